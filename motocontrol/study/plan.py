"""Design-study files: a whole study in one TOML file, read, checked and run.

A design-study file names the motorcycle, the speeds and the comfort
measure once, and then any of five studies, each a section (for the robust
study, also the uncertain parameters, ``[uncertainty]``, and the controller
it judges, ``[controller]``); the command ``motocontrol study STUDY.toml
--out DIR`` runs it (:func:`read_plan`, :func:`run_plan`) and writes the
results. Examples ship with the package (:func:`example_plan_text`;
``motocontrol study --template FILE`` writes the first). Every key, its
unit and default: the documentation's command line page, "The study file
format". An unknown key, a missing required key, a wrong type or a value
out of range is an error naming the file, the table and the key, found
before any study runs.
"""

from __future__ import annotations

import contextlib
import dataclasses
import math
import numbers
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from .. import standards
from .._validate import check_names
from ..model import COUPLINGS, build_model
from .._files import parse_toml, read_text_file
from ..parameters import PARAMETER_INFO, MotorcycleParameters
from ..signals import DEFAULT_POINT
from ..units import kmh, to_kmh
from .engine import Engine, progress_function
from .distributions import NONUNIFORMITY_KINDS, SAMPLING_METHODS, Nonuniformity, Normal, Uniform
from .montecarlo import BOUNDARIES_H, MonteCarlo, check_result_size, monte_carlo
from .mounting import Mounting, check_n_angles, match_mounting
from .sensitivities import Sensitivity, sensitivity
from .tolerance import TOLERANCE_KINDS, ToleranceSpec, tolerance_spec
from .population import PopulationFigures, RoadSpec, bike_by_bike
from .robust import RobustStability, parametric_lft, robust_stability
from .seat import SeatAbsorber, check_seat_arguments, seat_absorber
from .tuning import FAMILIES, TunedController, gains_text, tune_controller
from .uncertainty import Uncertainty
from .worstcase import BOUND_METRICS, METRIC_UNITS, METRICS, worst_case

__all__ = ["StudyPlan", "StudyResults", "ControllerSpec", "RobustResults", "read_plan",
           "parse_plan", "run_plan", "example_plan_text", "PLAN_KEYS", "STUDY_SECTIONS",
           "CONTROLLER_LAWS"]

#: The study sections of a design-study file, in the order they run (the quick ones first).
STUDY_SECTIONS = ("sensitivity", "tolerance", "mounting", "monte_carlo", "robust", "seat")
#: The laws of a ``[controller]`` table.
CONTROLLER_LAWS = ("skyhook", "groundhook", "hybrid", "state_space")
#: The keys of each table of a design-study file ("" is the top level).
PLAN_KEYS = {
    "": ("description", "parameters", "coupling", "seed", "point", "kind", "weighting",
         "speeds", "uncertainty", "controller") + STUDY_SECTIONS,
    "speeds": ("from_kmh", "to_kmh", "count", "kmh"),
    "monte_carlo": ("samples", "method", "boundaries_h", "confidence", "chunk_size",
                    "parameters", "nonuniformity"),
    "sensitivity": ("parameters", "step", "nonuniformity"),
    "tolerance": ("exposure_h", "nonuniformities", "wheels"),
    "mounting": ("wheel", "imbalance_kg", "runout_m", "objective", "n_angles"),
    "nonuniformity": ("kind", "wheel", "amplitude", "angle", "nominal"),
    "uniform": ("distribution", "low", "high", "relative"),
    "normal": ("distribution", "mean", "sd", "low", "high", "relative"),
    # an entry of [uncertainty] (whose keys are parameter names): a range, a distribution
    "uncertainty.range": ("low", "high", "absolute"),
    "uncertainty.uniform": ("distribution", "low", "high", "absolute"),
    "uncertainty.normal": ("distribution", "mean", "sd", "low", "high", "absolute"),
    "controller": ("law", "c", "alpha", "A", "B", "C", "D", "inputs", "outputs", "file"),
    # a controller file (file = "K.toml"): the state-space keys of [controller]
    "controller.file": ("A", "B", "C", "D", "inputs", "outputs"),
    "robust": ("road_class", "speeds_kmh", "samples", "worst_case", "bound", "stability",
               "tune"),
    "robust.tune": ("family", "bounds", "objective", "min_disk_margin", "training",
                    "validation", "grid", "maxiter"),
    "seat": ("point", "road_classes", "speeds_kmh", "wheel", "imbalance_kg", "runout_m",
             "k_bounds", "c_bounds", "max_sag_m", "grid", "aggregate"),
}
# The keys of [controller] each law takes.
_LAW_KEYS = {"skyhook": ("law", "c"), "groundhook": ("law", "c"),
             "hybrid": ("law", "c", "alpha"),
             "state_space": ("law", "A", "B", "C", "D", "inputs", "outputs", "file")}
_STATE_SPACE_KEYS = ("A", "B", "C", "D", "inputs", "outputs")
_EXAMPLES = {"study": "example_study.toml", "robust": "example_robust.toml",
             "rider": "example_rider.toml"}
_FIELDS = tuple(f.name for f in dataclasses.fields(MotorcycleParameters))


@dataclasses.dataclass(frozen=True, eq=False)
class StudyPlan:
    """A checked design study, ready to run (:func:`read_plan`, :func:`parse_plan`).

    Attributes
    ----------
    source : str
        The file it came from (or ``"<text>"``).
    text : str
        The file's text, verbatim (for the results' metadata).
    description : str
        Free text.
    params : MotorcycleParameters
        The motorcycle.
    params_source : str
        ``"paper"``, ``"measured"`` or the parameter file's path.
    coupling : str
        The form of Eq 10.
    seed : int
        The seed of every random draw.
    speeds : numpy.ndarray
        Speeds U [m/s].
    point, kind, weighting : str or float
        The comfort measure.
    studies : dict
        Per study section present, the keyword arguments of its function.
    uncertainty : Uncertainty or None
        The ``[uncertainty]`` table (checked against ``params``), for the
        robust study; None without one.
    controller : ControllerSpec or None
        The ``[controller]`` table (checked against the plant), the
        controller the robust study judges; None without one.
    """

    source: str
    text: str
    description: str
    params: MotorcycleParameters
    params_source: str
    coupling: str
    seed: int
    speeds: np.ndarray
    point: object
    kind: str
    weighting: str
    studies: dict
    uncertainty: Uncertainty | None = None
    controller: ControllerSpec | None = None


@dataclasses.dataclass(frozen=True, eq=False)
class ControllerSpec:
    """The controller of a ``[controller]`` table, built and checked against the plant.

    Attributes
    ----------
    law : str
        One of :data:`CONTROLLER_LAWS`.
    settings : dict
        The table's values as read: ``c`` [N s/m] (a number or ``[rear,
        front]``) and ``alpha`` [-] for the hook laws; ``A``, ``B``, ``C``,
        ``D`` (lists of rows), ``inputs``, ``outputs`` and, when read from
        one, ``file`` (its path) for ``"state_space"``.
    system : control.StateSpace
        The controller (continuous time; signal names the plant's).
    """

    law: str
    settings: dict
    system: object

    def __str__(self) -> str:
        s = self.settings
        if self.law != "state_space":
            c = s["c"]
            c = (f"c = {c:g} N s/m" if not isinstance(c, list)
                 else f"c = {c[0]:g} N s/m (rear), {c[1]:g} N s/m (front)")
            return f"{self.law}, {c}" + (f", alpha = {s['alpha']:g}" if "alpha" in s else "")
        n = len(s["A"])
        source = f" from {s['file']}" if "file" in s else ""
        return (f"state space{source}: {n} state{'s' if n != 1 else ''}, inputs "
                f"{', '.join(s['inputs'])}, outputs {', '.join(s['outputs'])}")


def _bound_text(metric: str, wc, unit: str) -> str:
    """``"; <= 1.8 m/s^2 over the whole box (...)"``: the bound of a worst case, if it has one."""
    if wc.bound is None:
        return ""
    side = ">=" if metric == "disk_margin" else "<="
    proof = ("proven" if wc.bound_guaranteed else
             "proven at the grid frequencies, not between them")
    return f"; {side} {wc.bound:.4g}{unit} over the whole box ({proof})"


@dataclasses.dataclass(frozen=True, eq=False)
class RobustResults:
    """The robust study of a design-study file (``[robust]``), as :func:`run_plan` ran it.

    Attributes
    ----------
    controller : ControllerSpec
        The controller judged (``[controller]``; the tuning's baseline).
    road : RoadSpec
        The road, speeds, point and weighting of ``a_w``.
    worst_cases : dict of str to WorstCase
        Per metric of ``worst_case``, in the file's order: the worst bike
        found in the box, *sampled* (:mod:`motocontrol.study.worstcase`),
        with ``bound = true`` also a bound over the whole box where the
        metric has one (:attr:`~motocontrol.study.WorstCase.bound`).
    tuned : TunedController or None
        The ``[robust.tune]`` controller, validated on fresh bikes beside
        ``controller``; None without that table.
    stability : RobustStability or None
        With ``stability = true``: how far the box may be scaled about the
        nominal bike before a bike is unstable, a sampled upper bound and a
        guaranteed lower one (:func:`~motocontrol.study.robust_stability`).
    """

    controller: ControllerSpec
    road: RoadSpec
    worst_cases: dict
    tuned: TunedController | None
    stability: RobustStability | None = None

    @property
    def population(self) -> PopulationFigures:
        """The figures of the searched bikes (the nominal, corners and Sobol points).

        Every search evaluates the same bikes; the disk-margin search's
        figures, if it ran, hold every figure (the others leave the margins out).
        """
        wc = self.worst_cases.get("disk_margin") or next(iter(self.worst_cases.values()))
        return wc.samples

    def lines(self) -> list[str]:
        """One line per result: each worst case and the tuning.

        Returns
        -------
        list of str
            ``"worst a_w = ... m/s^2 (nominal ...), sampled ..."`` per metric
            (or the unstable bike found), then the tuned gains and their
            validation against the baseline.
        """
        out = []
        for metric, wc in self.worst_cases.items():
            unit = "" if METRIC_UNITS[metric] == "-" else f" {METRIC_UNITS[metric]}"
            if wc.unstable:
                out.append(f"worst {metric}: an UNSTABLE bike in the box with {self.controller} "
                           f"(sampled; {wc.evaluations} bikes evaluated)")
            else:
                out.append(f"worst {metric} = {wc.value:.4g}{unit} (nominal {wc.nominal:.4g}"
                           f"{unit}), sampled: the worst of {wc.evaluations} bikes, not a bound"
                           + _bound_text(metric, wc, unit))
        s = self.stability
        if s is not None:
            lower = "no bound" if s.lower is None else f"{s.lower:.4g} times the box"
            above = (f"a bike at {s.upper:.4g} times it is unstable (sampled witness)"
                     if s.upper is not None else
                     f"no unstable bike found up to {s.beta_max:g} times it (sampled)")
            out.append(f"robust stability: every bike within {lower} about the nominal bike is "
                       f"stable ({'proven' if s.guaranteed else 'not proven'}); {above}")
        t = self.tuned
        if t is not None:
            def shown(v):
                return "UNSTABLE on some bikes" if v is None else f"{v:.4g} m/s^2"

            out.append(f"{t.family} tuned to {gains_text(t.family, t.gains)}: "
                       f"{t.objective} a_w on {len(t.validation)} validation bikes "
                       f"{shown(t.validation_value)} (the [controller]: "
                       f"{shown(t.baseline_value)})")
        return out


@dataclasses.dataclass(frozen=True, eq=False)
class StudyResults:
    """The results of a run design study (:func:`run_plan`); None where not asked for.

    Attributes
    ----------
    plan : StudyPlan
    monte_carlo : MonteCarlo or None
    sensitivity : Sensitivity or None
    tolerance : ToleranceSpec or None
    mounting : Mounting or None
    engine : str
        Where the Monte Carlo and the robust study ran.
    robust : RobustResults or None
    seat : SeatAbsorber or None
        The ``[seat]`` study: the saddle cushion as an absorber.
    """

    plan: StudyPlan
    monte_carlo: MonteCarlo | None
    sensitivity: Sensitivity | None
    tolerance: ToleranceSpec | None
    mounting: Mounting | None
    engine: str
    robust: RobustResults | None = None
    seat: SeatAbsorber | None = None

    def lines(self) -> list[str]:
        """The headline of each study that has one: the robust study's and the seat's.

        Returns
        -------
        list of str
            ``"robust: ..."`` lines (:meth:`RobustResults.lines`) and a
            ``"seat: ..."`` line (:meth:`~motocontrol.study.SeatAbsorber.lines`).
        """
        out = []
        if self.robust is not None:
            out += [f"robust: {line}" for line in self.robust.lines()]
        if self.seat is not None:
            out += [f"seat: {line}" for line in self.seat.lines()]
        return out


def example_plan_text(which: str = "study") -> str:
    """The text of an example design-study file shipped with the package.

    Parameters
    ----------
    which : {"study", "robust", "rider"}
        ``"study"``: the tire-wheel studies (every section but the robust
        and the seat ones); ``"robust"``: a controller over uncertain bikes
        (``[robust]``); ``"rider"``: the saddle cushion as an absorber for
        the biodynamic rider (``[seat]``).

    Returns
    -------
    str
        A complete study, ready to copy and edit.

    Raises
    ------
    ValueError
        For another ``which``.
    """
    from importlib import resources

    if which not in _EXAMPLES:
        raise ValueError(f"which must be one of {', '.join(map(repr, _EXAMPLES))}, got {which!r}")
    return resources.files("motocontrol").joinpath("data", _EXAMPLES[which]).read_text("utf-8")


def read_plan(path) -> StudyPlan:
    """Read and check a design-study file (format in the module docstring).

    Parameters
    ----------
    path : str or os.PathLike
        The TOML file (a regular file of at most 1 MiB).

    Returns
    -------
    StudyPlan

    Raises
    ------
    FileNotFoundError, OSError
        If it cannot be read, naming it.
    ValueError, TypeError
        For invalid TOML or a bad key or value, naming the file, the table
        and the key.
    """
    path = Path(path)
    text = read_text_file(path, "study file")
    return parse_plan(text, source=str(path), base_dir=path.parent)


def parse_plan(text: str, *, source: str = "<text>", base_dir=".") -> StudyPlan:
    """Check the text of a design-study file.

    Parameters
    ----------
    text : str
        TOML text (format in the module docstring).
    source : str
        The name errors give for it.
    base_dir : str or os.PathLike
        The folder a relative parameter or controller file is found in.

    Returns
    -------
    StudyPlan

    Raises
    ------
    ValueError, TypeError
        For invalid TOML or a bad key or value, naming the source, the table
        and the key.
    """
    where = f"study file {source!r}"
    doc = parse_toml(text, where)
    _keys(doc, "", where)
    description = doc.get("description", "")
    if not isinstance(description, str):
        raise TypeError(f"{where}: description must be a string")
    params, params_source = _params(doc.get("parameters", "paper"), where, Path(base_dir))
    coupling = doc.get("coupling", "paper")
    if coupling not in COUPLINGS:
        raise ValueError(f"{where}: coupling must be one of {', '.join(map(repr, COUPLINGS))}, "
                         f"got {coupling!r}")
    seed = _integer(doc.get("seed", 0), where, "seed", low=0)
    point = doc.get("point", DEFAULT_POINT)
    if isinstance(point, bool) or not isinstance(point, (str, numbers.Real)):
        raise TypeError(f"{where}: point must be an output name or a position x [m], "
                        f"got {point!r}")
    kind = _string(doc.get("kind", "reduced_comfort"), where, "kind")
    weighting = _string(doc.get("weighting", "Wk"), where, "weighting")
    if "speeds" not in doc:
        raise TypeError(f"{where}: missing table [speeds] (from_kmh, to_kmh, count or kmh)")
    speeds = _speeds(doc["speeds"], f"{where}, [speeds]")
    uncertainty = (_uncertainty(doc["uncertainty"], f"{where}, [uncertainty]", params)
                   if "uncertainty" in doc else None)
    controller = (_controller(doc["controller"], f"{where}, [controller]", params, coupling,
                              Path(base_dir)) if "controller" in doc else None)
    present = [s for s in STUDY_SECTIONS if s in doc]  # in the order they run
    if not present:
        raise TypeError(f"{where}: no study to run; add at least one of the tables "
                        f"{', '.join(f'[{s}]' for s in STUDY_SECTIONS)}")
    studies = {}
    for name in present:
        at = f"{where}, [{name}]"
        table = doc[name]
        if not isinstance(table, dict):
            raise TypeError(f"{at}: must be a table")
        _keys(table, name, at)
        studies[name] = _SECTIONS[name](table, at, params)
    if "monte_carlo" in studies:
        try:
            check_result_size(studies["monte_carlo"]["n"], speeds.size)
        except ValueError as exc:
            raise ValueError(f"{where}, [monte_carlo]: {exc}") from None
    if "robust" in studies:
        _robust_needs(studies["robust"], f"{where}, [robust]", uncertainty, controller, point,
                      speeds)
    plan = StudyPlan(source, text, description, params, params_source, coupling, seed,
                     speeds, point, kind, weighting, studies, uncertainty, controller)
    _check_measure(plan, where)
    return plan


def run_plan(plan: StudyPlan, *, workers: int | None = None, scheduler: str | None = None,
             progress=None, connect_timeout_s: float = 10.0) -> StudyResults:
    """Run every study of a plan.

    Parameters
    ----------
    plan : StudyPlan
        From :func:`read_plan` or :func:`parse_plan`.
    workers : int, optional
        Run the Monte Carlo and the robust study on a local Dask cluster of
        this many processes.
    scheduler : str, optional
        Run them on an existing Dask scheduler (``"tcp://host:8786"``).
    progress : bool or callable, optional
        ``progress(done, total, label)``: as each study starts (``total``
        the number of studies) and for each of the Monte Carlo's chunks
        (:func:`~motocontrol.study.monte_carlo`, ``label`` ``"monte_carlo"``);
        True: a bar on standard error (:func:`~motocontrol.study.engine.progress_function`).
    connect_timeout_s : float
        How long [s] to wait for ``scheduler``'s handshake.

    Returns
    -------
    StudyResults
    """
    if not isinstance(plan, StudyPlan):
        raise TypeError(f"plan must be a StudyPlan, got {type(plan).__name__}")
    if workers is not None and scheduler is not None:
        raise ValueError("give workers or scheduler, not both")
    measure = dict(point=plan.point, kind=plan.kind)
    model = build_model(plan.params, coupling=plan.coupling)
    s = plan.studies
    done = {}
    # the engine is checked and connected before any study runs: a wrong
    # address or worker count fails at once
    progress = progress_function(progress)
    engine = Engine(workers, scheduler, connect_timeout_s=connect_timeout_s)
    remote = "monte_carlo" in s or "robust" in s  # the studies that run in chunks
    with engine if remote else contextlib.nullcontext():
        _run_studies(plan, model, engine, measure, progress, done)
    mc_run = done.get("monte_carlo")
    where = (mc_run.engine if mc_run is not None else engine.description if remote
             else "in-process")
    return StudyResults(plan, mc_run, done.get("sensitivity"), done.get("tolerance"),
                        done.get("mounting"), where, done.get("robust"), done.get("seat"))


def _run_studies(plan, model, engine, measure, progress, done) -> None:
    total = len(plan.studies)
    for k, (name, kw) in enumerate(plan.studies.items()):
        if progress is not None:
            progress(k, total, f"{name} (study {k + 1} of {total})")
        try:
            if name == "monte_carlo":
                done[name] = monte_carlo(speeds=plan.speeds, base=plan.params,
                                         coupling=plan.coupling, seed=plan.seed,
                                         weighting=plan.weighting, engine=engine,
                                         progress=progress, **measure, **kw)
            elif name == "sensitivity":
                kw = dict(kw)
                ex = kw.pop("excitations")
                done[name] = sensitivity(model, excitations=ex or None,
                                         speeds=plan.speeds if ex else None,
                                         weighting=plan.weighting, **measure, **kw)
            elif name == "tolerance":
                done[name] = tolerance_spec(model, speeds=plan.speeds, **measure, **kw)
            elif name == "robust":
                done[name] = _run_robust(plan, engine, kw)
            elif name == "seat":
                done[name] = seat_absorber(plan.params, coupling=plan.coupling,
                                           **_seat_call(kw, plan.speeds))
            else:
                done[name] = match_mounting(model, speeds=plan.speeds, weighting=plan.weighting,
                                            **measure, **kw)
        except (ValueError, TypeError) as exc:
            raise type(exc)(f"study file {plan.source!r}, [{name}]: {exc}") from None
    if progress is not None:
        progress(total, total, "studies done")


def _run_robust(plan, engine, kw) -> RobustResults:
    """``[robust]``: each worst case, then the tuning with the controller as its baseline."""
    K = plan.controller.system
    road = RoadSpec(kw["road_class"], tuple(kw["speeds"]), plan.point, plan.weighting)
    common = dict(road_class=road.road_class, speeds=road.speeds, point=road.point,
                  weighting=road.weighting, seed=plan.seed, coupling=plan.coupling,
                  engine=engine)
    worst = {metric: worst_case(plan.params, K, plan.uncertainty, metric=metric,
                                samples=kw["samples"],
                                bound=kw["bound"] and metric in BOUND_METRICS, **common)
             for metric in kw["worst_case"]}
    tuned = None
    if kw["tune"] is not None:
        t = dict(kw["tune"])
        tuned = tune_controller(t.pop("family"), t.pop("bounds"), plan.params,
                                plan.uncertainty, baseline=K, **t, **common)
    stability = (robust_stability(plan.params, K, plan.uncertainty.box(plan.params),
                                  samples=kw["samples"], seed=plan.seed, coupling=plan.coupling)
                 if kw["stability"] else None)
    return RobustResults(plan.controller, road, worst, tuned, stability)


# ------------------------------------------------------------------- checks
def _keys(table: Mapping, name: str, where: str) -> None:
    known = PLAN_KEYS[name]
    unknown = [k for k in table if k not in known]
    if unknown:
        raise TypeError(f"{where}: unknown key(s) {', '.join(map(repr, unknown))}; known keys "
                        f"are: {', '.join(known)}")


def _string(value, where: str, key: str) -> str:
    if not isinstance(value, str):
        raise TypeError(f"{where}: {key} must be a string, got {value!r}")
    return value


def _number(value, where: str, key: str, unit: str) -> float:
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{where}: {key} [{unit}] must be a number, got {value!r}")
    x = float(value)
    if not math.isfinite(x):
        raise ValueError(f"{where}: {key} [{unit}] must be finite, got {value!r}")
    return x


def _exposure(value, where: str, key: str) -> float:
    """An exposure time [h] by the one rule of the library (check_exposure_time)."""
    from ..standards import check_exposure_time

    _number(value, where, key, "h")
    try:
        return check_exposure_time(value, key)
    except ValueError as exc:
        raise ValueError(f"{where}: {exc}") from None


def _integer(value, where: str, key: str, *, low: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        raise TypeError(f"{where}: {key} must be an integer, got {value!r}")
    if value < low:
        raise ValueError(f"{where}: {key} must be at least {low}, got {value}")
    return int(value)


def _names(value, where: str, key: str) -> list[str]:
    if not isinstance(value, list) or not value or not all(isinstance(v, str) for v in value):
        raise TypeError(f"{where}: {key} must be a non-empty list of strings, got {value!r}")
    return list(value)


def _params(value, where: str, base_dir: Path):
    if value == "paper":
        return MotorcycleParameters.paper(), "paper"
    if value == "measured":
        return MotorcycleParameters.paper_measured(), "measured"
    if not isinstance(value, str) or not value:
        raise TypeError(f"{where}: parameters must be \"paper\", \"measured\" or a parameter "
                        f"file, got {value!r}")
    path = Path(value)
    if not path.is_absolute():
        path = base_dir / path
    try:
        return MotorcycleParameters.from_toml(path), str(path)
    except (ValueError, TypeError, OSError) as exc:
        raise type(exc)(f"{where}: parameters: {exc}") from None


def _unknown_field(name: str) -> str:
    import difflib

    near = difflib.get_close_matches(name, _FIELDS, n=3)
    hint = f"; did you mean {' or '.join(map(repr, near))}?" if near else ""
    return f"{name!r} is not a parameter of the model{hint}"


def _speeds(table, where: str) -> np.ndarray:
    if not isinstance(table, dict):
        raise TypeError(f"{where}: must be a table (from_kmh, to_kmh, count or kmh)")
    _keys(table, "speeds", where)
    if "kmh" in table:
        if set(table) != {"kmh"}:
            raise TypeError(f"{where}: give kmh or from_kmh, to_kmh and count, not both")
        return _speed_list(table["kmh"], where, "kmh")
    missing = [k for k in ("from_kmh", "to_kmh", "count") if k not in table]
    if missing:
        raise TypeError(f"{where}: missing key(s) {', '.join(missing)} (or give kmh = [...])")
    lo = _number(table["from_kmh"], where, "from_kmh", "km/h")
    hi = _number(table["to_kmh"], where, "to_kmh", "km/h")
    n = _integer(table["count"], where, "count", low=1)
    if n > 10_000:
        raise ValueError(f"{where}: count must be at most 10000, got {n}")
    if hi < lo or (n > 1 and hi == lo):
        raise ValueError(f"{where}: to_kmh must exceed from_kmh, got {lo:g} ... {hi:g}")
    if n == 1 and hi != lo:
        raise ValueError(f"{where}: count = 1 is one speed: give from_kmh = to_kmh (or "
                         f"kmh = [...]), got {lo:g} ... {hi:g}")
    v = np.linspace(lo, hi, n)
    return _checked_speeds(v, where)


def _speed_list(values, where: str, key: str) -> np.ndarray:
    """A list of speeds [km/h] as given (``key = [...]``), checked: speeds U [m/s]."""
    if not isinstance(values, list) or not values:
        raise TypeError(f"{where}: {key} must be a non-empty list of speeds [km/h]")
    return _checked_speeds(np.array([_number(x, where, key, "km/h") for x in values]), where,
                           "speeds" if key == "kmh" else key)


def _checked_speeds(v: np.ndarray, where: str, key: str = "speeds") -> np.ndarray:
    if np.any(v <= 0):
        raise ValueError(f"{where}: {key} [km/h] must be positive, got {v[v <= 0][0]:g}")
    from ..limits import MAX_SPEED

    top = to_kmh(MAX_SPEED)
    if np.any(v > top):
        raise ValueError(f"{where}: {key} [km/h] must be at most {top:g} km/h (MAX_SPEED), "
                         f"got {v.max():g}")
    return kmh(v)


def _distribution(value, where: str, key: str, unit: str = "its unit"):
    if isinstance(value, dict):
        name = value.get("distribution")
        if name not in ("uniform", "normal"):
            raise ValueError(f"{where}: {key}.distribution must be \"uniform\" or \"normal\", "
                             f"got {name!r}")
        _keys(value, name, f"{where}: {key}")
        args = {k: v for k, v in value.items() if k != "distribution"}
        for k, v in args.items():
            if k == "relative":
                if not isinstance(v, bool):
                    raise TypeError(f"{where}: {key}.relative must be true or false, got {v!r}")
            else:
                _number(v, where, f"{key}.{k}", "-" if value.get("relative") else unit)
        need = ("low", "high") if name == "uniform" else ("mean", "sd")
        missing = [k for k in need if k not in args]
        if missing:
            raise TypeError(f"{where}: {key}: a {name} distribution needs "
                            f"{' and '.join(missing)}")
        try:
            return (Uniform if name == "uniform" else Normal)(**args)
        except (ValueError, TypeError) as exc:
            raise type(exc)(f"{where}: {key}: {exc}") from None
    return None


def _nonuniformities(tables, where: str, *, fixed: bool) -> list:
    if not isinstance(tables, list) or not all(isinstance(t, dict) for t in tables):
        raise TypeError(f"{where}: nonuniformity must be an array of tables "
                        f"([[...nonuniformity]])")
    out = []
    for i, t in enumerate(tables, start=1):
        at = f"{where}, nonuniformity {i}"
        _keys(t, "nonuniformity", at)
        for k in ("kind", "wheel", "amplitude"):
            if k not in t:
                raise TypeError(f"{at}: missing key {k!r}")
        if t["kind"] not in NONUNIFORMITY_KINDS:
            raise ValueError(f"{at}: kind must be one of {', '.join(map(repr, NONUNIFORMITY_KINDS))}"
                             f", got {t['kind']!r}")
        unit = "kg" if t["kind"] == "imbalance" else "m"
        kw = {}
        if fixed and t["kind"] == "out_of_roundness" and "angle" in t:
            raise TypeError(f"{at}: angle: one out-of-roundness alone has no phase to set "
                            f"(its major axis's position matters only against another "
                            f"elliptical tire); leave angle out")
        for k, u in (("amplitude", unit), ("angle", "rad")):
            if k not in t:
                continue
            d = _distribution(t[k], at, k, u)
            if d is not None and fixed:
                raise TypeError(f"{at}: {k} must be a number [{u}] here (one motorcycle), not "
                                f"a distribution")
            kw[k] = d if d is not None else _number(t[k], at, k, u)
        if "nominal" in t:
            kw["nominal"] = _number(t["nominal"], at, "nominal", unit)
        if fixed and "angle" not in kw:
            kw["angle"] = 0.0
        if not isinstance(kw["amplitude"], (Uniform, Normal)) and kw["amplitude"] < 0:
            raise ValueError(f"{at}: amplitude [{unit}] must be >= 0, got {kw['amplitude']:g}")
        try:
            out.append(Nonuniformity(t["kind"], t["wheel"], **kw))
        except (ValueError, TypeError) as exc:
            raise type(exc)(f"{at}: {exc}") from None
    return out


def _uncertainty(table, where: str, params) -> Uncertainty:
    """``[uncertainty]``: parameter name = [low, high], or a table (a range or a distribution)."""
    if not isinstance(table, dict) or not table:
        raise TypeError(f"{where}: must be a table of parameter name = [low, high] (or a "
                        f"table), with at least one parameter")
    ranges, absolute = {}, []
    for name, value in table.items():
        if name not in _FIELDS:
            raise ValueError(f"{where}: {_unknown_field(name)}")
        at = f"{where}: {name}"
        if isinstance(value, list):
            if len(value) != 2:
                raise TypeError(f"{at} must be [low, high] (two numbers), got {value!r}")
            ranges[name] = tuple(_number(v, where, name, "-") for v in value)
            continue
        if not isinstance(value, dict):
            raise TypeError(f"{at} must be [low, high] or a table, got {value!r}")
        if "relative" in value:
            raise TypeError(f"{at}: relative is not a key here: a range is relative unless "
                            f"absolute = true")
        flag = value.get("absolute", False)
        if not isinstance(flag, bool):
            raise TypeError(f"{at}.absolute must be true or false, got {flag!r}")
        unit = PARAMETER_INFO[name].unit if flag else "-"
        rest = {k: v for k, v in value.items() if k != "absolute"}
        if "distribution" in value:
            kind = value["distribution"]
            if kind not in ("uniform", "normal"):
                raise ValueError(f"{at}.distribution must be \"uniform\" or \"normal\", got "
                                 f"{kind!r}")
            _keys(value, f"uncertainty.{kind}", at)
            ranges[name] = _distribution(rest, where, name, unit)
        else:
            _keys(value, "uncertainty.range", at)
            missing = [k for k in ("low", "high") if k not in value]
            if missing:
                raise TypeError(f"{at}: missing key(s) {', '.join(missing)}")
            ranges[name] = (_number(value["low"], where, f"{name}.low", unit),
                            _number(value["high"], where, f"{name}.high", unit))
        if flag:
            absolute.append(name)
    try:
        unc = Uncertainty(ranges, absolute)
        unc.box(params)  # every set of the box a valid motorcycle
    except (ValueError, TypeError) as exc:
        raise type(exc)(f"{where}: {exc}") from None
    return unc


def _monte_carlo(table, where: str, params) -> dict:
    if "samples" not in table:
        raise TypeError(f"{where}: missing key 'samples' (the number of motorcycles)")
    kw = {"n": _integer(table["samples"], where, "samples", low=1)}
    method = table.get("method", "random")
    if method not in SAMPLING_METHODS:
        raise ValueError(f"{where}: method must be one of {', '.join(map(repr, SAMPLING_METHODS))}"
                         f", got {method!r}")
    kw["method"] = method
    if method == "sobol" and kw["n"] & (kw["n"] - 1):
        raise ValueError(f"{where}: samples must be a power of two for method = \"sobol\", got "
                         f"{kw['n']}")
    if "boundaries_h" in table:
        b = table["boundaries_h"]
        if not isinstance(b, list) or not b:
            raise TypeError(f"{where}: boundaries_h must be a non-empty list of times [h]")
        kw["boundaries_h"] = tuple(_exposure(x, where, f"boundaries_h[{k}]")
                                   for k, x in enumerate(b))
        if len(set(kw["boundaries_h"])) != len(b):
            raise ValueError(f"{where}: boundaries_h names a time twice: {b!r}")
    else:
        kw["boundaries_h"] = BOUNDARIES_H
    if "confidence" in table:
        kw["confidence"] = _number(table["confidence"], where, "confidence", "-")
    if "chunk_size" in table:
        kw["chunk_size"] = _integer(table["chunk_size"], where, "chunk_size", low=1)
    spread = table.get("parameters", {})
    if not isinstance(spread, dict):
        raise TypeError(f"{where}: parameters must be a table of distributions")
    dists = {}
    for name, value in spread.items():
        if name not in _FIELDS:
            raise ValueError(f"{where}, parameters: {_unknown_field(name)}")
        d = _distribution(value, f"{where}, parameters", name)
        if d is None:
            raise TypeError(f"{where}, parameters: {name} must be a distribution table "
                            f"{{ distribution = \"uniform\", ... }}, got {value!r}")
        dists[name] = d
    kw["parameters"] = dists
    if "nonuniformity" not in table:
        raise TypeError(f"{where}: missing [[monte_carlo.nonuniformity]] tables (at least one)")
    kw["nonuniformities"] = _nonuniformities(table["nonuniformity"], where, fixed=False)
    if not kw["nonuniformities"]:
        raise TypeError(f"{where}: give at least one [[monte_carlo.nonuniformity]]")
    return kw


def _sensitivity(table, where: str, params) -> dict:
    kw = {}
    if "parameters" in table:
        kw["parameters"] = _names(table["parameters"], where, "parameters")
    if "step" in table:
        kw["step"] = _number(table["step"], where, "step", "-")
    names = kw.get("parameters")
    if names is not None:
        bad = [p for p in names if p not in _FIELDS]
        if bad:
            raise ValueError(f"{where}: parameters: {_unknown_field(bad[0])}")
        zero = [p for p in names if getattr(params, p) == 0.0]
        if zero:
            raise ValueError(f"{where}: parameters: {zero[0]!r} is 0 in this motorcycle (an "
                             f"elasticity at a zero value is zero by definition); leave it out")
    if "step" in kw and not 1e-8 <= kw["step"] <= 1e-2:
        raise ValueError(f"{where}: step [-] must lie within 1e-8 ... 1e-2 (a relative step), "
                         f"got {kw['step']!r}")
    ex = []
    tables = table.get("nonuniformity", [])
    for i, x in enumerate(_nonuniformities(tables, where, fixed=True), start=1):
        try:
            e = _excitation(x, params)
            e.check_fit(params)
        except (ValueError, TypeError) as exc:
            unit = "kg" if x.kind == "imbalance" else "m"
            raise type(exc)(f"{where}, nonuniformity {i}: amplitude [{unit}] = {x.amplitude:g} "
                            f"does not fit this motorcycle: {exc}") from None
        ex.append(e)
    kw["excitations"] = ex
    return kw


def _excitation(x: Nonuniformity, params):
    from ..excitation import Eccentricity, MassImbalance, OutOfRoundness

    if x.kind == "imbalance":
        return MassImbalance(x.amplitude, x.wheel, angle=x.angle)
    if x.kind == "runout":
        return Eccentricity(x.amplitude, x.wheel, angle=x.angle)
    R = getattr(params, "R_" + x.wheel[0])
    return OutOfRoundness(R + x.amplitude, R, x.wheel)


def _tolerance(table, where: str, params) -> dict:
    kw = {}
    if "exposure_h" in table:
        kw["exposure_h"] = _exposure(table["exposure_h"], where, "exposure_h")
    for key, what, known in (("nonuniformities", "nonuniformity kind", TOLERANCE_KINDS),
                             ("wheels", "wheel", ("rear", "front"))):
        if key in table:
            kw[key] = _names(table[key], where, key)
            try:
                check_names(kw[key], what, known)
            except ValueError as exc:
                raise ValueError(f"{where}: {key}: {exc}") from None
    return kw


def _mounting(table, where: str, params) -> dict:
    for k in ("wheel", "imbalance_kg", "runout_m"):
        if k not in table:
            raise TypeError(f"{where}: missing key {k!r}")
    kw = {"wheel": _string(table["wheel"], where, "wheel"),
          "imbalance_kg": _number(table["imbalance_kg"], where, "imbalance_kg", "kg"),
          "runout_m": _number(table["runout_m"], where, "runout_m", "m")}
    if kw["wheel"] not in ("rear", "front"):
        raise ValueError(f"{where}: wheel must be 'rear' or 'front', got {kw['wheel']!r}")
    if "objective" in table:
        kw["objective"] = _string(table["objective"], where, "objective")
        if kw["objective"] not in ("a_w", "exposure"):
            raise ValueError(f"{where}: objective must be 'a_w' or 'exposure', got "
                             f"{kw['objective']!r}")
    if "n_angles" in table:
        kw["n_angles"] = _integer(table["n_angles"], where, "n_angles", low=8)
        try:
            check_n_angles(kw["n_angles"])
        except ValueError as exc:
            raise ValueError(f"{where}: {exc}") from None
    from ..excitation import Eccentricity, MassImbalance

    for key, cls in (("imbalance_kg", MassImbalance), ("runout_m", Eccentricity)):
        if kw[key] <= 0:
            raise ValueError(f"{where}: {key} must be positive, got {kw[key]:g}")
        try:
            cls(kw[key], kw["wheel"]).check_fit(params)
        except ValueError as exc:
            raise ValueError(f"{where}: {key}: {exc}") from None
    return kw


def _controller(table, where: str, params, coupling: str, base_dir: Path) -> ControllerSpec:
    """``[controller]``: a hook law or a state-space controller, closed on the nominal bike."""
    if not isinstance(table, dict):
        raise TypeError(f"{where}: must be a table (law = ...)")
    _keys(table, "controller", where)
    if "law" not in table:
        raise TypeError(f"{where}: missing key 'law' (one of "
                        f"{', '.join(map(repr, CONTROLLER_LAWS))})")
    law = table["law"]
    if law not in CONTROLLER_LAWS:
        raise ValueError(f"{where}: law must be one of {', '.join(map(repr, CONTROLLER_LAWS))}, "
                         f"got {law!r}")
    stray = [k for k in table if k not in _LAW_KEYS[law]]
    if stray:
        raise TypeError(f"{where}: {', '.join(map(repr, stray))} is not a key of law = "
                        f"{law!r} (its keys: {', '.join(_LAW_KEYS[law])})")
    if law == "state_space":
        system, settings = _state_space(table, where, base_dir)
    else:
        system, settings = _hook(table, where, law)
    from .batch import ModelBatch, close_loops

    try:  # the checks a population of loops applies (or the single route's), on the nominal bike
        nominal = ModelBatch([params], coupling=coupling)
        if bike_by_bike(nominal, system):
            from ..control import close_loop

            close_loop(nominal.model(0), system, check=False)
        else:
            close_loops(nominal, system)
    except (ValueError, TypeError) as exc:
        raise type(exc)(f"{where}: {exc}") from None
    return ControllerSpec(law, settings, system)


def _hook(table, where: str, law: str):
    from ..control.hooks import groundhook, hybrid_hook, skyhook

    if "c" not in table:
        raise TypeError(f"{where}: missing key 'c' (the damping [N s/m], a number or "
                        f"[rear, front])")
    c = table["c"]
    if isinstance(c, list):
        if len(c) != 2:
            raise TypeError(f"{where}: c [N s/m] must be a number or [rear, front], got {c!r}")
        c = tuple(_number(v, where, "c", "N s/m") for v in c)
    else:
        c = _number(c, where, "c", "N s/m")
    settings = {"c": list(c) if isinstance(c, tuple) else c}
    if law == "hybrid":
        if "alpha" not in table:
            raise TypeError(f"{where}: missing key 'alpha' (the blend [-], 1 skyhook, "
                            f"0 groundhook)")
        settings["alpha"] = _number(table["alpha"], where, "alpha", "-")
    try:
        if law == "hybrid":
            return hybrid_hook(c, settings["alpha"]), settings
        return (skyhook if law == "skyhook" else groundhook)(c), settings
    except (ValueError, TypeError) as exc:
        raise type(exc)(f"{where}: {exc}") from None


def _state_space(table, where: str, base_dir: Path):
    """``law = "state_space"``: the matrices inline or from ``file``."""
    import control

    if "file" in table:
        inline = [k for k in table if k not in ("law", "file")]
        if inline:
            raise TypeError(f"{where}: give file or the matrices ({', '.join(inline)}), "
                            f"not both")
        name = table["file"]
        if not isinstance(name, str) or not name:
            raise TypeError(f"{where}: file must be the path of a controller file, got "
                            f"{name!r}")
        path = Path(name) if Path(name).is_absolute() else base_dir / name
        try:
            text = read_text_file(path, "controller file")
        except (ValueError, OSError) as exc:
            raise type(exc)(f"{where}: file: {exc}") from None
        at = f"{where}: controller file {str(path)!r}"
        doc = parse_toml(text, at)
        _keys(doc, "controller.file", at)
        settings = {"file": str(path)}
    else:
        doc, at, settings = table, where, {}
    missing = [k for k in _STATE_SPACE_KEYS if k not in doc]
    if missing:
        raise TypeError(f"{at}: missing key(s) {', '.join(missing)} (a state-space controller "
                        f"has A, B, C, D, inputs and outputs, or file)")
    inputs = _names(doc["inputs"], at, "inputs")
    outputs = _names(doc["outputs"], at, "outputs")
    for key, names in (("inputs", inputs), ("outputs", outputs)):
        if len(set(names)) != len(names):
            raise ValueError(f"{at}: {key} names a signal twice: {names!r}")
    A = _matrix(doc["A"], at, "A", None)
    n, m, p = A.shape[0], len(inputs), len(outputs)
    B, C, D = (_matrix(doc[k], at, k, shape)
               for k, shape in (("B", (n, m)), ("C", (p, n)), ("D", (p, m))))
    settings.update(A=A.tolist(), B=B.tolist(), C=C.tolist(), D=D.tolist(), inputs=inputs,
                    outputs=outputs)
    try:
        system = (control.ss(A, B, C, D, inputs=inputs, outputs=outputs, name="controller")
                  if n else control.ss([], [], [], D, inputs=inputs, outputs=outputs,
                                       name="controller"))
    except (ValueError, TypeError) as exc:
        raise type(exc)(f"{at}: {exc}") from None
    return system, settings


def _matrix(value, where: str, key: str, shape) -> np.ndarray:
    """A matrix as a list of rows of finite numbers; ``shape`` None: square (A)."""
    if not isinstance(value, list) or not all(isinstance(r, list) for r in value):
        raise TypeError(f"{where}: {key} must be a list of rows (lists of numbers), e.g. "
                        f"[[1.0, 0.0]]; [] for none, got {value!r}")
    rows = len(value) if shape is None else shape[0]
    cols = len(value) if shape is None else shape[1]
    lengths = sorted({len(r) for r in value})
    if rows * cols == 0:
        if lengths not in ([], [0]) or len(value) not in (0, rows):
            raise ValueError(f"{where}: {key} must be empty ([]) here: it is {rows} x {cols}, "
                             f"got {value!r}")
        return np.zeros((rows, cols))
    if len(value) != rows or lengths != [cols]:
        what = "square" if shape is None else "the controller's"
        raise ValueError(f"{where}: {key} must be {rows} x {cols} ({what} shape), got "
                         f"{len(value)} row(s) of {'/'.join(map(str, lengths))} number(s)")
    return np.array([[_number(x, where, f"{key}[{i}][{j}]", "SI") for j, x in enumerate(r)]
                     for i, r in enumerate(value)])


def _robust(table, where: str, params) -> dict:
    kw = {"road_class": _string(table.get("road_class", "C"), where, "road_class")}
    try:
        standards.gd_n0(kw["road_class"])
    except ValueError as exc:
        raise ValueError(f"{where}: road_class: {exc}") from None
    kw["speeds"] = (tuple(float(u) for u in _speed_list(table["speeds_kmh"], where,
                                                           "speeds_kmh"))
                    if "speeds_kmh" in table else None)  # None: [speeds]
    kw["samples"] = _integer(table.get("samples", 256), where, "samples", low=1)
    if kw["samples"] & (kw["samples"] - 1):
        raise ValueError(f"{where}: samples must be a power of two (Sobol points), got "
                         f"{kw['samples']}")
    metrics = _names(table.get("worst_case", ["a_w", "disk_margin"]), where, "worst_case")
    # the nonuniformity a_w needs its excitations, which a [robust] table does not give
    file_metrics = tuple(m for m in METRICS if m != "nonuniformity_a_w")
    try:
        check_names(metrics, "metric", file_metrics)
    except ValueError as exc:
        raise ValueError(f"{where}: worst_case: {exc}") from None
    kw["worst_case"] = metrics
    for key in ("bound", "stability"):
        kw[key] = table.get(key, False)
        if not isinstance(kw[key], bool):
            raise TypeError(f"{where}: {key} must be true or false, got {kw[key]!r}")
    kw["tune"] = (_robust_tune(table["tune"], f"{where.removesuffix('[robust]')}[robust.tune]")
                  if "tune" in table else None)
    return kw


def _robust_tune(table, where: str) -> dict:
    """``[robust.tune]``: the family, its gains' box and the populations of the tuning."""
    if not isinstance(table, dict):
        raise TypeError(f"{where}: must be a table (family, bounds, ...)")
    _keys(table, "robust.tune", where)
    for k in ("family", "bounds"):
        if k not in table:
            raise TypeError(f"{where}: missing key {k!r}")
    family = table["family"]
    if family not in FAMILIES:
        raise ValueError(f"{where}: family must be one of {', '.join(map(repr, FAMILIES))}, "
                         f"got {family!r}")
    bounds = table["bounds"]
    sizes = (2,) if family == "hybrid" else (1, 2)
    units = ("N s/m", "-") if family == "hybrid" else ("N s/m", "N s/m")
    if not isinstance(bounds, list) or len(bounds) not in sizes or not all(
            isinstance(b, list) and len(b) == 2 for b in bounds):
        gains = ("[[c_low, c_high], [alpha_low, alpha_high]] (c [N s/m], alpha [-])"
                 if family == "hybrid" else "[[c_low, c_high]] or the rear's and the front's "
                                            "(c [N s/m])")
        raise TypeError(f"{where}: bounds of {family!r} must be {gains}, got {bounds!r}")
    b = [[_number(x, where, "bounds", u) for x in pair] for pair, u in zip(bounds, units)]
    bad = [pair for pair in b if not pair[0] < pair[1]]
    if bad:
        raise ValueError(f"{where}: bounds: each [low, high] needs low < high, got {bad[0]}")
    for corner in (tuple(lo for lo, _ in b), tuple(hi for _, hi in b)):
        try:  # the family at the box's corners (a negative damping, alpha beyond [0, 1])
            FAMILIES[family](corner)
        except (ValueError, TypeError) as exc:
            raise type(exc)(f"{where}: bounds: {exc}") from None
    kw = {"family": family, "bounds": b}
    objective = table.get("objective", "worst")
    if objective != "worst" and (isinstance(objective, bool) or not isinstance(
            objective, (int, float)) or not 0 < objective < 1):
        raise ValueError(f"{where}: objective must be \"worst\" or a quantile in (0, 1) [-], "
                         f"got {objective!r}")
    kw["objective"] = objective if objective == "worst" else float(objective)
    if "min_disk_margin" in table:
        dm = _number(table["min_disk_margin"], where, "min_disk_margin", "-")
        if not 0 < dm <= 2:
            raise ValueError(f"{where}: min_disk_margin [-] must lie in (0, 2], got {dm:g}")
        kw["min_disk_margin"] = dm
    for key, default, low in (("training", 64, 1), ("validation", 256, 1), ("grid", 7, 2),
                              ("maxiter", 60, 1)):
        kw[key] = _integer(table.get(key, default), where, key, low=low)
        if key in ("training", "validation") and kw[key] & (kw[key] - 1):
            raise ValueError(f"{where}: {key} must be a power of two (Sobol points), got "
                             f"{kw[key]}")
    return kw


def _robust_needs(kw: dict, where: str, uncertainty, controller, point, speeds) -> None:
    """What ``[robust]`` takes from the rest of the file: the box, the controller, the point."""
    if controller is None:
        raise TypeError(f"{where}: needs a [controller] table (the controller it judges)")
    if uncertainty is None:
        raise TypeError(f"{where}: needs an [uncertainty] table (the parameters whose box it "
                        f"searches)")
    if not isinstance(point, str):
        raise TypeError(f"{where}: judges a_w at an acceleration output: give point as an "
                        f"output name, not a position x = {point:g} m")
    if kw["speeds"] is None:
        kw["speeds"] = tuple(float(u) for u in speeds)


def _seat(table, where: str, params) -> dict:
    """``[seat]``: the cushion search, every argument checked before any study runs."""
    kw = {}
    if "point" in table:
        kw["point"] = _string(table["point"], where, "point")
    if "road_classes" in table:
        kw["road_classes"] = tuple(_names(table["road_classes"], where, "road_classes"))
    if "speeds_kmh" in table:
        kw["speeds"] = tuple(float(u) for u in _speed_list(table["speeds_kmh"], where,
                                                           "speeds_kmh"))
    for key, unit in (("k_bounds", "N/m"), ("c_bounds", "N s/m")):
        if key in table:
            pair = table[key]
            if not isinstance(pair, list) or len(pair) != 2:
                raise TypeError(f"{where}: {key} [{unit}] must be a pair [low, high], got "
                                f"{pair!r}")
            kw[key] = tuple(_number(x, where, key, unit) for x in pair)
    if "max_sag_m" in table:
        kw["max_sag"] = _number(table["max_sag_m"], where, "max_sag_m", "m")
    if "grid" in table:
        kw["grid"] = _integer(table["grid"], where, "grid", low=2)
    if "aggregate" in table:
        kw["aggregate"] = _string(table["aggregate"], where, "aggregate")
    wheel = _string(table.get("wheel", "front"), where, "wheel")
    if wheel not in ("rear", "front"):
        raise ValueError(f"{where}: wheel must be 'rear' or 'front', got {wheel!r}")
    from ..excitation import Eccentricity, MassImbalance

    ex = []
    for key, cls in (("imbalance_kg", MassImbalance), ("runout_m", Eccentricity)):
        if key in table:
            unit = key.rsplit("_", 1)[1]
            value = _number(table[key], where, key, unit)
            try:
                ex.append(cls(value, wheel))
            except ValueError as exc:
                raise ValueError(f"{where}: {key}: {exc}") from None
    kw["excitations"] = tuple(ex)
    try:
        check_seat_arguments(params, **_seat_call(kw, np.array([1.0])))
    except (ValueError, TypeError) as exc:
        raise type(exc)(f"{where}: {exc}") from None
    return kw


def _seat_call(kw: dict, speeds) -> dict:
    """The keyword arguments of seat_absorber: the table's speeds [m/s], else [speeds]'."""
    call = dict(kw)
    call["nonuniformities"] = call.pop("excitations")
    call["speeds"] = np.array(call["speeds"] if "speeds" in call else speeds, dtype=float)
    return call


_SECTIONS = {"monte_carlo": _monte_carlo, "sensitivity": _sensitivity,
             "tolerance": _tolerance, "mounting": _mounting, "robust": _robust, "seat": _seat}


def _check_measure(plan: StudyPlan, where: str) -> None:
    """The comfort measure, and the Monte Carlo on one sample, before anything runs.

    The sections' own values are checked as they are read; this checks what
    needs the model: the point, boundary kind and weighting on a one-set
    batch, the Monte Carlo's distributions on its first draw (a sample
    drawn later beyond its bound is reported by the run, naming the table),
    and the robust study's road on the controller's loop with the nominal bike.
    """
    from .batch import ModelBatch
    from ..excitation import MassImbalance
    from .comfort import batch_comfort

    try:
        batch_comfort(ModelBatch([plan.params], coupling=plan.coupling),
                      MassImbalance(1e-6, "front"), plan.speeds[:1], point=plan.point,
                      kind=plan.kind, weighting=plan.weighting)
    except (ValueError, TypeError) as exc:
        raise type(exc)(f"{where}: {exc}") from None
    kw = plan.studies.get("monte_carlo")
    if kw is not None:
        try:
            monte_carlo(speeds=plan.speeds[:1], base=plan.params, coupling=plan.coupling,
                        seed=plan.seed, weighting=plan.weighting, point=plan.point,
                        kind=plan.kind, **{**kw, "n": 1, "method": "random", "chunk_size": 1})
        except (ValueError, TypeError) as exc:
            raise type(exc)(f"{where}, [monte_carlo]: {exc}") from None
    kw = plan.studies.get("robust")
    if kw is not None:
        from .batch import ModelBatch, close_loops

        try:  # the road, the point and the weighting on the loop of the nominal bike
            nominal = ModelBatch([plan.params], coupling=plan.coupling)
            if bike_by_bike(nominal, plan.controller.system):  # tread damping: its own route
                from ..control import close_loop
                from ..ride import random_road_comfort

                random_road_comfort(close_loop(nominal.model(0), plan.controller.system),
                                    kw["road_class"], kw["speeds"][0], point=plan.point,
                                    weighting=plan.weighting, h2=False)
            else:
                close_loops(nominal, plan.controller.system).road_comfort(
                    kw["road_class"], kw["speeds"][:1], point=plan.point,
                    weighting=plan.weighting)
            if kw["stability"]:  # the box as the loop's parametric LFT (affine parameters)
                parametric_lft(plan.params, plan.controller.system,
                               plan.uncertainty.box(plan.params), coupling=plan.coupling)
        except (ValueError, TypeError) as exc:
            raise type(exc)(f"{where}, [robust]: {exc}") from None
