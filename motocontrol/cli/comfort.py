"""``motocontrol comfort``: ISO 2631 comfort verdicts of nonuniformities over speed."""

from __future__ import annotations

import argparse
import math

from ..limits import DEFAULT_POINT

from .errors import UsageError
from .options import (STUDY_EPILOG, add_excitation_options, add_model_options, add_out_option,
                      build_cli_model, build_excitations, check_speed_kmh, excitation_specs,
                      library_choice, suggest)
from .output import Progress, out_stage, to_json, write_csv, written

__all__ = ["add_arguments", "run", "parse_speeds",
           "speed_texts", "parse_point", "POINT_ALIASES", "HAND_ARM_POINTS"]

NAME = "comfort"
#: Above this many case x speed evaluations (or road speeds) the command shows
#: its progress on stderr: a few seconds of work.
_PROGRESS_CASE_SPEEDS = 3000
_PROGRESS_ROAD_SPEEDS = 100
HELP = ("ISO 2631 comfort verdicts of nonuniformities over speed (ISO 5349-1 hand-arm at the "
        "handlebar)")
#: Short names of ``--point`` for the rider and frame outputs.
POINT_ALIASES = {"seat": "z_seat_ddot", "head": "z_head_ddot",
                 "handlebar": "z_handlebar_ddot", "footrest": "z_footrest_ddot"}
#: Points assessed as hand-arm vibration (ISO 5349-1, Wh, both grip axes).
HAND_ARM_POINTS = ("z_handlebar_ddot", "x_handlebar_ddot")
_RIDERS = ("rigid", "none", "biodynamic")
DESCRIPTION = ("ISO 2631 comfort of periodic tire nonuniformities, in closed form (exact "
               "steady state): one-third-octave band RMS, the longest allowed exposure "
               "under an ISO 2631:1978 boundary (default reduced comfort) and the ISO "
               "2631-1:1997 weighted a_w with its comfort reaction. The nonuniformities "
               "given act together as one case (--separate: one case each); without any, "
               "the paper's six front-tire cases (Fig 9). Default speeds: the paper's 50, "
               "80 and 120 km/h. At the handlebar (--point handlebar) the whole-body "
               "verdict does not apply: the command prints the ISO 5349-1 Wh-weighted r.m.s. "
               "of both grip axes (vertical and fore-aft; the in-plane model has no "
               "lateral axis), their total value a_hv, the daily exposure A(8) of --hours "
               "and the time to reach the Directive 2002/44/EC hand-arm action (2.5 m/s^2) "
               "and limit (5 m/s^2) values.")
EPILOG = ("examples:\n"
          "  motocontrol comfort                               # the paper's Fig 9 cases\n"
          "  motocontrol comfort --speed 80 --eccentricity 0.002 --imbalance 0.18\n"
          "  motocontrol comfort --speeds 20:160:15 --out map  # 20, 30, ..., 160 km/h: "
          "CSV + PNG\n"
          "  motocontrol comfort --speed 80 --point z_saddle_ddot --road C --json\n"
          "  motocontrol comfort --speed 100 --point 0.3 --eccentricity 0.001:rear "
          "--eccentricity 0.001 --separate\n"
          "  motocontrol comfort --point head --road B      # the biodynamic rider's head\n"
          "  motocontrol comfort --point handlebar --speed 100 --hours 2   # hand-arm, "
          "ISO 5349-1\n\n"
          "files in --out: comfort.csv (one row per case and speed), road.csv (with "
          "--road),\ncomfort_map.png (with --speeds); at the handlebar handarm.csv (and "
          "road.csv)\n" + STUDY_EPILOG)


def _boundary_kinds():
    from ..standards import ISO2631_1978_KINDS

    return ISO2631_1978_KINDS


def _weightings():
    from ..standards import WEIGHTING_NAMES

    return WEIGHTING_NAMES


def add_arguments(p: argparse.ArgumentParser) -> None:
    """Add the options of ``motocontrol comfort``.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.
    """
    add_model_options(p)
    g = p.add_mutually_exclusive_group()
    g.add_argument("--speed", type=float, action="append", metavar="KMH",
                   help="forward speed [km/h], repeatable")
    g.add_argument("--speeds", metavar="FROM:TO:N",
                   help="a comfort map over N evenly spaced speeds from FROM to TO km/h, both "
                        "included (N is a count, not a step): 20:160:15 gives 20, 30, ..., "
                        "160 km/h")
    add_excitation_options(p, road=False)
    p.add_argument("--separate", action="store_true",
                   help="evaluate each given nonuniformity as its own case")
    p.add_argument("--point", default=DEFAULT_POINT,
                   help=f"evaluation point: an acceleration output of the sprung mass (default "
                        f"{DEFAULT_POINT}, the saddle; z_ddot, the centre of gravity as in the "
                        f"paper; z_susp_r_ddot, z_susp_f_ddot), a position x [m] forward of "
                        f"the CG, or the rider's: seat (z_seat_ddot, the seat pan), head "
                        f"(z_head_ddot, needs the biodynamic rider and implies it without "
                        f"--rider), footrest (z_footrest_ddot), handlebar (z_handlebar_ddot "
                        f"and x_handlebar_ddot: hand-arm vibration, ISO 5349-1)")
    p.add_argument("--rider", metavar="RIDER", choices=_RIDERS,
                   help="the rider model: rigid (default, the paper's: part of the sprung "
                        "mass), none (the motorcycle alone) or biodynamic (Boileau and "
                        "Rakheja's seated rider on the saddle cushion); --point head implies "
                        "biodynamic")
    p.add_argument("--hours", type=float, default=None, metavar="H",
                   help="daily riding time [h] of the hand-arm A(8) at the handlebar, at "
                        "most 24 (default 1; --point handlebar only)")
    p.add_argument("--boundary", default="reduced_comfort", metavar="KIND",
                   action=library_choice(_boundary_kinds, "boundary"),
                   help="ISO 2631:1978 boundary for the allowed exposure: reduced_comfort "
                        "(default), fatigue_decreased_proficiency or exposure_limit")
    p.add_argument("--weighting", default=None, metavar="NAME",
                   action=library_choice(_weightings, "weighting"),
                   help="frequency weighting of a_w: Wk (default, ISO 2631-1 vertical), Wd "
                        "(horizontal), or another of ISO 8041-1: Wb, Wc, We (rotational), Wf, "
                        "Wh (hand-arm), Wj, Wm; at the handlebar Wh only (the default there)")
    p.add_argument("--road", metavar="CLASS",
                   help="also the a_w on a random ISO 8608 road of this class (A-H) at each "
                        "speed, closed form")
    p.add_argument("--json", action="store_true", help="print the verdict table as JSON")
    add_out_option(p, "comfort.csv (and road.csv, comfort_map.png)")


def parse_speeds(text: str):
    """``FROM:TO:N``: N evenly spaced speeds [km/h] from FROM to TO, both included.

    Parameters
    ----------
    text : str
        The ``--speeds`` value.

    Returns
    -------
    numpy.ndarray
        The speeds [km/h].

    Raises
    ------
    UsageError
        For a malformed value, FROM >= TO or N out of range.
    """
    import numpy as np

    parts = text.split(":")
    try:
        if len(parts) != 3:
            raise ValueError
        lo, hi, n = float(parts[0]), float(parts[1]), int(parts[2])
    except ValueError:
        raise UsageError(f"--speeds {text!r}: expected FROM:TO:N, N evenly spaced speeds from "
                         f"FROM to TO km/h (both included, N an integer), e.g. 20:160:15 for "
                         f"20, 30, ..., 160 km/h") from None
    if not (math.isfinite(lo) and math.isfinite(hi) and 0 < lo < hi):
        raise UsageError(f"--speeds {text!r}: need 0 < FROM < TO [km/h]")
    check_speed_kmh(f"--speeds {text!r}: TO", hi)
    if not 2 <= n <= 10_000:
        raise UsageError(f"--speeds {text!r}: N (the number of speeds) must be between 2 and "
                         f"10000, got {n}")
    return np.linspace(lo, hi, n)


def speed_texts(speeds) -> list[str]:
    """Speeds [km/h] as text with the fewest decimals that show them.

    The fewest decimals (at most 3) that show every speed exactly, or else
    the fewest that tell them apart (22.9, 25.7 for a step of 2.857 km/h).

    Parameters
    ----------
    speeds : sequence of float
        The speeds [km/h].

    Returns
    -------
    list of str
        One text per speed.
    """
    values = [float(v) for v in speeds]
    for d in range(4):
        if all(abs(round(v, d) - v) <= 1e-9 * max(1.0, abs(v)) for v in values):
            return [f"{v:.{d}f}" for v in values]
    for d in range(1, 7):
        texts = [f"{v:.{d}f}" for v in values]
        if len(set(texts)) == len(texts):
            return texts
    return [f"{v:g}" for v in values]


def parse_point(model, text: str):
    """The ``--point`` value: an acceleration output, a rider point or a position x [m].

    Parameters
    ----------
    model : MotorcycleModel
        The model (its outputs and wheelbase).
    text : str
        The ``--point`` value: a sprung-mass acceleration, a rider or frame
        output (:data:`~motocontrol.signals.RIDER_POINTS`) or its short name
        (:data:`POINT_ALIASES`), or a position.

    Returns
    -------
    str or float
        The output name, or the position x [m] forward of the centre of
        gravity.

    Raises
    ------
    UsageError
        For an unknown name, an output that is no sprung-mass acceleration,
        a rider point the model lacks, or a position outside the wheelbase.
    """
    from ..signals import RIDER_POINTS, SPRUNG_POINTS, signal_unit

    lo, hi = -model.params.b, model.params.p - model.params.b
    text = POINT_ALIASES.get(text, text)
    try:
        x = float(text)
    except ValueError:
        if text in RIDER_POINTS:
            if text not in model.outputs.names:
                raise UsageError(f"--point {text}: the model with --rider {model.rider} has no "
                                 f"such output ({text} needs --rider biodynamic)" if text ==
                                 "z_head_ddot" else f"--point {text}: the model with --rider "
                                 f"{model.rider} has no seat pan (the motorcycle alone); use "
                                 f"--rider rigid or biodynamic") from None
            return text
        if text not in model.outputs.names:  # list what --point takes, not every output
            known = SPRUNG_POINTS + tuple(POINT_ALIASES)
            raise UsageError(f"--point {text}: unknown evaluation point"
                             f"{suggest(text, known)}; give a sprung-mass "
                             f"acceleration, one of {', '.join(SPRUNG_POINTS)}, a rider point "
                             f"({', '.join(POINT_ALIASES)}), or a "
                             f"position x [m] forward of the centre of gravity, from "
                             f"{lo:.4g} m (rear axle) to {hi:.4g} m (front axle)") from None
        if signal_unit(text) != "m/s^2":
            raise UsageError(f"--point {text}: not an acceleration output [m/s^2]; give a "
                             f"sprung-mass acceleration ({', '.join(SPRUNG_POINTS)}) or a "
                             f"position x [m] forward of the centre of gravity") from None
        if text not in SPRUNG_POINTS:
            raise UsageError(f"--point {text}: not a sprung-mass acceleration (comfort is "
                             f"evaluated on the sprung mass); give one of "
                             f"{', '.join(SPRUNG_POINTS)} or a position x [m] forward of the "
                             f"centre of gravity") from None
        return text
    if not math.isfinite(x):
        raise UsageError(f"--point {text!r}: must be an output name or a finite position x "
                         f"[m] forward of the centre of gravity")
    if not lo <= x <= hi:
        raise UsageError(f"--point {x:g} m lies outside the wheelbase ({lo:.4g} m, rear axle, "
                         f"to {hi:.4g} m, front axle, from the centre of gravity)")
    return x


def run(args: argparse.Namespace) -> int:
    """Evaluate, print and write the comfort verdicts.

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
    motocontrol.ride.comfort_map, motocontrol.ride.random_road_comfort :
        what is computed.
    """
    from ..ride import comfort_map
    from ..units import kmh

    stage = out_stage(args.out)
    _resolve_rider(args)
    model = build_cli_model(args)
    point = parse_point(model, args.point)
    hand_arm = point in HAND_ARM_POINTS
    if args.weighting is None:
        args.weighting = "Wh" if hand_arm else "Wk"
    elif hand_arm and args.weighting != "Wh":
        raise UsageError(f"--weighting {args.weighting} at the handlebar: hand-arm vibration "
                         f"is weighted with Wh (ISO 5349-1); leave --weighting out")
    if args.hours is not None and not hand_arm:
        raise UsageError(f"--hours {args.hours:g}: the daily riding time is that of the "
                         f"hand-arm A(8) at the handlebar; give it with --point handlebar")
    if args.hours is None:
        args.hours = 1.0
    if not (math.isfinite(args.hours) and 0 <= args.hours <= 24):
        raise UsageError(f"--hours {args.hours:g}: the daily riding time [h] must be between "
                         f"0 and 24")
    specs, study = excitation_specs(args, allow_road=False)
    if args.separate and not specs:
        raise UsageError("--separate needs nonuniformities given as options or in --study")
    speeds = _speeds(args, study)
    if args.road is not None:
        _check_road(args.road, point)
    cases, case_source = _cases(args, specs, model)
    if hand_arm:
        return _run_hand_arm(args, stage, model, cases, case_source, speeds)
    # long work shows progress on stderr (about 1 ms a case and speed, 20 ms a road speed)
    long_run = len(speeds) * len(cases) > _PROGRESS_CASE_SPEEDS or (
        args.road is not None and len(speeds) > _PROGRESS_ROAD_SPEEDS)
    progress = Progress(prefix="motocontrol comfort") if long_run else None
    try:
        cmap = comfort_map(model, cases, kmh(speeds), point=point, kind=args.boundary,
                           weighting=args.weighting, progress=progress)
        rows = _rows(cmap, speeds)
        road_rows = (_road_rows(model, args, speeds, point, progress)
                     if args.road is not None else [])
    finally:
        if progress is not None:
            progress.close()
    boundary_text = args.boundary.replace("_", " ")
    doc = {"coupling": args.coupling, "rider": args.rider, "point": point,
           "boundary": args.boundary,
           "weighting": args.weighting, "rows": rows}
    if args.road is not None:
        doc["road"] = road_rows
    files = _write_files(stage, rows, road_rows, cmap, boundary_text, args)
    if args.json:
        print(to_json(doc))
    else:
        _print_text(args, rows, road_rows, speeds, point, case_source, boundary_text)
    written(args, stage, files)
    return 0


def _resolve_rider(args) -> None:
    """``--rider``: default rigid; ``--point head`` implies biodynamic and refuses another."""
    head = POINT_ALIASES.get(args.point, args.point) == "z_head_ddot"
    if args.rider is None:
        args.rider = "biodynamic" if head else "rigid"
    elif head and args.rider != "biodynamic":
        raise UsageError(f"--point {args.point} with --rider {args.rider}: the head is a "
                         f"coordinate of the biodynamic rider only; use --rider biodynamic "
                         f"(or leave --rider out)")


def _run_hand_arm(args, stage, model, cases, case_source, speeds) -> int:
    """The handlebar: ISO 5349-1 Wh r.m.s. of both grip axes, a_hv, A(8) and the times to reach."""
    from ..ride import handlebar_vibration
    from ..units import kmh

    hb = handlebar_vibration(model, cases, kmh(speeds), hours=args.hours)
    rows = [{k: (None if isinstance(v, float) and not math.isfinite(v) else v)
             for k, v in r.items()} for r in hb.to_pandas().to_dict("records")]
    for r in rows:
        r["speed_kmh"] = float(r["speed_kmh"])
    road_rows = _hand_arm_road_rows(model, args, speeds) if args.road is not None else []
    doc = {"coupling": args.coupling, "rider": args.rider, "point": "handlebar",
           "weighting": "Wh", "hours": args.hours, "axes": ["x", "z"], "rows": rows}
    if road_rows:
        doc["road"] = road_rows
    files = []
    with stage as out:
        if out.path is not None:
            for name, table in (("handarm.csv", rows), ("road.csv", road_rows)):
                if table:
                    keys = list(table[0])
                    write_csv(out.file(name), keys, [[r[k] for r in table] for k in keys])
                    files.append(name)
    if args.json:
        print(to_json(doc))
    else:
        _print_hand_arm(args, rows, road_rows, speeds, case_source)
    written(args, stage, files)
    return 0


def _hand_arm_road_rows(model, args, speeds) -> list[dict]:
    """Wh-weighted road r.m.s. of both grip axes per speed, over the ISO 8608 band."""
    from ..ride import road_response
    from ..standards import ISO8608_N_RANGE, exposure_assessment, hand_arm_total_value
    from ..units import kmh

    n1, n2 = ISO8608_N_RANGE
    rows = []
    for v in speeds:
        U = kmh(float(v))
        r = road_response(model, args.road, U, list(HAND_ARM_POINTS), weighting="Wh")
        a_hv = hand_arm_total_value([r["x_handlebar_ddot"], 0.0, r["z_handlebar_ddot"]])
        e = exposure_assessment(a_hv, kind="hand-arm", hours=args.hours)
        rows.append({"road_class": args.road, "speed_kmh": float(v),
                     "band_lo_hz": n1 * U, "band_hi_hz": n2 * U,
                     "a_hz_m_s2": r["z_handlebar_ddot"], "a_hx_m_s2": r["x_handlebar_ddot"],
                     "a_hv_m_s2": a_hv, "a8_m_s2": e.levels[0].exposure,
                     "hours_to_action_h": e.levels[0].hours_to_reach,
                     "hours_to_limit_h": e.levels[1].hours_to_reach})
    return rows


def _print_hand_arm(args, rows, road_rows, speeds, case_source) -> None:
    """The hand-arm tables as text."""
    from .._text import text_table

    def hours(h):
        return "never" if h is None else f"{h:.3g} h"

    print(f"Hand-arm vibration at the handlebar (ISO 5349-1, Wh-weighted, exact steady "
          f"state) of {case_source}; a_hv of the vertical (z) and fore-aft (x) axes (the "
          f"in-plane model has no lateral axis: a lower bound on the three-axis value); "
          f"A(8) of {args.hours:g} h a day against the Directive 2002/44/EC hand-arm values")
    vtext = dict(zip([float(v) for v in speeds], speed_texts(speeds)))
    print(text_table(["case", "U [km/h]", "a_hz [m/s^2]", "a_hx [m/s^2]", "a_hv [m/s^2]",
                      "A(8) [m/s^2]", "to action 2.5", "to limit 5"],
                     [[r["case"], vtext[r["speed_kmh"]], f"{r['a_hz_m_s2']:.4f}",
                       f"{r['a_hx_m_s2']:.4f}", f"{r['a_hv_m_s2']:.4f}", f"{r['a8_m_s2']:.4f}",
                       hours(r["hours_to_action_h"]), hours(r["hours_to_limit_h"])]
                      for r in rows], right=(1, 2, 3, 4, 5, 6, 7)))
    print("to action / to limit: the daily riding time at which A(8) reaches 2.5 / 5 m/s^2")
    if road_rows:
        print()
        print(f"Random road, ISO 8608 class {args.road}, Wh-weighted, exact wheelbase delay; "
              f"the road's PSD covers only the ISO 8608 band (0.011-2.83 cycles/m), so each "
              f"value covers Wh from 6.3 Hz up to the band's top at that speed, not to 1250 Hz")
        print(text_table(["U [km/h]", "band [Hz]", "a_hz [m/s^2]", "a_hx [m/s^2]",
                          "a_hv [m/s^2]", "A(8) [m/s^2]", "to action 2.5", "to limit 5"],
                         [[vtext[r["speed_kmh"]],
                           f"{r['band_lo_hz']:.3g}-{r['band_hi_hz']:.3g}",
                           f"{r['a_hz_m_s2']:.4f}", f"{r['a_hx_m_s2']:.4f}",
                           f"{r['a_hv_m_s2']:.4f}", f"{r['a8_m_s2']:.4f}",
                           hours(r["hours_to_action_h"]), hours(r["hours_to_limit_h"])]
                          for r in road_rows], right=(0, 1, 2, 3, 4, 5, 6, 7)))


def _speeds(args, study):
    """The speeds [km/h]: --speeds, else --speed, else the study file's, else the paper's."""
    import numpy as np

    from ..paper import PAPER_SPEEDS_KMH

    if args.speeds is not None:
        return parse_speeds(args.speeds)
    if args.speed:
        return np.array([check_speed_kmh("--speed", v) for v in args.speed])
    if study is not None and study.speed_kmh is not None:
        return np.array([check_speed_kmh(f"speed_kmh in {args.study}", study.speed_kmh)])
    return np.array(PAPER_SPEEDS_KMH)


def _check_road(road, point) -> None:
    """The --road class, and an evaluation point that is an output name."""
    from ..standards import gd_n0

    try:
        gd_n0(road)  # the road class, with the library's message
    except (ValueError, TypeError) as exc:
        raise UsageError(f"--road {road}: {exc}") from None
    if not isinstance(point, str):
        raise UsageError("--road needs --point to be an acceleration output name (e.g. "
                         "z_saddle_ddot), not a position")


def _cases(args, specs, model):
    """The cases ``{label: excitations}`` and where they come from (the given or the paper's)."""
    from ..paper import nonuniformity_cases

    if not specs:
        cases = {c.label: c.excitations for c in nonuniformity_cases(model.params)}
        return cases, "the paper's six front-tire cases (Figs 6-9)"
    built = build_excitations(specs, model.params)
    if args.separate:
        cases = {}
        for ex, text in built:
            cases[text if text not in cases else f"{text} ({len(cases) + 1})"] = ex
    else:
        cases = {" + ".join(t for _, t in built): [e for e, _ in built]}
    return cases, "the given nonuniformities"


def _write_files(stage, rows, road_rows, cmap, boundary_text, args) -> list:
    """comfort.csv, road.csv and comfort_map.png in --out (none without it); their names."""
    files = []
    with stage as out:
        if out.path is not None:
            keys = list(rows[0])
            write_csv(out.file("comfort.csv"), keys, [[r[k] for r in rows] for k in keys])
            files.append("comfort.csv")
            if road_rows:
                keys = list(road_rows[0])
                write_csv(out.file("road.csv"), keys, [[r[k] for r in road_rows] for k in keys])
                files.append("road.csv")
            if args.speeds is not None:
                _comfort_map_png(cmap, road_rows, boundary_text, args,
                                 out.file("comfort_map.png"))
                files.append("comfort_map.png")
    return files


def _rows(cmap, speeds) -> list[dict]:
    """One record per case and speed."""
    import numpy as np

    rows = []
    for label, results in zip(cmap.labels, cmap.results):
        for v, r in zip(speeds, results):
            amp = np.abs(r.amplitudes)
            f0 = float(r.frequencies_hz[np.argmax(amp)]) if amp.size and amp.max() > 0 else None
            band = r.exposure.limiting_band_hz
            band_rms = None
            if band is not None:
                k = int(np.flatnonzero(r.spectrum.bands.nominal == band)[0])
                band_rms = float(r.spectrum.rms[k])
            rows.append({"case": label, "speed_kmh": float(v), "frequency_hz": f0,
                         "band_hz": band, "band_rms_m_s2": band_rms,
                         "exposure_h": r.exposure.exposure_h,
                         "exposure_relation": r.exposure.relation,
                         "exposure": r.exposure.exposure_text, "verdict": r.exposure.verdict,
                         "rms_m_s2": r.rms, "a_w_m_s2": r.a_w,
                         "reaction": "-" if r.reaction is None else str(r.reaction),
                         "contact_valid": r.contact_valid})
    return rows


def _road_rows(model, args, speeds, point, progress=None) -> list[dict]:
    """One random-road record per speed."""
    from ..ride import random_road_comfort
    from ..units import kmh

    rows = []
    for k, v in enumerate(speeds):
        if progress is not None and k % 50 == 0:
            progress(k, len(speeds), f"class {args.road} road, {len(speeds)} speeds")
        rc = random_road_comfort(model, args.road, kmh(float(v)), point=point,
                                 weighting=args.weighting, h2=True)
        rows.append({"road_class": args.road, "speed_kmh": float(v), "output": point,
                     "weighting": args.weighting, "a_w_m_s2": rc.a_w,
                     "a_w_all_frequencies_m_s2": rc.a_w_unlimited,
                     "a_w_h2_pade_m_s2": rc.a_w_h2,
                     "h2_relative_difference": rc.h2_difference,
                     "pade_order": rc.pade_order, "pade_sections": rc.pade_sections,
                     "reaction": "-" if rc.reaction is None else str(rc.reaction),
                     "lift_off_r": rc.lift_off[0],
                     "lift_off_f": rc.lift_off[1], "contact_valid": rc.contact_valid})
    if progress is not None:
        progress(len(speeds), len(speeds), "road done")
    return rows


def _print_text(args, rows, road_rows, speeds, point, case_source, boundary_text) -> None:
    """The verdict tables as text."""
    from .._text import text_table
    from ..standards import ISO2631_1978_RANGE_HZ

    lo, hi = ISO2631_1978_RANGE_HZ
    if args.rider != "rigid":
        print(f"the model: --rider {args.rider}"
              + (" (implied by --point head)" if point == "z_head_ddot" else ""))
    print(f"ISO 2631 comfort of {case_source} at {_point_words(point)}; exact steady state; "
          f"exposure under the ISO 2631:1978 {boundary_text} boundary over the {lo:g}-{hi:g} "
          f"Hz one-third-octave bands, a_w with the ISO 2631-1 {args.weighting} weighting")
    texts = speed_texts(speeds)
    vtext = dict(zip([float(v) for v in speeds], texts))
    if args.speeds is not None:
        step = f"{speeds[1] - speeds[0]:.4g}"
        print(f"{len(speeds)} speeds from {texts[0]} to {texts[-1]} km/h, every {step} km/h "
              f"(--speeds {args.speeds}: FROM:TO:N)")
    table = [[r["case"], vtext[r["speed_kmh"]],
              "-" if r["frequency_hz"] is None else f"{r['frequency_hz']:.2f}",
              "-" if r["band_hz"] is None else f"{r['band_hz']:g}",
              "-" if r["band_rms_m_s2"] is None else f"{r['band_rms_m_s2']:.4f}",
              r["exposure"], f"{r['a_w_m_s2']:.4f}", r["reaction"]] for r in rows]
    print(text_table(["case", "U [km/h]", "f [Hz]", "band [Hz]", "band RMS [m/s^2]",
                      "allowed exposure", "a_w [m/s^2]", "comfort reaction"], table,
                     right=(1, 2, 3, 4, 6)))
    print("f: strongest line; band: the one-third-octave band that limits the exposure; "
          "band RMS: the RMS in that band")
    lost = [r for r in rows if r["contact_valid"] is False]
    if lost:
        print(f"! contact not guaranteed in {len(lost)} row(s) (a tire's dynamic load may "
              f"exceed its static load; the linear model assumes contact): "
              f"{', '.join(sorted({r['case'] for r in lost}))}")
    if road_rows:
        print()
        print(f"Random road, ISO 8608 class {args.road}, {args.weighting}-weighted a_w of "
              f"{point} in closed form, two routes: exact wheelbase delay (frequency "
              f"integral) and H2 norm of an LTI model with a Pade delay")
        print(text_table(
            ["U [km/h]", "a_w exact, ISO 8608 band", "exact, all frequencies",
             "H2 / Pade, all frequencies", "H2 vs exact", "Pade", "comfort reaction",
             "lift-off r/f", "valid"],
            [[vtext[r["speed_kmh"]], f"{r['a_w_m_s2']:.4f}",
              f"{r['a_w_all_frequencies_m_s2']:.4f}", f"{r['a_w_h2_pade_m_s2']:.4f}",
              f"{100 * r['h2_relative_difference']:+.2g} %",
              f"{r['pade_order']} x {r['pade_sections']}", r["reaction"],
              f"{100 * r['lift_off_r']:.2g} / {100 * r['lift_off_f']:.2g} %",
              "yes" if r["contact_valid"] else "NO"]
             for r in road_rows], right=(0, 1, 2, 3, 4, 7)))
        print("a_w [m/s^2]; the comfort reaction is that of the exact a_w over the ISO 8608 "
              "band; 'H2 vs exact' compares the two all-frequency values (Pade order x "
              "sections); lift-off: the fraction of the time each tire leaves the road "
              "(Gaussian, from its RMS force); valid: at most 0.135 % (3 sigma) on both, "
              "else the linear model, which assumes contact, is outside its validity")


def _comfort_map_png(cmap, road_rows, boundary_text, args, path) -> None:
    """The comfort map over speed, written as PNG."""
    from .._figures import bare_figure
    from ..plotting import save_figure

    extra = ({f"ISO 8608 class {args.road} road": [r["a_w_m_s2"] for r in road_rows]}
             if road_rows else None)
    fig = cmap.plot(extra_a_w=extra, fig=bare_figure((10.5, 7.5)),
                           title=f"Comfort map over speed at {_point_words(cmap.point)} "
                                 f"[{args.coupling} coupling], exact steady state\nexposure "
                                 f"under the ISO 2631:1978 {boundary_text} boundary, "
                                 f"{args.weighting}-weighted a_w").figure
    save_figure(fig, path, dpi=100)


def _point_words(point) -> str:
    if point == "z_head_ddot":  # ISO 2631 weights and bounds the seat surface, not the head
        return ("z_head_ddot (the biodynamic rider's head; the weighting, the boundary and "
                "the comfort reaction applied for comparison only: ISO 2631 defines them at "
                "the seat surface)")
    return point if isinstance(point, str) else f"x = {point:g} m forward of the CG"
