"""Tune one controller's gains for a population of uncertain bikes, then validate it.

:func:`tune_controller` (the role of MATLAB's ``systune`` over a population)
chooses the gains of a controller family (the package's skyhook,
groundhook or hybrid law, or any function of the gains that returns a
linear controller) that minimize the worst case or a quantile of ``a_w``
over speeds on an ISO 8608 road, over a *training* population drawn from
an :class:`~motocontrol.study.Uncertainty` (the nominal bike and a
scrambled Sobol sample), subject to every training bike's loop being
stable and, if asked, a floor on the balanced disk margin. It then
evaluates the tuned controller on a fresh *validation* population (another
scramble) and reports both, beside an optional baseline controller on the
same validation bikes: a design that is better only on the bikes it was
tuned on shows it there.

The search is a coarse grid over the gains' box (log-spaced for a gain
whose bounds span more than a decade) followed by bounded Nelder-Mead from
the best grid point; an infeasible gain (an unstable bike, a margin under
the floor) scores a penalty above every feasible one, so the optimizer
leaves it. Each evaluation is one batched population
(:func:`~motocontrol.study.population.population_figures`), on the study
engine if asked. The figures are sampled: the training and validation
worst cases are those of the bikes drawn.
"""

from __future__ import annotations

import dataclasses
import itertools
import math
from typing import Callable

import control
import numpy as np
import scipy.optimize

from .._validate import count
from ..control.hooks import groundhook, hybrid_hook, skyhook
from ..parameters import MotorcycleParameters
from ..units import kmh
from .batch import ModelBatch
from .population import PopulationFigures, RoadSpec, population_figures
from .uncertainty import Uncertainty

__all__ = ["TunedController", "tune_controller", "gains_text", "FAMILIES"]

#: The package's controller families by name: gains -> controller.
FAMILIES = {
    "skyhook": lambda g: skyhook(g[0] if len(g) == 1 else tuple(g)),
    "groundhook": lambda g: groundhook(g[0] if len(g) == 1 else tuple(g)),
    "hybrid": lambda g: hybrid_hook(g[0], float(g[1])),
}
# Score of an infeasible gain: above any feasible a_w [m/s^2].
_PENALTY = 1e6


@dataclasses.dataclass(frozen=True, eq=False)
class TunedController:
    """A controller tuned over a training population and validated on a fresh one.

    Attributes
    ----------
    family : str
        The family's name (or the function's).
    gains : tuple of float
        The tuned gains [their units: N s/m for the hook dampings].
    controller : control.StateSpace
        The tuned controller.
    objective : str
        ``"worst"`` or ``"quantile q"`` of each bike's largest ``a_w`` over the speeds.
    training, validation : PopulationFigures
        The figures of the tuned controller on both populations.
    training_value : float
        The objective on the training bikes [m/s^2].
    validation_value : float or None
        The objective on the validation bikes [m/s^2]; None if the tuned
        controller destabilizes one of them (``validation.stable`` shows which).
    baseline_value : float or None
        The baseline controller's objective on the validation bikes
        [m/s^2]; None without a baseline or if it destabilizes one
        (``baseline_stable``).
    baseline_stable : bool or None
        Whether the baseline keeps every validation bike stable (None
        without a baseline).
    evaluations : int
        Populations evaluated by the search.
    baseline : PopulationFigures or None
        The baseline controller's figures on the validation bikes (None
        without a baseline).
    """

    family: str
    gains: tuple
    controller: object
    objective: str
    training: PopulationFigures
    validation: PopulationFigures
    training_value: float
    validation_value: float
    baseline_value: float | None
    baseline_stable: bool | None
    evaluations: int
    baseline: PopulationFigures | None = None

    def table(self) -> str:
        """Text summary: gains, the objective on both populations, margins and stability.

        Returns
        -------
        str
            A few lines.
        """
        def line(name, figs, value):
            stable = int(figs.stable.sum())
            dm = figs.disk_margin
            margin = f", least disk margin {dm.min():.3g}" if dm.count() else ""
            shown = (f"{self.objective} a_w {value:.4g} m/s^2" if value is not None
                     else "UNSTABLE on some bikes")
            return f"{name}: {shown} over {len(figs)} bikes ({stable} stable){margin}"

        lines = [f"{self.family} tuned to {gains_text(self.family, self.gains)}",
                 line("training", self.training, self.training_value),
                 line("validation", self.validation, self.validation_value)]
        if self.baseline_stable is not None:
            lines.append("baseline on the validation bikes: " + (
                f"{self.objective} a_w {self.baseline_value:.4g} m/s^2" if self.baseline_stable
                else "UNSTABLE on some bikes"))
        lines.append("sampled figures: the worst bikes drawn, not a bound")
        return "\n".join(lines)

    def plot(self, fig=None) -> control.ControlPlot:
        """The validation bikes' ``a_w``: the tuned controller against the baseline.

        Parameters
        ----------
        fig : matplotlib.figure.Figure, optional
            An empty figure to draw in.

        Returns
        -------
        control.ControlPlot
            One axes: the empirical distribution function of each validation
            bike's largest ``a_w`` over the speeds [m/s^2], one step curve per
            controller (the stable bikes; the legend gives their count), the
            objective of each as a dashed line.

        Raises
        ------
        ValueError
            If no validation bike is stable with the tuned controller.
        """
        from .._figures import new_figure

        curves = [(f"tuned {self.family} ({gains_text(self.family, self.gains)})",
                   self.validation, self.validation_value)]
        if self.baseline is not None:
            curves.append(("baseline", self.baseline, self.baseline_value))
        if not self.validation.stable.any():
            raise ValueError("no validation bike is stable with the tuned controller: there is "
                             "no a_w to draw")
        fig = new_figure(fig, (6.4, 4.0))
        ax = fig.subplots()
        lines = []
        for k, (label, figs, value) in enumerate(curves):
            worst = np.sort(figs.worst_a_w.compressed())
            share = np.arange(1, worst.size + 1) / len(figs)
            lines.append(ax.step(worst, share, where="post", color=f"C{k}",
                                 label=f"{label}: {worst.size} of {len(figs)} stable")[0])
            if value is not None:
                lines.append(ax.axvline(value, color=f"C{k}", ls="--", lw=0.8))
        ax.set_xlabel("largest a_w over the speeds [m/s^2]")
        ax.set_ylabel("share of the validation bikes [-]")
        ax.set_ylim(0.0, 1.02)
        ax.set_title(f"{len(self.validation)} validation bikes, class "
                     f"{self.validation.road.road_class} (sampled; dashed: the {self.objective} "
                     f"of each)", fontsize="small")
        ax.legend(fontsize="small", loc="upper left")
        out = np.empty((1, 1), dtype=object)
        out[0, 0] = lines
        return control.ControlPlot(out, np.array([[ax]]), fig)


def gains_text(family: str, gains) -> str:
    """A hook family's gains with their units (``"c = 2000 N s/m"``, ``"c = ..., alpha = 0.5"``).

    Parameters
    ----------
    family : str
        A name of :data:`FAMILIES` (another: the numbers alone).
    gains : sequence of float
        The gains [N s/m; alpha -].

    Returns
    -------
    str
    """
    g = [f"{x:.5g}" for x in gains]
    if family == "hybrid" and len(g) == 2:
        return f"c = {g[0]} N s/m, alpha = {g[1]}"
    if family in FAMILIES:
        return ("c = " + g[0] if len(g) == 1 else f"c = {g[0]} (rear), {g[1]} (front)") + \
            " N s/m"
    return ", ".join(g)


def _family(family) -> tuple[str, Callable]:
    if isinstance(family, str):
        if family not in FAMILIES:
            raise ValueError(f"family must be one of {list(FAMILIES)} or a function of the "
                             f"gains returning a linear controller, got {family!r}")
        return family, FAMILIES[family]
    if callable(family):
        return getattr(family, "__name__", "controller"), family
    raise TypeError(f"family must be a name or a callable, got {type(family).__name__}")


def _bounds(bounds) -> np.ndarray:
    b = np.asarray(bounds, dtype=float)
    if b.ndim == 1:
        b = b[None, :]
    if b.ndim != 2 or b.shape[1] != 2 or not np.all(np.isfinite(b)) or np.any(b[:, 0] >= b[:, 1]):
        raise ValueError(f"bounds must be (low, high) per gain with low < high, finite, got "
                         f"{bounds!r}")
    return b


def _score(figs: PopulationFigures, quantile: float | None, floor: float | None) -> float:
    """The objective of one population (a penalty above every feasible value if infeasible)."""
    if not figs.stable.all():
        return _PENALTY * (1.0 + float(np.sum(~figs.stable)))
    if floor is not None and figs.disk_margin.min() < floor:
        return _PENALTY * (1.0 + float(floor - figs.disk_margin.min()))
    worst = figs.worst_a_w.filled(np.nan)
    return float(worst.max() if quantile is None else np.quantile(worst, quantile))


def _objective(objective) -> tuple:
    """``objective``: "worst" or a quantile in (0, 1) -> (quantile or None, its label)."""
    if objective == "worst":
        return None, "worst"
    if isinstance(objective, (int, float)) and not isinstance(objective, bool) \
            and 0 < objective < 1:
        return float(objective), f"quantile {float(objective):g}"
    raise ValueError(f"objective must be 'worst' or a quantile in (0, 1), got {objective!r}")


def tune_controller(family, bounds, params: MotorcycleParameters, uncertainty: Uncertainty, *,
                    objective: str | float = "worst", road_class: str = "C",
                    speeds=(kmh(80.0),), point: str | None = None, weighting: str = "Wk",
                    min_disk_margin: float | None = None, training: int = 64,
                    validation: int = 256, seed: int = 0, grid: int = 7, maxiter: int = 60,
                    baseline=None, coupling: str = "paper", workers: int | None = None,
                    scheduler: str | None = None, engine=None) -> TunedController:
    """Tune a controller family's gains over a training population, validate on a fresh one.

    Parameters
    ----------
    family : {"skyhook", "groundhook", "hybrid"} or callable
        The family: a package law (gains: the damping [N s/m], or (rear,
        front); the hybrid's ``(c [N s/m], alpha [-])``), or a function of
        the gains (a sequence of floats) returning a linear controller.
    bounds : sequence of (float, float)
        Box of each gain [its unit].
    params : MotorcycleParameters
        The nominal bike.
    uncertainty : Uncertainty
        The production spread the populations are drawn from.
    objective : "worst" or float
        Minimize the largest, or this quantile (in (0, 1)), of the bikes'
        largest ``a_w`` over ``speeds``.
    road_class, speeds, point, weighting
        The road of ``a_w`` (:class:`~motocontrol.study.population.RoadSpec`).
    min_disk_margin : float, optional
        Every training bike's balanced disk margin at least this [-], in (0, 2].
    training, validation : int
        Bikes of the two Sobol populations (powers of two; the nominal
        is added to the training one).
    seed : int
        Seed of the training scramble (validation: ``seed + 1``).
    grid : int
        Grid points per gain of the coarse search.
    maxiter : int
        Nelder-Mead iterations.
    baseline : control.LTI, optional
        A controller to compare on the validation bikes.
    coupling : {"paper", "absolute"}
        Form of Eq 10.
    workers, scheduler, engine
        The study engine for each population (:func:`~motocontrol.study.engine.run_chunks`).

    Returns
    -------
    TunedController
        The gains, the controller and both populations' figures.

    Raises
    ------
    TypeError
        For a bad family, nominal or uncertainty.
    ValueError
        For bad bounds, objective, margin floor, counts or road, a family
        that returns a controller the loops refuse, or no feasible gain on
        the grid or after the search (every gain destabilizes a training
        bike or misses the margin floor).

    Examples
    --------
    >>> import motocontrol as mc
    >>> from motocontrol import study
    >>> unc = study.Uncertainty({"c_r": (-0.3, 0.3), "m": (-0.2, 0.2)})
    >>> t = study.tune_controller("skyhook", [(200.0, 8000.0)], mc.MotorcycleParameters.paper(),
    ...                           unc, training=8, validation=8, grid=5, maxiter=10)
    >>> len(t.gains), t.validation_value is not None
    (1, True)
    """
    name, make = _family(family)
    b = _bounds(bounds)
    if not isinstance(params, MotorcycleParameters):
        raise TypeError(f"params must be a MotorcycleParameters, got {type(params).__name__}")
    if not isinstance(uncertainty, Uncertainty):
        raise TypeError(f"uncertainty must be a study.Uncertainty, got "
                        f"{type(uncertainty).__name__}")
    quantile, label = _objective(objective)
    if min_disk_margin is not None and not (isinstance(min_disk_margin, (int, float))
                                            and 0 < min_disk_margin <= 2):
        raise ValueError(f"min_disk_margin [-] must lie in (0, 2], got {min_disk_margin!r}")
    road = RoadSpec(road_class, tuple(np.atleast_1d(np.asarray(speeds, float))),
                    point or RoadSpec.point, weighting)
    n_grid, n_iter = count("grid", grid), count("maxiter", maxiter)
    import pandas as pd

    train = pd.concat([uncertainty.from_delta(uncertainty.nominal_delta(params)[None, :], params),
                       uncertainty.sample(training, params, method="sobol", seed=seed)],
                      ignore_index=True)
    valid = uncertainty.sample(validation, params, method="sobol", seed=seed + 1)
    # each population's bikes built once, for every gain and controller judged on them
    train, valid = (ModelBatch(t, coupling=coupling) for t in (train, valid))
    margins = min_disk_margin is not None
    options = dict(coupling=coupling, workers=workers, scheduler=scheduler, engine=engine,
                   chunk_size=max(1, math.ceil(len(train) / max(1, workers or 1))))
    log = b[:, 0] > 0
    log &= b[:, 1] / np.where(b[:, 0] > 0, b[:, 0], 1.0) > 10.0
    state = {"evaluations": 0}

    def gains_of(x):
        x = np.clip(x, 0.0, 1.0)
        lo, hi = b[:, 0], b[:, 1]
        return np.where(log, lo * (hi / np.where(log, lo, 1.0)) ** x, lo + x * (hi - lo))

    def score(x):
        controller = make(tuple(float(g) for g in gains_of(x)))
        state["evaluations"] += 1
        figs = population_figures(train, controller, road, margins=margins, **options)
        return _score(figs, quantile, min_disk_margin)

    axis = np.linspace(0.0, 1.0, n_grid)
    points = [np.array(p) for p in itertools.product(axis, repeat=len(b))]
    scores = [score(p) for p in points]
    k = int(np.argmin(scores))
    if scores[k] >= _PENALTY:
        raise ValueError(f"no gain of {name} on the {n_grid}-point grid over {b.tolist()} keeps "
                         f"every training bike stable" + (f" with a disk margin of at least "
                                                          f"{min_disk_margin:g}" if margins
                                                          else "") + ": widen the bounds or "
                         "narrow the uncertainty")
    r = scipy.optimize.minimize(score, points[k], method="Nelder-Mead",
                                bounds=[(0.0, 1.0)] * len(b),
                                options={"maxiter": n_iter, "xatol": 1e-4, "fatol": 1e-6})
    x = r.x if r.fun <= scores[k] else points[k]
    gains = tuple(float(g) for g in gains_of(x))
    controller = make(gains)
    if not isinstance(controller, control.LTI):
        raise ValueError(f"family {name!r} returned {type(controller).__name__}, not a linear "
                         f"python-control system")
    figs_t = population_figures(train, controller, road, margins=True, **options)
    figs_v = population_figures(valid, controller, road, margins=True, **options)
    fb = base_v = base_ok = None
    if baseline is not None:
        fb = population_figures(valid, baseline, road, margins=True, **options)
        base_ok = bool(fb.stable.all())
        base_v = _score(fb, quantile, None) if base_ok else None
    val_v = _score(figs_v, quantile, None) if figs_v.stable.all() else None
    return TunedController(name, gains, controller, label, figs_t, figs_v,
                           _score(figs_t, quantile, min_disk_margin), val_v, base_v, base_ok,
                           state["evaluations"], fb)
