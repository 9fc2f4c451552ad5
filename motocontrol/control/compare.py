"""Passive suspension against closed loops: comfort, travel, road holding and force.

:func:`compare_controllers` evaluates every loop on ISO 8608 random roads
and on the periodic excitations it is given (tire-wheel nonuniformities,
e.g. the paper's cases from :func:`motocontrol.paper.nonuniformity_cases`),
in closed form for linear loops and by simulation for nonlinear ones. The
:class:`Comparison` it returns prints as text tables, converts to a
:class:`pandas.DataFrame` and draws grouped bar charts.
"""

from __future__ import annotations

import functools
import sys
from collections.abc import Iterable
from dataclasses import dataclass, field
from math import erfc, sqrt
from typing import Callable, Mapping, Sequence

import control
import numpy as np

from .. import standards
from .._grid import trapezoid
from .._text import text_table
from .._validate import check_finite_result
from ..model import MotorcycleModel, check_model
from ..ride.road import road_spectra
from ..simulation import line_spectrum_rms, line_spectrum_waveform
from ..units import kmh
from ._checks import gain
from .diagnostics import LoopDiagnostics, loop_diagnostics
from .loop import ClosedLoop, loop_steady_state, passive_loop, simulate_closed_loop

__all__ = ["ComparisonRow", "Comparison", "compare_controllers"]


@dataclass(frozen=True)
class ComparisonRow:
    """One controller under one condition.

    Attributes
    ----------
    controller : str
        Loop name.
    condition : str
        ``"ISO 8608 class C"`` or a nonuniformity label.
    speed_kmh : float
        Forward speed [km/h].
    a_w : float
        Wk-weighted RMS saddle acceleration [m/s^2].
    travel_rms : tuple of float
        RMS suspension deflection (rear, front) [m].
    tire_load_rms : tuple of float
        RMS dynamic tire load relative to the static load (rear, front) [-].
    force_rms : tuple of float
        RMS actuator force (rear, front) [N].
    method : str
        ``"closed form"`` or ``"simulation"``.
    contact_loss : tuple of float
        Fraction of the time the dynamic tire load is below minus the static
        load (rear, front) [-]: the tire would leave the road, where the
        linear tire (which can pull) and so every figure of the row stop
        being physical. Random road in closed form: the Gaussian tail
        ``P(F < -N) = erfc(N/(sqrt(2) sigma))/2``; nonuniformities: the
        periodic steady-state waveform; simulations: the samples.
    power_mean : tuple of float
        Mean actuator power ``u defl'`` (rear, front) [W]: positive, the
        actuator delivers power; negative, it absorbs it (a semi-active
        damper only absorbs). Random road in closed form: the integral of
        the cross-spectrum of ``u`` and ``defl'``; nonuniformities: the
        line spectra, ``sum Re(U_k conj(V_k)) / 2``; simulations: the
        samples.
    stroke_exceedance : tuple of float
        Share of the time the deflection ``|defl|`` exceeds the loop's
        :class:`~motocontrol.control.Actuator` ``stroke_limit`` (rear,
        front) [-]; 0 without a stroke limit. Random road: the Gaussian
        tail ``erfc(L/(sqrt(2) sigma))``; nonuniformities: the periodic
        waveform, its mean included; simulations: the samples.
    """

    controller: str
    condition: str
    speed_kmh: float
    a_w: float
    travel_rms: tuple
    tire_load_rms: tuple
    force_rms: tuple
    method: str
    contact_loss: tuple = (0.0, 0.0)
    power_mean: tuple = (0.0, 0.0)
    stroke_exceedance: tuple = (0.0, 0.0)


#: Quantities :meth:`Comparison.plot` draws: row field, scale, axis label.
_PLOT_QUANTITIES = {
    "a_w": ("a_w", 1.0, "Wk-weighted saddle a_w [m/s^2]"),
    "travel": ("travel_rms", 1e3, "RMS suspension travel,\nlarger of r/f [mm]"),
    "tire_load": ("tire_load_rms", 1.0, "RMS dynamic tire load / static,\nlarger of r/f [-]"),
    "contact_loss": ("contact_loss", 100.0, "time with a tire off the road,\nlarger of r/f [%]"),
    "force": ("force_rms", 1.0, "RMS actuator force,\nlarger of r/f [N]"),
}


@dataclass(frozen=True)
class Comparison:
    """Passive vs controllers: rows per condition, closed-loop poles per loop.

    Attributes
    ----------
    rows : tuple of ComparisonRow
        Per loop (passive first), speed and condition, in that order; a
        simulated loop's rows follow its closed-form ones.
    poles : dict of str to numpy.ndarray
        Closed-loop poles [1/s] of each linear loop.
    loops : tuple of ClosedLoop
        The loops compared, passive first (not part of equality).
    """

    rows: tuple[ComparisonRow, ...]
    poles: Mapping[str, np.ndarray]
    loops: tuple = field(default=(), repr=False, compare=False)

    @functools.cached_property
    def diagnostics(self) -> Mapping[str, LoopDiagnostics]:
        """Margins, S/T peaks and static compliance of each linear loop (computed once, on use).

        Returns
        -------
        dict of str to LoopDiagnostics
            :func:`~motocontrol.control.loop_diagnostics` of each linear loop
            of :attr:`loops`, by name, passive first.
        """
        return {lp.name: loop_diagnostics(lp) for lp in self.loops if lp.linear}

    def margins_table(self) -> str:
        """Text table of each linear loop's margins at the plant input.

        Returns
        -------
        str
            Per loop: the MIMO disk margin [-], the loop-at-a-time phase
            margins at u_r/u_f [deg] (``none`` without a gain crossover,
            as for the passive loop), the peaks of S and T [-], the static
            compliance over the passive bike's [-] and whether the
            controller is stable by itself.
        """
        head = ("controller", "disk margin", "PM r/f [deg]", "peak |S|", "peak |T|",
                "compliance / passive", "controller")
        rows = []
        for name, d in self.diagnostics.items():
            pm = "/".join("none" if m.phase_margin_deg is None else f"{m.phase_margin_deg:.0f}"
                          for m in d.margins)
            rows.append((name, f"{d.disk_margin:.3f}", pm, f"{d.sensitivity_peak:.2f}",
                         f"{d.complementary_peak:.2f}", f"{d.compliance_ratio:.3g}",
                         "stable" if d.controller_stable else "UNSTABLE"))
        return text_table(head, rows, right=(1, 2, 3, 4, 5))

    def margins_to_pandas(self):
        """Each linear loop's margins as a data frame, one row per loop.

        Returns
        -------
        pandas.DataFrame
            The columns of :meth:`LoopDiagnostics.to_pandas`, one row per
            loop (passive first); a value a loop lacks (an unbounded
            margin, an actuator it does not drive) is ``<NA>`` in a
            nullable ``Float64`` column, never NaN or inf.
        """
        import pandas as pd

        frames = [d.to_pandas() for d in self.diagnostics.values()]
        if not frames:
            return pd.DataFrame()
        df = pd.concat(frames, ignore_index=True)
        gaps = [c for c in df.columns if df[c].dtype == float and df[c].isna().any()]
        return df.astype({c: "Float64" for c in gaps})

    def table(self, full: bool = False) -> str:
        """Text table: compact (one line per loop and speed) or every row.

        Parameters
        ----------
        full : bool
            False (default): one line per loop, evaluation method and speed,
            the random-road ``a_w`` per road class, the largest ``a_w``
            under the nonuniformities and the worst travel, tire load,
            lift-off and force over the conditions and both wheels (it fits
            100 columns; 6 loops at 3 speeds make 18 lines). True: one line
            per row, as :meth:`to_pandas` has them.

        Returns
        -------
        str
            The table (travel in mm, lift-off in percent).
        """
        if full:
            head = ("controller", "condition", "U [km/h]", "a_w [m/s^2]", "travel r/f [mm]",
                    "tire load r/f [-]", "lift-off r/f [%]", "force r/f [N]", "method")
            rows = [(r.controller, r.condition, f"{r.speed_kmh:.0f}", f"{r.a_w:.3f}",
                     "/".join(f"{1e3 * v:.1f}" for v in r.travel_rms),
                     "/".join(f"{v:.3f}" for v in r.tire_load_rms),
                     "/".join(f"{100 * v:.1f}" for v in r.contact_loss),
                     "/".join(f"{v:.0f}" for v in r.force_rms), r.method) for r in self.rows]
            return text_table(head, rows)
        roads = list(dict.fromkeys(r.condition for r in self.rows
                                   if r.condition.startswith(_ROAD_PREFIX)))
        classes = "/".join(c[len(_ROAD_PREFIX):] for c in roads)
        groups: dict = {}
        for r in self.rows:
            groups.setdefault((r.controller, r.method, r.speed_kmh), []).append(r)
        head = ("controller", "km/h", f"a_w {classes}" if roads else "a_w road", "a_w NU",
                "travel", "tire", "lift", "force", "method")
        rows = []
        for (ctrl, method, v), rs in groups.items():
            by = {r.condition: r for r in rs}
            nu = [r.a_w for r in rs if not r.condition.startswith(_ROAD_PREFIX)]
            rows.append((ctrl, f"{v:.0f}",
                         "/".join(f"{by[c].a_w:.3f}" if c in by else "-" for c in roads) or "-",
                         f"{max(nu):.3f}" if nu else "-",
                         f"{1e3 * max(max(r.travel_rms) for r in rs):.1f}",
                         f"{max(max(r.tire_load_rms) for r in rs):.3f}",
                         f"{100 * max(max(r.contact_loss) for r in rs):.1f}",
                         f"{max(max(r.force_rms) for r in rs):.0f}", method))
        note = ("a_w [m/s^2]: Wk-weighted saddle, per road class; NU: the largest under the "
                "nonuniformities.\nWorst over conditions and wheels: travel [mm], tire: dynamic "
                "load / static [-],\nlift: time off the road [%], force [N]. Every row: "
                "table(full=True), to_pandas().")
        return text_table(head, rows, right=range(1, 8)) + "\n" + note

    def poles_table(self) -> str:
        """Text table of the closed-loop poles of each linear loop.

        Returns
        -------
        str
            Per loop: the number of poles, the largest real part [1/s], the
            least damping ratio [-] and its frequency [Hz], the largest
            magnitude [1/s].
        """
        head = ("controller", "poles", "slowest Re [1/s]", "least damping [-]",
                "at [Hz]", "fastest |s| [1/s]")
        rows = []
        for name, p in self.poles.items():
            p = np.asarray(p, complex)
            mag = np.abs(p)
            zeta = np.where(mag > 0, -p.real / np.where(mag > 0, mag, 1.0), 1.0)
            k = int(np.argmin(zeta))
            rows.append((name, str(p.size), f"{p.real.max():.3f}", f"{zeta[k]:.3f}",
                         f"{mag[k] / (2 * np.pi):.2f}", f"{mag.max():.4g}"))
        return text_table(head, rows)

    def select(self, controller: str | None = None, condition: str | None = None,
               speed_kmh: float | None = None, method: str | None = None) -> list[ComparisonRow]:
        """Rows matching the given fields.

        Parameters
        ----------
        controller : str, optional
            Loop name.
        condition : str, optional
            ``"ISO 8608 class C"`` or a nonuniformity label.
        speed_kmh : float, optional
            Speed [km/h].
        method : {"closed form", "simulation"}, optional
            Evaluation method.

        Returns
        -------
        list of ComparisonRow
            In the order of :attr:`rows`; every field left at None matches.
        """
        return [r for r in self.rows if (controller is None or r.controller == controller)
                and (condition is None or r.condition == condition)
                and (speed_kmh is None or r.speed_kmh == speed_kmh)
                and (method is None or r.method == method)]

    def to_pandas(self):
        """The rows as a data frame, one column per figure, units in the names.

        Returns
        -------
        pandas.DataFrame
            Columns ``controller``, ``condition``, ``speed_kmh``, ``method``,
            ``a_w_m_s2``, ``travel_rms_r_m``, ``travel_rms_f_m``,
            ``tire_load_rms_r``, ``tire_load_rms_f`` (per static load [-]),
            ``contact_loss_r``, ``contact_loss_f`` (fraction of time [-]),
            ``force_rms_r_n``, ``force_rms_f_n``, ``power_mean_r_w``,
            ``power_mean_f_w`` (mean actuator power [W]),
            ``stroke_exceedance_r``, ``stroke_exceedance_f`` (fraction of
            time beyond the stroke limit [-]).

            :meth:`pandas.DataFrame.pivot_table` gives one value per
            controller and condition (see :func:`compare_controllers`).
        """
        import pandas as pd

        cols = ["controller", "condition", "speed_kmh", "method", "a_w_m_s2", "travel_rms_r_m",
                "travel_rms_f_m", "tire_load_rms_r", "tire_load_rms_f", "contact_loss_r",
                "contact_loss_f", "force_rms_r_n", "force_rms_f_n", "power_mean_r_w",
                "power_mean_f_w", "stroke_exceedance_r", "stroke_exceedance_f"]
        data = [(r.controller, r.condition, r.speed_kmh, r.method, r.a_w, *r.travel_rms,
                 *r.tire_load_rms, *r.contact_loss, *r.force_rms, *r.power_mean,
                 *r.stroke_exceedance) for r in self.rows]
        return pd.DataFrame(data, columns=cols)

    def plot(self, quantities: str | Sequence[str] = "a_w", *,
             conditions: Sequence[str] | None = None,
             speeds_kmh: Sequence[float] | None = None,
             controllers: Sequence[str] | None = None,
             figsize: tuple[float, float] | None = None,
             title: str | None = None) -> control.ControlPlot:
        """Grouped bars: each quantity per condition and controller, one panel per speed.

        Parameters
        ----------
        quantities : str or sequence of str
            One row of panels per quantity: ``"a_w"`` (Wk-weighted saddle
            acceleration [m/s^2]), ``"travel"`` [mm], ``"tire_load"`` [-],
            ``"contact_loss"`` [%] or ``"force"`` [N]; of a per-wheel
            quantity the larger of rear and front is drawn.
        conditions : sequence of str, optional
            Conditions to draw, in that order (default all, in row order).
        speeds_kmh : sequence of float, optional
            Speeds [km/h], one column of panels each (default all).
        controllers : sequence of str, optional
            Loops to draw (default all). A loop evaluated both in closed
            form and by simulation (the passive baseline next to a
            nonlinear loop) gets one series per method.
        figsize : (float, float), optional
            Figure size [in] (default from the grid).
        title : str, optional
            Figure title.

        Returns
        -------
        control.ControlPlot
            ``axes`` of shape (len(quantities), len(speeds)), the panels of a
            row sharing their y axis; ``lines`` of
            the same shape, each entry the list of
            :class:`matplotlib.container.BarContainer` (one per series);
            ``legend`` the legend of the first panel.

        Raises
        ------
        ValueError
            If a quantity is unknown, or nothing is left to draw.
        """
        import matplotlib.pyplot as plt

        from .._figures import freeze_layout

        qs = [quantities] if isinstance(quantities, str) else list(quantities)
        bad = [q for q in qs if q not in _PLOT_QUANTITIES]
        if bad or not qs:
            raise ValueError(f"unknown quantity {bad}; choose from {list(_PLOT_QUANTITIES)}")
        rows = [r for r in self.rows
                if (conditions is None or r.condition in conditions)
                and (speeds_kmh is None or r.speed_kmh in speeds_kmh)
                and (controllers is None or r.controller in controllers)]
        if not rows:
            raise ValueError("no comparison row matches the selection: nothing to draw")
        conds = list(dict.fromkeys(r.condition for r in rows))
        if conditions is not None:
            conds = [c for c in conditions if c in conds]
        speeds = sorted(set(r.speed_kmh for r in rows))
        methods: dict[str, set] = {}
        for r in rows:
            methods.setdefault(r.controller, set()).add(r.method)
        series = list(dict.fromkeys((r.controller, r.method) for r in rows))

        def label(s):
            return s[0] if len(methods[s[0]]) == 1 else f"{s[0]} ({s[1]})"

        panel_w = min(max(5.0, 1.2 * len(conds) + 1.5), 7.0)
        fig = plt.figure(figsize=figsize or (panel_w * len(speeds), 3.5 * len(qs)))
        axes = np.atleast_2d(fig.subplots(len(qs), len(speeds), sharex=True, sharey="row",
                                          squeeze=False))
        lines = np.empty(axes.shape, dtype=object)
        x = np.arange(len(conds))
        width = 0.8 / len(series)
        value = {(r.controller, r.method, r.condition, r.speed_kmh): r for r in rows}
        for i, q in enumerate(qs):
            field, scale, ylabel = _PLOT_QUANTITIES[q]
            for j, v in enumerate(speeds):
                ax = axes[i, j]
                lines[i, j] = []
                for k, s in enumerate(series):
                    h = []
                    for c in conds:
                        r = value.get((s[0], s[1], c, v))
                        y = np.nan if r is None else np.max(getattr(r, field))
                        h.append(scale * y)
                    off = (k - (len(series) - 1) / 2) * width
                    lines[i, j].append(ax.bar(x + off, h, width, label=label(s)))
                ax.set_ylabel(ylabel if j == 0 else "")
                if i == 0:
                    ax.set_title(f"{v:g} km/h", fontsize="medium")
                ax.grid(True, axis="y", alpha=0.3)
            for j in range(len(speeds)):
                axes[-1, j].set_xticks(x, conds, rotation=30 if len(conds) > 2 else 0,
                                       ha="right" if len(conds) > 2 else "center")
        legend = axes[0, 0].legend(fontsize="small")
        if title:
            fig.suptitle(title)
        fig.tight_layout()
        freeze_layout(fig)  # no placeholder engine left: savefig then draws once
        return control.ControlPlot(lines, axes, fig, legend=legend)


_ROAD_PREFIX = "ISO 8608 class "
_SIM_DT = 1e-3          # sample spacing of simulated comparisons [s]
_WARM_UP_S = 1.0        # start-up transient discarded from simulated records [s]
_PERIODIC_SIM_S = 2.0   # length of a simulated nonuniformity record [s]


def _lines_waveform(omega, Y) -> np.ndarray:
    """Samples of line spectra (rows of Y, their mean included) for time fractions.

    One period of the lowest line when every line is a multiple of it (the
    fraction of time is then exact up to the sampling), else 50 of them.
    """
    w = omega[omega > 0]
    if w.size == 0:
        return line_spectrum_waveform(omega, Y, [0.0])
    ratio = w / np.min(w)
    periods = 1 if np.allclose(ratio, np.round(ratio), rtol=0, atol=1e-9) else 50
    n = periods * max(256, 16 * int(np.ceil(ratio.max())))
    t = np.arange(n) * (2 * np.pi / np.min(w) * periods / n)
    return line_spectrum_waveform(omega, Y, t)


def _print_progress(step: int, total: int, message: str) -> None:
    """One progress line on standard error, flushed."""
    print(f"[{step + 1}/{total}] {message}", file=sys.stderr, flush=True)


def _stroke_share(loop, defl, sd=None) -> tuple:
    """Share of the time beyond the loop's stroke limit (rear, front) [-].

    ``defl`` holds the samples (2, n); or, with ``sd`` the standard
    deviations, the Gaussian tail of a zero-mean deflection.
    """
    act = loop.info.get("actuator")
    if act is None or act.stroke_limit is None:
        return (0.0, 0.0)
    lim = np.asarray(act.stroke_limit)
    if sd is not None:
        return tuple(float(erfc(L / (sqrt(2) * s))) if s > 0 else 0.0 for L, s in zip(lim, sd))
    return tuple(float(v) for v in np.mean(np.abs(defl) > lim[:, None], axis=1))


def _cases(nonuniformities) -> dict:
    """``{label: excitations}`` from a mapping or from cases with ``.label``, ``.excitations``."""
    if nonuniformities is None:
        raise TypeError("nonuniformities must be a mapping {label: excitation(s)} or a sequence "
                        "of cases with .label and .excitations (e.g. "
                        "motocontrol.paper.nonuniformity_cases(model.params)); pass () for none")
    if isinstance(nonuniformities, Mapping):
        items = list(nonuniformities.items())
    elif isinstance(nonuniformities, Iterable) and not isinstance(nonuniformities, str):
        items = []
        for c in nonuniformities:
            if not (hasattr(c, "label") and hasattr(c, "excitations")):
                raise TypeError(f"a nonuniformity case needs .label and .excitations, got "
                                f"{type(c).__name__}; or pass a mapping {{label: excitation(s)}}")
            items.append((c.label, c.excitations))
    else:
        raise TypeError(f"nonuniformities must be a mapping {{label: excitation(s)}} or a "
                        f"sequence of cases, got {type(nonuniformities).__name__}")
    out = {}
    for label, ex in items:
        if not isinstance(label, str):
            raise TypeError(f"nonuniformity labels must be strings, got {label!r}")
        if label in out:
            raise ValueError(f"nonuniformity label {label!r} is used twice")
        out[label] = ex
    return out


#: Outputs of a compared row after the saddle acceleration: travel, tire load, force, rates.
_ROW_OUTPUTS = ["defl_r", "defl_f", "F_tire_r", "F_tire_f", "u_r", "u_f", "defl_r_dot",
                "defl_f_dot"]


def _progress_callback(progress):
    """The progress argument as a callable or None (None: print when stderr is a terminal)."""
    if progress is None:
        progress = bool(getattr(sys.stderr, "isatty", lambda: False)())
    if isinstance(progress, bool):
        return _print_progress if progress else None
    if not callable(progress):
        raise TypeError(f"progress must be a callable progress(step, total, message), a bool "
                        f"or None, got {type(progress).__name__}")
    return progress


def _check_loops(model, loops) -> None:
    """Every loop a ClosedLoop on ``model``, its name its own and not "passive"."""
    names = []
    for lp in loops:
        if not isinstance(lp, ClosedLoop):
            raise TypeError(f"loops must hold ClosedLoop objects (close_loop, "
                            f"semi_active_skyhook), got {type(lp).__name__}")
        if lp.name == "passive" or lp.name in names:
            why = "reserved for the passive loop" if lp.name == "passive" else "used twice"
            raise ValueError(f"loop name {lp.name!r} is {why}; give each loop its own name "
                             f"(close_loop(..., name=...))")
        if lp.model is not model and (lp.model.params != model.params
                                      or lp.model.coupling != model.coupling):
            raise ValueError(f"loop {lp.name!r} was built on a different model than the one "
                             f"compared (other parameters or coupling)")
        names.append(lp.name)


def _row(loop, cond, v, a_w, travel, tire, force, method, lift, power, stroke,
         loads) -> ComparisonRow:
    """A comparison row of plain floats, the tire loads relative to the static ``loads``."""
    return ComparisonRow(loop.name, cond, float(v), float(a_w), tuple(travel),
                         tuple(tire / loads), tuple(force), method, tuple(lift),
                         tuple(float(p) for p in power), tuple(stroke))


def _road_row(loop, cond, v, road_class, loads) -> ComparisonRow:
    """A linear loop on a random road, in closed form, from one frequency response.

    The integrals of :func:`~motocontrol.road_response` on its grid (the
    exact wheelbase delay): the Wk-weighted saddle ``a_w``, the RMS of
    the row outputs, and the mean ``u defl'`` (rear, front) [W], the
    integral of the one-sided cross-spectrum ``Re(H_u conj(H_v)) G``.
    """
    U = kmh(v)
    f, Hs, G, names, _ = road_spectra(loop, road_class, U, ["z_saddle_ddot"] + _ROW_OUTPUTS)
    H = dict(zip(names, Hs))
    wk = standards.weighting_response("Wk", 2 * np.pi * f)
    a_w = np.sqrt(trapezoid(np.abs(H["z_saddle_ddot"] * wk) ** 2 * G, f))
    r = np.sqrt(trapezoid(np.abs(Hs[1:]) ** 2 * G[None, :], f))  # _ROW_OUTPUTS, in order
    power = trapezoid(np.real(np.array([H["u_r"] * np.conj(H["defl_r_dot"]),
                                        H["u_f"] * np.conj(H["defl_f_dot"])])) * G[None, :], f)
    check_finite_result(np.concatenate([[a_w], r, power]), "road RMS",
                        f"class {road_class} at U = {U:g} m/s")
    lift = [0.5 * erfc(n / (sqrt(2) * sd)) if sd > 0 else 0.0 for n, sd in zip(loads, r[2:4])]
    return _row(loop, cond, v, a_w, r[:2], r[2:4], r[4:6], "closed form", lift,
                tuple(float(p) for p in power), _stroke_share(loop, None, r[:2]), loads)


def _periodic_row(loop, label, v, excitation, loads) -> ComparisonRow:
    """A linear loop under a nonuniformity, from its exact steady state."""
    om, Y = loop_steady_state(loop, excitation, kmh(v), ["z_saddle_ddot"] + _ROW_OUTPUTS)
    wr = np.abs(standards.weighting_response("Wk", np.where(om > 0, om, 1.0)))
    a_w = float(line_spectrum_rms(om, np.where(om > 0, wr, 0.0) * Y[0]))
    dyn = line_spectrum_rms(om, Y[1:5] * np.where(om > 0, 1.0, 0.0))
    lift = np.mean(_lines_waveform(om, Y[3:5]) < -loads[:, None], axis=1)
    power = (np.where(om > 0, 0.5, 1.0) * np.real(Y[5:7] * np.conj(Y[7:9]))).sum(axis=1)
    return _row(loop, label, v, a_w, dyn[:2], dyn[2:4], line_spectrum_rms(om, Y[5:7]),
                "closed form", lift, power, _stroke_share(loop, _lines_waveform(om, Y[1:3])),
                loads)


def _simulated_row(loop, cond, v, excitation, t_end, road_len, loads) -> ComparisonRow:
    """Any loop simulated for ``t_end`` [s], the warm-up discarded: sampling estimates."""
    U = kmh(v)
    t = np.arange(0.0, t_end, _SIM_DT)
    if t[-1] <= _WARM_UP_S + 0.5:
        raise ValueError(f"road_length_m [m] = {road_len:g} is too short at "
                         f"{v:g} km/h: the simulated record must outlast the "
                         f"{_WARM_UP_S:g} s warm-up by 0.5 s at least")
    res = simulate_closed_loop(loop, excitation, U, t, outputs=["z_saddle_ddot"] + _ROW_OUTPUTS)
    y = res.outputs[:, t >= _WARM_UP_S]
    a_w = standards.weighted_rms(y[0], 1 / _SIM_DT, "Wk", periodic=False)
    dyn = np.sqrt(np.mean((y[1:5] - y[1:5].mean(axis=1, keepdims=True)) ** 2, axis=1))
    force = np.sqrt(np.mean(y[5:7] ** 2, axis=1))
    lift = np.mean(y[3:5] < -loads[:, None], axis=1)
    power = np.mean(y[5:7] * y[7:9], axis=1)
    return _row(loop, cond, v, a_w, dyn[:2], dyn[2:4], force, "simulation", lift, power,
                _stroke_share(loop, y[1:3]), loads)


def _row_tasks(all_loops, simulated, speeds_kmh, road_classes, cases, road_len, seed, loads):
    """The rows in order, lazily: ``(loop, condition, speed, method, compute)``."""
    for loop in all_loops:
        for v in speeds_kmh:
            U = kmh(v)
            for rc in road_classes:
                cond = f"ISO 8608 class {rc}"
                if loop.linear:
                    yield loop, cond, v, "closed form", functools.partial(
                        _road_row, loop, cond, v, rc, loads)
                if loop in simulated:
                    yield loop, cond, v, "simulation", functools.partial(
                        _simulated_row, loop, cond, v,
                        standards.road_profile(rc, road_len, 0.05, seed), road_len / U,
                        road_len, loads)
            for label, ex in cases.items():
                if loop.linear:
                    yield loop, label, v, "closed form", functools.partial(
                        _periodic_row, loop, label, v, ex, loads)
                if loop in simulated:
                    yield loop, label, v, "simulation", functools.partial(
                        _simulated_row, loop, label, v, ex, _PERIODIC_SIM_S, road_len, loads)


def compare_controllers(model: MotorcycleModel, loops: Sequence[ClosedLoop], *,
                        nonuniformities=(),
                        road_classes: Sequence[str] = ("B", "C"),
                        speeds_kmh: Sequence[float] = (50.0, 80.0, 120.0),
                        road_length_m: float = 400.0, seed: int = 1,
                        progress: Callable[[int, int, str], object] | bool | None = None
                        ) -> Comparison:
    """Compare the passive suspension with closed loops on comfort, travel and road holding.

    Every loop, the passive one first, is evaluated at each speed on each
    ISO 8608 road class and under each nonuniformity case. Linear loops are
    evaluated in closed form (random road: exact-delay frequency-domain
    integral over the ISO 8608 band; nonuniformities: exact steady state).
    Nonlinear loops (semi-active) are simulated, on a seeded synthetic road
    of ``road_length_m`` and on each nonuniformity for 2 s, the first second
    discarded, sampled at 1 kHz (``method = "simulation"``: sampling
    estimates, not expectations, and with the nonuniformities not fully
    settled). When there is a nonlinear loop the passive suspension is
    simulated too, on the same road, records and estimator, so that the two
    are compared like for like; the passive closed-form rows stay as the
    reference.

    Travel and tire load are dynamic (about their mean); the actuator force
    RMS includes any standing force (a controller holding a static load,
    e.g. the mean ring force of an out-of-round tire, pays for it).

    Parameters
    ----------
    model : MotorcycleModel
        The plant (any tread damping: its loops then take the road rates,
        :func:`~motocontrol.control.close_loop`).
    loops : sequence of ClosedLoop
        Built on ``model``, with distinct names; the passive loop is added
        first automatically (the name "passive" is reserved for it).
    nonuniformities : mapping or sequence, optional
        The periodic cases: a mapping ``{label: excitation(s)}``, or a
        sequence of case objects with ``.label`` and ``.excitations`` (such
        as the paper's six front cases,
        ``motocontrol.paper.nonuniformity_cases(model.params)``). Default:
        none, random roads only.
    road_classes : sequence of str
        ISO 8608 classes (``()`` for none).
    speeds_kmh : sequence of float
        Speeds [km/h].
    road_length_m : float
        Synthetic road length for simulated loops [m].
    seed : int
        Seed of that road.
    progress : callable or bool, optional
        ``progress(step, total, message)``, called before each row is
        computed (``step`` from 0; a simulated row takes seconds, a
        closed-form one milliseconds); True: one line per row on standard
        error (``[step/total] loop: condition at speed (method)``, flushed);
        False: silent; None (default): True when standard error is a
        terminal.

    Returns
    -------
    Comparison
        Its :meth:`~Comparison.table`, :meth:`~Comparison.to_pandas` and
        :meth:`~Comparison.plot` present the rows;
        :meth:`~Comparison.margins_table` and
        :meth:`~Comparison.margins_to_pandas` each linear loop's disk
        margin, S/T peaks and static compliance
        (:attr:`~Comparison.diagnostics`, computed on first use).

    Raises
    ------
    ValueError
        If two loops share a name, a loop is named "passive", a loop comes
        from another model, or the road is too short for the warm-up.

    See Also
    --------
    motocontrol.control.close_loop, motocontrol.control.semi_active_skyhook :
        the loops to compare.
    motocontrol.road_response : the closed-form random-road response used.
    motocontrol.control.loop_steady_state : the exact periodic steady state used.

    Examples
    --------
    >>> import motocontrol as mc
    >>> from motocontrol import control as cd
    >>> model = mc.build_model()
    >>> sky = cd.close_loop(model, cd.skyhook(2000.0))
    >>> ecc = {"z_e 2 mm": mc.Eccentricity(0.002, "front")}
    >>> comp = cd.compare_controllers(model, [sky], road_classes=("C",), speeds_kmh=(80.0,),
    ...                               nonuniformities=ecc)
    >>> df = comp.to_pandas()
    >>> print(df.pivot_table("a_w_m_s2", "condition", "controller").round(3))
    ... # doctest: +NORMALIZE_WHITESPACE
    controller        passive  skyhook
    condition
    ISO 8608 class C    2.250    1.559
    z_e 2 mm            0.405    0.400
    """
    model = check_model(model)
    progress = _progress_callback(progress)
    _check_loops(model, loops)
    cases = _cases(nonuniformities)
    passive = passive_loop(model)
    all_loops = [passive] + list(loops)
    simulated = [lp for lp in all_loops if not lp.linear]
    if simulated:
        simulated = [passive] + simulated
    road_len = gain("road_length_m", "m", road_length_m)
    P = model.params
    loads = np.array([P.static_load_r, P.static_load_f])
    rows: list[ComparisonRow] = []
    n_cond = len(road_classes) + len(cases)
    total = sum(len(speeds_kmh) * n_cond * (int(lp.linear) + int(lp in simulated))
                for lp in all_loops)
    tasks = _row_tasks(all_loops, simulated, speeds_kmh, road_classes, cases, road_len, seed,
                       loads)
    for step, (loop, cond, v, method, compute) in enumerate(tasks):
        if progress is not None:
            progress(step, total, f"{loop.name}: {cond} at {v:g} km/h ({method})")
        rows.append(compute())
    poles = {lp.name: lp.poles() for lp in all_loops if lp.linear}
    return Comparison(tuple(rows), poles, tuple(all_loops))
