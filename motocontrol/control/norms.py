"""H2 and H-infinity norms from an ISO 8608 road to comfort, travel, road holding and force.

The ISO 8608 road (waviness 2) is white in its *velocity*, of one-sided PSD
``phi0 = 4 pi^2 n0^2 Gd(n0) U`` [(m/s)^2/Hz]; an output's RMS on it is
``sqrt(phi0/2)`` times the H2 norm of its transfer from the road velocity,
with the rear tire seeing the road ``p/U`` later (Eq 19).
:func:`road_norms` gives the H2 and H-infinity norms on a frequency grid
with the exact delay (in a band and unlimited) and of a Pade realization
with its error bound; its Notes give the method.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Mapping
from dataclasses import dataclass
from types import SimpleNamespace

import control
import numpy as np

from .. import standards
from .._figures import new_figure
from .._text import text_table
from .._validate import check_speed
from ..systems import as_ride_system, lti_frf, require_steady_state, ride_system, sample_time
from ..wheelbase import PadeRuleError, pade_sections
from ..contact import contact_holds, lift_off_probability
from ..stability import UnstableSystemError
from ..limits import PADE_BAND_HZ, PADE_ORDER, PADE_TOL
from ..model import MotorcycleModel
from ..signals import SIGNALS
from ..units import to_kmh
from .._grid import refined_grid, trapezoid

__all__ = ["NORM_OUTPUTS", "RoadNorms", "road_norms"]

#: The outputs :func:`road_norms` reports: ``a_w`` is the Wk-weighted
#: ``z_saddle_ddot``; the tire forces and actuator forces when the system has them.
NORM_OUTPUTS = ("a_w", "defl_r", "defl_f", "F_tire_r", "F_tire_f", "u_r", "u_f")
_F_LO = 1e-3
_F_MAX = 1e4


@dataclass(frozen=True)
class RoadNorms:
    """H2 / H-infinity norms and RMS values from an ISO 8608 road velocity.

    Arrays have one entry per output of :attr:`outputs`.

    Attributes
    ----------
    name : str
        System name.
    road_class : str
        ISO 8608 class.
    speed : float
        Forward speed U [m/s].
    road_velocity_psd : float
        One-sided PSD of the white road velocity, ``4 pi^2 n0^2 Gd(n0) U``
        [(m/s)^2/Hz].
    band_hz : (float, float)
        The stated band [Hz].
    f_max_hz : float or None
        Top of the unlimited grid [Hz] (None: a sampled-data loop, which
        has band norms only; every unlimited and Pade figure is then None).
    outputs : tuple of str
        Output names (``a_w``: Wk-weighted saddle acceleration).
    units : tuple of str
        Their units.
    h2_band, h2_unlimited : numpy.ndarray
        Grid H2 norms with the exact delay, in the band and unlimited
        [unit/(m/s) Hz^0.5].
    rms_band, rms_unlimited : numpy.ndarray
        The RMS values they give, ``sqrt(phi0/2) ||G||_2`` [unit].
    tail : numpy.ndarray
        Share of ``rms_unlimited^2`` outside the grid (below 1e-3 Hz and
        above ``f_max_hz``) [-]. This and every other unlimited or Pade
        figure below (``h2_unlimited``, ``rms_unlimited``,
        ``hinf_unlimited``, ``hinf_unlimited_hz``, ``h2_pade``,
        ``rms_pade``, ``rms_pade_bound``, ``hinf_pade``, ``pade_order``,
        ``pade_sections``, ``pade_delay_error``) is None for a sampled-data
        loop; the Pade figures alone are None when no Pade cascade meets
        ``pade_tol`` (low speeds: the delay ``p/U`` is long), with the reason
        in ``pade_note``.
    hinf_band, hinf_unlimited : numpy.ndarray
        Grid peak ``max |G(j omega)|`` in the band and unlimited [unit/(m/s)].
    hinf_band_hz, hinf_unlimited_hz : numpy.ndarray
        Their frequencies [Hz].
    h2_pade : numpy.ndarray
        H2 norm of the Pade realization (:func:`control.norm`) [unit/(m/s) Hz^0.5].
    rms_pade : numpy.ndarray
        Its RMS [unit].
    rms_pade_bound : numpy.ndarray
        Bound of ``|rms_pade - rms_unlimited|`` from the Pade error [unit].
    hinf_pade : numpy.ndarray
        H-infinity norm of the Pade realization (:func:`control.norm`) [unit/(m/s)].
    pade_order, pade_sections : int
        Pade order per section and sections.
    pade_delay_error : float
        ``max |P(j omega) - exp(-j omega p/U)|`` over the Pade band [-].
    static_loads : (float, float)
        Static tire loads (rear, front) [N] (Eq 30 inverted).
    sample_time : float
        Sample time T of a sampled-data loop [s] (0: continuous time).
    pade_note : str
        Why the Pade figures are None ("" when they are present or the
        loop is sampled-data).
    """

    name: str
    road_class: str
    speed: float
    road_velocity_psd: float
    band_hz: tuple
    f_max_hz: float
    outputs: tuple
    units: tuple
    h2_band: np.ndarray
    h2_unlimited: np.ndarray
    rms_band: np.ndarray
    rms_unlimited: np.ndarray
    tail: np.ndarray
    hinf_band: np.ndarray
    hinf_band_hz: np.ndarray
    hinf_unlimited: np.ndarray
    hinf_unlimited_hz: np.ndarray
    h2_pade: np.ndarray
    rms_pade: np.ndarray
    rms_pade_bound: np.ndarray
    hinf_pade: np.ndarray
    pade_order: int
    pade_sections: int
    pade_delay_error: float
    static_loads: tuple
    sample_time: float = 0.0
    pade_note: str = ""

    @property
    def nyquist_hz(self) -> float | None:
        """The Nyquist frequency ``1/(2 T)`` of a sampled-data loop [Hz] (None: continuous)."""
        return 0.5 / self.sample_time if self.sample_time > 0 else None

    def _index(self, output: str) -> int:
        if output not in self.outputs:
            raise ValueError(f"unknown output {output!r}; this result has {self.outputs}")
        return self.outputs.index(output)

    def rms(self, output: str, which: str = "band") -> float:
        """The RMS of one output.

        Parameters
        ----------
        output : str
            A name of :attr:`outputs`.
        which : {"band", "unlimited", "pade"}
            Grid in the band, grid unlimited, or the Pade H2 route.

        Returns
        -------
        float
            RMS [unit of the output].

        Raises
        ------
        ValueError
            For an unknown output or ``which``, ``"unlimited"`` / ``"pade"``
            of a sampled-data loop (band norms only), or ``"pade"`` of a
            result without the Pade route (:attr:`pade_note` says why).
        """
        arrays = {"band": self.rms_band, "unlimited": self.rms_unlimited, "pade": self.rms_pade}
        if which not in arrays:
            raise ValueError(f"which must be one of {list(arrays)}, got {which!r}")
        if arrays[which] is None and self.sample_time == 0:
            raise ValueError(f"{self.name!r} has no Pade route at {to_kmh(self.speed):.4g} km/h: "
                             f"{self.pade_note}; which='band' and which='unlimited' use the "
                             f"exact delay")
        if arrays[which] is None:
            raise ValueError(f"{self.name!r} is a sampled-data loop (T = {self.sample_time:g} s): "
                             f"it has band norms only, up to its Nyquist frequency "
                             f"{self.nyquist_hz:g} Hz; which={which!r} is not available "
                             f"(use which='band')")
        return float(arrays[which][self._index(output)])

    def tire_load_percent(self, which: str = "band") -> tuple:
        """RMS dynamic tire loads in percent of the static loads.

        Parameters
        ----------
        which : {"band", "unlimited", "pade"}
            As for :meth:`rms`.

        Returns
        -------
        tuple of float
            (rear, front) [%].

        Raises
        ------
        ValueError
            If the result lacks a tire force.
        """
        if not {"F_tire_r", "F_tire_f"} <= set(self.outputs):
            raise ValueError(f"tire_load_percent needs both tire forces F_tire_r, F_tire_f; "
                             f"this result has {self.outputs}")
        return tuple(100 * self.rms(f"F_tire_{s}", which) / n
                     for s, n in zip("rf", self.static_loads))

    @property
    def lift_off(self) -> dict[str, float]:
        """Fraction of the time each tire leaves the road [-], from its RMS over the band.

        ``{"F_tire_r": P_r, "F_tire_f": P_f}`` for the tire forces this
        result holds (Gaussian, :func:`~motocontrol.contact.lift_off_probability`).
        """
        return {f"F_tire_{s}": float(lift_off_probability(self.rms(f"F_tire_{s}"), n))
                for s, n in zip("rf", self.static_loads) if f"F_tire_{s}" in self.outputs}

    @property
    def contact_valid(self) -> bool | None:
        """Whether both tires stay on the road (lift-off at most 0.135 %); None without tire forces."""
        lift = self.lift_off
        return contact_holds(list(lift.values())) if lift else None

    def to_pandas(self):
        """One row per output, the norms and RMS values, units in the names.

        Returns
        -------
        pandas.DataFrame
            Columns ``output``, ``unit``, ``rms_band``, ``rms_unlimited``,
            ``rms_pade``, ``rms_pade_bound``, ``tail``, ``h2_band``,
            ``h2_unlimited``, ``h2_pade``, ``hinf_band``, ``hinf_band_hz``,
            ``hinf_unlimited``, ``hinf_unlimited_hz``, ``hinf_pade``,
            ``percent_static_band`` and ``percent_static_unlimited`` (tire
            forces: RMS over the static load [%], ``<NA>`` for the others),
            ``lift_off`` (tire forces: the fraction of the time off the road
            in the band, :attr:`lift_off`),
            in pandas' nullable ``Float64`` type; a sampled-data loop's
            unlimited and Pade columns are ``<NA>``. ``df.attrs`` holds the
            road, speed, band, sample time and Pade figures.
        """
        import pandas as pd

        n_out = len(self.outputs)

        def col(values):
            if values is None:
                return pd.array([None] * n_out, dtype="Float64")
            return pd.array(np.asarray(values, float), dtype="Float64")

        pct_b, pct_u = [None] * n_out, [None] * n_out
        for s, n in zip("rf", self.static_loads):
            if f"F_tire_{s}" in self.outputs:
                i = self.outputs.index(f"F_tire_{s}")
                pct_b[i] = 100 * self.rms_band[i] / n
                if self.rms_unlimited is not None:
                    pct_u[i] = 100 * self.rms_unlimited[i] / n
        df = pd.DataFrame({
            "output": self.outputs, "unit": self.units, "rms_band": col(self.rms_band),
            "rms_unlimited": col(self.rms_unlimited), "rms_pade": col(self.rms_pade),
            "rms_pade_bound": col(self.rms_pade_bound), "tail": col(self.tail),
            "h2_band": col(self.h2_band), "h2_unlimited": col(self.h2_unlimited),
            "h2_pade": col(self.h2_pade), "hinf_band": col(self.hinf_band),
            "hinf_band_hz": col(self.hinf_band_hz), "hinf_unlimited": col(self.hinf_unlimited),
            "hinf_unlimited_hz": col(self.hinf_unlimited_hz), "hinf_pade": col(self.hinf_pade),
            "percent_static_band": pd.array(pct_b, dtype="Float64"),
            "percent_static_unlimited": pd.array(pct_u, dtype="Float64"),
            "lift_off": pd.array([self.lift_off.get(o) for o in self.outputs],
                                 dtype="Float64")})
        df.attrs.update(name=self.name, road_class=self.road_class,
                        speed_kmh=to_kmh(self.speed), band_hz=self.band_hz,
                        f_max_hz=self.f_max_hz, road_velocity_psd=self.road_velocity_psd,
                        pade_order=self.pade_order, pade_sections=self.pade_sections,
                        pade_delay_error=self.pade_delay_error, sample_time_s=self.sample_time,
                        contact_valid=self.contact_valid)
        return df

    def table(self) -> str:
        """Text table, one line per output.

        Returns
        -------
        str
            RMS in the band, unlimited and by the Pade route (with its
            bound), and the grid H-infinity norm in the band with its
            frequency; of a sampled-data loop the band figures only.
        """
        if self.sample_time > 0:
            head = ("output", "unit", "RMS band", "Hinf band", "at [Hz]")
            rows = [(o, self.units[i], f"{self.rms_band[i]:.4g}", f"{self.hinf_band[i]:.4g}",
                     f"{self.hinf_band_hz[i]:.3g}") for i, o in enumerate(self.outputs)]
            title = (f"{self.name}: ISO 8608 class {self.road_class} at "
                     f"{to_kmh(self.speed):.4g} km/h, band {self.band_hz[0]:g}-"
                     f"{self.band_hz[1]:g} Hz, sampled at {self.sample_time:g} s (Nyquist "
                     f"{self.nyquist_hz:g} Hz): band norms only")
            return title + "\n" + text_table(head, rows, right=(2, 3, 4)) + self._contact_line()
        head = ("output", "unit", "RMS band", "RMS unlimited", "RMS Pade", "+-", "Hinf band",
                "at [Hz]")
        pade = self.rms_pade is not None
        rows = []
        for i, o in enumerate(self.outputs):
            rows.append((o, self.units[i], f"{self.rms_band[i]:.4g}",
                         f"{self.rms_unlimited[i]:.4g}",
                         f"{self.rms_pade[i]:.4g}" if pade else "-",
                         f"{self.rms_pade_bound[i]:.2g}" if pade else "-",
                         f"{self.hinf_band[i]:.4g}", f"{self.hinf_band_hz[i]:.3g}"))
        title = (f"{self.name}: ISO 8608 class {self.road_class} at {to_kmh(self.speed):.4g} "
                 f"km/h, band {self.band_hz[0]:g}-{self.band_hz[1]:g} Hz, unlimited to "
                 f"{self.f_max_hz:g} Hz, " + (f"Pade {self.pade_order} x {self.pade_sections}"
                                              if pade else f"no Pade route: {self.pade_note}"))
        return (title + "\n" + text_table(head, rows, right=(2, 3, 4, 5, 6, 7))
                + self._contact_line())

    def _contact_line(self) -> str:
        lift = self.lift_off
        if not lift:
            return ""
        shown = ", ".join(f"{o} {100 * p:.3g} %" for o, p in lift.items())
        verdict = ("contact holds (at most 0.135 %)" if self.contact_valid else
                   "OUTSIDE the linear model's validity: a tire leaves the road more than "
                   "0.135 % of the time")
        return f"\nlift-off (time off the road): {shown}; {verdict}"

    def plot(self, *, fig=None) -> control.ControlPlot:
        """Bars: each output's RMS in the band, unlimited and by the Pade route.

        Parameters
        ----------
        fig : matplotlib.figure.Figure, optional
            An empty figure to draw in.

        Returns
        -------
        control.ControlPlot
            One axes per output in a row, three bars each (the tire forces
            in percent of the static load); one, the band's, for a
            sampled-data loop.
        """
        n = len(self.outputs)
        fig = new_figure(fig, (2.2 * n + 1.0, 3.4))
        axes = np.atleast_2d(fig.subplots(1, n, squeeze=False))
        lines = np.empty(axes.shape, dtype=object)
        kinds = [k for k, v in (("band", self.rms_band), ("unlim.", self.rms_unlimited),
                                ("Pade", self.rms_pade)) if v is not None]
        for i, o in enumerate(self.outputs):
            ax = axes[0, i]
            vals = np.array([v[i] for v in (self.rms_band, self.rms_unlimited, self.rms_pade)
                             if v is not None])
            unit = self.units[i]
            if o.startswith("F_tire_"):
                vals = 100 * vals / self.static_loads["rf".index(o[-1])]
                unit = "% static"
            x = list(range(len(kinds)))
            lines[0, i] = [ax.bar(x, vals, color=[f"C{k}" for k in x])]
            ax.set_xticks(x, kinds, fontsize="small")
            ax.set_title(f"{o} [{unit}]", fontsize="small")
            ax.grid(True, axis="y", alpha=0.3)
        fig.suptitle(f"{self.name}: RMS on ISO 8608 class {self.road_class} at "
                     f"{to_kmh(self.speed):.4g} km/h (band {self.band_hz[0]:g}-"
                     f"{self.band_hz[1]:g} Hz)")
        return control.ControlPlot(lines, axes, fig)


def _system(loop):
    """(ride StateSpace with zg_r, zg_f inputs, params, name) of a model or a ride system."""
    if isinstance(loop, MotorcycleModel):
        outs = [o for o in ("z_saddle_ddot", "defl_r", "defl_f", "F_tire_r", "F_tire_f")
                if o not in loop.improper_outputs]
        return loop.ride_state_space(outs), loop.params, "passive"
    sys, params = ride_system(loop)
    return sys, params, getattr(loop, "name", sys.name)


def _check_band(band_hz, what: str = "band_hz"):
    try:
        lo, hi = (float(v) for v in band_hz)
    except (TypeError, ValueError):
        raise TypeError(f"{what} [Hz] must be a pair (low, high), got {band_hz!r}") from None
    if not (math.isfinite(lo) and math.isfinite(hi) and 0 < lo < hi):
        raise ValueError(f"{what} [Hz] must satisfy 0 < low < high, got {band_hz!r}")
    return lo, hi


def _envelope_tail(env_hi: np.ndarray, env_mid: np.ndarray, f_max: float, names) -> np.ndarray:
    """Integral of env^2 above f_max for env ~ f^-m, m from env at f_max/2 and f_max."""
    with np.errstate(divide="ignore", invalid="ignore"):
        m = np.log(env_mid / env_hi) / math.log(2.0)
    out = np.zeros(env_hi.shape)
    for i, (e, s) in enumerate(zip(env_hi, m)):
        if e == 0:
            continue
        if not s > 0.75:
            raise ValueError(f"the response of {names[i]} to the road velocity does not fall "
                             f"fast enough at f_max_hz = {f_max:g} Hz (slope {s:.2g}) for a "
                             f"bounded tail: raise f_max_hz")
        out[i] = e ** 2 * f_max / (2 * s - 1)
    return out


def _sampled_band_norms(loop, sys, params, name, dt, U, road_class, gd0, band, f_max_hz,
                        outs, units, weighted) -> RoadNorms:
    """Band norms of a sampled-data loop on its exact sample-instant response (module notes)."""
    nyquist = 0.5 / dt
    if band[1] > nyquist:
        raise ValueError(f"band_hz [Hz] = ({band[0]:g}, {band[1]:g}) reaches above the Nyquist "
                         f"frequency {nyquist:g} Hz of the sampled-data loop {name!r} (T = "
                         f"{dt:g} s): give band_hz ending at or below {nyquist:g} Hz")
    if f_max_hz is not None:
        raise ValueError(f"f_max_hz [Hz] = {f_max_hz!r} is for the unlimited norms, which the "
                         f"sampled-data loop {name!r} (T = {dt:g} s) does not have (they need "
                         f"its response above the Nyquist frequency {nyquist:g} Hz): leave "
                         f"f_max_hz out")
    z = np.linalg.eigvals(np.asarray(sys.A))
    if z.size and np.abs(z).max() >= 1.0:
        raise UnstableSystemError(f"sampled-data loop {name!r} is not asymptotically stable (a z-plane "
                         f"pole on or outside the unit circle): its road norms are infinite")
    lam = np.log(z[z != 0].astype(complex)) / dt
    info = getattr(loop, "info", None)
    plant = info.get("plant") if isinstance(info, Mapping) else None
    if isinstance(plant, control.StateSpace) and plant.nstates:
        lam = np.concatenate([lam, np.linalg.eigvals(np.asarray(plant.A))])
    f = refined_grid(lam, band[0], band[1])
    w = 2 * np.pi * f
    rows = ["z_saddle_ddot" if o == "a_w" else o for o in outs]
    H = as_ride_system(loop).frf(w, rows, ["zg_r", "zg_f"])  # (out, [r, f], w)
    W = np.where(weighted[:, None], standards.weighting_response("Wk", w)[None, :], 1.0)
    G = W * (H[:, 1] + H[:, 0] * np.exp(-1j * w * params.p / U)[None]) / (1j * w)[None]
    h2b = np.sqrt(2 * trapezoid(np.abs(G) ** 2, f))
    kb = np.argmax(np.abs(G), axis=1)
    hinf_b = np.abs(G)[np.arange(len(outs)), kb]
    phi0 = 4 * math.pi ** 2 * standards.ISO8608_N0 ** 2 * gd0 * U
    k = math.sqrt(phi0 / 2)
    if not all(np.all(np.isfinite(v)) for v in (h2b, hinf_b)):
        raise ValueError(f"the road norms of {name!r} came out non-finite")
    return RoadNorms(
        name, road_class, U, phi0, band, None, outs, units, h2b, None, k * h2b, None, None,
        hinf_b, f[kb], None, None, None, None, None, None, None, None, None,
        (params.static_load_r, params.static_load_f), dt)


def road_norms(loop, speed: float, road_class: str = "C", *,
               band_hz=standards.ISO2631_1_RANGE_HZ, f_max_hz: float | None = None,
               outputs=None, pade_order: int = PADE_ORDER, pade_tol: float = PADE_TOL,
               pade_band_hz=PADE_BAND_HZ) -> RoadNorms:
    """H2 and H-infinity norms from the ISO 8608 road velocity to comfort, travel, tires, force.

    See the module notes for the road model (white road velocity), the
    Eq 19 delay, the grids and the Pade route with its error bound. A
    sampled-data closed loop (a discrete controller) gets the band norms
    only, on its exact sample-instant response, with the band at or below
    its Nyquist frequency (module notes): its unlimited and Pade figures
    are None.

    Parameters
    ----------
    loop : ClosedLoop, MotorcycleModel or object with ``ride_system()``
        A linear closed loop (:func:`~motocontrol.control.close_loop`,
        continuous or sampled-data), the open model (its ride subsystem)
        or any continuous-time ride system.
    speed : float
        Forward speed U [m/s].
    road_class : str
        ISO 8608 class "A" ... "H" (gives ``Gd(n0)`` and so the road
        velocity intensity).
    band_hz : (float, float)
        The stated band [Hz] (default the ISO 2631-1 range, 0.5-80 Hz); of
        a sampled-data loop, ending at or below its Nyquist frequency
        ``1/(2 T)``.
    f_max_hz : float, optional
        Top of the unlimited grid [Hz] (above ``band_hz``; default 10
        kHz). Refused for a sampled-data loop, which has no unlimited
        norms.
    outputs : sequence of str, optional
        A subset of :data:`NORM_OUTPUTS` (default all the system has).
    pade_order : int
        Pade order per section of the H2 route.
    pade_tol : float
        Delay error [-] the fewest sections must meet over ``pade_band_hz``
        (:func:`~motocontrol.wheelbase.pade_sections`).
    pade_band_hz : (float, float)
        Band of that rule [Hz].

    Returns
    -------
    RoadNorms
        Per output: H2 (band, unlimited, Pade with its bound), the RMS
        values, the H-infinity norms (grid and Pade) and the tire loads
        against the static loads; of a sampled-data loop the band figures
        (``sample_time`` > 0, the others None); at low speeds, where no Pade
        cascade meets ``pade_tol``, the exact-delay figures with the Pade
        ones None (``pade_note`` says why).

    Raises
    ------
    TypeError
        If ``loop`` is not a system of the model.
    ValueError
        For a bad speed, class, band or output, a discrete-time system
        that is not a sampled-data closed loop, a sampled-data loop with a
        band above its Nyquist frequency or with ``f_max_hz``, an unstable
        system (:class:`~motocontrol.UnstableSystemError`, a ValueError), a
        system without ``z_saddle_ddot`` or the deflections, or
        (continuous time) an output whose response to a static road height
        does not vanish (its unlimited H2 norm is infinite: leave it out
        with ``outputs``).

    Notes
    -----
    With the ISO 8608 waviness w = 2 the road height under the front tire has
    the one-sided temporal PSD ``G(f) = Gd(n0) n0^2 U / f^2`` (ISO 8608:2016,
    ``Gd(n) = Gd(n0) (n/n0)^-2``, ``n0 = 0.1`` cycles/m, at the speed U), so the
    road *velocity* ``zg'`` is white with the one-sided PSD

        phi0 = 4 pi^2 n0^2 Gd(n0) U   [(m/s)^2/Hz],

    a two-sided intensity ``phi0/2``. The rear tire sees the same road ``p/U``
    later (the paper's Eq 19). For an output y the transfer from the road
    velocity is ``G_y(s) = W(s) (H_f(s) + H_r(s) exp(-s p/U)) / s`` (W the ISO
    2631-1 Wk weighting for the saddle acceleration, 1 otherwise), and ::

        y_rms = sqrt(phi0/2) ||G_y||_2,   ||G_y||_2^2 = 2 int_0^inf |G_y(j 2 pi f)|^2 df.

    :func:`road_norms` gives, per output:

    * grid H2 and H-infinity with the exact delay, over a stated band (default
      the ISO 2631-1 range :data:`~motocontrol.standards.ISO2631_1_RANGE_HZ`,
      0.5-80 Hz) and unlimited (1e-3 Hz up to ``f_max_hz``, default 10 kHz,
      the part below 1e-3 Hz taken at the grid's first value, the part above
      ``f_max_hz`` from the asymptotic slope of ``|W| (|H_f| + |H_r|)/omega``,
      reported as ``tail``); the grid is log-spaced, 100 points per decade,
      plus 41 evenly spaced and 21 tangent-spaced points (densest at the
      resonance) over +- 12 half-power bandwidths of every lightly damped
      pole of the system (trapezoidal rule);
    * the H2 norm of a state-space realization with the delay replaced by
      Pade sections (:func:`control.norm`, a Lyapunov solve over all
      frequencies) and its error bound: by the reverse triangle inequality,
      ``| ||G_pade||_2 - ||G||_2 | <= || |G_pade| - |G| ||_2`` (at most
      ``||W H_r (P - exp(-s p/U)) / s||_2``), evaluated on the same grid, above
      ``f_max_hz`` bounded by the envelope tail; and :func:`control.norm` with ``p="inf"`` of
      the same realization as a cross-check of the grid H-infinity norm.

    A sampled-data closed loop (a discrete controller, sample time T,
    :func:`~motocontrol.control.close_loop`) has band norms only: its exact
    response at the sample instants (:meth:`~motocontrol.control.ClosedLoop.ride_response`:
    the continuous plant's response to the road, the actuators through the
    zero-order hold, the controller at ``z = exp(j omega T)``) on the band's
    grid (refined around the loop's poles ``log(z)/T`` and the continuous
    plant's), so they are the H2 and H-infinity norms of the road's content in
    the band as seen at the sample instants (the ripple between samples is not
    in them). The band must end at or below the Nyquist frequency ``1/(2 T)``,
    where the controller's action ends and its sampled signals alias. The
    unlimited norms would need the response above it and beyond any grid, and
    the Pade route is a continuous-time realization: both are None in the
    result (:meth:`RoadNorms.rms` refuses them with the reason).

    The state-space realization of ``H(s)/s`` is written by hand because
    python-control has no realization of an integrator in front of a system
    whose static road gain vanishes: with ``H(s) = C (sI - A)^-1 B + D``,
    ``(H(s) - H(0))/s = C (sI - A)^-1 A^-1 B`` exactly, and since the road
    moves the bike rigidly at zero frequency, ``H_f(0) + H_r(0) = 0`` for the
    outputs here, so ``G = Hhat_f + Hhat_r P + H_r(0) (P - 1)/s`` with
    ``(P - 1)/s`` realized the same way from the Pade system (``P(0) = 1``):
    stable and strictly proper, so its H2 norm is finite.

    See Also
    --------
    motocontrol.road_response : RMS of any outputs on the ISO 8608 band, exact delay.
    motocontrol.random_road_comfort : a_w with the H2 cross-check.
    motocontrol.control.loop_diagnostics : margins of the same loop.

    Examples
    --------
    >>> import motocontrol as mc
    >>> from motocontrol import control as cd
    >>> n = cd.road_norms(cd.close_loop(mc.build_model(), cd.skyhook(2000.0)), mc.kmh(80), "C")
    >>> bool(abs(n.rms("a_w", "pade") - n.rms("a_w", "unlimited"))
    ...      <= n.rms_pade_bound[0] + 1e-3 * n.rms("a_w", "unlimited"))
    True
    >>> import control
    >>> s = cd.road_norms(cd.close_loop(mc.build_model(), control.c2d(cd.skyhook(2000.0), 1e-3)),
    ...                   mc.kmh(80), "C")
    >>> s.nyquist_hz, s.rms_unlimited is None, round(s.rms("a_w") / n.rms("a_w"), 3)
    (500.0, True, 0.997)
    """
    U = check_speed(speed)
    gd0 = standards.gd_n0(road_class)
    band = _check_band(band_hz)
    if f_max_hz is not None and (
            isinstance(f_max_hz, bool) or not isinstance(f_max_hz, (int, float))
            or not math.isfinite(f_max_hz) or f_max_hz <= band[1]):
        raise ValueError(f"f_max_hz [Hz] must be a finite number above the band's top "
                         f"{band[1]:g} Hz, got {f_max_hz!r}")
    if f_max_hz is None and band[1] >= _F_MAX:
        raise ValueError(f"band_hz [Hz] must end below the default f_max_hz = {_F_MAX:g} Hz, "
                         f"got {band_hz!r}: give f_max_hz above it")
    sys, params, name = _system(loop)
    dt = sample_time(sys)
    if dt > 0 and not callable(getattr(loop, "ride_response", None)):
        # a bare discrete system: no continuous plant to respond to the road between samples
        raise ValueError(f"system {name!r} is discrete-time (dt = {dt:g} s) without an exact "
                         f"sample-instant response: road_norms takes continuous-time systems "
                         f"and sampled-data closed loops (close_loop with a discrete "
                         f"controller)")
    outs, rows = _norm_outputs(sys, outputs)
    read = [sys.output_labels[r] for r in rows]
    if isinstance(loop, MotorcycleModel):
        require_steady_state(loop, ["zg_r", "zg_f"], read)
    else:
        as_ride_system(loop).require_steady_state(["zg_r", "zg_f"], read)
    units = tuple(SIGNALS["z_saddle_ddot" if o == "a_w" else o].unit for o in outs)
    weighted = np.array([o == "a_w" for o in outs])
    if dt > 0:
        return _sampled_band_norms(loop, sys, params, name, dt, U, road_class, gd0, band,
                                   f_max_hz, tuple(outs), units, weighted)
    cols = [sys.input_labels.index(u) for u in ("zg_r", "zg_f")]
    A, B = np.asarray(sys.A), np.asarray(sys.B)[:, cols]
    C, D = np.asarray(sys.C)[rows], np.asarray(sys.D)[np.ix_(rows, cols)]
    lam = np.linalg.eigvals(A)
    if lam.size and lam.real.max() >= 0:
        raise UnstableSystemError(
            f"system {name!r} has a pole on the imaginary axis that the road does not reach "
            f"({lam[lam.real >= 0][0]:.6g} 1/s): its H2 route (a Lyapunov solve) needs an "
            f"asymptotically stable realization; leave the unreached part out first "
            f"(motocontrol.reduction.reduce_system keeps the names)")
    tau = params.p / U
    phi0 = 4 * math.pi ** 2 * standards.ISO8608_N0 ** 2 * gd0 * U
    if f_max_hz is None:
        f_max_hz = _F_MAX
    grid = _grid_norms(A, B, C, D, lam, tau, weighted, outs, band, float(f_max_hz))
    k = math.sqrt(phi0 / 2)
    try:
        perr, h2p, hinfp, bound = _pade_norms(A, B, C, D, tau, weighted, grid, pade_band_hz,
                                              pade_tol, pade_order)
    except PadeRuleError as exc:
        # a long delay (low speed): the grid figures with the exact delay still stand
        perr, h2p, hinfp, bound, note = None, None, None, None, str(exc)
        pade = (None, None, None, None, None, None, None)
    else:
        note = ""
        pade = (h2p, k * h2p, k * bound, hinfp, perr.order, perr.sections, perr.max_error)
    h2b, h2u, tail, hinf_b, hinf_a = grid.h2b, grid.h2u, grid.tail, grid.hinf_b, grid.hinf_a
    values = [h2b, h2u, k * h2b, k * h2u, tail, hinf_b, hinf_a, *pade[:4]]
    if not all(np.all(np.isfinite(v)) for v in values if v is not None):
        raise ValueError(f"the road norms of {name!r} came out non-finite")
    return RoadNorms(
        name, road_class, U, phi0, band, float(f_max_hz), tuple(outs), units, h2b, h2u,
        k * h2b, k * h2u, tail, hinf_b, grid.f_band[grid.kb], hinf_a, grid.f_all[grid.ka],
        *pade, (params.static_load_r, params.static_load_f), pade_note=note)


def _norm_outputs(sys, outputs) -> tuple[list, list]:
    """The norms' outputs (``a_w`` for the weighted saddle) and their rows in ``sys``."""
    have = list(sys.output_labels)
    for need in ("z_saddle_ddot", "defl_r", "defl_f"):
        if need not in have:
            raise ValueError(f"the system has no output {need!r}; it has {have}")
    avail = [o for o in NORM_OUTPUTS if (o == "a_w" or o in have)]
    if outputs is None:
        outs = avail
    else:
        outs = [outputs] if isinstance(outputs, str) else list(outputs)
        bad = [o for o in outs if o not in avail]
        if bad or not outs:
            raise ValueError(f"outputs must be a non-empty subset of {avail}, got {outputs!r}")
    return outs, [have.index("z_saddle_ddot" if o == "a_w" else o) for o in outs]


def _grid_norms(A, B, C, D, lam, tau, weighted, outs, band, f_max_hz):
    """The grid H2 and H-infinity norms with the exact delay, in the band and unlimited."""
    H0 = D - C @ np.linalg.solve(A, B)

    def response(f):
        w = 2 * np.pi * f
        H = lti_frf(A, B, C, D, w)  # (out, [r, f], w)
        W = np.where(weighted[:, None], standards.weighting_response("Wk", w)[None, :], 1.0)
        delay = np.exp(-1j * w * tau)
        G = W * (H[:, 1] + H[:, 0] * delay[None]) / (1j * w)[None]
        return G, W, H, w

    f_band = refined_grid(lam, band[0], band[1])
    Gb, _, _, _ = response(f_band)
    f_all = np.union1d(refined_grid(lam, _F_LO, float(f_max_hz)), f_band)
    Ga, Wa, Ha, wa = response(f_all)
    # the static road gain must vanish (the road moves the bike rigidly), else the
    # transfer from the road velocity has a pole at zero frequency
    peak = np.abs(Ha[:, 1] + Ha[:, 0] * np.exp(-1j * wa * tau)[None]).max(axis=1)
    moving = np.abs(H0.sum(axis=1)) > 1e-6 * peak
    if np.any(moving):
        bad = [o for o, m in zip(outs, moving) if m]
        raise ValueError(f"output(s) {bad} respond to a static road height: the road velocity "
                         f"to them has a pole at zero frequency and an infinite H2 norm; "
                         f"leave them out with outputs=")
    h2b = np.sqrt(2 * trapezoid(np.abs(Gb) ** 2, f_band))
    core = 2 * trapezoid(np.abs(Ga) ** 2, f_all)
    low = 2 * np.abs(Ga[:, 0]) ** 2 * f_all[0]
    Gm, Wm, Hm, wm = response(np.array([f_max_hz / 2, f_max_hz]))
    env = np.abs(Wm) * (np.abs(Hm[:, 0]) + np.abs(Hm[:, 1])) / wm[None]
    high = 2 * _envelope_tail(env[:, 1], env[:, 0], float(f_max_hz), outs)
    h2u = np.sqrt(core + low + high)
    tail = np.divide(low + high, h2u ** 2, out=np.zeros(len(outs)), where=h2u > 0)
    kb, ka = np.argmax(np.abs(Gb), axis=1), np.argmax(np.abs(Ga), axis=1)
    hinf_b = np.abs(Gb)[np.arange(len(outs)), kb]
    hinf_a = np.abs(Ga)[np.arange(len(outs)), ka]
    return SimpleNamespace(H0=H0, f_band=f_band, f_all=f_all, Ga=Ga, Wa=Wa, Ha=Ha, wa=wa,
                           high=high, h2b=h2b, h2u=h2u, tail=tail, kb=kb, ka=ka,
                           hinf_b=hinf_b, hinf_a=hinf_a)


def _pade_delay(tau: float, p_lo: float, p_hi: float, pade_tol, pade_order):
    """The fewest Pade sections of the delay ``tau`` [s] meeting the rule, and their system.

    Returns the rule's result (:func:`~motocontrol.wheelbase.pade_sections`),
    one section's numerator and denominator, and the realization with
    outputs ``P`` (the delay) and ``(P - 1)/s = Cp (sI - Ap)^-1 Ap^-1 Bp``;
    made once per delay and rule (a population at one speed shares them).
    Only a rule of a Python float tolerance and int order is kept: any other
    value goes to :func:`~motocontrol.wheelbase.pade_sections` each time, which
    checks it (an array is no cache key, and ``3.0`` would find the entry of ``3``).
    """
    if all(type(x) is float for x in (tau, p_lo, p_hi, pade_tol)) and type(pade_order) is int:
        return _pade_delay_kept(tau, p_lo, p_hi, pade_tol, pade_order)
    return _pade_delay_made(tau, p_lo, p_hi, pade_tol, pade_order)


def _pade_delay_made(tau, p_lo, p_hi, pade_tol, pade_order):
    """:func:`_pade_delay`, made now."""
    w_rule = 2 * np.pi * np.logspace(math.log10(p_lo), math.log10(p_hi), 400)
    perr = pade_sections(tau, w_rule, pade_tol, order=pade_order)
    num, den = control.pade(tau / perr.sections, perr.order)
    part = control.ss(control.tf(num, den))
    Pd = part
    for _ in range(perr.sections - 1):
        Pd = control.series(Pd, part)
    Ap, Bp, Cp, Dp = (np.asarray(X) for X in (Pd.A, Pd.B, Pd.C, Pd.D))
    # outputs P (the delay) and (P - 1)/s = Cp (sI - Ap)^-1 Ap^-1 Bp
    PP = control.ss(Ap, Bp, np.vstack([Cp, Cp @ np.linalg.inv(Ap)]),
                    np.vstack([Dp, np.zeros_like(Dp)]))
    return perr, num, den, PP


_pade_delay_kept = functools.lru_cache(maxsize=256)(_pade_delay_made)


@functools.lru_cache(maxsize=None)
def _weighting_system(name: str):
    """A weighting's filter (:func:`~motocontrol.standards.weighting_filter`), realized once."""
    return control.ss(standards.weighting_filter(name))


def _pade_norms(A, B, C, D, tau, weighted, grid, pade_band_hz, pade_tol, pade_order):
    """The H2 and H-infinity norms of a Pade realization, and the bound of its H2 error."""
    H0, f_all, Ga, Wa, Ha, wa, high = (grid.H0, grid.f_all, grid.Ga, grid.Wa, grid.Ha,
                                       grid.wa, grid.high)
    n_out = C.shape[0]
    p_lo, p_hi = _check_band(pade_band_hz, "pade_band_hz")
    perr, num, den, PP = _pade_delay(tau, p_lo, p_hi, pade_tol, pade_order)
    AiB = np.linalg.solve(A, B)
    h2p = np.empty(n_out)
    hinfp = np.empty(n_out)
    Wk = _weighting_system("Wk")
    for i in range(n_out):
        c = C[i:i + 1]
        Hf = control.ss(A, AiB[:, 1:2], c, [[0.0]])
        Hr2 = control.ss(A, np.hstack([AiB[:, 0:1], np.zeros((A.shape[0], 1))]), c,
                         [[0.0, H0[i, 0]]])
        G = Hf + Hr2 * PP
        if weighted[i]:
            G = Wk * G
        h2p[i] = float(control.norm(G, p=2))
        hinfp[i] = float(control.norm(G, p="inf"))
    # Pade error bound: | ||G_p||_2 - ||G||_2 | <= || |G_p| - |G| ||_2 (reverse triangle
    # inequality, pointwise and in L2) on the grid; above f_max both are below the
    # envelope |W| (|H_f| + |H_r|)/omega, so their difference is too
    s_ = 1j * wa
    P_jw = (np.polyval(num, s_) / np.polyval(den, s_)) ** perr.sections
    Gp = Wa * (Ha[:, 1] + Ha[:, 0] * P_jw[None]) / s_[None]
    bound = np.sqrt(2 * trapezoid((np.abs(Gp) - np.abs(Ga)) ** 2, f_all) + high)
    return perr, h2p, hinfp, bound
