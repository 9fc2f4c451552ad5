"""The worst bike of an uncertainty box for one controller, found by search.

:func:`worst_case` (the role of MATLAB's ``wcgain`` for this model's
figures) searches the box of a :class:`~motocontrol.study.Uncertainty` for
the bike whose loop with the controller is worst by a metric: the largest
``a_w`` over the speeds on an ISO 8608 road, the smallest balanced disk
margin, or the largest spectral abscissa. The search evaluates the nominal,
the box's corners (up to :data:`MAX_SEARCH_CORNERS`), a scrambled Sobol
sample, and then refines from the worst few by bounded quasi-Newton steps
(L-BFGS-B, forward-difference gradients in the normalized coordinates, each
gradient one batch of ``k + 1`` bikes). Every evaluation is the batched
closed loop (:mod:`motocontrol.study.loops`), equal to the single-bike route.

The result is a *sampled* worst case: the witness is a real bike whose
figure is the value (it re-evaluates to it through
:func:`~motocontrol.control.close_loop`), so the true worst case is at least
as bad, but nothing bounds how much worse it can be. A guaranteed bound
needs a proof (for stability, :func:`~motocontrol.study.robust_stability`);
:attr:`WorstCase.guaranteed` is False here and the text says "sampled".
An unstable bike in the box makes ``a_w`` and the disk margin meaningless:
the result then reports the most unstable bike found, with ``unstable``
True and no value.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pandas as pd
import scipy.optimize

from .._validate import count
from ..excitation import as_excitation_list
from ..parameters import MotorcycleParameters
from ..units import kmh
from .batch import ModelBatch
from .diskmargin import robust_disk_margin
from .gainbound import NORM_METRICS, worst_gain_bound
from .population import PopulationFigures, RoadSpec, bike_by_bike, population_figures
from .robust import parametric_lft
from .uncertainty import Uncertainty

__all__ = ["WorstCase", "worst_case", "METRICS", "METRIC_UNITS", "NORM_METRICS",
           "BOUND_METRICS", "MAX_SEARCH_CORNERS"]

#: The metrics and whether larger is worse.
METRICS = {"a_w": True, "disk_margin": False, "spectral_abscissa": True,
           "nonuniformity_a_w": True, **{name: True for name in NORM_METRICS}}
#: The unit of each metric.
METRIC_UNITS = {"a_w": "m/s^2", "disk_margin": "-", "spectral_abscissa": "1/s",
                "nonuniformity_a_w": "m/s^2",
                **{name: unit for name, (_, _, unit) in NORM_METRICS.items()}}
#: Most uncertain parameters whose 2^k corners the search evaluates (1024 bikes).
MAX_SEARCH_CORNERS = 10
#: Step of the forward differences in the normalized coordinates [-].
_FD_STEP = 1e-4
#: The metrics ``bound=True`` bounds: the disk margin from below (proven), ``a_w`` and the
#: road norms from above (:func:`~motocontrol.study.worst_gain_bound`, at the grid frequencies).
BOUND_METRICS = ("disk_margin", "a_w", *NORM_METRICS)
#: Why an unstable box has no bound (``bound=True``).
_UNSTABLE_NO_BOUND = "a bike of the box is unstable: no bike's figure bounds the box's"
#: Why a metric has no bound (``bound=True``), by metric.
_NO_BOUND = {"nonuniformity_a_w": ("the nonuniformities' exact steady state has no bound "
                                   "implemented (study.worst_gain_bound bounds the random "
                                   "road's a_w and road norms)"),
             "spectral_abscissa": ("the spectral abscissa has no mu bound here; "
                                   "study.robust_stability bounds how far the box stays stable"),
             None: "no bound of {metric!r} is implemented"}


def _tread_box(params, uncertainty) -> bool:
    """Whether a bike of the box has tread damping (the LFT then has no road inputs)."""
    return any(getattr(params, n) > 0 or n in uncertainty.names for n in ("c_tvr", "c_tvf"))


@dataclasses.dataclass(frozen=True, eq=False)
class WorstCase:
    """The worst bike found in an uncertainty box (:func:`worst_case`).

    Attributes
    ----------
    metric : str
        ``"a_w"`` [m/s^2], ``"nonuniformity_a_w"`` [m/s^2],
        ``"disk_margin"`` [-], ``"spectral_abscissa"`` [1/s] or a road norm
        of :data:`NORM_METRICS` (``"rms_defl_r"`` [m], ``"hinf_a_w"`` ...).
    value : float or None
        The witness's figure; None when an unstable bike was found (for
        ``a_w`` and the disk margin).
    nominal : float
        The nominal bike's figure.
    witness : MotorcycleParameters
        The worst bike (the most unstable one when ``unstable``).
    witness_delta : numpy.ndarray
        Its normalized coordinates in the box [-].
    unstable : bool
        Whether a bike in the box has an unstable loop.
    guaranteed : bool
        False: a sampled worst case (the module notes).
    evaluations : int
        Bikes evaluated.
    method : str
        How it was found.
    samples : PopulationFigures
        The figures of the corners and the sample (for plots and tables).
    bound : float or None
        With ``bound=True``: for the disk margin, a lower bound on the worst
        disk margin [-] of the box (:func:`~motocontrol.study.robust_disk_margin`);
        for ``a_w`` and the road norms, an upper bound on the worst [the
        metric's unit] at the frequencies of a grid
        (:func:`~motocontrol.study.worst_gain_bound`). None otherwise, or
        when there is none.
    bound_guaranteed : bool
        Whether :attr:`bound` is proven on the whole frequency axis (the
        disk margin's certificates); False for a grid value (``a_w`` and the
        road norms: proven at the grid frequencies only) or no bound.
    bound_label : str
        What :attr:`bound` is, or why there is none ("" without ``bound=True``).
    """

    metric: str
    value: float | None
    nominal: float
    witness: MotorcycleParameters
    witness_delta: np.ndarray
    unstable: bool
    guaranteed: bool
    evaluations: int
    method: str
    samples: PopulationFigures
    bound: float | None = None
    bound_guaranteed: bool = False
    bound_label: str = ""

    def __str__(self) -> str:
        unit = METRIC_UNITS[self.metric]
        if self.unstable:
            head = (f"worst case of {self.metric}: an UNSTABLE bike in the box (spectral "
                    f"abscissa {self._abscissa():.4g} 1/s)")
        else:
            head = (f"worst {self.metric} = {self.value:.4g} {unit} (nominal {self.nominal:.4g}"
                    f"), sampled, not guaranteed")
        text = f"{head}\n{self.method}\nwitness (normalized): {np.round(self.witness_delta, 4)}"
        side = "upper" if METRICS[self.metric] else "lower"
        if self.bound is not None:
            proof = "proven" if self.bound_guaranteed else "not proven on the whole axis"
            text += f"\n{side} bound {self.bound:.4g} {unit} ({proof}): {self.bound_label}"
        elif self.bound_label:
            text += f"\nno {side} bound: {self.bound_label}"
        return text

    def _abscissa(self) -> float:
        k = int(np.argmax(self.samples.spectral_abscissa))
        return float(self.samples.spectral_abscissa[k])


def _norm_values(loops, metric: str, road: RoadSpec) -> np.ndarray:
    """A road-norm metric per bike, the largest over the speeds (NaN for an unstable bike)."""
    output, field, _ = NORM_METRICS[metric]
    per_speed = [getattr(loops.road_norms(u, road.road_class, outputs=[output]), field)[:, 0]
                 for u in road.speeds]
    return np.ma.max(np.ma.stack(per_speed, axis=1), axis=1).filled(np.nan)


def _loop_values(loops, metric: str, road: RoadSpec, lines, stable) -> np.ndarray:
    """A road-norm or nonuniformity metric per bike (NaN for an unstable bike)."""
    if metric in NORM_METRICS:
        return _norm_values(loops, metric, road)
    out = np.full(len(loops), np.nan)
    if stable.any():
        comfort = loops.select(stable).nonuniformity_comfort(
            lines, np.asarray(road.speeds), point=road.point, weighting=road.weighting)
        out[stable] = np.asarray(comfort.a_w).max(axis=1)
    return out


def _bike_by_bike_box(params, uncertainty, controller) -> bool:
    """Whether the box's loops go bike by bike: a discrete controller, or tread damping in the
    nominal bike or among the uncertain parameters (:func:`bike_by_bike`)."""
    damped = any(n in ("c_tvr", "c_tvf") for n in uncertainty.names)
    return damped or bike_by_bike(ModelBatch([params]), controller)


def _figure(figs: PopulationFigures, metric: str) -> np.ndarray:
    """The metric per bike (NaN for an unstable bike where it has none)."""
    if metric == "a_w":
        return figs.worst_a_w.filled(np.nan)
    if metric == "disk_margin":
        return figs.disk_margin.filled(np.nan)
    return figs.spectral_abscissa.copy()


def worst_case(params: MotorcycleParameters, controller, uncertainty, *,
               metric: str = "a_w", road_class: str = "C", speeds=(kmh(80.0),),
               point: str | None = None, weighting: str = "Wk", nonuniformities=None,
               samples: int = 256,
               seed: int = 0, starts: int = 3, refine: bool = True, scale: float = 1.0,
               coupling: str = "paper", workers: int | None = None,
               scheduler: str | None = None, engine=None, bound: bool = False) -> WorstCase:
    """The worst bike of an uncertainty box for one controller, by a metric (sampled).

    Parameters
    ----------
    params : MotorcycleParameters
        The nominal bike.
    controller : control.LTI
        A continuous-time linear controller (:func:`~motocontrol.study.close_loops`).
    uncertainty : Uncertainty
        The box (:class:`~motocontrol.study.Uncertainty`).
    metric : str
        What is worst: ``"a_w"``, the largest ``a_w`` over ``speeds``
        [m/s^2] on the road; ``"nonuniformity_a_w"``, the largest ``a_w``
        [m/s^2] under ``nonuniformities``; ``"disk_margin"``, the smallest
        disk margin [-];
        ``"spectral_abscissa"``, the largest real part of a pole [1/s]; or a
        road norm of :data:`NORM_METRICS`, the largest over ``speeds``: the
        band RMS of the travel (``"rms_defl_r"``, ``"rms_defl_f"`` [m]), the
        dynamic tire loads (``"rms_F_tire_r"``, ``"rms_F_tire_f"`` [N]), the
        actuator forces (``"rms_u_r"``, ``"rms_u_f"`` [N]) or the H-infinity
        norm from the road velocity to the weighted saddle acceleration
        (``"hinf_a_w"`` [(m/s^2)/(m/s)]), each as
        :func:`~motocontrol.control.road_norms` gives it (0.5-80 Hz), computed
        in this process.
    road_class : str
        ISO 8608 class of ``a_w`` and the road norms.
    speeds : sequence of float
        Forward speeds U [m/s] of ``a_w`` and the road norms.
    point : str, optional
        The acceleration output of ``a_w`` (default the saddle).
    weighting : {"Wk", "Wd"}
        ISO 2631-1 weighting.
    nonuniformities : Excitation or list of Excitation, optional
        For ``metric="nonuniformity_a_w"`` (and only then): the periodic
        tire-wheel nonuniformities acting together; the metric is the
        largest ``a_w`` [m/s^2] of their exact steady state over ``speeds``
        (:meth:`LoopBatch.nonuniformity_comfort`).
    samples : int
        Sobol points in the box (a power of two).
    seed : int
        Seed of the scrambled Sobol sequence.
    starts : int
        Worst points the refinement starts from (0: none).
    refine : bool
        Refine by L-BFGS-B from the worst points.
    scale : float
        Factor on the box about the nominal (:meth:`~motocontrol.study.Uncertainty.box`).
    coupling : {"paper", "absolute"}
        Form of Eq 10.
    workers, scheduler, engine
        The study engine for the corners and the sample
        (:func:`~motocontrol.study.engine.run_chunks`).
    bound : bool
        Also bound the worst over the whole box, into :attr:`WorstCase.bound`
        (the box's parametric LFT: a continuous controller, stiffnesses,
        dampings and masses, no tread damping for the road metrics; cvxpy
        needed): with ``metric="disk_margin"`` from below, proven
        (:func:`~motocontrol.study.robust_disk_margin`); with ``"a_w"`` or a
        road norm from above, by a mixed-mu bound at each frequency of a
        grid integrated by its trapezoidal rule (proven at the grid
        frequencies, not between them: :func:`~motocontrol.study.worst_gain_bound`).

    Returns
    -------
    WorstCase
        The value, the witness bike and how it was found.

    Raises
    ------
    TypeError
        If ``params`` is not a MotorcycleParameters or ``uncertainty`` not
        an Uncertainty.
    ValueError
        For an unknown metric, a bad road, count or box, a controller
        :func:`~motocontrol.study.close_loops` refuses, or ``bound=True``
        with ``"nonuniformity_a_w"`` or ``"spectral_abscissa"`` (no bound),
        with a road metric and tread damping in the box, or with a
        controller or parameter the box's LFT refuses (a discrete-time
        controller, a parameter entering nonlinearly), before the search.
    ImportError
        With ``bound=True``, if cvxpy (with CLARABEL) is missing.

    Examples
    --------
    >>> import motocontrol as mc
    >>> from motocontrol import control as cd, study
    >>> unc = study.Uncertainty({"c_r": (-0.3, 0.3), "m": (-0.2, 0.2)})
    >>> wc = study.worst_case(mc.MotorcycleParameters.paper(), cd.skyhook(2000.0), unc,
    ...                       samples=16, refine=False)
    >>> wc.guaranteed, bool(wc.value >= wc.nominal)
    (False, True)
    """
    if not isinstance(params, MotorcycleParameters):
        raise TypeError(f"params must be a MotorcycleParameters, got {type(params).__name__}")
    if not isinstance(uncertainty, Uncertainty):
        raise TypeError(f"uncertainty must be a study.Uncertainty, got "
                        f"{type(uncertainty).__name__}")
    if metric not in METRICS:
        raise ValueError(f"metric must be one of {list(METRICS)}, got {metric!r}")
    if not isinstance(bound, bool):
        raise TypeError(f"bound must be True or False, got {type(bound).__name__} {bound!r}")
    if bound and metric not in BOUND_METRICS:
        raise ValueError(f"bound=True is for the metrics {list(BOUND_METRICS)}, not metric "
                         f"{metric!r}: "
                         + _NO_BOUND.get(metric, _NO_BOUND[None]).format(metric=metric))
    if bound and metric != "disk_margin" and _tread_box(params, uncertainty):
        raise ValueError(f"bound=True with metric {metric!r} needs the road inputs of the box's "
                         f"parametric LFT, which it has not with tread damping (c_tvr, c_tvf in "
                         f"the box or the nominal bike): leave tread damping out, or bound=False")
    single = _bike_by_bike_box(params, uncertainty, controller)
    if single and (metric in NORM_METRICS or metric == "nonuniformity_a_w"):
        raise ValueError(f"metric {metric!r} takes a population of loops: a continuous-time "
                         f"controller on bikes without tread damping; a discrete controller or "
                         f"tread damping is searched by a_w, disk_margin or spectral_abscissa, "
                         f"bike by bike")
    if (metric == "nonuniformity_a_w") != (nonuniformities is not None):
        raise ValueError("nonuniformities go with metric='nonuniformity_a_w' (the a_w of their "
                         "steady state), and that metric needs them")
    road = RoadSpec(road_class, tuple(np.atleast_1d(np.asarray(speeds, float))),
                    point or RoadSpec.point, weighting)
    lines = None
    if nonuniformities is not None:
        lines = as_excitation_list(nonuniformities)
        bad = [type(e).__name__ for e in lines if not e.periodic]
        if bad:
            raise ValueError(f"nonuniformities must be periodic (MassImbalance, Eccentricity, "
                             f"OutOfRoundness), got {bad}")
        for e in lines:
            e.check_fit(params)
    n_starts = 0 if not refine or starts == 0 else count("starts", starts)
    unc = uncertainty.scaled(scale) if scale != 1.0 else uncertainty
    if bound:  # what the bound needs (the box's LFT: a continuous controller, parameters
        # that enter affinely), refused before the search rather than after it
        parametric_lft(params, controller, unc.box(params), coupling=coupling,
                       actuator_inputs=metric == "disk_margin")
    k = len(unc.names)
    tables = [unc.from_delta(unc.nominal_delta(params)[None, :], params)]
    notes = ["the nominal"]
    if k <= MAX_SEARCH_CORNERS:
        tables.append(unc.corners(params))
        notes.append(f"{2 ** k} corners")
    tables.append(unc.sample(samples, params, method="sobol", seed=seed))
    notes.append(f"{samples} Sobol points")
    table = pd.concat(tables, ignore_index=True)
    figs = population_figures(table, controller, road, coupling=coupling,
                              margins=metric == "disk_margin", workers=workers,
                              scheduler=scheduler, engine=engine)
    larger_worse = METRICS[metric]
    if metric in NORM_METRICS or lines is not None:  # in this process
        values = _loop_values(ModelBatch(table, coupling=coupling).close_loop(controller),
                              metric, road, lines, figs.stable)
    else:
        values = _figure(figs, metric)
    deltas = unc.to_delta(table, params)
    unstable = metric != "spectral_abscissa" and not figs.stable.all()
    evaluations = len(table)
    if unstable:
        i = int(np.argmax(figs.spectral_abscissa))
        return WorstCase(metric, None, float(values[0]), unc.from_delta(deltas[i], params),
                         deltas[i], True, False, evaluations,
                         " + ".join(notes) + ": an unstable bike found (sampled)", figs,
                         bound_label=_UNSTABLE_NO_BOUND if bound else "")
    sign = -1.0 if larger_worse else 1.0  # minimize sign * value
    best_i = int(np.argmin(sign * values))
    best_x, best_v = deltas[best_i].copy(), float(values[best_i])
    if n_starts:
        order = np.argsort(sign * values)[:n_starts]
        refine_out = _refine(params, controller, unc, road, coupling, metric, sign,
                             deltas[order], lines)
        evaluations += refine_out.evaluations
        if refine_out.unstable is not None:
            x = refine_out.unstable
            return WorstCase(metric, None, float(values[0]), unc.from_delta(x, params), x, True,
                             False, evaluations,
                             " + ".join(notes) + " + L-BFGS-B refinement: an unstable bike found "
                             "(sampled)", figs, bound_label=_UNSTABLE_NO_BOUND if bound else "")
        if sign * refine_out.value < sign * best_v:
            best_x, best_v = refine_out.x, refine_out.value
        notes.append(f"L-BFGS-B from the {len(order)} worst (forward-difference gradients)")
    if bound and metric != "disk_margin":
        gb = worst_gain_bound(params, controller, unc, metric, road.road_class, road.speeds,
                              point=point if metric == "a_w" else None, weighting=weighting,
                              seed=seed, coupling=coupling)
        method = (" + ".join(notes) + f": {evaluations} bikes, sampled (no proof bounds the "
                  f"true worst); the upper bound: {gb.method}")
        if gb.value is not None and best_v > gb.value:  # each bike's own grid against the bound's
            method += (f"; the sampled worst exceeds the bound by {best_v / gb.value - 1:.2g} "
                       f"(relative): its a_w is integrated on its own grid, the bound on the "
                       f"common one")
        return WorstCase(metric, best_v, float(values[0]), unc.from_delta(best_x, params),
                         best_x, False, False, evaluations, method, figs, gb.value, False,
                         gb.label if gb.value is not None else gb.method)
    if bound:
        rd = robust_disk_margin(params, controller, unc, samples=samples, seed=seed,
                                coupling=coupling)
        method = " + ".join(notes) + f": {evaluations} bikes, sampled; the lower bound: {rd.method}"
        return WorstCase(metric, best_v, float(values[0]), unc.from_delta(best_x, params),
                         best_x, False, False, evaluations, method, figs, rd.lower,
                         rd.guaranteed, rd.lower_label if rd.lower is not None else rd.method)
    method = " + ".join(notes) + f": {evaluations} bikes, sampled (no proof bounds the true worst)"
    return WorstCase(metric, best_v, float(values[0]), unc.from_delta(best_x, params), best_x,
                     False, False, evaluations, method, figs)


def _refine(params, controller, unc, road, coupling, metric, sign, starts, lines=None):
    """Bounded L-BFGS-B from each start; stops at the first unstable bike it meets."""
    k = len(unc.names)
    state = {"evaluations": 0, "unstable": None}

    class _Unstable(Exception):
        pass

    single = _bike_by_bike_box(params, unc, controller)

    def evaluate(X):
        table = unc.from_delta(np.clip(X, -1, 1), params)
        state["evaluations"] += len(X)
        if single:  # bike by bike through the single-bike route
            figs = population_figures(table, controller, road, coupling=coupling,
                                      margins=metric == "disk_margin")
            if metric != "spectral_abscissa" and not figs.stable.all():
                state["unstable"] = np.clip(X[int(np.argmin(figs.stable))], -1, 1)
                raise _Unstable
            return sign * np.asarray(_figure(figs, metric), float)
        loops = ModelBatch(table, coupling=coupling).close_loop(controller)
        stable = loops.is_stable()
        if metric != "spectral_abscissa" and not stable.all():
            state["unstable"] = np.clip(X[int(np.argmin(stable))], -1, 1)
            raise _Unstable
        if metric == "a_w":
            v = loops.road_comfort(road.road_class, road.speeds, point=road.point,
                                   weighting=road.weighting).max(axis=1).filled(np.nan)
        elif metric == "disk_margin":
            v = loops.disk_margins().filled(np.nan)
        elif metric in NORM_METRICS or lines is not None:
            v = _loop_values(loops, metric, road, lines, stable)
        else:
            v = loops.poles().real.max(axis=1)
        return sign * np.asarray(v, float)

    def fun(x):
        # the point and its forward neighbours, stepping inward at the box's edge
        h = np.where(x + _FD_STEP <= 1, _FD_STEP, -_FD_STEP)
        X = np.vstack([x, x + np.diag(h)])
        v = evaluate(X)
        return float(v[0]), (v[1:] - v[0]) / h

    best = None
    try:
        for x0 in starts:
            r = scipy.optimize.minimize(fun, x0, jac=True, method="L-BFGS-B",
                                        bounds=[(-1.0, 1.0)] * k,
                                        options={"maxiter": 30, "ftol": 1e-10})
            if best is None or r.fun < best.fun:
                best = r
    except _Unstable:
        pass
    value = None if best is None else sign * float(best.fun)
    x = None if best is None else np.clip(best.x, -1, 1)
    return _Refined(value, x, state["evaluations"], state["unstable"])


@dataclasses.dataclass(frozen=True)
class _Refined:
    value: float | None
    x: np.ndarray | None
    evaluations: int
    unstable: np.ndarray | None
