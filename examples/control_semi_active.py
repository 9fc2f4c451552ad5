"""Semi-active (clipped skyhook) damper as a control.nlsys, on a random road.

The controllable damper can only dissipate: its force ``u = -c(t) defl'``
with ``c`` in ``[c_min, c_max]``. The loop is nonlinear, so it is simulated
with :func:`control.input_output_response` on a seeded ISO 8608 class C road
at 80 km/h and compared with the passive suspension and the ideal skyhook.
Writes the force against the deflection rate (all points in the dissipative
quadrants), the saddle acceleration and its power spectral density (Welch;
a nonlinear loop has no transfer function to draw a Bode plot of)::

    python examples/control_semi_active.py --out /tmp/figures
"""

from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
from scipy import signal

import motocontrol as mc
from motocontrol import control as cd


def save(fig, path: Path) -> None:
    """Write ``fig`` to ``path`` as a PNG (100 dpi) and close it."""
    mc.plotting.save_figure(fig, path, dpi=100)  # laid out once, drawn once
    plt.close(fig)
    print(f"wrote {path}")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=Path(__file__).resolve().parent / "output")
    ap.add_argument("--duration", type=float, default=3.0, help="simulated time [s]")
    args = ap.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)

    model = mc.build_model()
    U = mc.kmh(80)
    road = mc.standards.road_profile("C", 200.0, 0.05, seed=11)
    dt = 1e-3
    t = np.arange(0.0, args.duration, dt)
    outs = ["z_saddle_ddot", "defl_f_dot", "u_f", "defl_r_dot", "u_r"]
    loops = [cd.passive_loop(model), cd.close_loop(model, cd.skyhook(2500.0)),
             cd.semi_active_skyhook(model, c_sky=2500.0, c_min=100.0, c_max=3000.0)]
    res = {lp.name: cd.simulate_closed_loop(lp, road, U, t, outputs=outs) for lp in loops}
    late = t >= 1.0
    print(f"class C road, 80 km/h, {args.duration:g} s simulated (first 1 s discarded)")
    for name, r in res.items():
        a = r.outputs[0][late]
        a_w = mc.standards.weighted_rms(a, 1 / dt, "Wk", periodic=False)
        power = r.outputs[2] * r.outputs[1] + r.outputs[4] * r.outputs[3]
        print(f"  {name:<12} a_w = {a_w:.3f} m/s^2, largest power into the suspension "
              f"{power.max() + 0.0:9.3g} W")

    sa = res["semi_active"].outputs
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.2))
    ax[0].plot(sa[1], sa[2], ".", ms=2, label="front")
    ax[0].plot(sa[3], sa[4], ".", ms=2, label="rear")
    ax[0].axhline(0, color="k", lw=0.5)
    ax[0].axvline(0, color="k", lw=0.5)
    ax[0].set_xlabel("suspension deflection rate [m/s]")
    ax[0].set_ylabel("semi-active force u [N]")
    ax[0].set_title("Clipped skyhook: force opposes the deflection rate")
    ax[0].legend()
    for name, r in res.items():
        ax[1].plot(t, r.outputs[0], lw=0.8, label=name)
    ax[1].set_xlabel("time [s]")
    ax[1].set_ylabel("saddle vertical acceleration [m/s^2]")
    ax[1].set_title("ISO 8608 class C road at 80 km/h")
    ax[1].legend()
    shown = []
    for name, r in res.items():
        f, psd = signal.welch(r.outputs[0][late], fs=1 / dt, nperseg=min(1024, int(late.sum())))
        ax[2].semilogy(f, psd, lw=1.0, label=name)
        shown.append(psd[(f > 0) & (f <= 40.0)])
    ax[2].set_xlim(0.0, 40.0)
    ax[2].set_ylim(0.5 * min(p.min() for p in shown), 2.0 * max(p.max() for p in shown))
    ax[2].set_xlabel("frequency [Hz]")
    ax[2].set_ylabel("PSD of saddle acceleration [(m/s^2)^2/Hz]")
    ax[2].set_title("Welch estimate, first 1 s discarded")
    ax[2].grid(True, which="both", alpha=0.3)
    ax[2].legend()
    fig.tight_layout()
    save(fig, args.out / "control_semi_active.png")


if __name__ == "__main__":
    main()
