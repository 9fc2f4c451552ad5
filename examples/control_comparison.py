"""Passive vs skyhook, groundhook, hybrid, LQR, H-infinity (closed form) and semi-active.

ISO 2631-1 Wk-weighted saddle a_w on ISO 8608 class B and C roads at 50, 80
and 120 km/h and under the paper's six front nonuniformities, RMS suspension
travel, RMS dynamic tire load relative to the static load, the share of time
a tire would leave the road, actuator force RMS and closed-loop poles.

The linear loops are evaluated in closed form over the whole grid. The
semi-active loop is nonlinear and is simulated, next to a passive suspension
simulated on the same road and records (a like-for-like baseline); by
default at 80 km/h only, to keep the run short (``--all-speeds`` for the
whole grid, a few minutes). Prints a summary of the saddle a_w per
controller and condition and the closed-loop poles; writes every row as CSV
(``Comparison.to_pandas()``), grouped bar charts (``Comparison.plot()``), a
Bode plot of the saddle acceleration per controller and a pole-zero map per
controller::

    python examples/control_comparison.py --out /tmp/figures
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import matplotlib.pyplot as plt

import motocontrol as mc
from motocontrol import control as cd

SPEEDS = (50.0, 80.0, 120.0)


def save(fig, path: Path) -> None:
    """Write ``fig`` to ``path`` as a PNG (100 dpi) and close it."""
    mc.plotting.save_figure(fig, path, dpi=100)  # laid out once, drawn once
    plt.close(fig)
    print(f"wrote {path}")


def write_csv(comp: cd.Comparison, path: Path) -> None:
    comp.to_pandas().to_csv(path, index=False, float_format="%.6g")
    print(f"{len(comp.rows)} rows")
    print(f"wrote {path}")


def report_progress(step: int, total: int, message: str) -> None:
    if message.endswith("(simulation)"):  # the slow rows; closed-form ones take milliseconds
        print(f"  [{step + 1}/{total}] {message}", file=sys.stderr, flush=True)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=Path(__file__).resolve().parent / "output")
    ap.add_argument("--all-speeds", action="store_true",
                    help="simulate the semi-active loop at 50, 80 and 120 km/h (slow)")
    args = ap.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)

    model = mc.build_model()
    cases = mc.paper.nonuniformity_cases(model.params)   # Figs 6-8: the six front cases
    loops = [cd.close_loop(model, cd.skyhook(2000.0)),
             cd.close_loop(model, cd.groundhook(500.0)),
             cd.close_loop(model, cd.hybrid_hook(2000.0, 0.7)),
             cd.close_loop(model, cd.lqr_design(model).controller),
             cd.close_loop(model, cd.hinf_design(model).controller)]
    comp = cd.compare_controllers(model, loops, speeds_kmh=SPEEDS, nonuniformities=cases)
    df = comp.to_pandas()
    names = ["passive"] + [lp.name for lp in loops]
    print("Linear loops, closed form (exact wheelbase delay, exact steady state): "
          "Wk-weighted saddle a_w [m/s^2] at 80 km/h")
    at80 = df[df.speed_kmh == 80.0].pivot_table("a_w_m_s2", "condition", "controller",
                                                sort=False)[names]
    print(at80.round(3).to_string())
    print("\nClosed-loop poles:")
    print(comp.poles_table())
    write_csv(comp, args.out / "control_comparison.csv")

    print("\nSemi-active (clipped skyhook) against the passive suspension, both simulated "
          "(100 m road; nonuniformities 2 s, first 1 s discarded):")
    semi = cd.compare_controllers(model, [cd.semi_active_skyhook(model)],
                                  speeds_kmh=SPEEDS if args.all_speeds else (80.0,),
                                  nonuniformities=cases, road_length_m=100.0,
                                  progress=report_progress)
    sim = cd.Comparison(tuple(semi.select(method="simulation")), {})
    print(sim.table())
    write_csv(sim, args.out / "control_comparison_semi_active.csv")

    cp = comp.plot(["a_w", "travel", "tire_load"], conditions=["ISO 8608 class C"],
                   title="Suspension controllers against the passive suspension: ISO 8608 "
                         "class C road (closed form)")
    for ax in cp.axes[2]:
        ax.axhline(1 / 3, color="0.3", ls="--", lw=0.8)
    cp.axes[2, 0].annotate("1/3: a 3-sigma trough lifts the tire", (-0.4, 1 / 3),
                           xytext=(0, 3), textcoords="offset points", fontsize=8)
    save(cp.figure, args.out / "control_comparison.png")
    cp = comp.plot("a_w", speeds_kmh=(80.0,), conditions=[c.label for c in cases],
                   figsize=(11.0, 4.5),
                   title="Wk-weighted saddle a_w under the paper's nonuniformities at 80 km/h "
                         "(exact steady state)")
    save(cp.figure, args.out / "control_comparison_nonuniformities.png")

    linear = [cd.passive_loop(model)] + loops
    fig = mc.plotting.frf_plot([lp.system for lp in linear], ["z_saddle_ddot"], ["zg_f"],
                               freq_range_hz=(0.3, 60.0), labels=[lp.name for lp in linear],
                               phase=False,
                               title="Saddle vertical acceleration per unit front road "
                                     "height, per controller").figure.figure
    save(fig, args.out / "control_comparison_bode.png")
    for lp in linear:
        fig = mc.channel_pole_zero(lp.system, "z_saddle_ddot", "zg_f").plot(
            title=f"{lp.name}: closed-loop poles and zeros of z_saddle_ddot/zg_f").figure
        save(fig, args.out / f"control_comparison_pzmap_{lp.name}.png")


if __name__ == "__main__":
    main()
