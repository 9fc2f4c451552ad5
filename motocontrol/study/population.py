"""A controller's figures over a population of bikes, in chunks (on Dask if asked).

:func:`population_figures` closes one controller around every parameter set
of a table (:class:`~motocontrol.study.loops.LoopBatch`) and gives per bike
whether its loop is stable, its spectral abscissa, its balanced disk margin
at the plant input and its ISO 2631-1 ``a_w`` on an ISO 8608 road at each
speed: the figures the worst-case search
(:func:`~motocontrol.study.worst_case`) and the tuning
(:func:`~motocontrol.study.tune_controller`) rank bikes and gains by. The
chunks run in this process or on the study engine
(:func:`~motocontrol.study.engine.run_chunks`); an unstable bike has no
margin and no comfort (masked), never a number.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from .. import standards
from .._pickling import pack, unpack
from .._validate import check_speed, count
from ..signals import DEFAULT_POINT
from ..units import kmh
from .batch import ModelBatch
from .engine import Engine, run_chunks

__all__ = ["PopulationFigures", "population_figures", "RoadSpec", "evaluate_loops",
           "bike_by_bike"]

#: Bikes per chunk of a population: about 3 ms each, so a chunk is a fraction of
#: a second of work and a progress step.
CHUNK_SIZE = 64


@dataclasses.dataclass(frozen=True)
class RoadSpec:
    """The road a population is judged on: ISO 8608 class, speeds, point and weighting.

    Parameters
    ----------
    road_class : str
        ISO 8608 class "A" ... "H".
    speeds : tuple of float
        Forward speeds U [m/s].
    point : str
        The acceleration output [m/s^2] (default the saddle).
    weighting : {"Wk", "Wd"}
        ISO 2631-1 weighting.

    Raises
    ------
    ValueError
        For a bad class, speed or weighting.
    """

    road_class: str = "C"
    speeds: tuple = (kmh(80.0),)
    point: str = DEFAULT_POINT
    weighting: str = "Wk"

    def __post_init__(self):
        standards.gd_n0(self.road_class)
        standards.check_weighting(self.weighting)
        speeds = tuple(check_speed(u) for u in np.atleast_1d(np.asarray(self.speeds, float)))
        if not speeds:
            raise ValueError("speeds [m/s] must hold at least one speed")
        object.__setattr__(self, "speeds", speeds)


@dataclasses.dataclass(frozen=True, eq=False)
class PopulationFigures:
    """Per bike: stability, spectral abscissa, disk margin and ``a_w`` at each speed.

    Attributes
    ----------
    params : pandas.DataFrame
        The parameter sets, one row per bike [SI units].
    road : RoadSpec
        The road of ``a_w``.
    stable : numpy.ndarray
        Whether each loop is asymptotically stable, shape (N,).
    spectral_abscissa : numpy.ndarray
        Largest real part of a closed-loop pole [1/s], shape (N,).
    disk_margin : numpy.ma.MaskedArray
        Balanced disk margin at the plant input [-], shape (N,); unstable
        bikes masked.
    a_w : numpy.ma.MaskedArray
        ``a_w`` [m/s^2], shape (N, S); unstable bikes masked.
    """

    params: object
    road: RoadSpec
    stable: np.ndarray
    spectral_abscissa: np.ndarray
    disk_margin: np.ma.MaskedArray
    a_w: np.ma.MaskedArray

    def __len__(self) -> int:
        return self.stable.size

    @property
    def worst_a_w(self) -> np.ma.MaskedArray:
        """Each bike's largest ``a_w`` over the speeds [m/s^2], shape (N,) (unstable masked)."""
        return self.a_w.max(axis=1)

    def to_pandas(self):
        """One row per bike: the varied parameters and the figures.

        Returns
        -------
        pandas.DataFrame
            The varied parameter columns, ``stable``, ``spectral_abscissa_1_s``,
            ``disk_margin``, and ``a_w_<speed>kmh_m_s2`` per speed (nullable
            ``Float64``, ``<NA>`` for an unstable bike).
        """
        import pandas as pd

        varied = [c for c in self.params.columns if self.params[c].nunique() > 1]
        df = self.params[varied].reset_index(drop=True).copy()
        df["stable"] = self.stable
        df["spectral_abscissa_1_s"] = self.spectral_abscissa
        df["disk_margin"] = pd.array(self.disk_margin.filled(np.nan), dtype="Float64")
        for k, u in enumerate(self.road.speeds):
            df[f"a_w_{3.6 * u:.4g}kmh_m_s2"] = pd.array(self.a_w[:, k].filled(np.nan),
                                                       dtype="Float64")
        return df


def evaluate_loops(table: dict, packed_controller, road: RoadSpec, coupling: str,
                   margins: bool = True) -> dict:
    """The figures of one chunk of bikes (what a study engine's worker runs).

    Parameters
    ----------
    table : dict of str to numpy.ndarray, or ModelBatch
        Parameter columns of the chunk (every field), or the chunk's bikes
        already built (a run in this process).
    packed_controller : object
        The controller packed by :func:`~motocontrol._pickling.pack`.
    road : RoadSpec
        The road.
    coupling : str
        Form of Eq 10.
    margins : bool
        Compute the disk margins (else masked).

    Returns
    -------
    dict
        ``stable``, ``spectral_abscissa``, ``disk_margin``, ``a_w`` arrays
        (masked entries as NaN with the ``stable`` flag).
    """
    controller = unpack(packed_controller)
    batch = table if isinstance(table, ModelBatch) else ModelBatch(table, coupling=coupling)
    if bike_by_bike(batch, controller):
        return _single_route_figures(batch, controller, road, margins)
    loops = batch.close_loop(controller)
    stable = loops.is_stable()
    dm = loops.disk_margins().filled(np.nan) if margins else np.full(stable.size, np.nan)
    aw = loops.road_comfort(road.road_class, road.speeds, point=road.point,
                            weighting=road.weighting).filled(np.nan)
    return {"stable": stable, "spectral_abscissa": loops.poles().real.max(axis=1),
            "disk_margin": dm, "a_w": aw}


def bike_by_bike(batch, controller) -> bool:
    """Whether a population's loops are closed one bike at a time, not as a batch.

    A population of loops (:class:`~motocontrol.study.LoopBatch`) is batched
    for continuous-time controllers on bikes without tread damping; a
    discrete controller (sampled-data loops) or tread damping (the velocity
    form of the ride plant) takes the single-bike route of
    :func:`~motocontrol.control.close_loop`, bike by bike.

    Parameters
    ----------
    batch : ModelBatch
        The bikes.
    controller : control.LTI
        The controller.

    Returns
    -------
    bool
    """
    damped = bool(np.any(batch.column("c_tvr") > 0) or np.any(batch.column("c_tvf") > 0))
    return damped or getattr(controller, "dt", 0) not in (0, None)


def _single_route_figures(batch, controller, road: RoadSpec, margins: bool) -> dict:
    """The figures of each bike's loop through the single-bike route (:func:`bike_by_bike`).

    :func:`~motocontrol.control.close_loop` (its stability check; the
    spectral abscissa of the poles, ``log|z|/dt`` in the z-plane of a
    sampled-data loop), :func:`~motocontrol.control.disk_margin` of its loop
    transfer and :func:`~motocontrol.random_road_comfort`: far slower than
    the batch, for what the batch does not take.
    """
    from ..control import close_loop, disk_margin, loop_transfer
    from ..ride import random_road_comfort
    from ..stability import UnstableSystemError

    n, dt = len(batch), float(controller.dt or 0.0)
    stable, sa = np.zeros(n, bool), np.zeros(n)
    dm, aw = np.full(n, np.nan), np.full((n, len(road.speeds)), np.nan)
    for i in range(n):
        model = batch.model(i)
        try:  # the single-bike route's own stability check
            loop, stable[i] = close_loop(model, controller), True
        except UnstableSystemError:
            loop = close_loop(model, controller, check=False)
        poles = loop.poles()
        sa[i] = (float(np.max(np.log(np.abs(poles)))) / dt if dt else
                 float(np.max(poles.real)))
        if not stable[i]:
            continue
        if margins:
            dm[i] = disk_margin(loop_transfer(loop))[0]
        aw[i] = [random_road_comfort(loop, road.road_class, u, point=road.point,
                                     weighting=road.weighting, h2=False).a_w
                 for u in road.speeds]
    return {"stable": stable, "spectral_abscissa": sa, "disk_margin": dm, "a_w": aw}


def population_figures(params, controller, road: RoadSpec | None = None, *,
                       coupling: str = "paper", margins: bool = True,
                       chunk_size: int = CHUNK_SIZE, workers: int | None = None,
                       scheduler: str | None = None, progress=None,
                       engine=None) -> PopulationFigures:
    """The figures of one linear controller on every bike of a table.

    Parameters
    ----------
    params : pandas.DataFrame or ModelBatch
        The bikes, one column per :class:`~motocontrol.MotorcycleParameters`
        field (e.g. :meth:`~motocontrol.study.Uncertainty.sample`), or their
        :class:`~motocontrol.ModelBatch` already built with ``coupling`` (a
        population judged with several controllers builds it once).
    controller : control.LTI
        A linear controller joined by signal names (as for
        :func:`~motocontrol.control.close_loop`): a continuous-time one on a
        batch of loops (:func:`~motocontrol.study.close_loops`), a discrete
        one bike by bike through its sampled-data loop, and so are bikes
        with tread damping (the single-bike route, :func:`bike_by_bike`:
        far slower).
    road : RoadSpec, optional
        The road of ``a_w`` (default class C at 80 km/h, the saddle, Wk).
    coupling : {"paper", "absolute"}
        Form of Eq 10.
    margins : bool
        Compute the disk margins.
    chunk_size : int
        Bikes per chunk.
    workers, scheduler, progress, engine
        The study engine (:func:`~motocontrol.study.engine.run_chunks`).

    Returns
    -------
    PopulationFigures
        Per bike, in the table's order.

    Raises
    ------
    ValueError
        For a bad table, controller or road (the first bad row named), a
        batch of another coupling, or a bad engine option.
    """
    import pandas as pd

    road = RoadSpec() if road is None else road
    if not isinstance(road, RoadSpec):
        raise TypeError(f"road must be a RoadSpec, got {type(road).__name__}")
    chunk = count("chunk_size", chunk_size)
    if isinstance(params, ModelBatch):
        if params.coupling != coupling:
            raise ValueError(f"params is a ModelBatch of coupling {params.coupling!r}, not "
                             f"coupling={coupling!r}")
        full = params
    else:
        full = ModelBatch(params, coupling=coupling)  # every row checked before any work
    if bike_by_bike(full, controller):  # the single route's checks, on the first bike
        from ..control import close_loop

        close_loop(full.model(0), controller, check=False)
    else:
        full.close_loop(controller)  # the controller's checks, once
    frame = full.to_pandas().reset_index(drop=True)
    packed = pack(controller)
    cols = {c: frame[c].to_numpy() for c in frame.columns}
    here = engine.in_process if isinstance(engine, Engine) else (
        engine is None and workers is None and scheduler is None)
    if len(frame) <= chunk and here:
        tasks = [(full, packed, road, coupling, margins)]  # one chunk here: the bikes built
    else:
        tasks = [({c: v[i:i + chunk] for c, v in cols.items()}, packed, road, coupling, margins)
                 for i in range(0, len(frame), chunk)]
    parts = run_chunks(evaluate_loops, tasks, workers=workers, scheduler=scheduler,
                       progress=progress, label="population", engine=engine)
    stable = np.concatenate([p["stable"] for p in parts])
    sa = np.concatenate([p["spectral_abscissa"] for p in parts])
    dm = np.concatenate([p["disk_margin"] for p in parts])
    aw = np.concatenate([p["a_w"] for p in parts])
    mask = ~stable
    return PopulationFigures(pd.DataFrame(frame), road, stable, sa,
                             np.ma.MaskedArray(np.where(mask, 0.0, dm), mask=mask),
                             np.ma.MaskedArray(np.where(mask[:, None], 0.0, aw),
                                               mask=np.broadcast_to(mask[:, None], aw.shape)))
