"""``motocontrol simulate``: forced time responses to nonuniformities or a road."""

from __future__ import annotations

import argparse
import math

from .errors import UsageError
from .options import (STUDY_EPILOG, add_excitation_options, add_model_options, add_out_option,
                      build_cli_model, build_excitations, check_names, excitation_specs, positive,
                      speed_ms)
from .output import out_stage, to_json, with_unit, write_csv, written

__all__ = ["add_arguments", "run",
           "MAX_TIME_POINTS", "STEPS_PER_PERIOD"]

NAME = "simulate"
HELP = "forced time response to nonuniformities or a road (CSV and a plot)"
DESCRIPTION = ("Time response from rest (exact for inputs linear between samples, as "
               "control.forced_response) to tire nonuniformities "
               "and/or an ISO 8608 road at a forward speed. Prints the RMS of each output "
               "over the last half of the record next to the exact steady-state RMS (no "
               "time stepping) for periodic excitations. With the paper's zero tire damping "
               "the tire modes decay slowly, so the two differ by what is left of the "
               "start-up transient.")
EPILOG = ("examples:\n"
          "  motocontrol simulate --eccentricity 0.002 --speed 80\n"
          "  motocontrol simulate --imbalance 0.2 --speed 120 --output z_ddot "
          "--output z_wf_ddot --out imb\n"
          "  motocontrol simulate --eccentricity 0.002 --imbalance 0.18:front:3.1416 "
          "--speed 80 --json\n"
          "  motocontrol simulate --out-of-roundness 1.01R:R --speed 50 --duration 4\n"
          "  motocontrol simulate --road C --seed 1 --speed 80 --output z_saddle_ddot\n"
          "  motocontrol simulate --study my_study.toml --out run1\n\n"
          "files in --out: simulate.csv (time_s, then one column per output named with "
          "its unit,\n  e.g. z_ddot_m_s2), simulate.png\n" + STUDY_EPILOG)

#: Most time points, so that a typo cannot exhaust the memory.
MAX_TIME_POINTS = 2_000_000
#: Required time steps per period of the fastest excitation line.
STEPS_PER_PERIOD = 10


def add_arguments(p: argparse.ArgumentParser) -> None:
    """Add the options of ``motocontrol simulate``.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.
    """
    add_model_options(p)
    add_excitation_options(p, road=True)
    p.add_argument("--speed", type=float, metavar="KMH", help="forward speed [km/h]")
    p.add_argument("--duration", type=float, metavar="S", help="simulated time [s] (default 2)")
    p.add_argument("--dt", type=float, metavar="S", help="time step [s] (default 5e-4)")
    p.add_argument("--output", action="append", metavar="NAME",
                   help="output name, repeatable (default z_ddot, the sprung-mass acceleration)")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    add_out_option(p, "simulate.csv and simulate.png")


def run(args: argparse.Namespace) -> int:
    """Simulate, print the RMS summary and write the record.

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
        For missing or inconsistent options.

    See Also
    --------
    motocontrol.simulation.simulate, motocontrol.simulation.steady_state :
        what is computed.
    """
    import numpy as np

    from ..signals import signal_unit
    from ..simulation import simulate, steady_state

    stage = out_stage(args.out)
    model = build_cli_model(args)
    specs, study = excitation_specs(args, allow_road=True)
    if not specs:
        raise UsageError("no excitation: give --imbalance, --eccentricity, --out-of-roundness, "
                         "--road or a --study file with [[excitation]] tables")
    speed_kmh, U = _speed(args, study)
    duration = _pick(args.duration, study, "duration", 2.0, "s")
    dt = _pick(args.dt, study, "dt", 5e-4, "s")
    outputs = args.output or (study.outputs if study and study.outputs else ["z_ddot"])
    option = "--output" if args.output or study is None else f"outputs in {args.study}"
    outputs = check_names(option, outputs, model.outputs.names, "output")
    n = _time_points(duration, dt)
    built = build_excitations(specs, model.params, U, duration)
    excitations = [e for e, _ in built]
    descriptions = [d for _, d in built]
    _check_step(dt, _fastest_line_hz(excitations, model.params, U), speed_kmh)
    t = dt * np.arange(n)
    res = simulate(model, excitations, U, t, outputs=list(outputs))
    y = np.asarray(res.outputs)
    periodic = all(s.periodic for s in specs)
    steady = steady_state(model, excitations, U, outputs=list(outputs)) if periodic else None
    rows = _rms_rows(t, y, outputs, steady)
    doc = {"coupling": args.coupling, "speed_kmh": float(speed_kmh), "duration_s": duration,
           "dt_s": dt, "description": study.description if study else None,
           "excitations": descriptions, "outputs": rows}
    with stage as out:
        if out.path is not None:
            write_csv(out.file("simulate.csv"),
                      ["time_s"] + [with_unit(o, signal_unit(o)) for o in outputs],
                      [t] + [y[k] for k in range(len(outputs))])
            _time_plot(t, y, outputs, descriptions, speed_kmh, args.coupling,
                       out.file("simulate.png"))
    if args.json:
        print(to_json(doc))
    else:
        _print_summary(doc, speed_kmh, duration, dt, n, periodic)
    written(args, stage, ["simulate.csv", "simulate.png"])
    return 0


def _speed(args, study):
    """The forward speed [km/h] of the option or the study file, and in m/s, checked."""
    speed_kmh = args.speed if args.speed is not None else (study and study.speed_kmh)
    if speed_kmh is None:
        raise UsageError("give --speed KMH (or speed_kmh in the --study file)")
    where = "--speed" if args.speed is not None else f"speed_kmh in {args.study}"
    return speed_kmh, speed_ms(where, speed_kmh)


def _time_points(duration, dt) -> int:
    """The number of time points of the record, at least 3 and at most MAX_TIME_POINTS."""
    n = int(round(duration / dt)) + 1
    if n < 3:
        raise UsageError(f"duration {duration:g} s with dt {dt:g} s gives {n} time points; "
                         f"need at least 3")
    if n > MAX_TIME_POINTS:
        raise UsageError(f"duration {duration:g} s with dt {dt:g} s gives {n} time points; at "
                         f"most {MAX_TIME_POINTS} (raise dt or shorten the duration)")
    return n


def _check_step(dt, f_top, speed_kmh) -> None:
    """Refuse a time step of fewer than STEPS_PER_PERIOD per period of the fastest line."""
    if dt > 1.0 / (STEPS_PER_PERIOD * f_top):
        raise UsageError(
            f"time step dt {dt:g} s is too coarse for the fastest excitation ({f_top:.4g} Hz at "
            f"{speed_kmh:g} km/h): use dt <= {1.0 / (STEPS_PER_PERIOD * f_top):.3g} s "
            f"({STEPS_PER_PERIOD} steps per period)")


def _rms_rows(t, y, outputs, steady) -> list:
    """Per output: the RMS over the last half, the steady-state RMS, their difference, the peak."""
    import numpy as np

    from ..signals import signal_unit

    late = t >= 0.5 * t[-1]
    rows = []
    for k, o in enumerate(outputs):
        rms_late = float(np.sqrt(np.mean(y[k, late] ** 2)))
        ss = None if steady is None else steady.rms_of(o)
        rel = None if not ss else (rms_late - ss) / ss
        rows.append({"output": o, "unit": signal_unit(o),
                     "rms_last_half": rms_late, "steady_state_rms": ss,
                     "relative_difference": rel, "peak": float(np.max(np.abs(y[k])))})
    return rows


def _print_summary(doc, speed_kmh, duration, dt, n, periodic) -> None:
    """The summary as text: the record, the RMS table and what the steady-state RMS is."""
    from .._text import text_table

    if doc["description"]:
        print(doc["description"])
    print(f"Forced response at {speed_kmh:g} km/h, {duration:g} s with dt {dt:g} s "
          f"({n} points), from rest: " + "; ".join(doc["excitations"]))
    table = []
    for r in doc["outputs"]:
        ss = "n/a" if r["steady_state_rms"] is None else f"{r['steady_state_rms']:.4g}"
        rel = "n/a" if r["relative_difference"] is None else \
            f"{100 * r['relative_difference']:+.2f} %"
        table.append([r["output"], r["unit"], f"{r['rms_last_half']:.4g}", ss, rel,
                      f"{r['peak']:.4g}"])
    print(text_table(["output", "unit", "RMS last half", "steady-state RMS", "difference",
                      "peak |y|"], table, right=(2, 3, 4, 5)))
    if periodic:
        print("steady-state RMS: exact periodic steady state (no time stepping). The record "
              "starts from rest, so its RMS also holds what is left of the start-up "
              "transient (with the paper's zero tire damping the tire modes decay slowly).")
    else:
        print("steady-state RMS: n/a, a road profile is not periodic")


def _pick(value, study, key, default, unit):
    """An option's value, else the study file's, else the default; checked positive."""
    option = f"--{key}"
    if value is None and study is not None and getattr(study, key) is not None:
        value, option = getattr(study, key), f"{key} in {study.path}"
    if value is None:
        value = default
    return positive(option, value, unit)


def _fastest_line_hz(excitations, params, speed) -> float:
    """Highest fundamental excitation frequency [Hz] (wheel spin or twice it, road band)."""
    from ..excitation import OutOfRoundness, RoadProfile
    from ..standards import ISO8608_N_RANGE

    f = 0.0
    for ex in excitations:
        if isinstance(ex, RoadProfile):
            f = max(f, ISO8608_N_RANGE[1] * speed)
        else:
            spin = params.spin_rate(speed, ex.wheel) / (2 * math.pi)
            f = max(f, (2 if isinstance(ex, OutOfRoundness) else 1) * spin)
    return f


def _time_plot(t, y, outputs, descriptions, speed_kmh, coupling, path) -> None:
    """The time responses, one axis per output, written as PNG."""
    from .._figures import bare_figure
    from ..plotting import save_figure
    from ..signals import signal_unit

    fig = bare_figure((9.0, 2.4 * len(outputs) + 1.2))
    axes = fig.subplots(len(outputs), 1, sharex=True, squeeze=False)[:, 0]
    for k, (ax, o) in enumerate(zip(axes, outputs)):
        ax.plot(t, y[k], lw=0.8)
        ax.set_ylabel(f"{o} [{signal_unit(o)}]")
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("time [s]")
    fig.suptitle(f"Forced response at {speed_kmh:g} km/h from rest [{coupling} coupling]\n"
                 + "; ".join(descriptions), fontsize="medium")
    save_figure(fig, path, dpi=100)
