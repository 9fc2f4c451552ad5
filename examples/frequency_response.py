"""Frequency responses of the paper's motorcycle: Fig 2, FRF plots, pole-zero chart.

Writes PNG figures to ``--out`` (default ``examples/output``) and prints the
Pade order that approximates the wheelbase delay p/U within a tolerance at
each of the paper's speeds. Runs headless (set ``MPLBACKEND=Agg`` on a
machine without a display)::

    python examples/frequency_response.py --out /tmp/figures
"""

from __future__ import annotations

import argparse
from pathlib import Path

import control
import matplotlib.pyplot as plt
import numpy as np

import motocontrol as mc
from motocontrol import plotting
from motocontrol.paper import PAPER_SPEEDS_KMH
from motocontrol.polezero import channel_pole_zero


def pade_orders(model, band_hz, tol):
    """Lowest Pade order (and number of sections) per speed; prints a table."""
    omega = 2 * np.pi * np.linspace(band_hz[0], band_hz[1], 2000)
    print(f"Pade approximation of the wheelbase delay p/U (p = {model.params.p} m), "
          f"max |exp(-j w p/U) - P(j w)| <= {tol:g} over {band_hz[0]:g}-{band_hz[1]:g} Hz")
    print(f"{'U [km/h]':>9}  {'p/U [s]':>8}  {'sections':>8}  {'order':>5}  {'max error':>9}")
    chosen = {}
    for v in PAPER_SPEEDS_KMH:
        for sections in (1, 2, 4, 8):
            try:
                res = mc.select_pade_order(model, mc.kmh(v), omega, tol, sections=sections)
            except ValueError:
                continue  # no order up to 12 with this many sections: try more
            print(f"{v:9.0f}  {res.delay:8.4f}  {sections:8d}  {res.order:5d}  "
                  f"{res.max_error:9.2e}")
            chosen[v] = res
            break
        else:
            print(f"{v:9.0f}  no order up to 12 with up to 8 sections; use wheelbase_frf")
    return chosen


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=Path(__file__).resolve().parent / "output",
                    help="folder for the PNG figures (default: examples/output)")
    ap.add_argument("--speed-kmh", type=float, default=80.0,
                    help="forward speed of the Fig 2 plot [km/h] (default 80)")
    args = ap.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)

    model = mc.build_model()
    chosen = pade_orders(model, (0.5, 30.0), 1e-2)
    written = []

    def save(cplt, name):
        path, fig = args.out / name, cplt.figure
        mc.plotting.save_figure(fig, path, dpi=100)  # laid out once, drawn once
        plt.close(fig)
        written.append(path)

    # Fig 2: saddle acceleration per road height, with (Eq 19, exact delay p/U) and
    # without wheelbase filtering (front input only; both tires in phase), and the
    # Pade LTI version chosen above: four systems with the same channel z_saddle_ddot/zg.
    U = mc.kmh(args.speed_kmh)
    out = "z_saddle_ddot"
    w = 2 * np.pi * np.logspace(np.log10(0.5), 2, 600)
    H = mc.frf(model, w, [out], ["zg_r", "zg_f"]).frdata  # (1, 2, len(w)): H_r, H_f
    curves = [mc.wheelbase_frf(model, U, w, outputs=[out]),
              control.FrequencyResponseData(H[:, [1]], w, inputs=["zg"], outputs=[out]),
              control.FrequencyResponseData(H[:, [1]] + H[:, [0]], w, inputs=["zg"],
                                            outputs=[out])]
    labels = [f"with wheelbase filtering (Eq 19, exact delay p/U = {model.params.p / U:.4f} s)",
              "without: front input only (H_f)", "without: no delay (H_f + H_r)"]
    pade = chosen.get(args.speed_kmh)
    if pade:
        curves.append(mc.wheelbase_system(model, U, pade.order, outputs=[out],
                                          sections=pade.sections))
        labels.append(f"Pade LTI, order {pade.order} x {pade.sections} section(s)")
    cplt = plotting.frf_plot(curves, out, "zg", w, labels=labels, phase=False,
                             title=f"Saddle vertical acceleration per road height, with and "
                                   f"without wheelbase filtering\n(one road profile, "
                                   f"U = {args.speed_kmh:g} km/h)")
    if pade:
        cplt.lines[0, 0][-1].set_linestyle("--")
    save(cplt, "fig2_saddle_frf.png")

    # Bounce and pitch accelerations from each tire's ground input.
    save(plotting.frf_plot(model, ["z_ddot", "mu_ddot"], ["zg_r", "zg_f"],
                           freq_range_hz=(0.5, 100.0), n_points=600),
         "frf_ground_inputs.png")

    # The front actuator channel (what a suspension controller sees).
    save(plotting.frf_plot(model, ["z_susp_f_ddot", "defl_f"], ["u_f"],
                           freq_range_hz=(0.5, 100.0), n_points=600,
                           title="Front suspension actuator u_f: z_susp_f_ddot and defl_f"),
         "frf_front_actuator.png")

    # Poles of the 20-state system, zeros of the saddle channel from the front road:
    # the ground input cannot reach the torsional modes, whose decoupling zeros cancel.
    pz = channel_pole_zero(model, "z_saddle_ddot", "zg_f")
    print(f"\n{pz.channel}: {pz.poles.size} poles, {pz.zeros.size} zeros "
          f"({pz.n_origin} at the origin), {pz.n_cancelled} pole-cancelling zeros left out")
    save(pz.plot(), "pole_zero.png")

    for path in written:
        print(f"wrote {path}")


if __name__ == "__main__":
    main()
