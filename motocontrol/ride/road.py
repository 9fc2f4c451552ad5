"""Comfort on a random road (ISO 8608), in closed form, exactly in the wheelbase delay.

With the road a stationary random process of one-sided temporal PSD ``G(f) =
Gd(f/U)/U`` under the front tire and the same road ``p/U`` later under the
rear, an output's mean square is ``integral |W|^2 |H_f + H_r exp(-j 2 pi f
p/U)|^2 G df`` (Eq 19; ``W`` the ISO 2631-1 weighting or 1).
:func:`road_response` evaluates it on a frequency grid refined around every
lightly damped mode; :func:`random_road_comfort` gives the weighted ``a_w`` of
one acceleration with, as a cross-check, the H2 norm of the model with a Pade
delay (the road as integrated white noise of its velocity, a Lyapunov solve).
Every result says whether the tires stay on the road (:mod:`motocontrol.contact`).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass
from typing import Sequence

import control
import numpy as np

from .. import standards
from .._figures import new_figure
from .._grid import road_grid, trapezoid
from .._validate import check_finite_result, check_speed
from ..contact import TIRE_FORCES, contact_holds, lift_off_probability
from ..frequency import frf_array
from ..model import MotorcycleModel, check_model
from ..signals import DEFAULT_POINT, SIGNALS, SPRUNG_POINTS, output_unit
from ..systems import as_ride_system, require_steady_state, ride_system, sample_time
from ..limits import MAX_PADE_SECTIONS
from ..stability import boundary_tolerance
from ..units import to_kmh
from ..wheelbase import wheelbase_system

__all__ = ["RoadResponse", "road_response", "RandomRoadComfort", "random_road_comfort"]


def _check_weighting(weighting):
    if weighting is None:
        return None
    standards.check_weighting(weighting)
    return weighting


def _check_n_range(n_range):
    if n_range is None:
        return None
    try:
        n_min, n_max = (float(v) for v in n_range)
    except (TypeError, ValueError):
        raise ValueError(f"n_range [cycles/m] must be a pair (n_min, n_max) or None, got "
                         f"{n_range!r}") from None
    if not (math.isfinite(n_min) and math.isfinite(n_max) and 0 < n_min < n_max):
        raise ValueError(f"n_range [cycles/m] must satisfy 0 < n_min < n_max, got {n_range!r}")
    return n_min, n_max


@dataclass(frozen=True)
class RoadResponse:
    """RMS responses of outputs to a random ISO 8608 road (closed form).

    Attributes
    ----------
    road_class : str
        ISO 8608 road class, "A" ... "H".
    speed : float
        Forward speed U [m/s].
    outputs : tuple of str
        Output names (rows of ``rms`` and ``psd``).
    weighting : str or None
        ISO 2631-1 weighting applied ("Wk", "Wd") or None.
    n_range : tuple of float or None
        Spatial band of the road [cycles/m] (None: unlimited).
    rms : numpy.ndarray
        RMS of each output (weighted if ``weighting``), in the output's unit.
    frequencies_hz : numpy.ndarray
        Integration grid [Hz].
    psd : numpy.ndarray
        One-sided PSD of each (weighted) output on the grid, shape
        (outputs, frequencies) [unit^2/Hz].
    static_loads : tuple of float
        Static loads of the rear and front tire [N] (the plant's
        parameters), against which :attr:`lift_off` judges the tire forces.
    """

    road_class: str
    speed: float
    outputs: tuple[str, ...]
    weighting: str | None
    n_range: tuple[float, float] | None
    rms: np.ndarray
    frequencies_hz: np.ndarray
    psd: np.ndarray
    static_loads: tuple[float, float] | None = None

    def __getitem__(self, output: str) -> float:
        if output not in self.outputs:
            raise ValueError(f"unknown output {output!r}; this result has {self.outputs}")
        return float(self.rms[self.outputs.index(output)])

    @property
    def lift_off(self) -> dict[str, float]:
        """Fraction of the time each tire force output leaves the road (Gaussian, from its RMS).

        ``{"F_tire_r": P_r, ...}`` for the unweighted tire-force outputs of
        this result (:func:`~motocontrol.contact.lift_off_probability`);
        empty when it has none.
        """
        if self.weighting is not None or self.static_loads is None:
            return {}
        return {o: float(lift_off_probability(self.rms[i], self.static_loads[k]))
                for i, o in enumerate(self.outputs)
                for k, t in enumerate(TIRE_FORCES) if o == t}

    @property
    def contact_valid(self) -> bool | None:
        """Whether every tire force of this result stays on the road (lift-off at most 0.135 %).

        None when the result holds no tire force; False flags a result
        outside the linear model's validity (:mod:`motocontrol.contact`).
        """
        lift = self.lift_off
        return contact_holds(list(lift.values())) if lift else None

    def to_pandas(self):
        """The (weighted) output PSDs on the integration grid.

        Returns
        -------
        pandas.DataFrame
            Column ``frequency_hz`` and one column ``<output>_psd`` per
            output with its one-sided PSD [unit^2/Hz]; ``df.attrs["rms"]``
            maps each output to its RMS, ``df.attrs["units"]`` to its unit;
            ``df.attrs["lift_off"]`` and ``df.attrs["contact_valid"]`` are
            :attr:`lift_off` and :attr:`contact_valid`.
        """
        import pandas as pd

        df = pd.DataFrame({"frequency_hz": self.frequencies_hz,
                           **{f"{o}_psd": self.psd[i] for i, o in enumerate(self.outputs)}})
        df.attrs["rms"] = {o: float(r) for o, r in zip(self.outputs, self.rms)}
        df.attrs["units"] = {o: SIGNALS[o].unit if o in SIGNALS else "" for o in self.outputs}
        df.attrs["lift_off"] = self.lift_off
        df.attrs["contact_valid"] = self.contact_valid
        return df

    def plot(self, *, fig=None):
        """The (weighted) output PSDs against frequency, one panel per output.

        Parameters
        ----------
        fig : matplotlib.figure.Figure, optional
            An empty figure to draw in.

        Returns
        -------
        control.ControlPlot
            One axes per output (log-log PSD [unit^2/Hz] against frequency [Hz]),
            its RMS in the legend.
        """
        fig = new_figure(fig, (8.0, 2.6 * len(self.outputs) + 0.8))
        axes = np.atleast_1d(fig.subplots(len(self.outputs), 1, sharex=True,
                                          squeeze=False))
        lines = np.empty(axes.shape, dtype=object)
        w = "" if self.weighting is None else f" {self.weighting}-weighted"
        for i, o in enumerate(self.outputs):
            ax = axes[i, 0]
            unit = SIGNALS[o].unit if o in SIGNALS else ""
            lines[i, 0] = ax.loglog(self.frequencies_hz, self.psd[i],
                                    label=f"{o}: RMS {self.rms[i]:.3g} {unit}")
            ax.set_ylabel(f"PSD of {o}{w} [({unit})^2/Hz]")
            ax.grid(True, which="both", alpha=0.25)
            ax.legend(fontsize="small")
        axes[-1, 0].set_xlabel("frequency [Hz]")
        fig.suptitle(f"ISO 8608 class {self.road_class} road at {to_kmh(self.speed):.4g} km/h"
                     f" (exact wheelbase delay)")
        return control.ControlPlot(lines, axes, fig)


def _road_frf(system, w: np.ndarray, outputs, params=None):
    """(H over [zg_r, zg_f], output names, wheelbase [m], parameters) of a model or a ride system.

    A :class:`MotorcycleModel` takes the fast modal path; anything else goes
    through :func:`~motocontrol.systems.ride_system` (a closed loop, any
    object with a ``ride_system()`` method, a python-control system with
    ``params``) and :func:`~motocontrol.systems.system_frf` (a discrete
    system at ``z = exp(j w dt)``, rate inputs times ``j w``).
    """
    if isinstance(system, MotorcycleModel) and params is None:
        require_steady_state(system, ["zg_r", "zg_f"], outputs)
        H, names, _ = frf_array(system, w, outputs, ["zg_r", "zg_f"])
        return H, names, system.params.p, system.params
    rs = as_ride_system(system, params)
    rs.require_steady_state(["zg_r", "zg_f"], list(outputs))
    rs.check_band(float(np.max(w)) if w.size else 0.0)
    return (rs.frf(w, list(outputs), ["zg_r", "zg_f"]), tuple(outputs), rs.params.p,
            rs.params)


def _eigenvalues(system, params=None) -> np.ndarray:
    """Continuous-time (s-plane) eigenvalues [1/s]; a discrete system's as log(z)/dt."""
    if isinstance(system, MotorcycleModel) and params is None:
        return np.concatenate([b[1] for b in system.modal_blocks])
    sys = ride_system(system, params)[0]
    lam = np.linalg.eigvals(sys.A)
    dt = sample_time(sys)
    if dt:
        lam = lam[lam != 0]  # pure delays (z = 0) have no resonance
        lam = np.log(lam.astype(complex)) / dt
    return lam


def road_spectra(model, road_class: str, speed: float, outputs: Sequence[str], *,
                 n_range=standards.ISO8608_N_RANGE, frequencies_hz=None, params=None) -> tuple:
    """The complex road-to-output responses and the road PSD of :func:`road_response`.

    On :func:`road_response`'s integration grid: ``Hs = H_f + H_r exp(-j
    omega p / U)`` of each output per metre of road height (the rear tire
    seeing the front's road ``p / U`` later), unweighted, and the road's
    one-sided temporal PSD ``G``. An output's mean square is the trapezoidal
    integral of ``|Hs|^2 G`` over the grid; two outputs' cross-spectrum is
    ``Hs_u conj(Hs_v) G``. For several figures of one system and road from
    one frequency response (:func:`motocontrol.control.compare_controllers`).

    Parameters
    ----------
    model : MotorcycleModel, ClosedLoop or control.LTI
        As :func:`road_response`.
    road_class : str
        ISO 8608 class "A" ... "H".
    speed : float
        Forward speed U [m/s], positive.
    outputs : str or sequence of str
        Outputs.
    n_range : (float, float) or None
        Spatial frequency band of the road [cycles/m], as :func:`road_response`.
    frequencies_hz : array_like, optional
        Integration grid [Hz], as :func:`road_response`.
    params : MotorcycleParameters, optional
        The plant's parameters of a raw python-control system.

    Returns
    -------
    f : numpy.ndarray
        The grid [Hz].
    Hs : numpy.ndarray
        Complex responses, shape (outputs, len(f)) [output unit/m].
    G : numpy.ndarray
        Road temporal PSD on the grid [m^2/Hz].
    names : tuple of str
        The outputs, in order.
    params : MotorcycleParameters
        The plant's parameters.

    Raises
    ------
    ValueError
        On a bad road class, speed, band or grid, or an output the system lacks.
    UnstableSystemError
        If the system has no steady state (:mod:`motocontrol.stability`).
    """
    U = check_speed(speed)
    n_range = _check_n_range(n_range)
    standards.gd_n0(road_class)  # validates the class
    if isinstance(outputs, str):
        outputs = [outputs]
    if frequencies_hz is None:
        lo, hi = (1e-3, 1e3) if n_range is None else (n_range[0] * U, n_range[1] * U)
        f = road_grid(_eigenvalues(model, params), lo, hi)
    else:
        f = np.atleast_1d(np.asarray(frequencies_hz, dtype=float))
        if f.ndim != 1 or f.size < 2 or not np.all(np.isfinite(f)) or np.any(f <= 0) or np.any(
                np.diff(f) <= 0):
            raise ValueError("frequencies_hz [Hz] must be a 1-D, positive, finite, strictly "
                             "increasing grid of at least 2 points")
        if n_range is not None:
            f = f[(f >= n_range[0] * U) & (f <= n_range[1] * U)]
    w = 2 * np.pi * f
    H, names, wheelbase, prm = _road_frf(model, w, list(outputs), params)
    Hs = H[:, 1, :] + H[:, 0, :] * np.exp(-1j * w * wheelbase / U)[None, :]
    G = standards.road_temporal_psd(f, road_class, U)
    return f, Hs, G, tuple(names), prm


def road_response(model, road_class: str, speed: float,
                  outputs: Sequence[str] = (DEFAULT_POINT,), *, weighting: str | None = None,
                  n_range=standards.ISO8608_N_RANGE, frequencies_hz=None,
                  params=None) -> RoadResponse:
    """RMS of model outputs on an ISO 8608 random road, exactly in the wheelbase delay.

    Any linear system of the model is accepted
    (:func:`~motocontrol.systems.ride_system`): a closed loop, a raw
    python-control system with ``params``; a discrete-time one is
    evaluated at ``z = exp(j omega dt)`` (its grid refined around the
    equivalent s-plane poles ``log(z)/dt``).

    Parameters
    ----------
    model : MotorcycleModel, ClosedLoop or control.LTI
        The model, a linear closed loop (:mod:`motocontrol.control`) or
        any linear system of the model.
    road_class : str
        ISO 8608 class "A" ... "H".
    speed : float
        Forward speed U [m/s], positive.
    outputs : sequence of str
        Outputs (for a model any, the improper ones included).
    weighting : {"Wk", "Wd", None}
        ISO 2631-1 frequency weighting applied to every output (for
        accelerations in m/s^2).
    n_range : (float, float) or None
        Spatial frequency band of the road [cycles/m]; default the ISO 8608
        range (0.011, 2.83). None integrates over all frequencies (finite
        only for weighted accelerations).
    frequencies_hz : array_like, optional
        Integration grid [Hz] (default: log grid 0.001-1000 Hz cut to the band,
        refined around every mode).
    params : MotorcycleParameters, optional
        The plant's parameters of a raw python-control system (required
        for one, refused otherwise).

    Returns
    -------
    RoadResponse
        RMS [output unit] and one-sided PSD [unit^2/Hz] of each (weighted)
        output on the integration grid.

    See Also
    --------
    motocontrol.ride.random_road_comfort : Weighted a_w of one acceleration, with the H2 cross-check.
    motocontrol.wheelbase.wheelbase_frf : The exact road-to-output response (Eq 19).
    motocontrol.standards.iso8608.road_temporal_psd : The road's temporal PSD at a speed.
    motocontrol.simulation.simulate : Time response on a sampled road profile.

    Raises
    ------
    ValueError
        On a bad road class, speed, weighting, band or grid, or an output
        the system lacks.
    UnstableSystemError
        If the system is unstable, or an undamped mode it has is met
        (:mod:`motocontrol.stability`): it has no steady state.

    Examples
    --------
    >>> import motocontrol as mc
    >>> r = mc.road_response(mc.build_model(), "C", mc.kmh(80), ["z_saddle_ddot"],
    ...                      weighting="Wk")
    >>> 0.1 < r["z_saddle_ddot"] < 3.0
    True
    """
    U = check_speed(speed)
    weighting = _check_weighting(weighting)
    n_range = _check_n_range(n_range)
    f, Hs, G, names, prm = road_spectra(model, road_class, U, outputs, n_range=n_range,
                                        frequencies_hz=frequencies_hz, params=params)
    if weighting is not None:
        Hs = Hs * standards.weighting_response(weighting, 2 * np.pi * f)[None, :]
    psd = np.abs(Hs) ** 2 * G[None, :]
    rms = np.sqrt(trapezoid(psd, f))
    check_finite_result(rms, "road RMS", f"class {road_class} at U = {U:g} m/s")
    return RoadResponse(road_class, U, tuple(names), weighting, n_range, rms, f, psd,
                        (prm.static_load_r, prm.static_load_f))


@dataclass(frozen=True)
class RandomRoadComfort:
    """Frequency-weighted a_w of one output on an ISO 8608 road, by two routes.

    Attributes
    ----------
    road_class : str
        ISO 8608 road class, "A" ... "H".
    speed : float
        Forward speed U [m/s].
    point : str
        The acceleration output evaluated [m/s^2] (the measurement point).
    weighting : str
        ISO 2631-1 weighting, "Wk" or "Wd".
    a_w : float
        Weighted RMS [m/s^2] over the ISO 8608 band (exact delay).
    a_w_unlimited : float
        The same over all frequencies (exact delay), the H2 route's target
        [m/s^2].
    a_w_h2 : float or None
        Lyapunov/H2 route with a Pade delay of ``pade_order`` (x
        ``pade_sections``), over all frequencies [m/s^2]; None without it
        (``h2=False``, or by default a realization with undamped modes the
        road does not reach, whose H2 norm is not finite).
    pade_order, pade_sections : int or None
        Pade order per section and number of sections of the H2 route
        (None without it).
    reaction : standards.ComfortReaction or None
        ISO 2631-1 Annex C comfort reaction to ``a_w``; None for a weighting
        the scale does not judge (:data:`~motocontrol.standards.COMFORT_WEIGHTINGS`).
    tire_force_rms : tuple of float or None
        RMS of the rear and front dynamic tire forces [N] on the same road
        band, unweighted; None for a system without the outputs
        ``F_tire_r``, ``F_tire_f``.
    lift_off : tuple of float or None
        The fraction of the time each tire leaves the road [-] (Gaussian,
        :func:`~motocontrol.contact.lift_off_probability`), or None.
    """

    road_class: str
    speed: float
    point: str
    weighting: str
    a_w: float
    a_w_unlimited: float
    a_w_h2: float | None
    pade_order: int | None
    pade_sections: int | None
    reaction: standards.ComfortReaction | None
    tire_force_rms: tuple[float, float] | None = None
    lift_off: tuple[float, float] | None = None

    @property
    def output(self) -> str:
        """Deprecated name of :attr:`point` (one release)."""
        warnings.warn("RandomRoadComfort.output is deprecated: use .point (the measurement "
                      "point has one name across the package)", DeprecationWarning, stacklevel=2)
        return self.point

    @property
    def contact_valid(self) -> bool | None:
        """Whether both tires stay on the road (lift-off at most 0.135 %): the result is valid.

        False: the tires leave the road more often than the linear model
        can describe (it assumes contact), so ``a_w`` is outside its
        validity. None when the system has no tire-force outputs.
        """
        return None if self.lift_off is None else contact_holds(self.lift_off)

    @property
    def h2_difference(self) -> float | None:
        """Relative difference (a_w_h2 - a_w_unlimited)/a_w_unlimited."""
        if self.a_w_h2 is None:
            return None
        return (self.a_w_h2 - self.a_w_unlimited) / self.a_w_unlimited

    def to_pandas(self):
        """The result as a one-row DataFrame.

        Returns
        -------
        pandas.DataFrame
            Columns ``road_class``, ``speed_kmh``, ``point``, ``weighting``,
            ``a_w_m_s2`` (ISO 8608 band), ``a_w_unlimited_m_s2`` (all
            frequencies), ``a_w_h2_m_s2`` (H2 route with a Pade delay, or NaN),
            ``pade_order``, ``pade_sections``, ``reaction`` (ISO 2631-1
            Annex C), ``lift_off_r``, ``lift_off_f`` (fraction of the time,
            or NaN) and ``contact_valid`` (or None).
        """
        import pandas as pd

        lift = (np.nan, np.nan) if self.lift_off is None else self.lift_off
        return pd.DataFrame([{
            "road_class": self.road_class, "speed_kmh": to_kmh(self.speed),
            "point": self.point, "weighting": self.weighting, "a_w_m_s2": self.a_w,
            "a_w_unlimited_m_s2": self.a_w_unlimited,
            "a_w_h2_m_s2": np.nan if self.a_w_h2 is None else self.a_w_h2,
            "pade_order": self.pade_order, "pade_sections": self.pade_sections,
            "reaction": None if self.reaction is None else " or ".join(self.reaction.labels),
            "lift_off_r": lift[0], "lift_off_f": lift[1],
            "contact_valid": self.contact_valid}])


def _weighting_over_s(name: str) -> control.TransferFunction:
    """W(s)/s with the origin zero of the high-pass cancelled exactly (stable, proper)."""
    W = standards.weighting_filter(name)
    num = np.atleast_1d(np.squeeze(W.num[0][0]))
    den = np.atleast_1d(np.squeeze(W.den[0][0]))
    if num[-1] != 0:
        raise ValueError(f"weighting {name} has no zero at the origin to absorb the integrator")
    return control.tf(num[:-1], den)


def random_road_comfort(model: MotorcycleModel, road_class: str, speed: float,
                        point: str = DEFAULT_POINT, *, weighting: str = "Wk",
                        n_range=standards.ISO8608_N_RANGE, h2: bool | None = None,
                        pade_order: int = 8, pade_sections: int | None = None,
                        params=None, output: str | None = None) -> RandomRoadComfort:
    """ISO 2631-1 weighted a_w of an acceleration output on an ISO 8608 road.

    Any linear system of the model is accepted (a closed loop, a raw
    python-control system with ``params``), as in :func:`road_response`.

    Parameters
    ----------
    model : MotorcycleModel, ClosedLoop or control.LTI
        The model (see :func:`~motocontrol.model.build_model`), or any
        linear system of it (:func:`~motocontrol.systems.ride_system`).
    road_class : str
        "A" ... "H".
    speed : float
        Forward speed U [m/s].
    point : str
        The measurement point, an acceleration output [m/s^2] of the system
        (default the saddle, :data:`~motocontrol.signals.DEFAULT_POINT`): the
        ISO 2631-1 weightings and ``a_w`` are defined for accelerations.
    weighting : str
        An ISO 8041-1 weighting name (Wk vertical, the default; Wd
        horizontal; Wh hand-arm at the grips, where the comfort reaction is
        None: ISO 2631-1 judges whole-body vibration only).
    n_range : (float, float)
        Road band [cycles/m] of the headline ``a_w``.
    h2 : bool, optional
        Also compute the Lyapunov/H2 route with a Pade delay. Default: for
        continuous-time systems at speeds whose delay takes at most
        :data:`~motocontrol.limits.MAX_PADE_SECTIONS` sections (from about
        14 km/h on). A discrete-time system has no such route
        (its H2 norm is that of a sampled noise, not of the road's
        continuous white velocity): ``h2=True`` is refused for one, and for
        a realization with an undamped mode the road does not reach (the
        default then leaves the route out).
    pade_order : int
        Pade order per section for the H2 route.
    pade_sections : int, optional
        Sections for the H2 route; default enough that each section's delay
        times the top of the weighting band (100 Hz) stays below 4 rad.
    params : MotorcycleParameters, optional
        The plant's parameters of a raw python-control system (required
        for one, refused otherwise).
    output : str, optional
        Deprecated name of ``point`` (one release, with a
        :class:`DeprecationWarning`).

    Returns
    -------
    RandomRoadComfort
        ``a_w`` [m/s^2] over the band and over all frequencies, the H2
        route's value and the ISO 2631-1 comfort reaction.

    See Also
    --------
    motocontrol.ride.road_response : RMS and PSD of any outputs on the same road.
    motocontrol.wheelbase.wheelbase_system : The Pade-delay system of the H2 route.
    motocontrol.ride.nonuniformity_comfort : Comfort of periodic tire nonuniformities.
    motocontrol.standards.iso2631_1997.comfort_reaction : ISO 2631-1 Annex C reactions.

    Raises
    ------
    ValueError
        If ``point`` is unknown or not an acceleration (unit m/s^2 in the
        model's output table, e.g. ``defl_f`` [m] or ``mu_ddot``
        [rad/s^2]), or on a bad road class, speed, weighting or band.
    UnstableSystemError
        If the system is unstable, or an undamped mode it has is met
        (:mod:`motocontrol.stability`): it has no steady state.
    """
    if output is not None:
        warnings.warn("random_road_comfort(output=...) is deprecated: use point=... (the "
                      "measurement point has one name across the package)", DeprecationWarning,
                      stacklevel=2)
        point = output
    if isinstance(model, MotorcycleModel) and params is None:
        model = check_model(model)
        prm, discrete = model.params, False
    else:
        sys, prm = ride_system(model, params)
        discrete = sample_time(sys) > 0
    U = check_speed(speed)
    standards.check_weighting(weighting)
    # the H2 route's Pade sections: enough that each section's delay times the top of
    # the weighting band (100 Hz) stays below 4 rad
    auto_sections = max(1, math.ceil(prm.p / U * 2 * np.pi * 100.0 / 4.0))
    feasible = pade_sections is not None or auto_sections <= MAX_PADE_SECTIONS
    h2_given = h2 is not None
    if h2 is None:
        h2 = not discrete and feasible  # below about 14 km/h the delay needs too many
    elif h2 and not feasible:
        raise ValueError(f"h2=True at U = {U:g} m/s: the wheelbase delay p/U = {prm.p / U:.3g} s "
                         f"needs {auto_sections} Pade sections for the H2 route, more than "
                         f"{MAX_PADE_SECTIONS}; use h2=False (a_w comes from the exact "
                         f"frequency-domain integral) or give pade_sections")
    elif h2 and discrete:
        raise ValueError("h2=True: a discrete-time system has no H2 route to the road's "
                         "continuous white velocity; use h2=False (a_w comes from the exact "
                         "frequency-domain integral)")
    if isinstance(model, MotorcycleModel) and params is None:
        _check_acceleration_output(model, point)
    else:
        _check_system_acceleration(sys, point, model)
    banded = road_response(model, road_class, U, [point], weighting=weighting, n_range=n_range,
                           params=params)
    full = road_response(model, road_class, U, [point], weighting=weighting, n_range=None,
                         params=params)
    a_w, a_w_full = float(banded.rms[0]), float(full.rms[0])
    tire_rms = lift = None
    names = (model.outputs.names if isinstance(model, MotorcycleModel) and params is None
             else sys.output_labels)
    if all(t in names for t in TIRE_FORCES):
        tires = road_response(model, road_class, U, list(TIRE_FORCES), n_range=n_range,
                              params=params)
        tire_rms = tuple(float(x) for x in tires.rms)
        lift = tuple(tires.lift_off[t] for t in TIRE_FORCES)
    a_h2 = None
    sections = None
    if h2:
        sections = pade_sections or auto_sections
        plant = wheelbase_system(model, U, pade_order, [point], sections=sections,
                                 minimal=True, params=params)
        shaped = control.series(plant, control.ss(_weighting_over_s(weighting)))
        phi0 = 4 * np.pi**2 * standards.ISO8608_N0**2 * standards.ISO8608_GD_N0[road_class] * U
        poles = shaped.poles()
        if poles.size and poles.real.max() >= -boundary_tolerance(shaped.A):
            # undamped modes the road does not reach (a user's interconnection keeps the
            # torsional ring modes): no finite H2 norm of this realization
            if h2_given:
                raise ValueError(
                    f"h2=True: the realization of {point!r} keeps a pole at "
                    f"{poles[np.argmax(poles.real)]:.6g} 1/s on the imaginary axis that the road "
                    f"does not reach, so its H2 norm is not finite; use h2=False (a_w comes "
                    f"from the exact frequency-domain integral) or leave the unreached part "
                    f"out (motocontrol.reduction.reduce_system keeps the names)")
            h2, sections = False, None
        else:
            # unit-intensity white noise has a one-sided PSD of 2 per Hz
            a_h2 = math.sqrt(phi0 / 2.0) * float(control.norm(shaped, p=2))
    return RandomRoadComfort(road_class, U, point, weighting, a_w, a_w_full, a_h2,
                             pade_order if h2 else None, sections,
                             standards.comfort_reaction(a_w)
                             if weighting in standards.COMFORT_WEIGHTINGS else None,
                             tire_rms, lift)


def _check_system_acceleration(sys, output, given=None) -> str:
    """Return ``output`` if it is an output of ``sys`` and an acceleration [m/s^2].

    The unit is the one declared on the object the user passed (``given``,
    :func:`~motocontrol.signals.declare_units`) or on ``sys``, else the
    model's (:data:`~motocontrol.signals.SIGNALS`).
    """
    if not isinstance(output, str):
        raise TypeError(f"output must be an output name (str), got {type(output).__name__}")
    if output not in sys.output_labels:
        raise ValueError(f"unknown output {output!r}; system {sys.name!r} has "
                         f"{', '.join(sys.output_labels)}")
    declared = getattr(given, "signal_units", None) or {}
    unit = declared[output] if output in declared else output_unit(sys, output)
    if unit != "m/s^2":
        raise ValueError(
            f"output {output!r} [{unit or 'unknown unit'}] is not an acceleration [m/s^2]: the "
            f"ISO 2631-1 weighting and a_w apply to accelerations (e.g. "
            f"{', '.join(SPRUNG_POINTS)}); declare the unit of an output of your own with "
            f"motocontrol.signals.declare_units(sys, {{{output!r}: 'm/s^2'}})")
    return output


def _check_acceleration_output(model: MotorcycleModel, output) -> str:
    """Return ``output`` if it is an acceleration output [m/s^2] of the model."""
    if not isinstance(output, str):
        raise TypeError(f"output must be an output name (str), got {type(output).__name__}")
    model.check_outputs([output])
    k = model.outputs.names.index(output)
    unit = model.outputs.units[k]
    if unit != "m/s^2":
        raise ValueError(
            f"output {output!r} is the {model.outputs.descriptions[k]} [{unit}], not an "
            f"acceleration [m/s^2]: the ISO 2631-1 weighting and a_w apply to accelerations "
            f"(e.g. {', '.join(SPRUNG_POINTS)})")
    return output

