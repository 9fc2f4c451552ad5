"""``motocontrol frf``: frequency responses, with the exact or Pade wheelbase delay."""

from __future__ import annotations

import argparse
import math

from ..limits import MAX_PADE_ORDER, MAX_PADE_SECTIONS, PADE_TOL
from .errors import UsageError
from .options import (add_model_options, add_out_option, build_cli_model, check_band_hz,
                      check_names, check_speed_kmh, speed_ms)
from .output import out_stage, paren, to_json, unit_suffix, write_csv, written

__all__ = ["add_arguments", "run",
           "MAX_POINTS", "MAX_BODE_CHANNELS", "MAX_PADE_STATES"]

NAME = "frf"
HELP = "frequency responses (Eq 16), with the exact or Pade wheelbase delay (Eq 19)"
DESCRIPTION = ("Frequency response of chosen outputs. With --speed the input is one road "
               "profile zg under the front tire that reaches the rear tire p/U later "
               "(Eq 19): --delay exact (default with --speed) evaluates "
               "H_f + H_r exp(-j w p/U) exactly, --delay pade uses an LTI model with a Pade "
               "delay on the rear input. --delay none (default without --speed) gives the "
               "plain FRF to each --input. Magnitudes are in output unit per input unit, "
               "phases in degrees (wrapped).")
EPILOG = ("examples:\n"
          "  motocontrol frf                                   # saddle accel. / zg_f\n"
          "  motocontrol frf --speed 80 --out fig2             # Fig 2 style, CSV + Bode\n"
          "  motocontrol frf --speed 80 --delay pade --pade-order 8 --json\n"
          "  motocontrol frf --output z_ddot --output mu_ddot --input zg_r --input zg_f\n"
          "  motocontrol frf --fmin 1 --fmax 30 --points 200 --output defl_f\n\n"
          "files in --out: frf.csv (frequency_hz, then per channel\n"
          "  <output>/<input>_magnitude_<unit>, e.g. z_saddle_ddot/zg_magnitude_m_s2_per_m, "
          "and\n  <output>/<input>_phase_deg), bode.png")

#: Most frequencies, so that a typo cannot exhaust the memory.
MAX_POINTS = 100_000
#: Most delay states, order x sections. The cost grows with the cube of the
#: states: 384 (6 x 64, the automatic choice's largest) takes about 2 s,
#: 512 about 3.5 s, 1280 (20 x 64) 40 s and 1200 (6 x 200) 44 s and 0.8 GB
#: for the default 500 points (measured on two cores); 1000 sections ran out
#: of memory after a minute.
MAX_PADE_STATES = 512
#: Most channels one Bode figure holds.
MAX_BODE_CHANNELS = 16


def add_arguments(p: argparse.ArgumentParser) -> None:
    """Add the options of ``motocontrol frf``.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.
    """
    add_model_options(p)
    p.add_argument("--output", action="append", metavar="NAME",
                   help="output name, repeatable (default z_saddle_ddot, the saddle vertical "
                        "acceleration of Fig 2; an unknown name lists the known ones)")
    p.add_argument("--input", action="append", metavar="NAME",
                   help="input name with --delay none, repeatable (default zg_f, the road "
                        "under the front tire; an unknown name lists the known ones)")
    p.add_argument("--fmin", type=float, default=0.5, help="lowest frequency [Hz] (default 0.5)")
    p.add_argument("--fmax", type=float, default=100.0,
                   help="highest frequency [Hz] (default 100)")
    p.add_argument("--points", type=int, default=500,
                   help="number of log-spaced frequencies (default 500)")
    p.add_argument("--speed", type=float, metavar="KMH",
                   help="forward speed [km/h] for the wheelbase delay p/U")
    p.add_argument("--delay", choices=("exact", "pade", "none"),
                   help="wheelbase delay: exact (Eq 19), pade, or none (default: exact with "
                        "--speed, none without)")
    p.add_argument("--pade-order", type=int, metavar="N",
                   help=f"Pade order per section with --delay pade, 1 to {MAX_PADE_ORDER} "
                        f"(default 6)")
    p.add_argument("--pade-sections", type=int, metavar="N",
                   help=f"cascaded Pade sections with --delay pade, 1 to {MAX_PADE_SECTIONS}, "
                        f"order x sections at most {MAX_PADE_STATES} (default: the fewest "
                        f"that keep the delay error within {PADE_TOL:g} over the band)")
    p.add_argument("--json", action="store_true", help="print the whole table as JSON")
    add_out_option(p, "frf.csv and bode.png")


def run(args: argparse.Namespace) -> int:
    """Compute, print and write the frequency responses.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed options.

    Returns
    -------
    int
        The exit status, 0.

    Raises
    ------
    UsageError
        For inconsistent or out-of-range options.

    See Also
    --------
    motocontrol.frequency.frf, motocontrol.wheelbase.wheelbase_frf,
    motocontrol.wheelbase.wheelbase_system : what is computed.
    """
    import numpy as np

    from ..signals import INPUT_UNITS, INPUTS, ROAD_INPUT, signal_unit

    stage = out_stage(args.out)
    fmin, fmax = check_band_hz(args.fmin, args.fmax)
    if not 2 <= args.points <= MAX_POINTS:
        raise UsageError(f"--points must be between 2 and {MAX_POINTS}, got {args.points}")
    if args.speed is not None:
        check_speed_kmh("--speed", args.speed)
    _check_pade_options(args)
    model = build_cli_model(args)
    outputs = check_names("--output", args.output or ["z_saddle_ddot"], model.outputs.names,
                          "output")
    delay = args.delay or ("exact" if args.speed is not None else "none")
    if delay == "none":
        if args.speed is not None:
            raise UsageError("--speed applies to the wheelbase delay only (--delay exact or "
                             "pade); with --delay none the inputs are independent")
        inputs = check_names("--input", args.input or ["zg_f"], INPUTS, "input")
    else:
        if args.speed is None:
            raise UsageError(f"--delay {delay} needs --speed KMH (the wheelbase delay is p/U)")
        if args.input:
            raise UsageError(f"--input does not apply with --delay {delay}: the input is the "
                             f"road profile '{ROAD_INPUT}' under the front tire, reaching the "
                             f"rear p/U later (use --delay none for chosen inputs)")
        inputs = (ROAD_INPUT,)
    n_channels = len(outputs) * len(inputs)
    if args.out is not None and n_channels > MAX_BODE_CHANNELS:
        raise UsageError(f"--out: the Bode plot holds at most {MAX_BODE_CHANNELS} channels, "
                         f"got {len(outputs)} outputs x {len(inputs)} inputs = {n_channels}; "
                         f"choose fewer (--json prints any number)")
    if delay != "pade" and (args.pade_order is not None or args.pade_sections is not None):
        raise UsageError("--pade-order and --pade-sections apply with --delay pade only")
    f = np.logspace(math.log10(fmin), math.log10(fmax), args.points)
    w = 2 * np.pi * f
    H, what, pade = _responses(model, w, outputs, inputs, delay, args)
    channels = []
    for a, o in enumerate(outputs):
        for b, i in enumerate(inputs):
            h = H[a, b]
            unit = f"{paren(signal_unit(o))}/{paren(INPUT_UNITS[i])}"
            channels.append({"output": o, "input": i, "unit": unit,
                             "magnitude": np.abs(h).tolist(),
                             "phase_deg": np.degrees(np.angle(h)).tolist()})
    doc = {"coupling": args.coupling, "delay": delay, "speed_kmh": args.speed, "pade": pade,
           "frequency_hz": f.tolist(), "channels": channels}
    with stage as out:
        if out.path is not None:
            header, cols = ["frequency_hz"], [f]
            for c in channels:
                per = (f"{unit_suffix(signal_unit(c['output']))}_per_"
                       f"{unit_suffix(INPUT_UNITS[c['input']])}")
                header += [f"{c['output']}/{c['input']}_magnitude_{per}",
                           f"{c['output']}/{c['input']}_phase_deg"]
                cols += [c["magnitude"], c["phase_deg"]]
            write_csv(out.file("frf.csv"), header, cols)
            _bode_png(H, w, inputs, outputs, f"Frequency response, {what.split(',')[0]} "
                                             f"[{args.coupling} coupling]", out.file("bode.png"))
    if args.json:
        print(to_json(doc))
    else:
        from .._text import text_table

        print(f"Frequency response {fmin:g}-{fmax:g} Hz, {args.points} log-spaced points; {what}")
        rows = []
        for c in channels:
            mag = np.asarray(c["magnitude"])
            k = int(np.argmax(mag))
            rows.append([f"{c['output']}/{c['input']}", c["unit"], f"{mag[k]:.4g}",
                         f"{f[k]:.3f}"])
        print(text_table(["channel", "unit", "peak |H|", "at [Hz]"], rows, right=(2, 3)))
        if args.out is None:
            print("(--json prints the full table; --out DIR writes frf.csv and bode.png)")
    written(args, stage, ["frf.csv", "bode.png"])
    return 0


def _check_pade_options(args: argparse.Namespace) -> None:
    """``--pade-order`` and ``--pade-sections`` within their bounds."""
    for option, value, top in (("--pade-order", args.pade_order, MAX_PADE_ORDER),
                               ("--pade-sections", args.pade_sections, MAX_PADE_SECTIONS)):
        if value is not None and not 1 <= value <= top:
            raise UsageError(f"{option} must be an integer from 1 to {top}, got {value}")
    if args.pade_order is not None and args.pade_sections is not None:
        states = args.pade_order * args.pade_sections
        if states > MAX_PADE_STATES:
            raise UsageError(f"--pade-order {args.pade_order} x --pade-sections "
                             f"{args.pade_sections} = {states} delay states, more than "
                             f"{MAX_PADE_STATES} (the cost grows with their cube); lower one "
                             f"of them, or use --delay exact")


def _responses(model, w, outputs, inputs, delay, args):
    """The responses H (outputs x inputs x frequencies), a description, the Pade summary."""
    import control
    import numpy as np

    from ..frequency import frf
    from ..wheelbase import pade_error, pade_sections, wheelbase_frf, wheelbase_system
    from ..signals import ROAD_INPUT

    if delay == "none":
        H = np.asarray(frf(model, w, outputs, inputs).frdata)
        return H, "no wheelbase delay (inputs independent)", None
    U = speed_ms("--speed", args.speed)
    if delay == "exact":
        H = np.asarray(wheelbase_frf(model, U, w, outputs).frdata)
        return H, f"exact wheelbase delay (Eq 19) at {args.speed:g} km/h", None
    order = 6 if args.pade_order is None else args.pade_order
    tau = model.params.p / U
    if args.pade_sections is None:  # the library's rule: fewest sections meeting PADE_TOL
        err = pade_sections(tau, w, PADE_TOL, order=order,
                           max_sections=min(MAX_PADE_SECTIONS, MAX_PADE_STATES // order))
        sections = err.sections
    else:
        sections = args.pade_sections
        err = pade_error(tau, w, order=order, sections=sections)
    sys_ = wheelbase_system(model, U, order, outputs, sections=sections)
    k = sys_.input_labels.index(ROAD_INPUT)
    road = control.ss(sys_.A, sys_.B[:, [k]], sys_.C, sys_.D[:, [k]])
    H = np.asarray(control.frequency_response(road, w, squeeze=False).frdata)
    pade = {"order": order, "sections": sections, "max_delay_error": err.max_error}
    what = (f"Pade wheelbase delay (order {order} x {sections} section(s)) at "
            f"{args.speed:g} km/h, max |exp(-j w p/U) - P(j w)| = {err.max_error:.3g} "
            f"over the band")
    return H, what, pade


def _bode_png(H, w, inputs, outputs, title, path) -> None:
    """The Bode plot of the responses, written as PNG."""
    import control

    from .._figures import bare_figure
    from ..plotting import frf_plot, save_figure

    frd = control.FrequencyResponseData(H, w, inputs=list(inputs), outputs=list(outputs),
                                        name="motocontrol")
    fig = bare_figure((max(8.0, 4.6 * len(inputs) + 1.0), 5.2 * len(outputs) + 1.0))
    frf_plot(frd, title=title, fig=fig)
    save_figure(fig, path, dpi=100)
