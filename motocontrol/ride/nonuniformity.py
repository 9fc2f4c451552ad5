"""Comfort of periodic tire-wheel nonuniformities (ISO 2631:1978 and ISO 2631-1), exact.

A periodic nonuniformity gives lines at the wheel harmonics: the exact steady
state at an evaluation point of the sprung mass is put into one-third-octave
bands, judged against an ISO 2631:1978 boundary (the longest allowed
exposure) and weighted for the ISO 2631-1 ``a_w`` of the line spectrum. The
point is ``z_saddle_ddot`` (default), ``z_ddot`` (the centre of gravity, the
paper's), ``z_susp_r_ddot``, ``z_susp_f_ddot`` or a position ``x`` [m] forward
of the centre of gravity within the wheelbase (``z'' + x mu''``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import control
import numpy as np

from .. import standards
from .._figures import new_figure
from .._validate import check_speed
from ..contact import TIRE_FORCES, unloading_bound
from ..model import MotorcycleModel, check_model
from ..signals import DEFAULT_POINT, SPRUNG_POINTS, point_outputs
from ..simulation import line_spectrum_rms, steady_state_sweep
from ..systems import ride_system
from ..units import to_kmh

__all__ = ["sprung_point_lines", "NonuniformityComfort", "nonuniformity_comfort",
           "case_comforts"]


def sprung_point_lines(responses, point, *, model: MotorcycleModel | None = None
                       ) -> list[tuple[np.ndarray, np.ndarray]]:
    """Line spectra (frequency [Hz], complex amplitude) of a point from steady states.

    Parameters
    ----------
    responses : sequence of SteadyStateResponse
        Holding the outputs the point needs (the point's own output, or
        ``z_ddot`` and ``mu_ddot`` for a position).
    point : str or float
        A sprung-mass acceleration output (``z_ddot``, ``z_saddle_ddot``,
        ``z_susp_r_ddot``, ``z_susp_f_ddot``) or a position x [m] forward of
        the centre of gravity.
    model : MotorcycleModel, optional
        If given, a position is checked against its wheelbase [-b, p - b].

    Returns
    -------
    list of (numpy.ndarray, numpy.ndarray)
        Per response: line frequencies [Hz] and complex accelerations [m/s^2].
    """
    names, combo = point_outputs(point, model)
    out = []
    for r in responses:
        a = np.array([r[n] for n in names])
        amp = a[0] if combo is None else combo @ a
        out.append((r.frequencies_hz, amp))
    return out


@dataclass(frozen=True)
class NonuniformityComfort:
    """Comfort of a periodic nonuniformity at one speed.

    Attributes
    ----------
    speed : float
        Forward speed U [m/s].
    point : str or float
        Evaluation point (output name or x [m] forward of the CG).
    frequencies_hz : numpy.ndarray
        Line frequencies (constant part excluded) [Hz].
    amplitudes : numpy.ndarray
        Complex acceleration amplitudes [m/s^2].
    spectrum : standards.BandSpectrum
        One-third-octave band RMS, 1-80 Hz.
    exposure : standards.ExposureVerdict
        Under the ISO 2631:1978 boundary ``kind``.
    a_w : float
        ISO 2631-1 weighted RMS [m/s^2] of the line spectrum.
    weighting : str
        ISO 2631-1 weighting of ``a_w``, "Wk" or "Wd".
    reaction : standards.ComfortReaction or None
        ISO 2631-1 Annex C comfort reaction to ``a_w``; None for a weighting
        the scale does not judge (Wh, Wm, Wf, Wj:
        :data:`~motocontrol.standards.COMFORT_WEIGHTINGS`).
    tire_unloading : tuple of float or None
        The most the rear and front dynamic tire forces can unload each tire
        [N], ``sum_k |Y_k| - Y_0`` (:func:`~motocontrol.contact.unloading_bound`);
        None for a system without the outputs ``F_tire_r``, ``F_tire_f``.
    static_loads : tuple of float or None
        The tires' static loads [N].
    """

    speed: float
    point: object
    frequencies_hz: np.ndarray
    amplitudes: np.ndarray
    spectrum: standards.BandSpectrum
    exposure: standards.ExposureVerdict
    a_w: float
    weighting: str
    reaction: standards.ComfortReaction | None
    tire_unloading: tuple[float, float] | None = None
    static_loads: tuple[float, float] | None = None

    @property
    def contact_valid(self) -> bool | None:
        """Whether both tires are guaranteed to stay on the road (unloading below the static load).

        True is a proof (the dynamic force never unloads a tire by more than
        :attr:`tire_unloading`); False means contact is not guaranteed and
        the result may lie outside the linear model's validity. None without
        tire-force outputs.
        """
        if self.tire_unloading is None or self.static_loads is None:
            return None
        return bool(all(p < s for p, s in zip(self.tire_unloading, self.static_loads)))

    @property
    def rms(self) -> float:
        """Overall RMS of the point's acceleration [m/s^2]."""
        return float(line_spectrum_rms(2 * np.pi * self.frequencies_hz, self.amplitudes))

    def to_pandas(self):
        """The one-third-octave band spectrum, one row per band.

        Returns
        -------
        pandas.DataFrame
            Columns ``nominal_hz``, ``lower_hz``, ``upper_hz``, ``rms_m_s2``
            (band RMS of the point's acceleration) and ``boundary_m_s2``
            (the ISO 2631:1978 boundary of the verdict's kind at the
            allowed exposure, NaN where the exposure is clipped).
        """
        import pandas as pd

        b = self.spectrum.bands
        T = self.exposure.exposure_h
        bound = (standards.iso2631_1978_boundary(b.nominal, T, self.exposure.kind)
                 if self.exposure.relation == "=" else np.full(b.nominal.shape, np.nan))
        return pd.DataFrame({"nominal_hz": b.nominal, "lower_hz": b.lower, "upper_hz": b.upper,
                             "rms_m_s2": self.spectrum.rms, "boundary_m_s2": bound})

    def plot(self, *, exposures_h: Sequence[float] | None = None, fig=None):
        """Band RMS of the point's acceleration over the ISO 2631:1978 boundaries.

        Parameters
        ----------
        exposures_h : sequence of float, optional
            Exposure times [h] whose boundaries are drawn (default the
            standard's 1 min ... 24 h).
        fig : matplotlib.figure.Figure, optional
            An empty figure to draw in.

        Returns
        -------
        control.ControlPlot
            One axes: band RMS [m/s^2] at the nominal band centres [Hz] (log-log)
            and the boundary curves of the verdict's kind.
        """
        # the exposure times checked before a figure is made (none is left on an error)
        exposures = [standards.check_exposure_time(T) for T in (
            standards.ISO2631_1978_EXPOSURES_H if exposures_h is None else exposures_h)]
        fig = new_figure(fig, (7.5, 5.0))
        ax = fig.subplots()
        lo, hi = standards.ISO2631_1978_RANGE_HZ
        f = np.logspace(math.log10(lo), math.log10(hi), 200)
        kind = self.exposure.kind
        curves = [ax.loglog(f, standards.iso2631_1978_boundary(f, T, kind), color="0.7",
                            lw=0.8)[0] for T in exposures]
        for T in exposures:  # each boundary named at its right end
            ax.text(hi * 1.03, standards.iso2631_1978_boundary(hi, T, kind),
                    f"{T * 60:.0f} min" if T < 1 else f"{T:g} h", fontsize="x-small",
                    color="0.3", va="center")
        b = self.spectrum.bands
        keep = self.spectrum.rms > 0
        pts = ax.loglog(b.nominal[keep], self.spectrum.rms[keep], "o", color="C0",
                        label=f"band RMS ({self.exposure.verdict})")
        ax.set_xlabel("one-third-octave band, nominal centre [Hz]")
        ax.set_ylabel("band RMS acceleration [m/s^2]")
        ax.set_title(f"ISO 2631:1978 {kind.replace('_', ' ')} boundaries (grey), "
                     f"{to_kmh(self.speed):.4g} km/h", fontsize="medium")
        ax.grid(True, which="both", alpha=0.25)
        legend = ax.legend(fontsize="small")
        lines = np.empty((1, 1), dtype=object)
        lines[0, 0] = curves + pts
        return control.ControlPlot(lines, np.array([[ax]]), fig, legend=legend)


def _lines_comfort(U, point, f, a, bands, kind, weighting, tires=None,
                   loads=None) -> NonuniformityComfort:
    keep = f > 0
    f, a = f[keep], a[keep]
    spec = standards.line_spectrum_band_rms(f, a, bands)
    verdict = standards.iso2631_1978_exposure(spec, kind)
    wr = standards.weighting_response(weighting, 2 * np.pi * f) if f.size else np.zeros(0)
    a_w = float(line_spectrum_rms(2 * np.pi * f, wr * a))
    return NonuniformityComfort(U, point, f, a, spec, verdict, a_w, weighting,
                                standards.comfort_reaction(a_w)
                                if weighting in standards.COMFORT_WEIGHTINGS else None,
                                tires, loads)


def nonuniformity_comfort(model: MotorcycleModel, excitations, speed: float, *,
                          point=DEFAULT_POINT, kind: str = "reduced_comfort",
                          weighting: str = "Wk", params=None) -> NonuniformityComfort:
    """ISO 2631 comfort of periodic nonuniformities at one speed (exact steady state).

    Any linear system of the model is accepted (a closed loop, a raw
    python-control system with ``params``), its steady state by
    :func:`~motocontrol.simulation.steady_state` (whose Notes say how the
    ring torques are treated; a discrete system at ``z = exp(j omega dt)``).

    Parameters
    ----------
    model : MotorcycleModel, ClosedLoop or control.LTI
        The model (see :func:`~motocontrol.model.build_model`), or any
        linear system of it (:func:`~motocontrol.systems.ride_system`).
    excitations : Excitation or list
        Periodic excitations.
    speed : float
        Forward speed U [m/s].
    point : str or float
        Evaluation point on the sprung mass: ``"z_saddle_ddot"`` (the
        saddle, default), ``"z_ddot"`` (centre of gravity, the paper's
        choice), ``"z_susp_r_ddot"``, ``"z_susp_f_ddot"``, a rider or frame
        point (``"z_seat_ddot"``, ``"z_handlebar_ddot"``,
        ``"x_handlebar_ddot"``, ``"z_footrest_ddot"``, ``"z_head_ddot"``
        with ``rider="biodynamic"``) or a position x [m] forward of the CG
        within the wheelbase [-b, p - b]. The one-third-octave verdict is
        ISO 2631:1978 whole-body; for the handlebar use ``weighting="Wh"``
        (ISO 5349-1) and read ``a_w``, or
        :func:`~motocontrol.ride.handlebar_vibration`.
    kind : str
        ISO 2631:1978 boundary, default ``"reduced_comfort"`` (or
        ``"fatigue_decreased_proficiency"``, ``"exposure_limit"``).
    weighting : str
        For ``a_w``: an ISO 8041-1 name (Wk default, Wd horizontal, Wh
        hand-arm, ...); exact on the lines, whatever their frequency.
    params : MotorcycleParameters, optional
        The plant's parameters of a raw python-control system (required
        for one, refused otherwise).

    Returns
    -------
    NonuniformityComfort
        Line spectrum [Hz, m/s^2], one-third-octave band RMS, the longest
        allowed exposure [h] and ``a_w`` [m/s^2] with its comfort reaction.

    See Also
    --------
    motocontrol.ride.comfort_map : The same over many speeds and nonuniformity sets.
    motocontrol.simulation.steady_state : The exact steady state it evaluates.
    motocontrol.ride.random_road_comfort : Comfort on an ISO 8608 random road.
    motocontrol.standards.iso2631_1978.iso2631_1978_exposure : The ISO 2631:1978 verdict.

    Raises
    ------
    ValueError
        If ``point`` is not a sprung-mass acceleration (e.g. ``"z"``, a
        displacement, or ``"z_wf_ddot"``, the unsprung wheel) or a position
        outside the wheelbase; on a bad kind or weighting.
    UnstableSystemError
        If the system is unstable, or an undamped mode it has is met
        (:mod:`motocontrol.stability`): it has no steady state.
    """
    return case_comforts(model, excitations, [check_speed(speed)], point=point, kind=kind,
                         weighting=weighting, params=params)[0]


def case_comforts(model, excitations, speeds, *, point=DEFAULT_POINT,
                  kind: str = "reduced_comfort", weighting: str = "Wk",
                  params=None) -> tuple:
    """The comfort of one set of nonuniformities at each speed: the one evaluation of them all.

    :func:`nonuniformity_comfort` is it at one speed,
    :func:`~motocontrol.ride.comfort_map` per case over many.

    Parameters
    ----------
    model : MotorcycleModel, ClosedLoop or control.LTI
        The model or any linear system of it.
    excitations : Excitation or list of Excitation
        Periodic excitations.
    speeds : array_like
        Forward speeds U [m/s].
    point, kind, weighting, params
        As in :func:`nonuniformity_comfort`.

    Returns
    -------
    tuple of NonuniformityComfort
        One per speed.

    Raises
    ------
    ValueError
        As :func:`nonuniformity_comfort`.
    UnstableSystemError
        If the system is unstable, or an undamped mode it has is met
        (:mod:`motocontrol.stability`): it has no steady state.
    """
    if isinstance(model, MotorcycleModel) and params is None:
        model = check_model(model)
        geometry, prm, have = model, model.params, model.outputs.names
    else:
        sys, prm = ride_system(model, params)
        geometry, have = None, tuple(sys.output_labels)
    if kind not in standards.ISO2631_1978_KINDS:
        raise ValueError(f"kind must be one of {standards.ISO2631_1978_KINDS}, got {kind!r}")
    standards.check_weighting(weighting)
    names, combo = point_outputs(point, geometry)
    if geometry is None and combo is not None and not -prm.b <= combo[1] <= prm.p - prm.b:
        raise ValueError(f"point {point!r} [m] lies outside the wheelbase, {-prm.b:.4g} to "
                         f"{prm.p - prm.b:.4g} m (rear to front axle); point must be a "
                         f"sprung-mass vertical acceleration [m/s^2], one of "
                         f"{', '.join(SPRUNG_POINTS)}, or a position x [m] forward of the "
                         f"centre of gravity within the wheelbase")
    U = np.atleast_1d(np.asarray(speeds, dtype=float))
    bands = standards.third_octave_bands(*standards.ISO2631_1978_RANGE_HZ)
    tires = [t for t in TIRE_FORCES if t in have and t not in names]
    contact = all(t in have for t in TIRE_FORCES)
    loads = (prm.static_load_r, prm.static_load_f) if contact else None
    resp = steady_state_sweep(model, excitations, U, list(names) + tires, params=params).responses
    lines = sprung_point_lines(resp, point, model=geometry)
    peaks = [tuple(float(unloading_bound(r.omega, r[t])) for t in TIRE_FORCES)
             if contact else None for r in resp]
    return tuple(_lines_comfort(u, point, f, a, bands, kind, weighting, pk, loads)
                 for u, (f, a), pk in zip(U, lines, peaks))
