"""Passive vs skyhook, groundhook, hybrid, LQR, H-infinity (closed form) and semi-active.

ISO 2631-1 Wk-weighted saddle a_w on ISO 8608 class B and C roads at 50, 80
and 120 km/h and under the paper's six front nonuniformities, RMS suspension
travel, RMS dynamic tire load relative to the static load, the share of time
a tire would leave the road, actuator force RMS and closed-loop poles.

The linear loops are evaluated in closed form over the whole grid. The
semi-active loop is nonlinear and is simulated, next to a passive suspension
simulated on the same road and records (a like-for-like baseline); by
default at 80 km/h only, to keep the run short (``--all-speeds`` for the
whole grid, a few minutes). Writes the tables as CSV, a bar chart, a Bode
plot of the saddle acceleration per controller and a pole-zero map per
controller::

    python examples/control_comparison.py --out /tmp/figures
"""

from __future__ import annotations

import argparse
import csv
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

import motocontrol as mc
from motocontrol import control as cd

SPEEDS = (50.0, 80.0, 120.0)


def write_csv(path: Path, rows) -> None:
    with path.open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["controller", "condition", "speed_kmh", "a_w_m_s2", "travel_rms_r_m",
                    "travel_rms_f_m", "tire_load_rms_r", "tire_load_rms_f", "lift_off_r",
                    "lift_off_f", "force_rms_r_N", "force_rms_f_N", "method"])
        for r in rows:
            w.writerow([r.controller, r.condition, r.speed_kmh, f"{r.a_w:.6g}",
                        *[f"{v:.6g}" for v in r.travel_rms + r.tire_load_rms + r.contact_loss
                          + r.force_rms], r.method])
    print(f"wrote {path}")


def save(fig, path: Path) -> None:
    fig.savefig(path, dpi=100)
    plt.close(fig)
    print(f"wrote {path}")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=Path(__file__).resolve().parent / "output")
    ap.add_argument("--all-speeds", action="store_true",
                    help="simulate the semi-active loop at 50, 80 and 120 km/h (slow)")
    args = ap.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)

    model = mc.build_model()
    loops = [cd.close_loop(model, cd.skyhook(2000.0)),
             cd.close_loop(model, cd.groundhook(500.0)),
             cd.close_loop(model, cd.hybrid_hook(2000.0, 0.7)),
             cd.close_loop(model, cd.lqr_design(model).controller),
             cd.close_loop(model, cd.hinf_design(model).controller)]
    comp = cd.compare_controllers(model, loops)
    print("Linear loops, closed form (exact wheelbase delay, exact steady state):")
    print(comp.table())
    print("\nClosed-loop poles:")
    print(comp.poles_table())
    write_csv(args.out / "control_comparison.csv", comp.rows)

    semi = cd.compare_controllers(model, [cd.semi_active_skyhook(model)],
                                  speeds_kmh=SPEEDS if args.all_speeds else (80.0,),
                                  road_length_m=100.0)
    sim_rows = semi.select(method="simulation")
    print("\nSemi-active (clipped skyhook) against the passive suspension, both simulated "
          "(100 m road; nonuniformities 2 s, first 1 s discarded):")
    print(cd.Comparison(tuple(sim_rows), {}).table())
    write_csv(args.out / "control_comparison_semi_active.csv", sim_rows)

    names = ["passive"] + [lp.name for lp in loops]
    width = 0.8 / len(names)
    fig, ax = plt.subplots(1, 3, figsize=(14, 4.4))
    x = np.arange(len(SPEEDS))
    for k, name in enumerate(names):
        sel = [comp.select(name, "ISO 8608 class C", v)[0] for v in SPEEDS]
        off = (k - (len(names) - 1) / 2) * width
        ax[0].bar(x + off, [r.a_w for r in sel], width, label=name)
        ax[1].bar(x + off, [1e3 * max(r.travel_rms) for r in sel], width, label=name)
        ax[2].bar(x + off, [max(r.tire_load_rms) for r in sel], width, label=name)
    for a, lab in zip(ax, ("Wk-weighted saddle a_w [m/s^2]", "larger RMS suspension travel [mm]",
                           "larger RMS dynamic tire load / static load [-]")):
        a.set_xticks(x, [f"{v:.0f} km/h" for v in SPEEDS])
        a.set_ylabel(lab)
        a.set_title("ISO 8608 class C road (closed form)", fontsize="medium")
    ax[2].axhline(1 / 3, color="0.3", ls="--", lw=0.8)
    ax[2].annotate("1/3: a 3-sigma trough lifts the tire", (x[0] - 0.4, 1 / 3),
                   xytext=(0, 3), textcoords="offset points", fontsize=8)
    ax[0].legend(fontsize=8)
    fig.suptitle("Suspension controllers against the passive suspension")
    fig.tight_layout()
    save(fig, args.out / "control_comparison.png")

    linear = [cd.passive_loop(model)] + loops
    fig = mc.plotting.bode_plot([lp.system for lp in linear], ["z_saddle_ddot"], ["zg_f"],
                       freq_range_hz=(0.3, 60.0), labels=[lp.name for lp in linear],
                       phase=False,
                       title="Saddle vertical acceleration per unit front road height, "
                             "per controller")
    save(fig, args.out / "control_comparison_bode.png")
    for lp in linear:
        fig = mc.plotting.pole_zero_plot(lp.system, "z_saddle_ddot", "zg_f",
                                title=f"{lp.name}: closed-loop poles and zeros of "
                                      f"z_saddle_ddot/zg_f")
        save(fig, args.out / f"control_comparison_pzmap_{lp.name}.png")


if __name__ == "__main__":
    main()
