"""The paper's nonuniformity studies: Figs 6-8 time responses and the Fig 11b spectra.

Figs 6-8: sprung-mass acceleration z_ddot of the front-tire cases (mass
imbalance 100/200 g, eccentricity 1/2 mm, out-of-roundness a = 1.005/1.01 R_f)
at 50, 80 and 120 km/h, by ``control.forced_response`` from rest (the paper's
zero tire damping: the start-up transient of the vertical modes decays
through the suspension dampers, slowest with the bounce mode, time constant
1/(zeta omega_n) of about 0.5 s). Fig 11b: front-suspension (Eq 33,
linearized) and front-wheel acceleration line spectra of a 2 mm front
eccentricity with and without a 180 g imbalance at 80 km/h, from the exact
steady state, and their time responses from rest. Also prints the
steady-state RMS of z_ddot per case and speed.

Writes PNG figures to ``--out`` (default ``examples/output``)::

    python examples/nonuniformity_time_responses.py --out /tmp/figures
"""

from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

import motocontrol as mc
from motocontrol import plotting
from motocontrol.paper import FIG11_SPEED_KMH, PAPER_SPEEDS_KMH, fig11_cases, nonuniformity_cases

FIGURES = {"Fig 6": "mass imbalance", "Fig 7": "eccentricity", "Fig 8": "out-of-roundness"}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=Path(__file__).resolve().parent / "output",
                    help="folder for the PNG figures (default: examples/output)")
    ap.add_argument("--duration", type=float, default=1.0,
                    help="simulated time [s] (default 1)")
    args = ap.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)

    model = mc.build_model()
    cases = nonuniformity_cases(model.params)
    # Step well below the period of the fastest line (out-of-roundness at
    # 120 km/h: 2 U/R_f = 30 Hz, with its higher even harmonics).
    t = np.arange(0.0, args.duration, 2e-4)
    written = []

    def save(cplt, name):
        path, fig = args.out / name, cplt.figure
        mc.plotting.save_figure(fig, path, dpi=100)  # laid out once, drawn once
        plt.close(fig)
        written.append(path)

    print("Steady-state RMS of z_ddot [m/s^2] (exact, no time stepping)")
    print(f"{'case':<16}" + "".join(f"{v:>12.0f} km/h" for v in PAPER_SPEEDS_KMH))
    for figure, what in FIGURES.items():
        fig_cases = [c for c in cases if c.figure == figure]
        for case in fig_cases:
            rms = [mc.steady_state(model, case.excitations, mc.kmh(v),
                                   outputs=["z_ddot"]).rms_of("z_ddot")
                   for v in PAPER_SPEEDS_KMH]
            print(f"{case.label:<16}" + "".join(f"{r:17.4f}" for r in rms))
        # One panel per speed, both magnitudes of the nonuniformity in each.
        responses, labels, panels = [], [], []
        for v in PAPER_SPEEDS_KMH:
            for case in fig_cases:
                responses.append(mc.simulate(model, case.excitations, mc.kmh(v), t,
                                             outputs=["z_ddot"]))
                labels.append(case.label)
                panels.append(f"U = {v:g} km/h")
        save(plotting.time_overlay_plot(
            responses, "z_ddot", labels=labels, panels=panels,
            title=f"{figure}: sprung-mass acceleration, front tire {what}\n"
                  f"(forced response from rest, paper's zero tire damping)"),
            f"{figure.lower().replace(' ', '')}_{what.replace(' ', '_')}.png")

    outs = ["z_susp_f_ddot", "z_wf_ddot"]
    U = mc.kmh(FIG11_SPEED_KMH)
    spectra = {label: mc.steady_state(model, ex, U, outputs=outs)
               for label, ex in ((c.label, c.excitations) for c in fig11_cases(model.params))}
    print(f"\nFig 11b at {FIG11_SPEED_KMH:g} km/h: RMS [m/s^2]")
    for label, r in spectra.items():
        print(f"  {label:<32} " + "  ".join(f"{o} {r.rms_of(o):.3f}" for o in outs))
    # Fig 11b: the three cases share the once-per-revolution line, drawn side by side;
    # the axis runs to twice the highest line so the lines sit mid-axis.
    top = max(float(r.frequencies_hz.max()) for r in spectra.values())
    save(plotting.line_spectrum_plot(
        spectra, outs, freq_max_hz=2 * top,
        ylabels=["front suspension\nacceleration", "front wheel\nacceleration"],
        title=f"Fig 11b: front suspension and front wheel acceleration spectra at "
              f"U = {FIG11_SPEED_KMH:g} km/h\n(exact steady state, one stem per harmonic)"),
        "fig11b_spectra.png")
    cases11 = fig11_cases(model.params)
    for out, what in (("z_wf_ddot", "front wheel"), ("z_susp_f_ddot", "front suspension")):
        save(plotting.time_overlay_plot(
            [mc.simulate(model, c.excitations, U, t, outputs=[out]) for c in cases11], out,
            labels=[c.label for c in cases11], time_range=(0.6 * t[-1], t[-1]),
            title=f"Fig 11 case at {FIG11_SPEED_KMH:g} km/h: {what} vertical acceleration\n"
                  f"(forced response from rest, paper's zero tire damping; last 40 % of "
                  f"the record, after the start-up transient)"),
            f"fig11_time_{out}.png")

    for path in written:
        print(f"wrote {path}")


if __name__ == "__main__":
    main()
