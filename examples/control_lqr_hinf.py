"""LQR (full state, Wk-weighted comfort) and output-feedback H-infinity designs.

* :func:`motocontrol.control.lqr_design`: ``control.lqr`` on the ride
  states (taken relative to the road, so a constant road height needs no
  force) and an ISO 2631-1 Wk filter on the saddle acceleration, weights on
  comfort, suspension travel, tire load and force;
* :func:`motocontrol.control.hinf_design`: ``control.hinfsyn``
  (slycot) from suspension deflections and sprung-mass accelerations, with a
  Wk comfort objective; the delivered controller is the sub-optimal one at
  1.05 times the optimal gamma (the optimal one is near-singular).

Prints the designs' figures on a class C road at 80 km/h and writes the
saddle-acceleration Bode plot and the closed-loop pole maps::

    python examples/control_lqr_hinf.py --out /tmp/figures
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
    lqr = cd.lqr_design(model)
    hinf = cd.hinf_design(model)
    w = np.concatenate(([0.0], np.logspace(-4, 4, 4000)))
    sv = np.linalg.svd(np.moveaxis(control.frequency_response(
        hinf.weighted_closed_loop, w).complex, -1, 0), compute_uv=False)[:, 0]
    print(f"H-infinity: optimal gamma {hinf.gamma_optimal:.4f} (hinfsyn); delivered controller "
          f"for gamma = {hinf.gamma:.4f} achieves {sv.max():.4f} on a frequency grid; order "
          f"{hinf.controller.nstates}, {'stable' if hinf.controller_stable else 'UNSTABLE'}, "
          f"fastest controller pole {np.abs(hinf.controller.poles()).max():.3g} rad/s")
    print(f"LQR: gain {lqr.K.shape}, design-model poles slowest "
          f"{lqr.closed_loop_poles.real.max():.3f} 1/s")
    loops = [cd.passive_loop(model), cd.close_loop(model, lqr.controller),
             cd.close_loop(model, hinf.controller)]
    U = mc.kmh(80)
    for loop in loops:
        a_w = mc.road_response(loop, "C", U, ["z_saddle_ddot"], weighting="Wk").rms[0]
        r = mc.road_response(loop, "C", U, ["defl_r", "defl_f", "u_r", "u_f"]).rms
        print(f"  {loop.name:<8} a_w = {a_w:.3f} m/s^2, travel {1e3 * r[0]:.1f}/{1e3 * r[1]:.1f} mm, "
              f"force {r[2]:.0f}/{r[3]:.0f} N (class C, 80 km/h)")
    fig = mc.plotting.frf_plot([lp.system for lp in loops], ["z_saddle_ddot"], ["zg_f"],
                               freq_range_hz=(0.5, 50.0), labels=[lp.name for lp in loops],
                               title="Saddle acceleration per unit front road "
                                     "displacement").figure
    save(fig, args.out / "control_lqr_hinf_bode.png")
    for loop in loops[1:]:
        fig = mc.channel_pole_zero(loop.system).plot(
            title=f"{loop.name} closed loop: poles").figure
        save(fig, args.out / f"control_{loop.name}_poles.png")


if __name__ == "__main__":
    main()
