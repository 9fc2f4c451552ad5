"""The paper reproduced in one call: every table and figure, data, and a report.

:func:`reproduce_paper` regenerates the paper's study (Table 1, Fig 2,
Figs 6-8, Fig 9, Fig 11b; plus a comfort map over speed) with a parameter
set, and writes into one output folder::

    figures/<stem>.png, figures/<stem>.svg   every figure
    data/<stem>.csv                          the numbers behind each figure and table
    report.md                                the paper's numbers and claims next to ours
    report.html                              the same, self-contained (inline CSS,
                                             figures as base64 PNG, no external fetch)

Everything is built in a temporary folder next to ``out_dir`` and moved into
place only when complete, so a failed run leaves nothing behind. The output
is deterministic: two runs with the same inputs give byte-identical CSV,
Markdown, HTML, SVG and PNG files (no dates; matplotlib's SVG hash salt and
metadata are fixed).

The comparison logic lives here too: each claim of the paper is a
:class:`ClaimCheck` with the paper's value, ours, the relative difference,
a verdict and a one-line explanation where they differ.
"""

from __future__ import annotations

import base64
import csv
import html
import io
import math
import os
import re
import shutil
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Sequence

import numpy as np

__all__ = ["reproduce_paper", "PaperReport", "Table1Row", "ClaimCheck", "FIG2_SPEED_KMH",
           "FIGURE_STEMS", "COMFORT_MAP_SPEEDS_KMH"]

#: Speed of the Fig 2 reproduction [km/h]. The paper gives no speed for Fig 2;
#: 80 km/h is the middle speed of Figs 6-9 and the speed of the Fig 11 test.
FIG2_SPEED_KMH = 80.0

#: Speeds of the comfort map [km/h] (an addition to the paper's three speeds).
COMFORT_MAP_SPEEDS_KMH = tuple(float(v) for v in range(20, 201, 2))

#: File stem of each figure (``figures/<stem>.png|svg``, ``data/<stem>.csv``).
FIGURE_STEMS = {
    "Fig 2": "fig2_saddle_frf",
    "Fig 6": "fig6_imbalance_time",
    "Fig 7": "fig7_eccentricity_time",
    "Fig 8": "fig8_out_of_roundness_time",
    "Fig 9": "fig9_iso2631_rms",
    "Fig 11b": "fig11b_front_spectra",
    "Comfort map": "comfort_map",
}

# Time responses of Figs 6-8: forced response from rest. 0.2 ms resolves the
# fastest line (out-of-roundness at 120 km/h: 30 Hz and its harmonics) and
# the 98.8 Hz ring mode; 1 s holds the start-up transient and many periods of
# the steady state. How fast the transient decays is computed from the modal
# table (the slowest damped sprung-mass mode, see _slowest_decay), and what
# is left of it from the records (see _time_note).
_TIME_STEP_S = 2.0e-4
_DURATION_S = 1.0
_STEADY_FROM_S = 0.5  # the "late" window of the time records
_FIG9_RECORD_S = 4.0  # record length of the transient-including Fig 9 column
_FIG9_RECORD_STEP_S = 5.0e-4  # its step: 66 samples per period of the fastest line (30 Hz)
_RING_FROM_S = 0.2  # what is left of the start-up transient is measured from here ...
_RING_TAIL_S = 0.2  # ... and over the last _RING_TAIL_S of the record
_RING_TAIL_FROM_S = _DURATION_S - _RING_TAIL_S
_VISIBLE = 0.05  # a residual under 5 % of the steady amplitude is "too small to see"
_ROAD_CLASS = "C"  # ISO 8608 road of the coupling comparison
_FRF_POINTS = 600
_FRF_BAND_HZ = (0.5, 100.0)
_PAPER_FIG11_WHEEL = 8.0  # "the amplitude of the front wheel reaches almost 8 m/s^2"
_PAPER_FIG8_HZ = 20.14  # "it creates a second harmonic excitation ... (20.14 Hz)" at 80 km/h
_ALMOST_TOL = 0.10  # "almost 8": from 10 % under 8 m/s^2 up to 8 m/s^2
_SQUARE_TOL = 0.10  # Fig 6: "a function of the angular velocity squared" within 10 %
_FIG2_DIP_TOL = 0.25  # a comb dip counts within a quarter of U/p (nearer than the comb maxima)
_DPI = 100

_FIG_TITLES = {
    "Fig 6": "mass imbalance",
    "Fig 7": "eccentricity (radial run-out)",
    "Fig 8": "out-of-roundness (elliptical tire)",
}


# ----------------------------------------------------------------- results
@dataclass(frozen=True)
class Table1Row:
    """One mode of Table 1, the paper's next to ours.

    Attributes
    ----------
    mode : int
    paper_hz, ours_hz : float
        Natural frequency [Hz]: printed in the paper; ours (undamped, from
        :func:`~motocontrol.modal_table`).
    relative_difference : float
        ``(ours - paper) / paper``.
    paper_description : str
        As printed in the paper.
    paper_description_corrected : str
        With the 7th-mode misprint corrected (see
        :data:`motocontrol.paper.TABLE_1_NOTE`).
    ours_description : str
        Generated from our mode shape.
    description_agrees : bool
        Ours equals the corrected description.
    explanation : str
        One line: why the values differ, or how they agree.
    """

    mode: int
    paper_hz: float
    ours_hz: float
    relative_difference: float
    paper_description: str
    paper_description_corrected: str
    ours_description: str
    description_agrees: bool
    explanation: str


@dataclass(frozen=True)
class ClaimCheck:
    """A statement of the paper next to our result.

    Attributes
    ----------
    figure : str
        Where the paper makes it (``"Fig 8"``, ``"Fig 9"``, ...).
    claim : str
        The paper's words (shortened with "...").
    paper_value : str
        The paper's number or statement, as text.
    ours_value : str
        Ours, as text.
    relative_difference : float, tuple of float, or None
        ``(ours - paper) / paper`` when both are numbers; one per number
        when the claim is checked on several (e.g. two speed ratios).
    verdict : str
        ``"agrees"``, ``"partly"`` or ``"disagrees"``.
    explanation : str
        Why, in one line (one short sentence).
    detail : str
        Longer reasoning behind the explanation ("" if none); the report
        prints it below the comparison table.
    """

    figure: str
    claim: str
    paper_value: str
    ours_value: str
    relative_difference: float | tuple[float, ...] | None
    verdict: str
    explanation: str
    detail: str = ""

    @property
    def agrees(self) -> bool:
        """True if the verdict is ``"agrees"``."""
        return self.verdict == "agrees"


@dataclass(frozen=True)
class PaperReport:
    """What :func:`reproduce_paper` wrote and found.

    Attributes
    ----------
    out_dir : pathlib.Path
        The output folder.
    files : tuple of str
        Every file written, as paths relative to ``out_dir`` (POSIX
        separators), sorted.
    figures : dict of str to str
        Figure name (``"Fig 2"``, ...) to its file stem: the figure is
        ``figures/<stem>.png`` and ``.svg``, its data ``data/<stem>.csv``.
    coupling : str
    fig2_speed_kmh : float
        Speed of the Fig 2 reproduction [km/h] (the paper gives none).
    table1 : tuple of Table1Row
        Table 1, mode by mode.
    fig9 : tuple of motocontrol.paper.Fig9Comparison
        The paper's Fig 9 claims compared (from :func:`motocontrol.paper.fig9_study`).
    claims : tuple of ClaimCheck
        Every claim of the paper the report checks (Figs 2, 6-9, 11b), in
        report order.
    """

    out_dir: Path
    files: tuple[str, ...]
    figures: dict
    coupling: str
    fig2_speed_kmh: float
    table1: tuple[Table1Row, ...]
    fig9: tuple
    claims: tuple[ClaimCheck, ...]


# ----------------------------------------------------------------- helpers
def _rel(ours: float, paper: float) -> float:
    return (ours - paper) / paper


def _pct(x) -> str:
    """A relative difference (or several, as a tuple) in percent; "-" for none."""
    if isinstance(x, tuple):
        return " / ".join(_pct(v) for v in x)
    if x is None or not math.isfinite(x):
        return "-"
    return f"{100.0 * x:+.2f} %"


def _num(x, fmt: str | None = None) -> str:
    """A number for a CSV cell: full precision (repr) unless a format is given."""
    if x is None:
        return ""
    if isinstance(x, (bool, np.bool_)):
        return "true" if x else "false"
    if isinstance(x, (int, np.integer)):
        return str(int(x))
    if isinstance(x, (float, np.floating)):
        x = float(x)
        if math.isnan(x):
            return "nan"
        return repr(x) if fmt is None else format(x, fmt)
    return str(x)


def _cap(text: str) -> str:
    """First letter upper case, the rest as it is (str.capitalize lowers it)."""
    return text[:1].upper() + text[1:]


def _exposure_text_h(h: float) -> str:
    return f"{h * 60:.3g} min" if h < 1 else f"{h:.3g} h"


class _Writer:
    """Collects files written under a root, with deterministic figure output."""

    def __init__(self, root: Path):
        self.root = root
        self.files: list[str] = []
        self.png: dict[str, bytes] = {}
        for sub in ("figures", "data"):
            (root / sub).mkdir()

    def _path(self, rel: str) -> Path:
        self.files.append(rel)
        return self.root / rel

    def csv(self, stem: str, header: Sequence[str], rows) -> str:
        rel = f"data/{stem}.csv"
        with open(self._path(rel), "w", newline="", encoding="utf-8") as fh:
            w = csv.writer(fh, lineterminator="\n")
            w.writerow(header)
            for r in rows:
                w.writerow([_num(v) if not isinstance(v, str) else v for v in r])
        return rel

    def figure(self, fig, stem: str) -> None:
        # Lay out once (constrained layout is the slow part of saving), then
        # freeze the positions so both formats share them.
        engine = fig.get_layout_engine()
        if engine is not None:
            engine.execute(fig)
            fig.set_layout_engine("none")
        buf = io.BytesIO()
        fig.savefig(buf, format="png", dpi=_DPI, metadata={"Software": None})
        data = buf.getvalue()
        self._path(f"figures/{stem}.png").write_bytes(data)
        self.png[stem] = data
        fig.savefig(self._path(f"figures/{stem}.svg"), format="svg",
                    metadata={"Date": None, "Creator": "motocontrol"})

    def text(self, rel: str, content: str) -> None:
        with open(self._path(rel), "w", newline="\n", encoding="utf-8") as fh:
            fh.write(content)


def _new_fig(size):
    from matplotlib.figure import Figure

    # A bare Figure (no pyplot): no GUI backend, no global figure registry.
    return Figure(figsize=size, layout="constrained")


# ----------------------------------------------------------------- stages
def _table1(model):
    from ..modal import modal_table
    from ..paper import TABLE_1, TABLE_1_NOTE

    table = modal_table(model)
    paper_params = _is_paper_params(model.params)
    rows = []
    for pm, m in zip(TABLE_1, table):
        rel = _rel(m.frequency_hz, pm.frequency_hz)
        desc_ok = m.description == pm.description
        if abs(m.frequency_hz - pm.frequency_hz) <= 0.005 + 1e-9:
            why = "same to the paper's printed 2 decimals"
        elif not paper_params:
            why = "your parameter set differs from the paper's"
        elif model.coupling != "paper" and "Torsional" not in m.description:
            why = ("coupling='absolute' (suspension on the absolute wheel displacement); "
                   "the paper's Table 1 follows Eq 10 as printed")
        elif "opposite phase" in m.description:
            why = "torsional pair, uncoupled: closed form from the printed inputs gives ours"
        else:
            why = "differs by more than the paper's rounding"
        if pm.printed != pm.description:
            why += "; printed 'rear', it is the front pair (note)"
        if not desc_ok:
            why += f"; our mode shape reads '{m.description}'"
        rows.append(Table1Row(pm.index, pm.frequency_hz, float(m.frequency_hz), rel,
                              pm.printed, pm.description, m.description, desc_ok, why))
    return table, tuple(rows), TABLE_1_NOTE


def _is_paper_params(params) -> bool:
    from ..parameters import MotorcycleParameters

    return params == MotorcycleParameters.paper()


def _fig2(model, speed_kmh):
    from ..frequency import frf_array
    from ..units import kmh

    U = kmh(speed_kmh)
    f = np.logspace(math.log10(_FRF_BAND_HZ[0]), math.log10(_FRF_BAND_HZ[1]), _FRF_POINTS)
    w = 2 * np.pi * f
    H, _, _ = frf_array(model, w, ["z_saddle_ddot"], ["zg_r", "zg_f"])
    Hr, Hf = H[0, 0], H[0, 1]
    tau = model.params.p / U
    Hw = Hf + Hr * np.exp(-1j * w * tau)
    mag = np.abs(Hw)
    dips = np.flatnonzero((mag[1:-1] < mag[:-2]) & (mag[1:-1] < mag[2:])) + 1
    return dict(U=U, f=f, w=w, Hw=Hw, Hf=Hf, Hr=Hr, tau=tau, dips_hz=f[dips])


def _coupling_effect(model) -> dict:
    """What the Eq 10 coupling does at low frequency, for both couplings, computed.

    ``dc[c]``: low-frequency limit of |H_f + H_r| / omega^2 of the saddle
    acceleration, i.e. the static saddle rise per metre of road rise under
    both tires [m/m]; ``a_w[c]``: Wk-weighted a_w [m/s^2] of the saddle on an
    ISO 8608 class C road at the Fig 2 speed (exact delay, ISO 8608 band).
    """
    from ..frequency import frf_array
    from ..model import build_model
    from ..ride import random_road_comfort
    from ..units import kmh

    from ..modal import modal_table

    w = np.array([2 * np.pi * 1e-4])  # rad/s: quasi-static
    dc, aw, modes = {}, {}, {}
    for coupling in ("paper", "absolute"):
        m = model if model.coupling == coupling else build_model(model.params, coupling=coupling)
        H, _, _ = frf_array(m, w, ["z_saddle"], ["zg_r", "zg_f"])
        dc[coupling] = float(abs(H[0, 0, 0] + H[0, 1, 0]))
        aw[coupling] = float(random_road_comfort(m, _ROAD_CLASS, kmh(FIG2_SPEED_KMH),
                                                 h2=False).a_w)
        f = {md.description: md.frequency_hz for md in modal_table(m)}
        modes[coupling] = [f.get(d, math.nan) for d in _COUPLING_MODES]
    return dict(dc=dc, a_w=aw, modes=modes, road_class=_ROAD_CLASS, speed_kmh=FIG2_SPEED_KMH)


#: The modes the coupling moves most (compared in the conventions).
_COUPLING_MODES = ("Motorcycle bounce", "Motorcycle pitch", "Vertical displacement of rear wheel",
                   "Vertical displacement of rear tire")


def _coupling_sentence(ce, current: str, *, why: bool = True) -> str:
    """One or two sentences on the DC doubling, with the computed numbers."""
    p, a = ce["dc"]["paper"], ce["dc"]["absolute"]
    because = (" (Eq 10 as printed: the suspension acts on z - b mu - Z_W - Z_T although Z_W "
               "and Z_T are absolute displacements)" if why else "")
    return (f"With `coupling=\"paper\"`{because} raising the "
            f"road by 1 m under both tires raises the saddle by {p:.2f} m at DC, so "
            f"|H| -> {p:.2f} omega^2 at low frequency; `coupling=\"absolute\"` gives "
            f"{a:.2f} omega^2, the rigid-body value. This also scales road-excited comfort: "
            f"on an ISO 8608 class {ce['road_class']} road at {ce['speed_kmh']:g} km/h the "
            f"saddle a_w is {ce['a_w']['paper']:.2f} m/s^2 (\"paper\") against "
            f"{ce['a_w']['absolute']:.2f} m/s^2 (\"absolute\"); this run uses "
            f"`\"{current}\"`.")


def _axis_zeros_hz(model, output: str, input_: str, band=(25.0, 40.0)) -> list[float]:
    """Undamped transmission zeros [Hz] of one channel in a band (antiresonances).

    Zeros that coincide with a pole (decoupling zeros, e.g. the torsional
    modes a ground input cannot reach) are left out.
    """
    import control

    from ..signals import INPUTS

    sys_ = model.state_space([output])[0, INPUTS.index(input_)]
    poles = np.asarray(control.poles(sys_))
    out = []
    for z in np.asarray(control.zeros(sys_), dtype=complex):
        if z.imag <= 0 or abs(z.real) > 1e-6 * abs(z):
            continue
        if poles.size and np.min(np.abs(poles - z)) <= 1e-6 * abs(z):
            continue
        f = abs(z) / (2 * np.pi)
        if band[0] <= f <= band[1]:
            out.append(float(f))
    return sorted(out)


def _antiresonance(model, cmap, cases) -> dict:
    """The ~32 Hz antiresonance behind the Fig 2 dip and the comfort-map notch, computed."""
    from ..model import build_model

    other = "absolute" if model.coupling == "paper" else "paper"
    m2 = build_model(model.params, coupling=other)
    res = dict(coupling=model.coupling, other=other,
               fig2={i: _axis_zeros_hz(model, "z_saddle_ddot", i) for i in ("zg_f", "zg_r")},
               fig2_other=[z for i in ("zg_f", "zg_r")
                           for z in _axis_zeros_hz(m2, "z_saddle_ddot", i)],
               force=_axis_zeros_hz(model, "z_ddot", "F_tf"),
               force_other=_axis_zeros_hz(m2, "z_ddot", "F_tf"), notch=None)
    oor = {c.label for c in cases if c.kind == "out-of-roundness"}
    rows = [k for k, lab in enumerate(cmap.labels) if lab in oor]
    if rows and res["force"]:
        k = rows[0]
        j = int(np.nanargmin(np.where(cmap.a_w[k] > 0, cmap.a_w[k], np.nan)))
        f = np.asarray(cmap.results[k][j].frequencies_hz, dtype=float)
        f = f[f > 0]
        if f.size and 0 < j < len(cmap.speeds) - 1:  # a notch inside the range, not an end
            res["notch"] = dict(speed_kmh=float(cmap.speeds[j] * 3.6), line_hz=float(f.min()),
                                zero_hz=min(res["force"], key=lambda z: abs(z - f.min())))
    return res


def _time_responses(model, cases):
    from ..paper import PAPER_SPEEDS_KMH
    from ..simulation import simulate, steady_state
    from ..units import kmh

    t = np.arange(0.0, _DURATION_S + 0.5 * _TIME_STEP_S, _TIME_STEP_S)
    out = []
    for case in cases:
        for v in PAPER_SPEEDS_KMH:
            U = kmh(v)
            sim = simulate(model, case.excitations, U, t, outputs=["z_ddot"])
            ss = steady_state(model, case.excitations, U, outputs=["z_ddot"])
            y = np.asarray(sim.outputs)[0]
            amp = np.abs(ss["z_ddot"])
            amp[ss.omega == 0] = 0.0
            k = int(np.argmax(amp))
            # What is left of the start-up transient: the record minus the exact
            # steady state, after the first spike has passed; and the steady
            # state's own peak (all its lines), the scale it is seen against.
            steady = np.asarray(ss.signal(t))[0]
            resid = np.abs(y - steady)
            out.append(dict(case=case, speed_kmh=v, sim=sim, t=t, y=y,
                            f0=float(ss.frequencies_hz[k]), amp=float(amp[k]),
                            rms=float(ss.rms_ac[0]), steady_peak=float(np.max(np.abs(steady))),
                            ring=float(np.max(resid[t >= _RING_FROM_S])),
                            ring_end=float(np.max(resid[t >= _RING_TAIL_FROM_S])),
                            peak_all=float(np.max(np.abs(y))),
                            peak_late=float(np.max(np.abs(y[t >= _STEADY_FROM_S])))))
    return out


def _slowest_decay(modes) -> dict | None:
    """The slowest-decaying damped mode the sprung mass takes part in, from the modal table.

    Modes holding at least DOMINANT_ENERGY_FRACTION of their kinetic energy
    in z and mu, with damping; the one with the longest time constant
    1/(zeta omega_n) [s] of its envelope exp(-zeta omega_n t). None if there
    is no such mode.
    """
    from ..signals import COORDINATES
    from ..modal import DOMINANT_ENERGY_FRACTION

    sprung = [COORDINATES.index("z"), COORDINATES.index("mu")]
    cand = [m for m in modes if m.damping_ratio > 0
            and float(np.sum(m.energy_fraction[sprung])) >= DOMINANT_ENERGY_FRACTION]
    if not cand:
        return None
    m = max(cand, key=lambda m: 1.0 / (m.damping_ratio * m.frequency_hz))
    tau = 1.0 / (m.damping_ratio * 2 * np.pi * m.frequency_hz)
    return dict(description=m.description, frequency_hz=float(m.frequency_hz),
                damping_ratio=float(m.damping_ratio), tau_s=float(tau))


def _decay_text(decay) -> str:
    """The slowest sprung-mass decay in words, with its numbers."""
    if decay is None:
        return "no damped sprung-mass mode: the transient does not decay"
    return (f"the slowest damped sprung-mass mode, {decay['description'].lower()} "
            f"({decay['frequency_hz']:.2f} Hz, zeta {decay['damping_ratio']:.2f}), decays with "
            f"time constant 1/(zeta omega_n) = {decay['tau_s']:.2f} s")


def _residual(rows) -> dict:
    """The largest residual after _RING_FROM_S against the record's steady amplitude."""
    worst = max(rows, key=lambda r: r["ring"] / r["steady_peak"])
    return dict(ring=max(r["ring"] for r in rows), end=max(r["ring_end"] for r in rows),
                ratio=worst["ring"] / worst["steady_peak"], worst=worst,
                visible=worst["ring"] / worst["steady_peak"] >= _VISIBLE)


def _fig11(model, cases):
    from ..paper import FIG11_SPEED_KMH
    from ..simulation import steady_state
    from ..units import kmh

    U = kmh(FIG11_SPEED_KMH)
    outs = ["z_susp_f_ddot", "z_wf_ddot"]
    return {label: steady_state(model, ex, U, outputs=outs) for label, ex in cases.items()}


# ------------------------------------------------------------ claim checks
def _by(resp, label, v):
    return next(r for r in resp if r["case"].label == label and r["speed_kmh"] == v)


def _fig2_claims(fig2, model) -> list[ClaimCheck]:
    U, tau = fig2["U"], fig2["tau"]
    ideal = [(k + 0.5) / tau for k in range(20) if (k + 0.5) / tau <= _FRF_BAND_HZ[1]]
    dips = fig2["dips_hz"]
    # Offset of the nearest dip from each (k + 1/2) U/p, in units of U/p.
    off = [min(abs(d - x) for d in dips) * tau if dips.size else math.inf for x in ideal]
    hit = sum(o <= _FIG2_DIP_TOL for o in off)
    # Rule: every comb minimum has a dip within a quarter of U/p (nearer to it than
    # to the comb maxima k U/p): agrees; at least half of them: partly.
    verdict = ("agrees" if hit == len(ideal) else
               "partly" if 2 * hit >= len(ideal) else "disagrees")
    worst = max(range(len(ideal)), key=lambda i: off[i])
    return [ClaimCheck(
        "Fig 2", "Eq (19) shows that the response of the vehicle is modulated with a "
        "frequency U/p due to the imaginary exponential term",
        f"modulation period U/p = {U / model.params.p:.2f} Hz in frequency "
        f"(at {U * 3.6:.0f} km/h)",
        "dips of the filtered FRF at " + ", ".join(f"{d:.1f}" for d in dips) + " Hz",
        None, verdict,
        f"{hit} of the {len(ideal)} minima (k + 1/2) U/p of Eq 19 have a dip within "
        f"{100 * _FIG2_DIP_TOL:.0f} % of U/p (largest offset {100 * off[worst]:.1f} %).",
        "By Eq 19, |H|^2 = |H_f|^2 + |H_r|^2 + 2 Re(H_f conj(H_r) exp(j omega p/U)): the last "
        "term oscillates with period U/p in frequency. Where |H_r| is close to |H_f| the two "
        "contributions cancel near f = (k + 1/2) U/p = " + ", ".join(f"{x:.1f}" for x in ideal)
        + " Hz; the phase of H_f conj(H_r) shifts the dips, and extra dips come from "
        "antiresonances (transmission zeros). Rule: *agrees* if every such minimum in "
        f"{_FRF_BAND_HZ[0]:g}-{_FRF_BAND_HZ[1]:g} Hz has a dip of the filtered FRF within a "
        f"quarter of U/p (nearer to it than to the comb maxima k U/p), *partly* if at least "
        f"half of them do. The largest offset is {100 * off[worst]:.1f} % of U/p, at "
        f"{ideal[worst]:.1f} Hz.")]


def _wheel_hop_hz(modes) -> tuple[float, float]:
    """Undamped frequencies [Hz] of our rear and front wheel-hop modes."""
    f = {m.description: m.frequency_hz for m in modes}
    return (f.get("Vertical displacement of rear wheel", math.nan),
            f.get("Vertical displacement of front wheel", math.nan))


def _trend_claims(resp, modes) -> list[ClaimCheck]:
    from ..paper import PAPER_SPEEDS_KMH

    v0, v1, v2 = PAPER_SPEEDS_KMH
    claims = []
    hop_r, hop_f = _wheel_hop_hz(modes)
    hop = f"{hop_r:.2f} and {hop_f:.2f} Hz"

    def amps(label):
        return [_by(resp, label, v)["amp"] for v in PAPER_SPEEDS_KMH]

    def fmt(a):
        return " / ".join(f"{x:.4f}" for x in a)

    speeds_txt = "/".join(f"{v:g}" for v in PAPER_SPEEDS_KMH) + " km/h"
    # Fig 6 ---------------------------------------------------------------
    a100, a200 = amps("m_imb 100 g"), amps("m_imb 200 g")
    inc = all(np.diff(a100) > 0) and all(np.diff(a200) > 0) and all(
        x < y for x, y in zip(a100, a200))
    claims.append(ClaimCheck(
        "Fig 6", "the amplitude increases with velocity and mass",
        "increases with speed and with imbalance mass",
        f"steady-state amplitude of z_ddot at {speeds_txt}: 100 g {fmt(a100)}, "
        f"200 g {fmt(a200)} m/s^2", None, "agrees" if inc else "disagrees",
        f"Both masses grow with speed; 200 g gives {a200[0] / a100[0]:.2f} x 100 g (linear "
        f"model)." if inc else "Not monotone in our model: see the amplitude table."))
    r1, r2 = a100[1] / a100[0], a100[2] / a100[1]
    q1, q2 = (v1 / v0) ** 2, (v2 / v1) ** 2
    f_lo, f_hi = _by(resp, "m_imb 100 g", v0)["f0"], _by(resp, "m_imb 100 g", v2)["f0"]
    square = max(abs(_rel(r1, q1)), abs(_rel(r2, q2))) <= _SQUARE_TOL
    claims.append(ClaimCheck(
        "Fig 6", "This increment, analyzed for the velocity, is a function of the angular "
        "velocity squared, in accordance with Eqs. (21) and (22)",
        f"amplitude ratio = speed ratio squared: {q1:.2f} ({v0:g} to {v1:g} km/h), "
        f"{q2:.2f} ({v1:g} to {v2:g} km/h)",
        f"amplitude ratio {r1:.2f} ({v0:g} to {v1:g} km/h) and {r2:.2f} ({v1:g} to {v2:g} "
        f"km/h)", (_rel(r1, q1), _rel(r2, q2)),
        "agrees" if square else "partly",
        "The force m R Omega^2 grows with the speed squared, and so does the response."
        if square else
        f"The force grows with the speed squared; the response grows "
        f"{'faster' if r1 > q1 else 'slower'}, as its line nears the wheel-hop modes.",
        ("" if square else
         f"The excitation frequency ({f_lo:.1f} to {f_hi:.1f} Hz) moves relative to the "
         f"wheel-hop modes ({hop}), which changes the force-to-sprung-mass transmissibility. ")
        + f"Rule: *agrees* if both amplitude ratios are within {100 * _SQUARE_TOL:.0f} % of "
        f"the speed ratio squared, else *partly* (the response grows, but not as the "
        f"speed squared)."))
    claims.append(ClaimCheck(
        "Fig 6", f"for U = {v0:g} km/h, the amplitude is very low",
        f"very low at {v0:g} km/h",
        f"{a200[0]:.4f} m/s^2 (200 g), {100 * a200[0] / a200[2]:.0f} % of the "
        f"{v2:g} km/h value", None, "agrees" if a200[0] < 0.2 * a200[2] else "partly",
        "The lowest of the three speeds by far (force and transmissibility both small)."))
    # Fig 7 ---------------------------------------------------------------
    e1, e2 = amps("z_e 1 mm"), amps("z_e 2 mm")
    inc7 = all(np.diff(e1) > 0) and all(np.diff(e2) > 0) and all(x < y for x, y in zip(e1, e2))
    claims.append(ClaimCheck(
        "Fig 7", "the amplitude increases with run-out magnitude and velocity",
        "increases with run-out and with speed",
        f"steady-state amplitude at {speeds_txt}: 1 mm {fmt(e1)}, 2 mm {fmt(e2)} m/s^2",
        None, "agrees" if inc7 else "disagrees",
        f"Linear in the run-out (2 mm gives {e2[0] / e1[0]:.2f} x 1 mm) and rising with speed."
        if inc7 else "Not monotone in our model: see the amplitude table."))
    g_e, g_i = e1[2] / e1[0], a100[2] / a100[0]
    claims.append(ClaimCheck(
        "Fig 7", "this increment is less sensitive with the velocity, different than "
        "observed in mass imbalance analysis",
        "grows less with speed than the imbalance response",
        f"{v0:g} to {v2:g} km/h: eccentricity x{g_e:.2f}, imbalance x{g_i:.2f}", None,
        "agrees" if g_e < g_i else "disagrees",
        "The run-out is a displacement input, not a force that grows with the speed squared.",
        "The run-out acts through the tread stiffness and does not depend on the speed; only "
        "its frequency (and so the transmissibility) changes with speed, while the imbalance "
        "force itself grows with the speed squared."))
    # Fig 8 ---------------------------------------------------------------
    r80 = _by(resp, "a_f 1.01 R_f", v1)
    claims.append(ClaimCheck(
        "Fig 8", f"it creates a second harmonic excitation ... ({_PAPER_FIG8_HZ:g} Hz) "
        f"[at {v1:g} km/h]",
        f"{_PAPER_FIG8_HZ:g} Hz at {v1:g} km/h", f"{r80['f0']:.2f} Hz",
        _rel(r80["f0"], _PAPER_FIG8_HZ),
        "agrees" if abs(r80["f0"] - _PAPER_FIG8_HZ) < 0.01 else "disagrees",
        "Twice the front wheel spin U/R_f (Eq 26 repeats every half revolution)."))
    o1, o2 = amps("a_f 1.005 R_f"), amps("a_f 1.01 R_f")
    o2_f = [_by(resp, "a_f 1.01 R_f", v)["f0"] for v in PAPER_SPEEDS_KMH]
    pk1 = [_by(resp, "a_f 1.01 R_f", v)["peak_all"] for v in PAPER_SPEEDS_KMH]
    ratio_ss, ratio_pk = o2[2] / o2[1], pk1[2] / pk1[1]
    # Amplitudes are compared in steady state (see the conventions); the peaks of
    # the records from rest, set by the start-up transient, are reported beside.
    peaks = (f"The peaks of the records from rest are {pk1[1]:.3f} and {pk1[2]:.3f} m/s^2 "
             f"(ratio {ratio_pk:.2f}): they are set by the start-up transient (the "
             f"out-of-roundness starts at Delta R = a - b, a step, and its centrifugal term "
             f"m_T Delta R Omega^2 of Eq 28 grows with speed); the paper's time plots may show "
             f"those. The verdict follows the steady state, as for every amplitude claim.")
    near = abs(ratio_ss - 1) <= 0.3
    claims.append(ClaimCheck(
        "Fig 8", f"the amplitudes related to U = {v1:g} km/h and {v2:g} km/h are very near",
        f"{v2:g} km/h amplitude close to the {v1:g} km/h one",
        f"a_f 1.01 R_f steady-state amplitude {o2[1]:.4f} and {o2[2]:.4f} m/s^2 "
        f"(ratio {ratio_ss:.2f}); peak of the record from rest {pk1[1]:.3f} and "
        f"{pk1[2]:.3f} m/s^2 (ratio {ratio_pk:.2f})", ratio_ss - 1.0,
        "agrees" if near else "disagrees",
        (f"In steady state the two differ by {100 * abs(ratio_ss - 1):.0f} %." if near else
         f"In steady state the {v2:g} km/h line ({o2_f[2]:.1f} Hz) is "
         f"{max(ratio_ss, 1 / ratio_ss):.1f}x {'smaller' if ratio_ss < 1 else 'larger'}"
         + (": it lies above the wheel-hop modes." if o2_f[2] > max(hop_r, hop_f) else ".")),
        (f"Above the wheel-hop modes ({hop}) the suspension isolates the sprung mass. "
         if o2_f[2] > max(hop_r, hop_f) else "") + peaks))
    inc8 = o2[2] > o2[1]
    claims.append(ClaimCheck(
        "Fig 8", f"for U = {v2:g} km/h, the amplitude keeps increasing, since the motorcycle "
        "velocity also increases",
        f"larger at {v2:g} than at {v1:g} km/h",
        f"steady state {o1[1]:.4f} -> {o1[2]:.4f} (1.005 R_f), {o2[1]:.4f} -> {o2[2]:.4f} "
        f"m/s^2 (1.01 R_f); record peak {pk1[1]:.3f} -> {pk1[2]:.3f} m/s^2",
        _rel(o2[2], o2[1]), "agrees" if inc8 else "disagrees",
        "Rises with speed in steady state." if inc8 else
        f"The steady-state amplitude falls by {100 * (1 - o2[2] / o2[1]):.0f} % beyond the "
        f"wheel-hop resonance ({hop}).",
        peaks if not inc8 and ratio_pk > 1 else ""))
    top = max(PAPER_SPEEDS_KMH, key=lambda v: _by(resp, "a_f 1.01 R_f", v)["amp"])
    claims.append(ClaimCheck(
        "Fig 8", f"for U = {v1:g} km/h, the frequency excitation (20.14 Hz) is near to the "
        "first vertical frequencies of wheels (22.85 Hz and 23.28 Hz)",
        f"resonance amplification at {v1:g} km/h",
        f"largest steady-state amplitude at {top:g} km/h", None,
        "agrees" if top == v1 else "disagrees",
        f"{o2_f[1]:.2f} Hz sits "
        f"{'just below' if o2_f[1] < min(hop_r, hop_f) else 'near'} our wheel-hop modes "
        f"({hop}): the response peaks at {v1:g} km/h." if top == v1 else
        f"Our out-of-roundness response is largest at {top:g} km/h (wheel-hop modes {hop})."))
    return claims


def _fig9_claims(study) -> list[ClaimCheck]:
    """The Fig 9 claims as the study compared them (range, difference, words: Fig9Comparison)."""
    from ..paper.paper import _range_text

    out = []
    for c in study.comparisons:
        row = study.row(c.claim.label, c.claim.speed_kmh)
        span = _range_text(c.claim.exposure_range_h)
        if c.band_rms_range is None:
            paper = f"exposure {span} (reduced comfort)"
            ours = f"{row.exposure_text} (line at {row.frequency_hz:.2f} Hz)"
        else:
            low, high = c.band_rms_range
            rms = (f"band RMS above {low:.3f} m/s^2" if math.isinf(high) else
                   f"band RMS {low:.3f} to {high:.3f} m/s^2")
            paper = (f"exposure {span} (reduced comfort), i.e. {rms} in the {c.band_hz:g} Hz "
                     f"band")
            tr = ("" if row.exposure_transient is None else
                  f"; {row.record_used_s:.3g} s record from rest: "
                  f"{row.exposure_transient.exposure_text}")
            ours = (f"{row.exposure_text} ({c.band_rms:.3f} m/s^2 in the {c.band_hz:g} Hz "
                    f"band){tr}")
        note = ("" if c.band_rms_range is None else
                " (Relative difference: our band RMS against the nearest end of the band RMS "
                "range the paper's exposure range implies; 0 inside it. Every alternative "
                "evaluation is in the diagnostics table below.)")
        out.append(ClaimCheck(
            "Fig 9", f"[{c.claim.label} at {c.claim.speed_kmh:g} km/h] {c.claim.text}",
            paper, ours, c.relative_difference, "agrees" if c.agrees else "disagrees",
            c.summary, c.explanation.strip() + note))
    # The ranking claim (80 km/h): the study's own ranking, and under its alternatives.
    rk = study.ranking
    v = rk.claim.speed_kmh
    missing = [lab for lab in rk.claim.top if lab not in rk.top]
    repro = study.ranking_reproduced_by
    if rk.agrees:
        line = "Same cases, in our ranking by severity too."
    else:
        if len(repro) == 1:
            line = (f"Ours: {', '.join(rk.top)} worst; the paper's holds only with "
                    f"{repro[0]}.")
        elif repro:
            line = (f"Ours: {', '.join(rk.top)} worst; {len(repro)} alternative evaluations "
                    f"give the paper's (see the Fig 9 section).")
        else:
            line = (f"Ours ranks {' and '.join(rk.top)} worst; " + "; ".join(
                f"the paper's {lab} has no band" if lab in rk.outside else
                f"the paper's {lab} ranks {rk.order.index(lab) + 1} of {len(rk.order)}"
                for lab in missing) + ".")
    out.append(ClaimCheck(
        "Fig 9", rk.claim.text,
        f"worst {len(rk.claim.top)} at {v:g} km/h: " + ", ".join(rk.claim.top),
        f"worst {len(rk.top)} at {v:g} km/h: " + ", ".join(
            f"{lab} ({ex})" for lab, ex in zip(rk.top, rk.exposure_text)), None,
        "agrees" if rk.agrees else ("partly" if rk.hits else "disagrees"), line,
        rk.explanation + " (Severity: band RMS over the reduced comfort boundary of its band "
        "at 24 h, which orders the cases as their allowed exposure does.) "
        + study.ranking_finding))
    return out


def _fig11_claims(spectra) -> list[ClaimCheck]:
    from ..paper import FIG11_SPEED_KMH

    alone = spectra["2 mm"]
    f0 = float(alone.frequencies_hz[int(np.argmax(np.abs(alone["z_wf_ddot"])))])
    out = [ClaimCheck(
        "Fig 11b", "When evaluated only with an eccentricity of 2 mm in the front tire, the "
        "model shows a peak in the front suspension response and in the front wheel response "
        "also in 10 Hz", "peak at 10 Hz", f"line at {f0:.2f} Hz", _rel(f0, 10.0),
        "agrees" if abs(f0 - 10.0) < 0.5 else "disagrees",
        f"The front wheel spin frequency U/(2 pi R_f) at {FIG11_SPEED_KMH:g} km/h.")]
    a_alone = float(np.max(np.abs(alone["z_wf_ddot"])))
    # "Adding 180 g ... the front wheel reaches almost 8 m/s^2": a direction (the
    # amplitude rises when the imbalance is added) and a magnitude (almost 8: from
    # _ALMOST_TOL under 8 up to 8). One claim; each reading of "in phase" is judged
    # by both, the better one gives the verdict, the other is reported in the detail.
    low, high = _PAPER_FIG11_WHEEL * (1 - _ALMOST_TOL), _PAPER_FIG11_WHEEL
    rank = {"agrees": 0, "partly": 1, "disagrees": 2}
    readings = []
    for label, r in spectra.items():
        if label == "2 mm":
            continue
        a = float(np.max(np.abs(r["z_wf_ddot"])))
        rises = a > a_alone
        near = low <= a <= high
        verdict = "agrees" if rises and near else ("partly" if rises else "disagrees")
        mag = ("within 'almost 8'" if near else
               "above 'almost 8'" if a > high else "below 'almost 8'")
        how = ("heavy spot at the high spot (theta = -alpha): the first-harmonic ring forces "
               "partly cancel" if "same position" in label else
               "imbalance force in phase with the run-out force (theta = pi, alpha = 0): they "
               "add")
        readings.append(dict(label=label, short=label.split(", ")[-1], a=a, rel=_rel(a, high),
                             verdict=verdict, mag=mag, rises=rises, how=how))
    readings.sort(key=lambda x: (rank[x["verdict"]], abs(x["rel"])))
    best = readings[0]

    def clause(x, mag=True):
        verb = "raises" if x["rises"] else "lowers"
        return f"{verb} it to {x['a']:.2f} ({x['short']}" + (f", {x['mag']})" if mag else ")")

    head = f"{next(iter(spectra))} alone already gives {a_alone:.2f} m/s^2; the imbalance "
    line = head + ", or ".join([clause(best)] + [clause(x, False) for x in readings[1:]]) + "."
    if len(line) > 120:
        line = head + clause(best) + "."
    out.append(ClaimCheck(
        "Fig 11b", "Adding a 180 g mass imbalance nonuniformity in phase with eccentricity "
        "in the front wheel, the amplitude of the front wheel reaches almost 8 m/s^2",
        "rises to almost 8 m/s^2 (peak amplitude of the 10 Hz line)",
        f"{best['short']}: {best['a']:.2f} m/s^2 (2 mm alone: {a_alone:.2f}); " + "; ".join(
            f"{x['short']}: {x['a']:.2f}" for x in readings[1:]), best["rel"],
        best["verdict"], line,
        f"In our model the 2 mm eccentricity alone already gives {a_alone:.2f} m/s^2. "
        + " ".join(f"Reading '{x['short']}' ({x['how']}): {x['a']:.2f} m/s^2, "
                   f"{100 * (x['a'] / a_alone - 1):+.1f} % from the 2 mm alone, "
                   f"{100 * x['rel']:+.1f} % from {high:g} m/s^2: {x['verdict']}."
                   for x in readings)
        + f" Rule: the statement has a direction (adding the imbalance makes the wheel "
        f"amplitude rise) and a magnitude ('almost 8': {low:.1f} to {high:.0f} m/s^2); a "
        f"reading *agrees* if it rises into that range, *partly* if it rises outside it, "
        f"*disagrees* if it does not rise. One claim: the verdict is that of the better "
        f"reading ({best['short']}), the relative difference its amplitude against "
        f"{high:g} m/s^2."))
    # The experiment's observation (Fig 11a) against the model.
    lab = next(k for k in spectra if "in phase" in k)
    r = spectra[lab]
    gw = float(np.max(np.abs(r["z_wf_ddot"]))) / a_alone
    gs = float(np.max(np.abs(r["z_susp_f_ddot"]))) / float(np.max(np.abs(alone["z_susp_f_ddot"])))
    ok = gw > 1.05 and abs(gs - 1) < 0.02
    out.append(ClaimCheck(
        "Fig 11a (test)", "When a 180 g mass imbalance is added in the front tire, this peak "
        "increases on the front wheel, but it remains practically constant on the front "
        "suspension", "wheel up, suspension unchanged (measured)",
        f"model ({lab}): wheel x{gw:.3f}, suspension x{gs:.3f}", None,
        "agrees" if ok else "disagrees",
        "As measured." if ok else
        "Both are forces on the front tire ring at one frequency: every response scales alike.",
        "" if ok else
        "In the model both nonuniformities are vertical forces on the front tire ring at the "
        "same frequency, so adding the imbalance scales every response by the same factor; "
        "the model cannot make the wheel peak grow while the suspension peak stays."))
    return out


# ------------------------------------------------------------------ figures
def _plot_fig2(fig2, model, ce, ar):
    from ..plotting import fig2_plot

    x = model.params.x_saddle
    where = ("saddle at x_saddle = 0 m, i.e. at the centre of gravity" if x == 0 else
             f"saddle at x_saddle = {x:g} m forward of the centre of gravity")
    fig = fig2_plot(model, fig2["U"], fig2["w"], without="both", fig=_new_fig((9.5, 5.6)),
                    title=f"Fig 2: saddle vertical acceleration per road height "
                          f"|z_saddle_ddot / zg| at U = {fig2['U'] * 3.6:.0f} km/h,\n"
                          "with wheelbase filtering (Eq 19: the rear tire sees the road p/U "
                          f"later) and without it;\n{where} (the paper gives no saddle "
                          f"position)")
    ax = fig.axes[0]
    ax.set_ylabel("|z_saddle_ddot / zg| [(m/s^2)/m]")
    # The low-frequency asymptote: the static saddle rise per metre of road.
    g = ce["dc"][model.coupling]
    f = fig2["f"]
    low = f <= 1.0
    ax.loglog(f[low], g * (2 * np.pi * f[low]) ** 2, color="k", ls=":", lw=1.2,
              label=f"low-frequency asymptote {g:.2f} omega^2: 1 m of road lifts the saddle "
                    f"{g:.2f} m\n(coupling=\"{model.coupling}\"; "
                    f"\"{'absolute' if model.coupling == 'paper' else 'paper'}\" gives "
                    f"{ce['dc']['absolute' if model.coupling == 'paper' else 'paper']:.2f})")
    ax.legend(fontsize="small", loc="upper left")
    zf = ar["fig2"].get("zg_f") or []
    if zf:  # the deepest dip: an antiresonance, not a numerical glitch
        z = zf[0]
        y = float(np.min(np.abs(fig2["Hf"][np.abs(fig2["f"] - z) < 1.0])))
        ax.annotate(f"antiresonance: transmission zero\nat {z:.2f} Hz (from zg_f)", (z, y),
                    xytext=(-130, 10), textcoords="offset points", fontsize="x-small",
                    color="0.2", arrowprops=dict(arrowstyle="->", color="0.4", lw=0.8))
    return fig


def _time_note(rows, figure, decay) -> str:
    """The subtitle of Figs 6-8: what the start-up transient leaves, in numbers.

    The residual (record minus exact steady state) after _RING_FROM_S is
    compared with the steady amplitude of the same record, the scale at
    which it shows; the decay time comes from the modal table.
    """
    what = {"Fig 6": "the imbalance force starts at its maximum",
            "Fig 7": "the run-out starts as a step",
            "Fig 8": "Delta R starts as a step, with a mean (a - b)/2"}[figure]
    res = _residual(rows)
    w = res["worst"]
    tau = ("" if decay is None else f"it dies out with the {decay['description'].lower()}, "
           f"time constant 1/(zeta omega_n) = {decay['tau_s']:.2f} s;\n")
    text = (f"spike at t = 0: start-up transient, {what};\n{tau}after {_RING_FROM_S:g} s the "
            f"record is within {res['ring']:.2g} m/s^2 of the exact steady state "
            f"({res['end']:.2g} after {_RING_TAIL_FROM_S:g} s),\n")
    if res["visible"]:
        text += (f"up to {100 * res['ratio']:.0f} % of the steady amplitude "
                 f"({w['case'].label} at {w['speed_kmh']:g} km/h): a slow oscillation on the "
                 f"steady state")
    else:
        text += (f"at most {100 * res['ratio']:.1f} % of the steady amplitude: too small to "
                 f"see here")
    return text


def _case_text(case) -> str:
    """A case in a legend: its kind, then its label (the label alone names it in the data)."""
    return f"{case.kind}: {case.label}"


def _plot_time(resp, figure, decay):
    from ..paper import PAPER_SPEEDS_KMH
    from ..plotting import time_response_plot

    rows = [r for r in resp if r["case"].figure == figure]
    n = len(PAPER_SPEEDS_KMH)
    fig = time_response_plot(
        [r["sim"] for r in rows], "z_ddot", labels=[_case_text(r["case"]) for r in rows],
        panels=[f"U = {r['speed_kmh']:g} km/h (excitation {r['f0']:.2f} Hz)" for r in rows],
        title=f"{figure}: sprung-mass vertical acceleration z_ddot, front tire "
              f"{_FIG_TITLES[figure]},\nforced response from rest, same scale in every panel\n"
              f"({_time_note(rows, figure, decay)})",
        fig=_new_fig((10.5, 2.2 * n + 2.4)))
    lim = 1.08 * max(r["peak_all"] for r in rows)
    for ax in fig.axes:
        ax.set_ylabel("z_ddot [m/s^2]")
        ax.set_xlim(0.0, _DURATION_S)
        ax.set_ylim(-lim, lim)
        ax.legend(fontsize="small", loc="upper left", bbox_to_anchor=(1.01, 1.0))
    return fig


def _plot_fig9(study):
    from ..plotting import fig9_plot

    return fig9_plot(study, transient=False, fig=_new_fig((10.5, 6.2)))


def _fig11_words(cases) -> str:
    """The Fig 11b cases in words, from their excitations (e.g. "front tire 2 mm ...")."""
    from ..excitation import Eccentricity, MassImbalance

    ecc = next(e for ex in cases.values() for e in ex if isinstance(e, Eccentricity))
    imb = next(e for ex in cases.values() for e in ex if isinstance(e, MassImbalance))
    return (f"{ecc.wheel} tire {1e3 * ecc.amplitude:g} mm eccentricity, alone and with a "
            f"{1e3 * imb.mass:g} g imbalance")


def _plot_fig11(spectra, cases):
    from ..paper import FIG11_SPEED_KMH
    from ..plotting import fig11b_plot

    fig = fig11b_plot(spectra, fig=_new_fig((10.5, 6.4)),
                      title="Fig 11b: front suspension (Eq 33, linearized) and front wheel "
                            f"vertical acceleration at {FIG11_SPEED_KMH:g} km/h\n"
                            f"{_fig11_words(cases)} (two readings of 'in phase'); "
                            "exact steady state")
    ax = fig.axes[1]
    from ..excitation import MassImbalance

    mass = next(e.mass for ex in cases.values() for e in ex if isinstance(e, MassImbalance))
    ax.axhline(_PAPER_FIG11_WHEEL, color="k", ls="--", lw=1.0, zorder=0,
               label=f"paper: 'almost {_PAPER_FIG11_WHEEL:g} m/s^2'\n"
                     f"(with the {1e3 * mass:g} g imbalance)")
    ax.set_ylim(0, 1.15 * max(ax.get_ylim()[1], _PAPER_FIG11_WHEEL))
    # The cases share one line: write each amplitude next to its (side-by-side) stem.
    from matplotlib.lines import Line2D

    for ax, o in zip(fig.axes, ("z_susp_f_ddot", "z_wf_ddot")):
        right = (max(float(c.markerline.get_xdata().max()) for c in ax.containers)
                 + 0.02 * ax.get_xlim()[1])
        keys = []
        for k, ((lab, r), cont) in enumerate(zip(spectra.items(), ax.containers)):
            i = int(np.argmax(np.abs(r[o])))
            a = float(abs(r[o][i]))
            mk = cont.markerline
            ax.annotate(f"{a:.2f} m/s^2 at {float(r.frequencies_hz[i]):.2f} Hz ({lab})",
                        (float(mk.get_xdata()[i]), a), xytext=(right, a), textcoords="data",
                        va="center", ha="left", fontsize="x-small", color=mk.get_color(),
                        bbox=dict(boxstyle="square,pad=0.1", fc="white", ec="none"),
                        arrowprops=dict(arrowstyle="-", color=mk.get_color(), lw=0.6,
                                        ls=":", shrinkA=0, shrinkB=4))
            keys.append(Line2D([], [], color=mk.get_color(), marker=mk.get_marker(), lw=2.0,
                               ms=7, mfc=mk.get_markerfacecolor(), label=lab))
        keys += [h for h in ax.get_lines() if h.get_label().startswith("paper")]
        ax.legend(handles=keys, fontsize="small", loc="upper left", bbox_to_anchor=(1.01, 1.0))
    return fig


def _plot_comfort_map(cmap, cases):
    from ..plotting import comfort_map_plot

    return comfort_map_plot(cmap, names={c.label: _case_text(c) for c in cases},
                            fig=_new_fig((10.5, 7.6)),
                            title="Comfort map (addition to the paper): the six front-tire "
                                  "nonuniformities of Figs 6-9 over speed,\nsprung-mass "
                                  "acceleration z_ddot, exact steady state")


# --------------------------------------------------------------- documents
# The report is a list of blocks rendered both to Markdown and to HTML:
# ("h", level, text) | ("p", text) | ("ul", [text]) | ("table", header, rows)
# | ("fig", stem, caption) | ("pre", text)

_CODE = re.compile(r"`([^`]+)`")
_BOLD = re.compile(r"\*\*([^*]+)\*\*")
_ITALIC = re.compile(r"(?<![\w*])\*([^*\s][^*]*)\*(?![\w*])")


# A file of the report written as `data/x.csv` in the text becomes a relative link.
_FILE_REF = re.compile(r"`((?:data|figures)/[\w.-]+\.(?:csv|png|svg)|report\.(?:md|html))`")


def _md_links(text: str) -> str:
    return _FILE_REF.sub(lambda m: f"[`{m.group(1)}`]({m.group(1)})", text)


def _inline_html(text: str) -> str:
    s = html.escape(text, quote=False)
    s = _FILE_REF.sub(lambda m: f'<a href="{m.group(1)}"><code>{m.group(1)}</code></a>', s)
    s = _CODE.sub(lambda m: f"<code>{m.group(1)}</code>", s)
    s = _BOLD.sub(lambda m: f"<strong>{m.group(1)}</strong>", s)
    return _ITALIC.sub(lambda m: f"<em>{m.group(1)}</em>", s)


def _md_cell(text: str) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def _render_md(blocks) -> str:
    out = []
    for b in blocks:
        kind = b[0]
        if kind == "h":
            out.append("#" * b[1] + " " + b[2])
        elif kind == "p":
            out.append(_md_links(b[1]))
        elif kind == "ul":
            out.append("\n".join(f"- {_md_links(x)}" for x in b[1]))
        elif kind == "table":
            head, rows = b[1], b[2]
            lines = ["| " + " | ".join(_md_cell(h) for h in head) + " |",
                     "|" + "|".join("---" for _ in head) + "|"]
            lines += ["| " + " | ".join(_md_links(_md_cell(c)) for c in r) + " |"
                      for r in rows]
            out.append("\n".join(lines))
        elif kind == "fig":
            stem, caption = b[1], b[2]
            out.append(f"![{caption}](figures/{stem}.png)\n\n*{caption}* "
                       f"([SVG](figures/{stem}.svg), [data](data/{stem}.csv))")
        elif kind == "pre":
            out.append("```\n" + b[1] + "\n```")
        else:  # pragma: no cover - internal
            raise ValueError(kind)
    return "\n\n".join(out) + "\n"


_CSS = """
body { font-family: -apple-system, "Segoe UI", Helvetica, Arial, sans-serif; max-width: 1100px;
       margin: 2em auto; padding: 0 1em; color: #222; line-height: 1.45; }
h1 { border-bottom: 2px solid #ccc; padding-bottom: .2em; }
h2 { border-bottom: 1px solid #ddd; padding-bottom: .15em; margin-top: 2em; }
table { border-collapse: collapse; margin: 1em 0; font-size: 0.88em; }
th, td { border: 1px solid #ccc; padding: .25em .5em; vertical-align: top; text-align: left; }
th { background: #f2f2f2; }
tr:nth-child(even) td { background: #fafafa; }
td.agrees { color: #1a6b1a; font-weight: bold; }
td.disagrees { color: #a01818; font-weight: bold; }
td.partly { color: #9a6700; font-weight: bold; }
figure { margin: 1.5em 0; }
figure img { max-width: 100%; border: 1px solid #ddd; }
figcaption { font-size: 0.9em; color: #444; }
code, pre { background: #f5f5f5; font-family: Menlo, Consolas, monospace; font-size: 0.9em; }
pre { padding: .6em; overflow-x: auto; }
"""


def _render_html(blocks, png: dict[str, bytes], title: str) -> str:
    out = ["<!DOCTYPE html>", '<html lang="en">', "<head>", '<meta charset="utf-8">',
           f"<title>{html.escape(title)}</title>", f"<style>{_CSS}</style>", "</head>", "<body>"]
    verdicts = ("agrees", "disagrees", "partly")
    for b in blocks:
        kind = b[0]
        if kind == "h":
            out.append(f"<h{b[1]}>{_inline_html(b[2])}</h{b[1]}>")
        elif kind == "p":
            out.append(f"<p>{_inline_html(b[1])}</p>")
        elif kind == "ul":
            out.append("<ul>" + "".join(f"<li>{_inline_html(x)}</li>" for x in b[1]) + "</ul>")
        elif kind == "table":
            head, rows = b[1], b[2]
            s = ["<table>", "<tr>" + "".join(f"<th>{_inline_html(h)}</th>" for h in head)
                 + "</tr>"]
            for r in rows:
                cells = []
                for c in r:
                    cls = f' class="{c}"' if c in verdicts else ""
                    cells.append(f"<td{cls}>{_inline_html(str(c))}</td>")
                s.append("<tr>" + "".join(cells) + "</tr>")
            s.append("</table>")
            out.append("\n".join(s))
        elif kind == "fig":
            stem, caption = b[1], b[2]
            data = base64.b64encode(png[stem]).decode("ascii")
            out.append(f'<figure><img alt="{html.escape(caption)}" '
                       f'src="data:image/png;base64,{data}">'
                       f"<figcaption>{_inline_html(caption)} "
                       f'(<a href="figures/{stem}.svg">SVG</a>, '
                       f'<a href="data/{stem}.csv">data</a>)'
                       f"</figcaption></figure>")
        elif kind == "pre":
            out.append(f"<pre>{html.escape(b[1], quote=False)}</pre>")
        else:  # pragma: no cover - internal
            raise ValueError(kind)
    out += ["</body>", "</html>"]
    return "\n".join(out) + "\n"


def _short(text: str, n: int = 70) -> str:
    return text if len(text) <= n else text[:n].rsplit(" ", 1)[0] + " ..."


def _claims_blocks(number: dict, claims: Sequence[ClaimCheck]) -> list:
    """The comparison table (one-line explanations), then the longer details below it."""
    blocks = [("table", ["#", "figure", "the paper says", "paper", "ours", "rel. diff.",
                         "verdict", "explanation"],
               [[str(number[id(c)]), c.figure, c.claim, c.paper_value, c.ours_value,
                 _pct(c.relative_difference), c.verdict, c.explanation] for c in claims])]
    details = [f"**#{number[id(c)]}** ({c.figure}, \"{_short(c.claim)}\"): {c.detail}"
               for c in claims if c.detail]
    if details:
        blocks.append(("p", "Details:"))
        blocks.append(("ul", details))
    return blocks


def _transient_text(ctx) -> str:
    """What the start-up transient is and what is left of it, per figure, computed."""
    parts = []
    for n in ("Fig 6", "Fig 7", "Fig 8"):
        res = _residual([r for r in ctx["resp"] if r["case"].figure == n])
        w = res["worst"]
        parts.append(f"{n} up to {res['ring']:.2g} m/s^2, at most {100 * res['ratio']:.1f} % "
                     f"of the steady amplitude ({w['case'].label} at {w['speed_kmh']:g} km/h"
                     + ("" if res["visible"] else "; too small to see") + ")")
    return ("every nonuniformity is at its maximum at t = 0 (imbalance force m R Omega^2, "
            "run-out Z_e, out-of-roundness Delta R = a - b) and so acts as a step when a "
            "simulation starts from rest: the spikes at t = 0 in Figs 6-8. "
            + _cap(_decay_text(ctx["decay"]))
            + f", so after {_RING_FROM_S:g} s some of the slow ringing is still there: the "
            f"records then differ from the exact steady state by "
            + "; ".join(parts) + f". Visible (at least {100 * _VISIBLE:.0f} % of the steady "
            "amplitude) means a slow oscillation superposed on the steady state in that "
            "panel; the amplitudes are therefore compared in steady state, and the record "
            "peaks are listed too")


def _document(ctx) -> list:
    from ..paper import FIG11_SPEED_KMH, OUTSIDE_ISO_RANGE, PAPER_SPEEDS_KMH

    model, t1rows = ctx["model"], ctx["table1"]
    claims = ctx["claims"]
    n_ok = sum(c.verdict == "agrees" for c in claims)
    n_part = sum(c.verdict == "partly" for c in claims)
    n_no = sum(c.verdict == "disagrees" for c in claims)
    t1_worst = max(t1rows, key=lambda r: abs(r.relative_difference))
    t1_max = abs(t1_worst.relative_difference)
    speeds_txt = ", ".join(f"{v:g}" for v in PAPER_SPEEDS_KMH) + " km/h"
    b = [("h", 1, "The paper reproduced: 10-DOF motorcycle ride model with tire "
                  "nonuniformities")]
    b.append(("p", "This report regenerates every table and figure of the study in "
                   "\"Motorcycle Analytical Modeling Including Tire-Wheel Nonuniformities for "
                   "Ride Comfort Analysis\" with `motocontrol`, and puts the paper's numbers "
                   f"and statements next to ours. Regenerate it with `{ctx['command']}` "
                   "(into a new or empty folder: add `--out DIR`, or delete this one "
                   "first)."))
    b.append(("ul", [
        f"Parameters: {ctx['params_text']}",
        f"Suspension coupling: `coupling=\"{model.coupling}\"` "
        + ("(Eq 10 as printed, the default; reproduces Table 1)" if model.coupling == "paper"
           else "(absolute wheel displacement, not the paper's Eq 10 as printed)"),
        f"Table 1: largest frequency difference {100 * t1_max:.2f} % (mode {t1_worst.mode}, "
        f"{t1_worst.ours_description.lower()}: {t1_worst.ours_hz:.4f} against "
        f"{t1_worst.paper_hz:.2f} Hz)",
        f"Claims checked: {len(claims)}: {n_ok} agree, {n_part} partly, {n_no} disagree "
        "(summary below, details in each section)",
        "**Fig 9 ranking, the most telling result:** " + ctx["fig9"].ranking_finding,
    ]))
    b.append(("h", 2, "Summary of the paper's claims"))
    number = {id(c): k for k, c in enumerate(claims, 1)}
    b.append(("table", ["#", "figure", "the paper says", "ours", "rel. diff.", "verdict"],
              [[str(k), c.figure, c.claim, c.ours_value, _pct(c.relative_difference),
                c.verdict] for k, c in enumerate(claims, 1)]))
    b.append(("p", "Verdicts: *agrees*, *partly* (the trend or part of the statement holds), "
                   "*disagrees*; amplitudes are compared in steady state. Each section below "
                   "gives the paper's value, ours and a one-line explanation, with longer "
                   "details under its table; `data/claims.csv` has them all."))

    # Table 1 ---------------------------------------------------------------
    b.append(("h", 2, "Table 1: natural frequencies and mode shapes"))
    b.append(("p", "Undamped natural frequencies from the generalized eigenproblem "
                   "K phi = omega^2 M phi; damped frequencies and damping ratios from the "
                   "state matrix; the description is generated from each mode's kinetic "
                   "energy distribution. Data: `data/table1_modes.csv`."))
    b.append(("table", ["mode", "paper [Hz]", "ours [Hz]", "rel. diff.", "ours damped [Hz]",
                        "ours zeta [-]", "paper description (printed)", "ours",
                        "explanation"],
              [[str(r.mode), f"{r.paper_hz:.2f}", f"{r.ours_hz:.4f}",
                _pct(r.relative_difference), f"{ctx['modes'][r.mode - 1].damped_frequency_hz:.4f}",
                f"{ctx['modes'][r.mode - 1].damping_ratio:.4f}", r.paper_description,
                r.ours_description + ("" if r.description_agrees else " (differs)"),
                r.explanation] for r in t1rows]))
    b.append(("p", "**Note on the 7th mode.** " + ctx["table1_note"]))
    if any("opposite phase" in r.ours_description and abs(r.ours_hz - r.paper_hz) > 0.005
           for r in t1rows):
        b.append(("p", "**Torsional pairs.** They are uncoupled from the rest of the model, so "
                       "their frequencies follow in closed form from each wheel's and tire's "
                       "inertias and the torsional stiffness; the paper's printed inputs give "
                       "our values, so where Table 1 differs the difference lies in the data "
                       "the paper used, not in the model."))

    # Fig 2 -------------------------------------------------------------------
    f2 = ctx["fig2"]
    b.append(("h", 2, "Fig 2: saddle vertical acceleration FRF with wheelbase filtering"))
    b.append(("p", f"The paper does not state the speed of Fig 2; we use "
                   f"**{ctx['fig2_speed_kmh']:g} km/h** (the middle speed of Figs 6-9 and the "
                   f"speed of the Fig 11 test), delay p/U = {f2['tau']:.4f} s. One road "
                   f"profile drives both tires, the rear one p/U after the front (Eq 19, exact "
                   f"delay): H = H_f + H_r exp(-j omega p/U). \"Without wheelbase filtering\" "
                   f"is drawn two ways: the front input only (H_f) and both tires in phase "
                   f"(H_f + H_r, no delay). The saddle is at x_saddle = "
                   f"{model.params.x_saddle:g} m forward of the centre of gravity"
                   + (", i.e. at the centre of gravity itself" if model.params.x_saddle == 0
                      else "") + " (the paper "
                   f"gives no saddle position). The paper compares Fig 2 qualitatively with "
                   f"Cossalter's multibody model and gives no numbers to compare."))
    b.append(("p", "**Low-frequency level.** " + _coupling_sentence(ctx["coupling_effect"],
                                                                    model.coupling)))
    ar = ctx["antiresonance"]
    if ar["fig2"]["zg_f"] or ar["fig2"]["zg_r"]:
        zs = "; ".join(f"from {i}: " + ", ".join(f"{z:.2f}" for z in zz) + " Hz"
                       for i, zz in ar["fig2"].items() if zz)
        allz = [z for zz in ar["fig2"].values() for z in zz]
        span = (f"{min(allz):.0f}" if f"{min(allz):.0f}" == f"{max(allz):.0f}" else
                f"{min(allz):.0f}-{max(allz):.0f}")
        b.append(("p", f"**The deep dip near {span} Hz** in every curve is an antiresonance: "
                       f"undamped transmission zeros of the saddle acceleration ({zs}; "
                       "`control.zeros`)" + (
                           f", which exist only with `coupling=\"paper\"` (the suspension "
                           f"sees Z_W + Z_T); with `\"{ar['other']}\"` they are gone."
                           if ar["coupling"] == "paper" and not ar["fig2_other"] else ".")))
    b.append(("fig", FIGURE_STEMS["Fig 2"],
              f"Fig 2 reproduced: |z_saddle_ddot / zg| at {ctx['fig2_speed_kmh']:g} km/h, with "
              f"and without wheelbase filtering."))
    b.extend(_claims_blocks(number, [c for c in claims if c.figure == "Fig 2"]))

    # Figs 6-8 ----------------------------------------------------------------
    b.append(("h", 2, "Figs 6-8: sprung-mass acceleration, time responses"))
    by_fig = {}
    for c in ctx["cases"]:
        by_fig.setdefault(c.figure, []).append(c)
    case_list = "; ".join(f"{c[0].kind} " + " and ".join(x.label for x in c) + f" ({f})"
                          for f, c in by_fig.items())
    b.append(("p", f"Front-tire cases at {speeds_txt}: {case_list}. Forced response from rest "
                   f"with `control.forced_response`, {_DURATION_S:g} s at a "
                   f"{1e3 * _TIME_STEP_S:g} ms step, output z_ddot (sprung-mass centre of "
                   f"gravity). The amplitudes compared are the steady-state peak amplitudes "
                   f"of the fundamental line (exact, no time stepping); the table also gives "
                   f"the peaks of the time records, over the whole record (start-up transient "
                   f"included) and after {_STEADY_FROM_S:g} s. Data: "
                   f"`data/figs6-8_amplitudes.csv`."))
    b.append(("p", "**Start-up transient.** " + _cap(_transient_text(ctx)) + "."))
    for fig_name in ("Fig 6", "Fig 7", "Fig 8"):
        b.append(("fig", FIGURE_STEMS[fig_name],
                  f"{fig_name} reproduced: z_ddot for the front tire {_FIG_TITLES[fig_name]}, "
                  f"one panel per speed."))
    b.append(("table", ["figure", "case", "U [km/h]", "f [Hz]", "steady amplitude [m/s^2]",
                        "steady RMS [m/s^2]", "record peak, all [m/s^2]",
                        f"record peak, t >= {_STEADY_FROM_S:g} s [m/s^2]",
                        f"record - steady, t >= {_RING_FROM_S:g} s [m/s^2]",
                        "of the steady amplitude"],
              [[r["case"].figure, r["case"].label, f"{r['speed_kmh']:g}", f"{r['f0']:.2f}",
                f"{r['amp']:.4f}", f"{r['rms']:.4f}", f"{r['peak_all']:.4f}",
                f"{r['peak_late']:.4f}", f"{r['ring']:.4f}",
                f"{100 * r['ring'] / r['steady_peak']:.1f} %"] for r in ctx["resp"]]))
    b.extend(_claims_blocks(number, [c for c in claims
                                     if c.figure in ("Fig 6", "Fig 7", "Fig 8")]))

    # Fig 9 -------------------------------------------------------------------
    study = ctx["fig9"]
    recorded = [r for r in study.rows if r.band_rms_transient is not None]
    if recorded:
        used = sorted({f"{r.record_used_s:.3g}" for r in recorded})
        diff = max(abs(r.band_rms_transient - r.band_rms) / r.band_rms for r in recorded)
        changed = sum(r.exposure_transient.verdict != r.exposure.verdict for r in recorded)
        record_text = (f"A second value comes from a forced response from rest "
                       f"({' / '.join(used)} s: {study.record_s:g} s trimmed to whole wheel "
                       f"periods; transients included): it differs from the steady state by "
                       f"at most {100 * diff:.2g} % in band RMS and changes {changed} of the "
                       f"{len(recorded)} verdicts. ")
    else:
        record_text = ""
    b.append(("h", 2, "Fig 9: RMS over the ISO 2631:1978 reduced comfort boundaries"))
    outside = [r for r in study.rows if not r.in_iso_range]
    outside_text = ("" if not outside else
                    f"{len(outside)} of the {len(study.rows)} rows have their excitation "
                    f"{OUTSIDE_ISO_RANGE} (" + "; ".join(
                        f"{r.label} at {r.speed_kmh:g} km/h, {r.frequency_hz:.1f} Hz"
                        for r in outside) + "): the standard has no boundary there, so they "
                    "have no band, no verdict and no place in the figure or the ranking. ")
    b.append(("p", "As in the paper, each nonuniformity gives one RMS value: the "
                   "sprung-mass acceleration z_ddot in the one-third-octave band that holds "
                   "its excitation frequency, compared with the ISO 2631:1978 vertical reduced "
                   "comfort boundary (fatigue-decreased proficiency / 3.15) at that band's "
                   "nominal centre; the allowed exposure is interpolated log-log between the "
                   "standard's times (1 min ... 24 h). Band RMS from the exact steady state. "
                   + outside_text + record_text + "a_w is the ISO 2631-1:1997 Wk-weighted RMS "
                   "of the whole line spectrum, for reference. Data: "
                   "`data/fig9_iso2631_rms.csv`, boundary curves `data/fig9_boundaries.csv`, "
                   "alternative evaluations `data/fig9_diagnostics.csv`, ranking "
                   "`data/fig9_ranking.csv` and under each alternative "
                   "`data/fig9_ranking_alternatives.csv`."))
    b.append(("fig", FIGURE_STEMS["Fig 9"],
              "Fig 9 reproduced: band RMS of z_ddot per case (colour) and speed (marker) over "
              "the reduced comfort boundaries."))
    b.append(("table", ["case", "U [km/h]", "f [Hz]", "band [Hz]", "band RMS [m/s^2]",
                        "exposure", "verdict", "band RMS, record from rest [m/s^2]",
                        "exposure, record", "a_w (Wk) [m/s^2]"],
              [[r.label, f"{r.speed_kmh:g}", f"{r.frequency_hz:.2f}",
                "-" if r.band_hz is None else f"{r.band_hz:g}",
                "-" if r.band_rms is None else f"{r.band_rms:.4f}", r.exposure_text,
                r.verdict or "-",
                "-" if r.band_rms_transient is None else f"{r.band_rms_transient:.4f}",
                "-" if r.exposure_transient is None else r.exposure_transient.exposure_text,
                f"{r.a_w:.4f}"] for r in study.rows]))
    b.extend(_claims_blocks(number, [c for c in claims if c.figure == "Fig 9"]))
    b.append(("p", "**Alternative evaluations of each claim's case** (from the study's "
                   "diagnostics; each value against the reduced comfort boundary of the "
                   "claim's band; *in range*: inside the paper's exposure range; an "
                   "alternative marked *same as ours here* equals our evaluation by "
                   "construction for that case and is not counted as one):"))
    b.append(("table", ["claim", "topic", "evaluated as", "band RMS [m/s^2]", "exposure",
                        "in range"],
              [[f"{c.claim.label} at {c.claim.speed_kmh:g} km/h", d.topic,
                d.what + (f" (same as ours here: {d.same_as_ours})" if d.same_as_ours else ""),
                f"{d.band_rms:.4f}", d.exposure_text, "yes" if d.inside_range else "no"]
               for c in study.comparisons for d in c.diagnostics]))
    rk = study.ranking
    b.append(("p", f"**Ranking at {rk.claim.speed_kmh:g} km/h** (severity: band RMS over the "
                   "reduced comfort boundary of its band at 24 h, most severe first): "
                   + "; ".join(f"{k}. {lab} {sev:.2f} ({ex})" for k, (lab, sev, ex) in
                               enumerate(zip(rk.order, rk.severity, rk.exposure_text), 1))
                   + "." + (f" Not ranked ({OUTSIDE_ISO_RANGE}): " + ", ".join(rk.outside)
                            + "." if rk.outside else "")))
    n_top = len(rk.claim.top)
    b.append(("p", f"**The ranking under each alternative evaluation** (the paper names "
                   f"{' and '.join(rk.claim.top)}; a case an alternative does not apply to "
                   f"keeps its own value, e.g. the eccentricity under the ring-force move):"))
    b.append(("table", ["evaluated as", f"most severe {n_top}", "the paper's ranking",
                        "full order (exposure)"],
              [[a.what, ", ".join(a.top), "yes" if a.agrees else "no",
                "; ".join(f"{lab} ({ex})" for lab, ex in zip(a.order, a.exposure_text))]
               for a in (rk,) + tuple(study.ranking_alternatives)]))
    b.append(("p", "**What this says about the paper.** " + study.ranking_finding))

    # Fig 11b -----------------------------------------------------------------
    f11 = ctx["fig11"]
    b.append(("h", 2, "Fig 11b: front suspension and front wheel spectra"))
    b.append(("p", f"{FIG11_SPEED_KMH:g} km/h, {_fig11_words(ctx['fig11_cases'])}. \"In "
                   "phase\" is ambiguous, so both readings are shown: "
                   "*same position* (heavy spot at the high spot of the run-out, theta = "
                   "-alpha) and *forces in phase* (the imbalance force in phase with the "
                   "run-out's tread force, theta = pi with alpha = 0). Front suspension: Eq 33 "
                   "linearized, z'' + (p - b) mu''; front wheel: Z_Wf''. Exact steady state: "
                   "one line per harmonic (a single line at the wheel spin frequency here). "
                   "Amplitudes are peak amplitudes of the line. Data: "
                   "`data/fig11b_front_spectra.csv`."))
    rms = {lab: r.rms_of("z_wf_ddot") for lab, r in f11.items()}
    rms_txt = ", ".join(f"{lab}: {v:.2f}" for lab, v in rms.items())
    where = (f"all further below {_PAPER_FIG11_WHEEL:g} m/s^2"
             if max(rms.values()) < _PAPER_FIG11_WHEEL else
             f"against the paper's {_PAPER_FIG11_WHEEL:g} m/s^2")
    b.append(("p", "The paper does not say whether its spectra show peak or RMS amplitudes; we "
                   "compare peak amplitudes. Read as RMS, our front wheel values are " + rms_txt
              + f" m/s^2, {where}."))
    b.append(("fig", FIGURE_STEMS["Fig 11b"],
              "Fig 11b reproduced: line spectra of the front suspension and front wheel "
              "accelerations; dashed: the paper's 'almost 8 m/s^2'."))
    b.append(("table", ["case", "output", "f [Hz]", "amplitude [m/s^2]", "RMS [m/s^2]"],
              [[lab, o, f"{r.frequencies_hz[k]:.2f}", f"{abs(r[o][k]):.3f}",
                f"{r.rms_of(o):.3f}"]
               for lab, r in ctx["fig11"].items() for o in r.outputs
               for k in [int(np.argmax(np.abs(r[o])))]]))
    b.extend(_claims_blocks(number, [c for c in claims if c.figure.startswith("Fig 11")]))

    # Comfort map ------------------------------------------------------------
    cm = ctx["cmap"]
    b.append(("h", 2, "Addition: comfort map over speed"))
    b.append(("p", f"The same six cases at {len(cm.speeds)} speeds from "
                   f"{cm.speeds[0] * 3.6:g} to {cm.speeds[-1] * 3.6:g} km/h, all in closed form: "
                   "the longest exposure under the ISO 2631:1978 reduced comfort boundary (all "
                   "bands 1-80 Hz, not only the excitation's) and the Wk-weighted a_w. It shows "
                   "where the paper's three speeds sit relative to the wheel-hop resonance. "
                   "The steps in the exposure curves are where an excitation frequency crosses "
                   "a one-third-octave band edge: the standard compares each band with its "
                   "boundary at the band's nominal centre. Data: `data/comfort_map.csv`."))
    nt = ctx["antiresonance"]["notch"]
    if nt is not None:
        ar = ctx["antiresonance"]
        b.append(("p", f"**The notch near {nt['speed_kmh']:.0f} km/h** in the out-of-roundness "
                       f"a_w curves is not a glitch: there their line (twice the wheel spin, "
                       f"{nt['line_hz']:.1f} Hz) meets the undamped transmission zero of "
                       f"z_ddot from the front tire-ring force at {nt['zero_hz']:.2f} Hz "
                       f"(`control.zeros`), so the sprung mass hardly moves; it is the same "
                       f"antiresonance as the ~{nt['zero_hz']:.0f} Hz dip of Fig 2"
                       + (f". It exists only with `coupling=\"paper\"`; with "
                          f"`\"{ar['other']}\"` there is no such zero and no notch."
                          if ar["coupling"] == "paper" and not ar["force_other"] else ".")))
    b.append(("fig", FIGURE_STEMS["Comfort map"],
              "Comfort map: allowed exposure and a_w against speed per case."))

    # Conventions ------------------------------------------------------------
    ce = ctx["coupling_effect"]
    b.append(("h", 2, "What we did differently, and conventions"))
    b.append(("ul", [
        "**Coupling (Eq 10).** As printed, Eq 10 couples the suspension to "
        "z - b mu - Z_W - Z_T (rear) although Z_W and Z_T are absolute displacements. "
        "`coupling=\"paper\"` (default) keeps it and reproduces Table 1; "
        "`coupling=\"absolute\"` uses z - b mu - Z_W and gives "
        + ", ".join(f"{x:.2f}" for x in ce["modes"]["absolute"]) + " Hz instead of "
        + ", ".join(f"{x:.2f}" for x in ce["modes"]["paper"]) + " Hz (bounce, pitch, rear "
        "wheel, rear tire). " + _coupling_sentence(ce, model.coupling, why=False)
        + " The eccentricity "
        "levels of Fig 9 are sensitive to this choice too (see the Fig 9 explanations).",
        "**'In phase' (Fig 11b).** Eq 22: F = -m R Omega^2 cos(Omega t + theta); Eq 23: "
        "z_e = Z_e cos(Omega t - alpha). 'Same position' puts heavy spot and high spot at "
        "the same place on the tire (theta = -alpha; the first-harmonic ring forces then "
        "oppose); 'forces in phase' puts the imbalance force in phase with the run-out's "
        "tread force (theta = pi, alpha = 0; they add). Both are reported.",
        "**Zero tire damping.** The paper gives no tire damping, and neither do we. The "
        "torsional modes are then undamped and ring forever in a response from rest, but "
        "they are uncoupled from the vertical motion, so z_ddot does not see them; the "
        "vertical start-up transient decays through the suspension dampers: "
        + _decay_text(ctx["decay"]) + ". Steady-state values (Figs 6-9 amplitudes, Fig 11b) "
        "are exact and need no damping.",
        "**Start-up transients.** " + _cap(_transient_text(ctx)) + ".",
        "**Evaluation point.** z_ddot at the sprung-mass centre of gravity for Figs 6-9 (the "
        "paper's 'sprung mass'); the Fig 2 'saddle' is at x_saddle = "
        f"{model.params.x_saddle:g} m from the centre of gravity (parameter file); Fig 11b "
        "uses Eq 33 linearized (cos mu = 1, the mu'^2 sin mu term dropped) at p - b forward "
        "of the centre of gravity, and Z_Wf''.",
        "**RMS method (Fig 9).** The paper takes one RMS per nonuniformity in the band of its "
        "excitation frequency; so do we, from the exact line spectrum (the out-of-roundness "
        "higher harmonics fall in other bands and are negligible). The ISO 2631:1978 "
        "standard is superseded by ISO 2631-1:1997; its boundaries here come from the "
        "project's design notes (secondary source).",
        "**Time integration.** `control.forced_response` holds inputs linear between samples; "
        f"a {1e3 * _TIME_STEP_S:g} ms step is far below the shortest period of interest.",
        f"**Fig 2 speed.** Not stated in the paper: {ctx['fig2_speed_kmh']:g} km/h here.",
    ]))

    b.append(("h", 2, "Files"))
    b.append(("ul", [f"`{f}`" for f in ctx["files"]]))
    return b


def _params_text(params) -> str:
    if _is_paper_params(params):
        return "the paper's Pirelli motorcycle (`MotorcycleParameters.paper()`, shipped file)"
    return ("a user parameter set (not the paper's): differences from the paper's numbers "
            "are expected")


# --------------------------------------------------------------- CSV writers
def _write_data(w: _Writer, ctx) -> None:
    from ..standards import ISO2631_1978_EXPOSURES_H, iso2631_1978_boundary

    w.csv("table1_modes", ["mode", "paper_hz", "ours_hz", "relative_difference",
                           "ours_damped_hz", "ours_damping_ratio", "paper_description_printed",
                           "paper_description_corrected", "ours_description",
                           "description_agrees", "explanation"],
          [[r.mode, r.paper_hz, r.ours_hz, r.relative_difference,
            ctx["modes"][r.mode - 1].damped_frequency_hz, ctx["modes"][r.mode - 1].damping_ratio,
            r.paper_description, r.paper_description_corrected, r.ours_description,
            r.description_agrees, r.explanation] for r in ctx["table1"]])
    f2 = ctx["fig2"]
    w.csv(FIGURE_STEMS["Fig 2"],
          ["frequency_hz", "with_filtering_abs_m_s2_per_m", "with_filtering_phase_deg",
           "front_only_abs_m_s2_per_m", "no_delay_abs_m_s2_per_m", "rear_only_abs_m_s2_per_m"],
          [[_num(f, ".8g"), _num(abs(a), ".8g"), _num(np.degrees(np.angle(a)), ".6g"),
            _num(abs(b), ".8g"), _num(abs(b + c), ".8g"), _num(abs(c), ".8g")]
           for f, a, b, c in zip(f2["f"], f2["Hw"], f2["Hf"], f2["Hr"])])
    resp = ctx["resp"]
    for fig_name in ("Fig 6", "Fig 7", "Fig 8"):
        rows = [r for r in resp if r["case"].figure == fig_name]
        head = ["time_s"] + [f"z_ddot_m_s2_{r['case'].label.replace(' ', '_')}_"
                             f"{r['speed_kmh']:g}kmh" for r in rows]
        t = rows[0]["t"]
        ys = np.array([r["y"] for r in rows])
        w.csv(FIGURE_STEMS[fig_name], head,
              [[_num(t[i], ".6g")] + [_num(v, ".8g") for v in ys[:, i]]
               for i in range(t.size)])
    w.csv("figs6-8_amplitudes", ["figure", "case", "speed_kmh", "frequency_hz",
                                 "steady_amplitude_m_s2", "steady_rms_m_s2",
                                 "record_peak_all_m_s2",
                                 f"record_peak_after_{_STEADY_FROM_S:g}s_m_s2",
                                 f"record_minus_steady_after_{_RING_FROM_S:g}s_max_m_s2",
                                 "steady_peak_m_s2"],
          [[r["case"].figure, r["case"].label, r["speed_kmh"], r["f0"], r["amp"], r["rms"],
            r["peak_all"], r["peak_late"], r["ring"], r["steady_peak"]] for r in resp])
    study = ctx["fig9"]
    w.csv(FIGURE_STEMS["Fig 9"],
          ["case", "kind", "speed_kmh", "frequency_hz", "band_hz", "band_rms_m_s2",
           "exposure_h", "relation", "limiting_band_hz", "verdict", "band_rms_record_m_s2",
           "exposure_record_h", "record_used_s", "a_w_m_s2"],
          [[r.label, r.kind, r.speed_kmh, r.frequency_hz, r.band_hz, r.band_rms,
            None if r.exposure is None else r.exposure.exposure_h,
            None if r.exposure is None else r.exposure.relation,
            None if r.exposure is None else r.exposure.limiting_band_hz,
            r.verdict or r.exposure_text, r.band_rms_transient,
            None if r.exposure_transient is None else r.exposure_transient.exposure_h,
            r.record_used_s, r.a_w]
           for r in study.rows])
    w.csv("fig9_diagnostics", ["case", "speed_kmh", "topic", "what", "band_rms_m_s2",
                               "exposure_h", "exposure_text", "inside_range", "same_as_ours"],
          [[c.claim.label, c.claim.speed_kmh, d.topic, d.what, d.band_rms, d.exposure_h,
            d.exposure_text, d.inside_range, d.same_as_ours]
           for c in study.comparisons for d in c.diagnostics])
    rk = study.ranking
    w.csv("fig9_ranking", ["rank", "case", "speed_kmh", "severity", "exposure_text",
                           "named_by_paper"],
          [[k, lab, rk.claim.speed_kmh, sev, ex, lab in rk.claim.top]
           for k, (lab, sev, ex) in enumerate(zip(rk.order, rk.severity, rk.exposure_text), 1)])
    w.csv("fig9_ranking_alternatives", ["evaluated_as", "reproduces_paper_ranking", "rank",
                                        "case", "speed_kmh", "severity", "exposure_text",
                                        "named_by_paper"],
          [[a.what, a.agrees, k, lab, a.claim.speed_kmh, sev, ex, lab in a.claim.top]
           for a in (rk,) + tuple(study.ranking_alternatives)
           for k, (lab, sev, ex) in enumerate(zip(a.order, a.severity, a.exposure_text), 1)])
    fgrid = np.logspace(0.0, math.log10(80.0), 121)
    w.csv("fig9_boundaries", ["frequency_hz"] + [
        f"reduced_comfort_{_exposure_text_h(T).replace(' ', '')}_m_s2"
        for T in ISO2631_1978_EXPOSURES_H],
        [[_num(f, ".8g")] + [_num(iso2631_1978_boundary(f, T, "reduced_comfort"), ".8g")
                             for T in ISO2631_1978_EXPOSURES_H] for f in fgrid])
    w.csv(FIGURE_STEMS["Fig 11b"], ["case", "output", "frequency_hz", "amplitude_m_s2",
                                    "phase_deg", "rms_m_s2"],
          [[lab, o, float(fk), float(abs(a)), float(np.degrees(np.angle(a))), r.rms_of(o)]
           for lab, r in ctx["fig11"].items() for o in r.outputs
           for fk, a in zip(r.frequencies_hz, r[o])])
    cm = ctx["cmap"]
    w.csv(FIGURE_STEMS["Comfort map"], ["case", "speed_kmh", "exposure_h", "relation",
                                        "limiting_band_hz", "a_w_m_s2"],
          [[lab, float(cm.speeds[j] * 3.6), float(cm.exposure_h[i, j]), str(cm.relation[i, j]),
            float(cm.limiting_band_hz[i, j]), float(cm.a_w[i, j])]
           for i, lab in enumerate(cm.labels) for j in range(len(cm.speeds))])
    w.csv("claims", ["number", "figure", "claim", "paper", "ours", "relative_difference",
                     "verdict", "explanation", "detail"],
          [[k, c.figure, c.claim, c.paper_value, c.ours_value,
            " ".join(map(repr, c.relative_difference))
            if isinstance(c.relative_difference, tuple) else c.relative_difference,
            c.verdict, c.explanation, c.detail] for k, c in enumerate(ctx["claims"], 1)])


# -------------------------------------------------------------- entry point
def _check_out_dir(out_dir) -> Path:
    if not isinstance(out_dir, (str, os.PathLike)):
        raise TypeError(f"out_dir must be a path, got {type(out_dir).__name__}")
    out = Path(out_dir)
    for parent in out.absolute().parents:  # the nearest existing folder above out_dir
        if parent.exists():
            if not parent.is_dir():
                raise ValueError(f"out_dir {str(out)!r}: {str(parent)!r} is a file, not a "
                                 f"folder, so nothing can be written under it")
            break
    if out.exists():
        if not out.is_dir():
            raise ValueError(f"out_dir {str(out)!r} exists and is not a directory")
        if any(out.iterdir()):
            raise ValueError(f"out_dir {str(out)!r} is not empty (results are never overwritten); "
                             f"delete it or give a new or empty folder")
    return out


def reproduce_paper(out_dir, params=None, coupling="paper", *,
                    progress: Callable[[int, int, str], object] | None = None,
                    command: str | None = None) -> PaperReport:
    """Regenerate every table and figure of the paper and write a comparison report.

    Parameters
    ----------
    out_dir : str or os.PathLike
        Output folder; it must not exist or be empty. It receives
        ``figures/*.png|svg``, ``data/*.csv``, ``report.md`` and
        ``report.html`` (see the module docstring).
    params : MotorcycleParameters, optional
        Default: the paper's set (:meth:`MotorcycleParameters.paper`).
    coupling : {"paper", "absolute"}
        Suspension coupling of Eq 10 (see :func:`~motocontrol.build_model`).
    progress : callable, optional
        ``progress(step, total, message)``, called as each stage starts
        with the number of stages done (0, 1, ..., strictly increasing) and
        finally with ``step == total`` when everything is in place.
    command : str, optional
        The command line that regenerates the report, quoted in it (the
        ``motocontrol paper`` command passes its own options). Default:
        ``motocontrol paper`` with the ``--coupling`` option if not
        ``"paper"`` and a ``--params FILE`` placeholder for a parameter set
        other than the paper's.

    Returns
    -------
    PaperReport

    Raises
    ------
    ValueError
        If ``out_dir`` exists and is not an empty directory (nothing is
        written), or for a bad ``coupling`` or parameter value.
    TypeError
        For a wrong argument type.

    Notes
    -----
    Everything is built in a temporary folder next to ``out_dir`` and moved
    into place only on success; on any error the temporary folder (and any
    parent folders this call created) is removed. The output is
    deterministic (byte-identical files for the same inputs).
    """
    import matplotlib

    from ..model import build_model
    from ..paper import fig9_study, fig11_cases, nonuniformity_cases
    from ..parameters import MotorcycleParameters
    from ..ride import comfort_map
    from ..units import kmh

    out = _check_out_dir(out_dir)
    if progress is not None and not callable(progress):
        raise TypeError(f"progress must be a callable progress(step, total, message) or None, "
                        f"got {type(progress).__name__}")
    if params is not None and not isinstance(params, MotorcycleParameters):
        raise TypeError(f"params must be a MotorcycleParameters or None, got "
                        f"{type(params).__name__}")
    model = build_model(params, coupling=coupling)  # validates coupling
    if command is None:
        command = "motocontrol paper"
        if not _is_paper_params(model.params):
            command += " --params FILE"
        if model.coupling != "paper":
            command += f" --coupling {model.coupling}"
    elif not isinstance(command, str) or not command.strip():
        raise TypeError(f"command must be a non-empty string or None, got {command!r}")

    stages = ["Table 1: modal analysis",
              f"Fig 2: saddle FRF with wheelbase filtering at {FIG2_SPEED_KMH:g} km/h",
              "Figs 6-8: time responses of the nonuniformity cases",
              "Fig 9: band RMS over the ISO 2631 reduced comfort boundaries",
              "Fig 11b: front suspension and front wheel spectra",
              "Comfort map over speed",
              "Drawing and saving figures",
              "Writing data, report.md and report.html"]
    total = len(stages)

    def step(i: int, message: str | None = None) -> None:
        if progress is not None:
            progress(i, total, message if message is not None else stages[i])

    # Folders this call creates above out_dir, removed again on failure.
    created: list[Path] = []
    parent = out.absolute().parent
    missing = []
    while not parent.exists():
        missing.append(parent)
        parent = parent.parent
    for d in reversed(missing):
        d.mkdir()
        created.append(d)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name or 'paper'}.tmp-", dir=out.absolute().parent))
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o777 & ~umask)  # mkdtemp makes it private (0700)
    try:
        rc = {"svg.hashsalt": "motocontrol-paper", "svg.fonttype": "path",
              "path.simplify": True, "figure.dpi": _DPI}
        with matplotlib.rc_context(rc):
            ctx = {"model": model}
            step(0)
            modes, ctx["table1"], ctx["table1_note"] = _table1(model)
            ctx["modes"] = modes
            ctx["decay"] = _slowest_decay(modes)
            step(1)
            ctx["fig2"] = _fig2(model, FIG2_SPEED_KMH)
            ctx["fig2_speed_kmh"] = FIG2_SPEED_KMH
            ctx["coupling_effect"] = _coupling_effect(model)
            step(2)
            cases = nonuniformity_cases(model.params)
            ctx["resp"] = _time_responses(model, cases)
            step(3)
            ctx["fig9"] = fig9_study(model, record_s=_FIG9_RECORD_S, dt=_FIG9_RECORD_STEP_S)
            step(4)
            ctx["fig11_cases"] = fig11_cases(model.params)
            ctx["fig11"] = _fig11(model, ctx["fig11_cases"])
            step(5)
            ctx["cases"] = cases
            ctx["cmap"] = comfort_map(model, {c.label: c.excitations for c in cases},
                                      kmh(np.array(COMFORT_MAP_SPEEDS_KMH)))
            ctx["antiresonance"] = _antiresonance(model, ctx["cmap"], cases)
            ctx["command"] = command
            claims = (_fig2_claims(ctx["fig2"], model) + _trend_claims(ctx["resp"], ctx["modes"])
                      + _fig9_claims(ctx["fig9"]) + _fig11_claims(ctx["fig11"]))
            ctx["claims"] = tuple(claims)
            ctx["params_text"] = _params_text(model.params)
            step(6)
            w = _Writer(tmp)
            plots = [("Fig 2", lambda: _plot_fig2(ctx["fig2"], model, ctx["coupling_effect"],
                                                  ctx["antiresonance"]))]
            plots += [(n, (lambda n=n: _plot_time(ctx["resp"], n, ctx["decay"])))
                      for n in ("Fig 6", "Fig 7", "Fig 8")]
            plots += [("Fig 9", lambda: _plot_fig9(ctx["fig9"])),
                      ("Fig 11b", lambda: _plot_fig11(ctx["fig11"], ctx["fig11_cases"])),
                      ("Comfort map", lambda: _plot_comfort_map(ctx["cmap"], cases))]
            for name, make in plots:
                w.figure(make(), FIGURE_STEMS[name])
            step(7)
            _write_data(w, ctx)
            final = sorted(w.files + ["report.md", "report.html"])
            ctx["files"] = final
            blocks = _document(ctx)
            w.text("report.md", _render_md(blocks))
            w.text("report.html", _render_html(
                blocks, w.png, "motocontrol: the paper reproduced"))
        files = tuple(sorted(w.files))
        # Move into place. out_dir was checked empty (or absent) above.
        if out.exists():
            out.rmdir()  # fails (OSError) if something appeared in it meanwhile
        os.replace(tmp, out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        for d in reversed(created):
            try:
                d.rmdir()
            except OSError:
                pass
        raise
    step(total, f"done: {len(files)} files in {out}")
    return PaperReport(out_dir=out, files=files, figures=dict(FIGURE_STEMS),
                       coupling=model.coupling, fig2_speed_kmh=FIG2_SPEED_KMH,
                       table1=ctx["table1"], fig9=ctx["fig9"].comparisons,
                       claims=ctx["claims"])
