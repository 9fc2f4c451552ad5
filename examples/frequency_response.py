"""Frequency responses of the paper's motorcycle: Fig 2, Bode plots, pole-zero map.

Writes PNG figures to ``--out`` (default ``examples/output``) and prints the
Pade order that approximates the wheelbase delay p/U within a tolerance at
each of the paper's speeds. Runs headless (set ``MPLBACKEND=Agg`` on a
machine without a display)::

    python examples/frequency_response.py --out /tmp/figures
"""

from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

import motocontrol as mc
from motocontrol import plotting
from motocontrol.paper import PAPER_SPEEDS_KMH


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

    def save(fig, name):
        path = args.out / name
        fig.savefig(path, dpi=100)
        plt.close(fig)
        written.append(path)

    # Fig 2: saddle acceleration per road height, with (Eq 19, exact delay) and
    # without wheelbase filtering, and the Pade LTI version chosen above.
    U = mc.kmh(args.speed_kmh)
    pade = chosen.get(args.speed_kmh)
    save(plotting.fig2_plot(model, U, n_points=600,
                            pade_order=pade.order if pade else None,
                            pade_sections=pade.sections if pade else 1),
         "fig2_saddle_frf.png")

    # Bode of the bounce and pitch accelerations from each tire's ground input.
    save(plotting.bode_plot(model, ["z_ddot", "mu_ddot"], ["zg_r", "zg_f"],
                            freq_range_hz=(0.5, 100.0), n_points=600),
         "bode_ground_inputs.png")

    # Bode of the front actuator channel (what a suspension controller sees).
    save(plotting.bode_plot(model, ["z_susp_f_ddot", "defl_f"], ["u_f"],
                            freq_range_hz=(0.5, 100.0), n_points=600,
                            title="Front suspension actuator u_f: z_susp_f_ddot and defl_f"),
         "bode_front_actuator.png")

    # Poles of the 20-state system, zeros of the saddle channel from the front road.
    save(plotting.pole_zero_plot(model, "z_saddle_ddot", "zg_f"), "pole_zero.png")

    for path in written:
        print(f"wrote {path}")


if __name__ == "__main__":
    main()
