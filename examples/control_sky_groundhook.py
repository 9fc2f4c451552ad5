"""Skyhook, groundhook and hybrid suspension control composed with the model by name.

Each controller is a static python-control system reading plant signals
(``z_susp_r_dot``, ``defl_r_dot`` ...) and driving the actuators ``u_r``,
``u_f``; :func:`motocontrol.control.close_loop` joins it to the ride
model with :func:`control.interconnect`. Prints closed-form comfort, travel
and tire-load figures on an ISO 8608 class C road at 80 km/h, the wheel-hop
peak of the tire load with and without groundhook for both Eq 10 couplings,
and writes a Bode plot of the saddle acceleration and a pole-zero map::

    python examples/control_sky_groundhook.py --out /tmp/figures
"""

from __future__ import annotations

import argparse
from pathlib import Path

import control
import matplotlib.pyplot as plt
import numpy as np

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
    args = ap.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)

    model = mc.build_model()
    loops = [cd.passive_loop(model),
             cd.close_loop(model, cd.skyhook(2000.0)),
             cd.close_loop(model, cd.groundhook(500.0)),
             cd.close_loop(model, cd.hybrid_hook(2000.0, 0.7))]
    U = mc.kmh(80)
    print("ISO 8608 class C road at 80 km/h, closed form (exact wheelbase delay)")
    print(f"{'controller':<12} {'a_w [m/s^2]':>12} {'travel r/f [mm]':>16} {'force r/f [N]':>14}")
    for loop in loops:
        a_w = mc.road_response(loop, "C", U, ["z_saddle_ddot"], weighting="Wk").rms[0]
        r = mc.road_response(loop, "C", U, ["defl_r", "defl_f", "u_r", "u_f"]).rms
        print(f"{loop.name:<12} {a_w:12.3f} {1e3 * r[0]:7.1f}/{1e3 * r[1]:<8.1f} "
              f"{r[2]:6.0f}/{r[3]:<6.0f}")

    # Groundhook and the Eq 10 coupling: with coupling="paper" the wheel side
    # of the suspension is Z_W + Z_T; with "absolute" it is the wheel disc,
    # and the groundhook damps the wheel hop of the dynamic tire load.
    w = 2 * np.pi * np.linspace(10.0, 35.0, 500)
    for coupling in ("paper", "absolute"):
        m = mc.build_model(coupling=coupling)
        peaks = [control.frequency_response(lp.system["F_tire_f", "zg_f"], w).magnitude.max()
                 for lp in (cd.passive_loop(m), cd.close_loop(m, cd.groundhook(500.0)))]
        print(f"wheel-hop peak of |F_tire_f/zg_f|, coupling={coupling!r}: passive "
              f"{peaks[0] / 1e3:.0f} kN/m, groundhook {peaks[1] / 1e3:.0f} kN/m")

    fig = mc.plotting.frf_plot([lp.system for lp in loops], ["z_saddle_ddot"], ["zg_f"],
                               freq_range_hz=(0.5, 50.0), labels=[lp.name for lp in loops],
                               title="Saddle acceleration per unit front road "
                                     "displacement").figure
    save(fig, args.out / "control_hooks_bode.png")
    fig = mc.channel_pole_zero(loops[1].system, "z_saddle_ddot", "zg_f").plot(
        title="Skyhook closed loop: poles and zeros of z_saddle_ddot/zg_f").figure
    save(fig, args.out / "control_skyhook_pzmap.png")


if __name__ == "__main__":
    main()
