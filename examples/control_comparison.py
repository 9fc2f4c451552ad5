"""Passive vs skyhook, hybrid, LQR, H-infinity (closed form) and semi-active (simulated).

ISO 2631-1 Wk-weighted saddle a_w on ISO 8608 class B and C roads and under
the paper's front nonuniformities, RMS suspension travel, RMS dynamic tire
load relative to the static load, actuator force RMS, closed-loop poles.
The semi-active loop is nonlinear and is simulated (80 km/h only, to keep
the run short). Writes the table as CSV and a bar chart::

    python examples/control_comparison.py --out /tmp/figures
"""

from __future__ import annotations

import argparse
import csv
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

import motocontrol as mc
from motocontrol import control_design as cd


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=Path(__file__).resolve().parent / "output")
    args = ap.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)

    model = mc.build_model()
    loops = [cd.close_loop(model, cd.skyhook(2000.0)),
             cd.close_loop(model, cd.hybrid_hook(2000.0, 0.7)),
             cd.close_loop(model, cd.lqr_design(model).controller),
             cd.close_loop(model, cd.hinf_design(model).controller)]
    comp = cd.compare_controllers(model, loops)
    semi = cd.compare_controllers(
        model, [cd.semi_active_skyhook(model)], road_classes=("C",), speeds_kmh=(80.0,),
        nonuniformities={"z_e 2 mm": mc.Eccentricity(0.002, "front")}, road_length_m=100.0)
    rows = list(comp.rows) + [r for r in semi.rows if r.controller == "semi_active"]
    print(cd.Comparison(tuple(rows), comp.poles).table())
    print("\nslowest closed-loop pole per controller [1/s]:")
    for name, p in comp.poles.items():
        print(f"  {name:<10} {p.real.max():8.3f}")
    path = args.out / "control_comparison.csv"
    with path.open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["controller", "condition", "speed_kmh", "a_w_m_s2", "travel_rms_r_m",
                    "travel_rms_f_m", "tire_load_rms_r", "tire_load_rms_f", "force_rms_r_N",
                    "force_rms_f_N", "method"])
        for r in rows:
            w.writerow([r.controller, r.condition, r.speed_kmh, f"{r.a_w:.6g}",
                        *[f"{v:.6g}" for v in r.travel_rms + r.tire_load_rms + r.force_rms],
                        r.method])
    print(f"wrote {path}")

    names = ["passive"] + [lp.name for lp in loops]
    fig, ax = plt.subplots(1, 3, figsize=(13, 4))
    x = np.arange(3)
    for k, name in enumerate(names):
        sel = [comp.select(name, "ISO 8608 class C", v)[0] for v in (50.0, 80.0, 120.0)]
        off = (k - len(names) / 2) * 0.15
        ax[0].bar(x + off, [r.a_w for r in sel], 0.15, label=name)
        ax[1].bar(x + off, [1e3 * max(r.travel_rms) for r in sel], 0.15, label=name)
        ax[2].bar(x + off, [max(r.tire_load_rms) for r in sel], 0.15, label=name)
    for a, lab in zip(ax, ("Wk-weighted saddle a_w [m/s^2]", "max RMS suspension travel [mm]",
                           "max RMS dynamic tire load / static load [-]")):
        a.set_xticks(x, ["50 km/h", "80 km/h", "120 km/h"])
        a.set_ylabel(lab)
        a.set_title("ISO 8608 class C road")
    ax[0].legend(fontsize=8)
    fig.tight_layout()
    path = args.out / "control_comparison.png"
    fig.savefig(path, dpi=100)
    plt.close(fig)
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
