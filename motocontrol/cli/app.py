"""The ``motocontrol`` command.

Subcommands (``motocontrol COMMAND --help`` shows each one's options and
examples):

``modes``
    the modal table (the paper's Table 1);
``params``
    show a parameter set with units (``--show``) or write an editable
    parameter file (``--template FILE``);
``frf``
    frequency responses of chosen channels, with the exact (Eq 19) or Pade
    wheelbase delay or none; CSV and a Bode plot;
``simulate``
    forced time responses to nonuniformities (options or a TOML study file,
    see :mod:`motocontrol.studyfile`) and ISO 8608 roads; CSV, a plot, and
    late RMS next to the exact steady-state RMS;
``comfort``
    ISO 2631 verdicts of nonuniformities at a speed or over a speed range;
``paper``
    the whole paper reproduced into a folder with a report.

Errors in what the user gave (a bad file, a bad value, an unknown signal
name, a non-empty ``--out`` folder, a ValueError or TypeError raised by the
library) print one line ``motocontrol: error: ...`` to stderr and exit with
status 2, without a traceback (set ``MOTOCONTROL_TRACEBACK=1`` to see one).
Results are written into a temporary folder next to ``--out`` and moved into
place only when everything succeeded, so ``--out`` never holds partial
results; ``--out`` must be absent or an empty folder.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import os
import re
import shutil
import sys
import tempfile
from pathlib import Path
from typing import Sequence

from .._text import text_table as _text_table
from ..model import COUPLINGS, build_model
from ..signals import INPUTS
from ..modal import modal_table
from ..parameters import PARAMETER_INFO, MotorcycleParameters

__all__ = ["main", "build_parser"]

_FORMATTER = argparse.RawDescriptionHelpFormatter
#: Upper limits that keep a run from exhausting memory by a typo.
_MAX_FRF_POINTS = 100_000
_MAX_TIME_POINTS = 2_000_000
#: Required time steps per period of the fastest excitation line.
_STEPS_PER_PERIOD = 10
#: Top of the ISO 8608 spatial band [cycles/m] (road content in simulate).
_ROAD_N_MAX = 2.83
#: Default Pade sections of ``frf --delay pade``: the fewest (up to the
#: maximum) whose delay error max |exp(-j w tau) - P(j w)| over the band is
#: within the tolerance.
_PADE_TOL = 1e-2
#: Most channels one Bode figure holds (plotting.bode_plot's limit).
_MAX_BODE_CHANNELS = 16
_MAX_PADE_SECTIONS = 64


class _UsageError(Exception):
    """A user error: reported in one line, exit status 2."""


class _Parser(argparse.ArgumentParser):
    """ArgumentParser whose usage errors are one line (still exit status 2)."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.commands: dict[str, argparse.ArgumentParser] = {}  # subcommand parsers by name

    def error(self, message):  # noqa: D401 - argparse API
        self.exit(2, f"motocontrol: error: {message} (see '{self.prog} --help')\n")


def _unknown(extra: Sequence[str]) -> str:
    """The usage error for arguments no parser took: options named as options."""
    options = [a for a in extra if a.startswith("-")]
    if options:
        return (f"unknown option{'s' if len(options) > 1 else ''} {' '.join(options)}"
                + (f" (and unexpected {' '.join(a for a in extra if a not in options)})"
                   if len(options) < len(extra) else ""))
    return f"unexpected argument{'s' if len(extra) > 1 else ''} {' '.join(extra)}"


# ---------------------------------------------------------------- helpers
def _load_params(path: str | None) -> MotorcycleParameters:
    if path is None:
        return MotorcycleParameters.paper()
    if Path(path).is_dir():
        raise _UsageError(f"--params {path}: is a folder; give a parameter file (TOML, e.g. "
                          f"from 'motocontrol params --template my_bike.toml')")
    try:
        return MotorcycleParameters.from_toml(path)
    except FileNotFoundError as exc:
        if exc.strerror:  # the operating system's error, not the library's own message
            raise _UsageError(f"--params {path}: parameter file does not exist") from None
        raise _UsageError(f"--params {path}: {exc}") from None
    except OSError as exc:
        raise _UsageError(f"--params {path}: cannot read it: "
                          f"{exc.strerror or exc}") from None
    except (ValueError, TypeError) as exc:
        raise _UsageError(f"--params {path}: {exc}") from None


def _model(args):
    return build_model(_load_params(args.params), coupling=args.coupling)


def _add_model_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--params", metavar="FILE",
                   help="parameter file (TOML, see 'motocontrol params --template'); default: "
                        "the paper's Pirelli motorcycle")
    p.add_argument("--coupling", choices=COUPLINGS, default="paper",
                   help="suspension coupling of Eq 10: 'paper' as printed (default, reproduces "
                        "Table 1) or 'absolute' wheel displacement")


def _add_out_option(p: argparse.ArgumentParser, what: str) -> None:
    p.add_argument("--out", metavar="DIR",
                   help=f"write {what} into this folder (must not exist or be empty; created "
                        f"only when everything succeeded)")


def _positive(option: str, value: float | None, unit: str) -> float | None:
    if value is None:
        return None
    if not (math.isfinite(value) and value > 0):
        raise _UsageError(f"{option} must be a positive number [{unit}], got {value:g}")
    return float(value)


def _speed_ms(option: str, kmh: float) -> float:
    return _positive(option, kmh, "km/h") / 3.6


def _status(args, text: str) -> None:
    """Informational line: stdout, or stderr when stdout carries JSON."""
    print(text, file=sys.stderr if getattr(args, "json", False) else sys.stdout)


def _json(doc) -> str:
    return json.dumps(doc, indent=2, allow_nan=False)


def _finite_or_none(x):
    x = float(x)
    return x if math.isfinite(x) else None


def _check_out(out: Path) -> None:
    for parent in out.absolute().parents:  # the nearest existing folder above out
        if parent.exists():
            if not parent.is_dir():
                raise _UsageError(f"--out {out}: {parent} is a file, not a folder, so nothing "
                                  f"can be written under it; pass --out DIR with a new or "
                                  f"empty folder")
            break
    if out.exists() and not out.is_dir():
        raise _UsageError(f"--out {out}: exists and is not a folder; pass --out DIR with a new "
                          f"or empty folder")
    if out.is_dir() and any(out.iterdir()):
        raise _UsageError(f"--out {out}: folder is not empty (results are never overwritten); "
                          f"delete it or pass --out DIR with a new or empty folder")


class _Staged:
    """Write results into a temporary folder; move them to ``out`` on success.

    ``path`` is a folder (created on entry) inside a temporary folder next to
    ``out`` (same file system, so the final move is a rename). On an
    exception everything is deleted and ``out`` is left as it was.
    """

    def __init__(self, out: str | None, *, create: bool = True):
        self.out = None if out is None else Path(out)
        self.create = create
        self._tmp: Path | None = None
        self.path: Path | None = None
        if self.out is not None:
            _check_out(self.out)

    def __enter__(self) -> "_Staged":
        if self.out is None:
            return self
        anchor = self.out.absolute().parent
        while not anchor.is_dir():
            anchor = anchor.parent
        try:
            self._tmp = Path(tempfile.mkdtemp(prefix=f".{self.out.name}.motocontrol-tmp-",
                                              dir=anchor))
        except OSError as exc:
            raise _UsageError(f"--out {self.out}: cannot write in {anchor}: "
                              f"{exc.strerror}") from None
        self.path = self._tmp / "out"
        if self.create:
            self.path.mkdir()
        return self

    def __exit__(self, exc_type, exc, tb) -> bool:
        if self._tmp is None:
            return False
        try:
            if exc_type is None:
                self._commit()
        finally:
            shutil.rmtree(self._tmp, ignore_errors=True)
        return False

    def _commit(self) -> None:
        if not self.path.is_dir():
            raise _UsageError(f"--out {self.out}: nothing was written")
        _check_out(self.out)  # still absent or empty
        mask = os.umask(0)
        os.umask(mask)
        self.path.chmod(0o777 & ~mask)  # mkdtemp made it private
        if self.out.is_dir():
            self.out.rmdir()
        self.out.absolute().parent.mkdir(parents=True, exist_ok=True)
        os.rename(self.path, self.out)

    def file(self, name: str) -> Path:
        return self.path / name

    def written(self, args, names: Sequence[str]) -> None:
        if self.out is not None:
            _status(args, "wrote " + ", ".join(str(self.out / n) for n in names))


def _write_csv(path: Path, header: Sequence[str], columns: Sequence[Sequence]) -> None:
    with path.open("w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(header)
        for row in zip(*columns):
            w.writerow([_cell(v) for v in row])


def _cell(v):
    if isinstance(v, str) or v is None:
        return "" if v is None else v
    return repr(float(v))


def _new_figure(figsize):
    # A bare Figure (no pyplot): independent of the user's backend, never shown.
    from matplotlib.figure import Figure

    return Figure(figsize=figsize, layout="constrained")


def _output_unit(model, name: str) -> str:
    return model.outputs.units[model.outputs.names.index(name)]


def _check_outputs(model, outputs, option="--output") -> tuple[str, ...]:
    try:
        return model.check_outputs(outputs)
    except ValueError as exc:
        raise _UsageError(f"{option}: {exc}") from None


# ------------------------------------------------------------------ modes
def _cmd_modes(args: argparse.Namespace) -> int:
    model = build_model(_load_params(args.params), coupling=args.coupling)
    table = modal_table(model)
    print(table.to_json() if args.json else table.to_text())
    return 0


# ----------------------------------------------------------------- params
def _cmd_params(args: argparse.Namespace) -> int:
    params = _load_params(args.params)
    source = args.params or "the paper's Pirelli motorcycle (shipped default)"
    if args.template is not None:
        if args.json:
            raise _UsageError("--json applies to --show only")
        path = Path(args.template)
        if path.exists():
            raise _UsageError(f"--template {path}: file exists; not overwriting it (choose "
                              f"another name or delete it)")
        if not path.absolute().parent.is_dir():
            raise _UsageError(f"--template {path}: folder {path.absolute().parent} does not "
                              f"exist")
        note = (f"motocontrol parameter file, written by 'motocontrol params --template' from "
                f"{source}. Every value is in SI units (unit and meaning in the comment of each "
                f"line); every parameter must be present. Edit the values and use the file with "
                f"--params {path.name}.")
        try:
            params.to_toml(path, note=note)
        except OSError as exc:
            raise _UsageError(f"--template {path}: cannot write: {exc.strerror}") from None
        print(f"wrote {path} ({len(PARAMETER_INFO)} parameters from {source}); edit it, then "
              f"run e.g. 'motocontrol modes --params {path}'")
        return 0
    if args.json:
        records = [{"name": n, "value": getattr(params, n), "unit": i.unit,
                    "description": i.description} for n, i in PARAMETER_INFO.items()]
        print(_json({"source": source, "file": args.params or _SHIPPED_PARAMS,
                     "parameters": records}))
    else:
        print(f"Parameters of {source} (SI units)")
        print(_parameter_text(params))
    return 0


#: The shipped default parameter file (package-relative).
_SHIPPED_PARAMS = "motocontrol/data/pirelli_paper.toml"
#: Widest line of the ``params --show`` table [characters].
_TABLE_WIDTH = 100


def _parameter_text(params) -> str:
    """The parameter table, descriptions wrapped so no line exceeds _TABLE_WIDTH."""
    import textwrap

    rows = [(n, f"{getattr(params, n):.6g}", i.unit, i.description)
            for n, i in PARAMETER_INFO.items()]
    head = ("name", "value", "unit", "description")
    w = [max(len(r[k]) for r in rows + [head]) for k in range(3)]
    indent = sum(w) + 6
    wrap = max(_TABLE_WIDTH - indent, 30)
    desc_w = min(wrap, max(len(r[3]) for r in rows))

    def line(r, desc):
        return f"{r[0]:<{w[0]}}  {r[1]:>{w[1]}}  {r[2]:<{w[2]}}  {desc}".rstrip()

    out = [line(head, head[3]), "-" * (indent + desc_w)]
    for r in rows:
        parts = textwrap.wrap(r[3], wrap) or [""]
        out.append(line(r, parts[0]))
        out += [" " * indent + p for p in parts[1:]]
    return "\n".join(out)


# -------------------------------------------------------------------- frf
def _cmd_frf(args: argparse.Namespace) -> int:
    import control
    import numpy as np

    from ..frequency import frf, pade_error, wheelbase_frf, wheelbase_system
    from ..signals import ROAD_INPUT
    from ..plotting import INPUT_UNITS, bode_plot

    model = _model(args)
    fmin = _positive("--fmin", args.fmin, "Hz")
    fmax = _positive("--fmax", args.fmax, "Hz")
    if not fmin < fmax:
        raise _UsageError(f"--fmin {fmin:g} Hz must be below --fmax {fmax:g} Hz")
    if not 2 <= args.points <= _MAX_FRF_POINTS:
        raise _UsageError(f"--points must be between 2 and {_MAX_FRF_POINTS}, got {args.points}")
    outputs = _check_outputs(model, args.output or ["z_saddle_ddot"])
    delay = args.delay or ("exact" if args.speed is not None else "none")
    if delay == "none":
        if args.speed is not None:
            raise _UsageError("--speed applies to the wheelbase delay only (--delay exact or "
                              "pade); with --delay none the inputs are independent")
        inputs = tuple(args.input or ["zg_f"])
        unknown = [i for i in inputs if i not in INPUTS]
        if unknown:
            raise _UsageError(f"--input: unknown input name(s) {unknown}; known inputs are: "
                              f"{', '.join(INPUTS)}")
    else:
        if args.speed is None:
            raise _UsageError(f"--delay {delay} needs --speed KMH (the wheelbase delay is p/U)")
        if args.input:
            raise _UsageError(f"--input does not apply with --delay {delay}: the input is the "
                              f"road profile '{ROAD_INPUT}' under the front tire, reaching the "
                              f"rear p/U later (use --delay none for chosen inputs)")
        inputs = (ROAD_INPUT,)
    n_channels = len(outputs) * len(inputs)
    if args.out is not None and n_channels > _MAX_BODE_CHANNELS:
        raise _UsageError(f"--out: the Bode plot holds at most {_MAX_BODE_CHANNELS} channels, "
                          f"got {len(outputs)} outputs x {len(inputs)} inputs = {n_channels}; "
                          f"choose fewer (--json prints any number)")
    if delay != "pade" and (args.pade_order is not None or args.pade_sections is not None):
        raise _UsageError("--pade-order and --pade-sections apply with --delay pade only")
    for option, value in (("--pade-order", args.pade_order),
                          ("--pade-sections", args.pade_sections)):
        if value is not None and value < 1:
            raise _UsageError(f"{option} must be an integer >= 1, got {value}")
    f = np.logspace(math.log10(fmin), math.log10(fmax), args.points)
    w = 2 * np.pi * f
    U = None if args.speed is None else _speed_ms("--speed", args.speed)
    pade = None
    if delay == "none":
        H = np.asarray(frf(model, w, outputs, inputs).frdata)
        what = "no wheelbase delay (inputs independent)"
    elif delay == "exact":
        H = np.asarray(wheelbase_frf(model, w, U, outputs).frdata)
        what = f"exact wheelbase delay (Eq 19) at {args.speed:g} km/h"
    else:
        order = 6 if args.pade_order is None else args.pade_order
        tau = model.params.p / U
        if args.pade_sections is None:  # fewest sections meeting the tolerance over the band
            for sections in range(1, _MAX_PADE_SECTIONS + 1):
                err = pade_error(tau, order, w, sections=sections)
                if err.max_error <= _PADE_TOL:
                    break
        else:
            sections = args.pade_sections
            err = pade_error(tau, order, w, sections=sections)
        sys_ = wheelbase_system(model, U, order, outputs, sections=sections)
        k = sys_.input_labels.index(ROAD_INPUT)
        road = control.ss(sys_.A, sys_.B[:, [k]], sys_.C, sys_.D[:, [k]])
        H = np.asarray(control.frequency_response(road, w, squeeze=False).frdata)
        pade = {"order": order, "sections": sections, "max_delay_error": err.max_error}
        what = (f"Pade wheelbase delay (order {order} x {sections} section(s)) at "
                f"{args.speed:g} km/h, max |exp(-j w p/U) - P(j w)| = {err.max_error:.3g} "
                f"over the band")
    units = {**INPUT_UNITS}
    channels = []
    for a, o in enumerate(outputs):
        for b, i in enumerate(inputs):
            h = H[a, b]
            unit = f"{_paren(_output_unit(model, o))}/{_paren(units[i])}"
            channels.append({"output": o, "input": i, "unit": unit,
                             "magnitude": np.abs(h).tolist(),
                             "phase_deg": np.degrees(np.angle(h)).tolist()})
    doc = {"coupling": args.coupling, "delay": delay, "speed_kmh": args.speed, "pade": pade,
           "frequency_hz": f.tolist(), "channels": channels}
    with _Staged(args.out) as out:
        if out.path is not None:
            header, cols = ["frequency_hz"], [f]
            for c in channels:
                per = (f"{_unit_suffix(_output_unit(model, c['output']))}_per_"
                       f"{_unit_suffix(units[c['input']])}")
                header += [f"{c['output']}/{c['input']}_magnitude_{per}",
                           f"{c['output']}/{c['input']}_phase_deg"]
                cols += [c["magnitude"], c["phase_deg"]]
            _write_csv(out.file("frf.csv"), header, cols)
            frd = control.FrequencyResponseData(H, w, inputs=list(inputs), outputs=list(outputs),
                                                name="motocontrol")
            fig = _new_figure((max(8.0, 4.6 * len(inputs) + 1.0), 5.2 * len(outputs) + 1.0))
            bode_plot(frd, title=f"Frequency response, {what.split(',')[0]} "
                                 f"[{args.coupling} coupling]", fig=fig)
            fig.savefig(out.file("bode.png"), dpi=100)
    if args.json:
        print(_json(doc))
    else:
        print(f"Frequency response {fmin:g}-{fmax:g} Hz, {args.points} log-spaced points; {what}")
        rows = []
        for c in channels:
            mag = np.asarray(c["magnitude"])
            k = int(np.argmax(mag))
            rows.append([f"{c['output']}/{c['input']}", c["unit"], f"{mag[k]:.4g}",
                         f"{f[k]:.3f}"])
        print(_text_table(["channel", "unit", "peak |H|", "at [Hz]"], rows, right=(2, 3)))
        if args.out is None:
            print("(--json prints the full table; --out DIR writes frf.csv and bode.png)")
    out.written(args, ["frf.csv", "bode.png"])
    return 0


def _paren(u: str) -> str:
    return f"({u})" if ("/" in u or " " in u) else u


def _unit_suffix(unit: str) -> str:
    """A unit for a CSV column name: m/s^2 -> m_s2, N m -> N_m; "" for dimensionless."""
    if unit in ("", "-", "1"):
        return ""
    return unit.replace("(", "").replace(")", "").replace("^", "").replace("/", "_") \
        .replace(" ", "_")


def _with_unit(name: str, unit: str) -> str:
    suffix = _unit_suffix(unit)
    return f"{name}_{suffix}" if suffix else name


# --------------------------------------------------------- excitations
def _excitation_specs(args, *, allow_road: bool):
    """Excitation specs from the options or the study file, and the study."""
    from . import studyfile

    # in the order given on the command line
    specs = [studyfile.parse_option(type_, text) for type_, text in args.excitation_options]
    road = getattr(args, "road_excitation", None)
    if road is not None:
        specs.append(studyfile.ExcitationSpec(
            "road", {"class": road, "seed": args.seed, "dx": 0.05},
            f"--road {road}"))
    study = None
    if args.study is not None:
        try:
            study = studyfile.read_study(args.study)
        except (FileNotFoundError, ValueError, TypeError) as exc:
            raise _UsageError(f"--study {args.study}: {exc}") from None
        if specs and study.excitations:
            raise _UsageError("give the excitations either as options or in the --study file, "
                              "not both")
        specs = specs or list(study.excitations)
    if not allow_road:
        for s in specs:
            if not s.periodic:
                raise _UsageError(f"{s.source}: comfort evaluates periodic nonuniformities; a "
                                  f"road excitation is for 'motocontrol simulate' (use --road "
                                  f"CLASS here for the random-road a_w)")
    return specs, study


def _build(specs, params, speed=None, duration=None):
    from .studyfile import build_excitation

    return [build_excitation(s, params, speed, duration) for s in specs]


def _line_frequencies_hz(excitations, params, speed) -> float:
    """Highest fundamental excitation frequency [Hz] (wheel spin or twice it, road band)."""
    from ..excitation import OutOfRoundness, RoadProfile

    f = 0.0
    for ex in excitations:
        if isinstance(ex, RoadProfile):
            f = max(f, _ROAD_N_MAX * speed)
        else:
            spin = params.spin_rate(speed, ex.wheel) / (2 * math.pi)
            f = max(f, (2 if isinstance(ex, OutOfRoundness) else 1) * spin)
    return f


# ---------------------------------------------------------------- simulate
def _cmd_simulate(args: argparse.Namespace) -> int:
    import numpy as np

    from ..simulation import simulate, steady_state

    model = _model(args)
    specs, study = _excitation_specs(args, allow_road=True)
    if not specs:
        raise _UsageError("no excitation: give --imbalance, --eccentricity, --out-of-roundness, "
                          "--road or a --study file with [[excitation]] tables")
    speed_kmh = args.speed if args.speed is not None else (study and study.speed_kmh)
    if speed_kmh is None:
        raise _UsageError("give --speed KMH (or speed_kmh in the --study file)")
    where = "--speed" if args.speed is not None else f"speed_kmh in {args.study}"
    U = _speed_ms(where, speed_kmh)
    duration = _pick(args.duration, study, "duration", 2.0, "s")
    dt = _pick(args.dt, study, "dt", 5e-4, "s")
    outputs = args.output or (study.outputs if study and study.outputs else ["z_ddot"])
    option = "--output" if args.output or study is None else f"outputs in {args.study}"
    outputs = _check_outputs(model, outputs, option)
    n = int(round(duration / dt)) + 1
    if n < 3:
        raise _UsageError(f"duration {duration:g} s with dt {dt:g} s gives {n} time points; "
                          f"need at least 3")
    if n > _MAX_TIME_POINTS:
        raise _UsageError(f"duration {duration:g} s with dt {dt:g} s gives {n} time points; at "
                          f"most {_MAX_TIME_POINTS} (raise dt or shorten the duration)")
    built = _build(specs, model.params, U, duration)
    excitations = [e for e, _ in built]
    descriptions = [d for _, d in built]
    f_top = _line_frequencies_hz(excitations, model.params, U)
    if dt > 1.0 / (_STEPS_PER_PERIOD * f_top):
        raise _UsageError(
            f"time step dt {dt:g} s is too coarse for the fastest excitation ({f_top:.4g} Hz at "
            f"{speed_kmh:g} km/h): use dt <= {1.0 / (_STEPS_PER_PERIOD * f_top):.3g} s "
            f"({_STEPS_PER_PERIOD} steps per period)")
    t = dt * np.arange(n)
    res = simulate(model, excitations, U, t, outputs=list(outputs))
    y = np.asarray(res.outputs)
    late = t >= 0.5 * t[-1]
    periodic = all(s.periodic for s in specs)
    steady = steady_state(model, excitations, U, outputs=list(outputs)) if periodic else None
    rows = []
    for k, o in enumerate(outputs):
        rms_late = float(np.sqrt(np.mean(y[k, late] ** 2)))
        ss = None if steady is None else steady.rms_of(o)
        rel = None if not ss else (rms_late - ss) / ss
        rows.append({"output": o, "unit": _output_unit(model, o),
                     "rms_last_half": rms_late, "steady_state_rms": ss,
                     "relative_difference": rel, "peak": float(np.max(np.abs(y[k])))})
    doc = {"coupling": args.coupling, "speed_kmh": float(speed_kmh), "duration_s": duration,
           "dt_s": dt, "description": study.description if study else None,
           "excitations": descriptions, "outputs": rows}
    with _Staged(args.out) as out:
        if out.path is not None:
            _write_csv(out.file("simulate.csv"),
                       ["time_s"] + [_with_unit(o, _output_unit(model, o)) for o in outputs],
                       [t] + [y[k] for k in range(len(outputs))])
            _time_plot(model, t, y, outputs, descriptions, speed_kmh, args.coupling,
                       out.file("simulate.png"))
    if args.json:
        print(_json(doc))
    else:
        if doc["description"]:
            print(doc["description"])
        print(f"Forced response at {speed_kmh:g} km/h, {duration:g} s with dt {dt:g} s "
              f"({n} points), from rest: " + "; ".join(descriptions))
        table = []
        for r in rows:
            ss = "n/a" if r["steady_state_rms"] is None else f"{r['steady_state_rms']:.4g}"
            rel = "n/a" if r["relative_difference"] is None else \
                f"{100 * r['relative_difference']:+.2f} %"
            table.append([r["output"], r["unit"], f"{r['rms_last_half']:.4g}", ss, rel,
                          f"{r['peak']:.4g}"])
        print(_text_table(["output", "unit", "RMS last half", "steady-state RMS", "difference",
                           "peak |y|"], table, right=(2, 3, 4, 5)))
        if periodic:
            print("steady-state RMS: exact periodic steady state (no time stepping). The record "
                  "starts from rest, so its RMS also holds what is left of the start-up "
                  "transient (with the paper's zero tire damping the tire modes decay slowly).")
        else:
            print("steady-state RMS: n/a, a road profile is not periodic")
    out.written(args, ["simulate.csv", "simulate.png"])
    return 0


def _pick(value, study, key, default, unit):
    option = f"--{key}"
    if value is None and study is not None and getattr(study, key) is not None:
        value, option = getattr(study, key), f"{key} in {study.path}"
    if value is None:
        value = default
    return _positive(option, value, unit)


def _time_plot(model, t, y, outputs, descriptions, speed_kmh, coupling, path):
    fig = _new_figure((9.0, 2.4 * len(outputs) + 1.2))
    axes = fig.subplots(len(outputs), 1, sharex=True, squeeze=False)[:, 0]
    for k, (ax, o) in enumerate(zip(axes, outputs)):
        ax.plot(t, y[k], lw=0.8)
        ax.set_ylabel(f"{o} [{_output_unit(model, o)}]")
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("time [s]")
    fig.suptitle(f"Forced response at {speed_kmh:g} km/h from rest [{coupling} coupling]\n"
                 + "; ".join(descriptions), fontsize="medium")
    fig.savefig(path, dpi=100)


# ----------------------------------------------------------------- comfort
def _parse_speeds(text: str):
    """``FROM:TO:N``: N evenly spaced speeds [km/h] from FROM to TO, both included."""
    import numpy as np

    parts = text.split(":")
    try:
        if len(parts) != 3:
            raise ValueError
        lo, hi, n = float(parts[0]), float(parts[1]), int(parts[2])
    except ValueError:
        raise _UsageError(f"--speeds {text!r}: expected FROM:TO:N, N evenly spaced speeds from "
                          f"FROM to TO km/h (both included, N an integer), e.g. 20:160:15 for "
                          f"20, 30, ..., 160 km/h") from None
    if not (math.isfinite(lo) and math.isfinite(hi) and 0 < lo < hi):
        raise _UsageError(f"--speeds {text!r}: need 0 < FROM < TO [km/h]")
    if not 2 <= n <= 10_000:
        raise _UsageError(f"--speeds {text!r}: N (the number of speeds) must be between 2 and "
                          f"10000, got {n}")
    return np.linspace(lo, hi, n)


def _speed_texts(speeds) -> list[str]:
    """Speeds [km/h] as text with the fewest decimals (at most 3) that show them exactly,
    or else the fewest that tell them apart (22.9, 25.7 for a step of 2.857 km/h)."""
    values = [float(v) for v in speeds]
    for d in range(4):
        if all(abs(round(v, d) - v) <= 1e-9 * max(1.0, abs(v)) for v in values):
            return [f"{v:.{d}f}" for v in values]
    for d in range(1, 7):
        texts = [f"{v:.{d}f}" for v in values]
        if len(set(texts)) == len(texts):
            return texts
    return [f"{v:g}" for v in values]


def _parse_point(model, text: str):
    try:
        x = float(text)
    except ValueError:
        from ..signals import SPRUNG_POINTS

        if text not in model.outputs.names:  # list what --point takes, not every output
            lo, hi = -model.params.b, model.params.p - model.params.b
            raise _UsageError(f"--point {text}: unknown evaluation point; give a sprung-mass "
                              f"acceleration, one of {', '.join(SPRUNG_POINTS)}, or a "
                              f"position x [m] forward of the centre of gravity, from "
                              f"{lo:.4g} m (rear axle) to {hi:.4g} m (front axle)") from None
        name = text
        if _output_unit(model, name) != "m/s^2":
            raise _UsageError(f"--point {text}: not an acceleration output [m/s^2]; give a "
                              f"sprung-mass acceleration ({', '.join(SPRUNG_POINTS)}) or a "
                              f"position x [m] forward of the centre of gravity") from None
        if name not in SPRUNG_POINTS:
            raise _UsageError(f"--point {text}: not a sprung-mass acceleration (comfort is "
                              f"evaluated on the sprung mass); give one of "
                              f"{', '.join(SPRUNG_POINTS)} or a position x [m] forward of the "
                              f"centre of gravity") from None
        return name
    if not math.isfinite(x):
        raise _UsageError(f"--point {text!r}: must be an output name or a finite position x "
                          f"[m] forward of the centre of gravity")
    lo, hi = -model.params.b, model.params.p - model.params.b
    if not lo <= x <= hi:
        raise _UsageError(f"--point {x:g} m lies outside the wheelbase ({lo:.4g} m, rear axle, "
                          f"to {hi:.4g} m, front axle, from the centre of gravity)")
    return x


def _cmd_comfort(args: argparse.Namespace) -> int:
    import numpy as np

    from ..paper import PAPER_SPEEDS_KMH, nonuniformity_cases
    from ..ride import comfort_map, random_road_comfort

    model = _model(args)
    point = _parse_point(model, args.point)
    specs, study = _excitation_specs(args, allow_road=False)
    if args.separate and not specs:
        raise _UsageError("--separate needs nonuniformities given as options or in --study")
    if args.speeds is not None:
        speeds = _parse_speeds(args.speeds)
    elif args.speed:
        speeds = np.array([_positive("--speed", v, "km/h") for v in args.speed])
    elif study is not None and study.speed_kmh is not None:
        speeds = np.array([_positive(f"speed_kmh in {args.study}", study.speed_kmh, "km/h")])
    else:
        speeds = np.array(PAPER_SPEEDS_KMH)
    if args.road is not None:
        from ..standards import gd_n0

        try:
            gd_n0(args.road)  # the road class, with the library's message
        except (ValueError, TypeError) as exc:
            raise _UsageError(f"--road {args.road}: {exc}") from None
        if not isinstance(point, str):
            raise _UsageError("--road needs --point to be an acceleration output name (e.g. "
                              "z_saddle_ddot), not a position")
    if specs:
        built = _build(specs, model.params)
        if args.separate:
            cases = {}
            for ex, text in built:
                cases[text if text not in cases else f"{text} ({len(cases) + 1})"] = ex
        else:
            cases = {" + ".join(t for _, t in built): [e for e, _ in built]}
        case_source = "the given nonuniformities"
    else:
        cases = {c.label: c.excitations for c in nonuniformity_cases(model.params)}
        case_source = "the paper's six front-tire cases (Figs 6-9)"
    cmap = comfort_map(model, cases, speeds / 3.6, point=point, kind=args.boundary,
                       weighting=args.weighting)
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
                         "rms_m_s2": r.rms, "a_w_m_s2": r.a_w, "reaction": str(r.reaction)})
    road_rows = []
    if args.road is not None:
        for v in speeds:
            rc = random_road_comfort(model, args.road, float(v) / 3.6, output=point,
                                     weighting=args.weighting, h2=True)
            road_rows.append({"road_class": args.road, "speed_kmh": float(v), "output": point,
                              "weighting": args.weighting, "a_w_m_s2": rc.a_w,
                              "a_w_all_frequencies_m_s2": rc.a_w_unlimited,
                              "a_w_h2_pade_m_s2": rc.a_w_h2,
                              "h2_relative_difference": rc.h2_difference,
                              "pade_order": rc.pade_order, "pade_sections": rc.pade_sections,
                              "reaction": str(rc.reaction)})
    boundary_text = args.boundary.replace("_", " ")
    doc = {"coupling": args.coupling, "point": point, "boundary": args.boundary,
           "weighting": args.weighting, "rows": rows}
    if args.road is not None:
        doc["road"] = road_rows
    written = []
    with _Staged(args.out) as out:
        if out.path is not None:
            keys = list(rows[0])
            _write_csv(out.file("comfort.csv"), keys, [[r[k] for r in rows] for k in keys])
            written.append("comfort.csv")
            if road_rows:
                keys = list(road_rows[0])
                _write_csv(out.file("road.csv"), keys, [[r[k] for r in road_rows] for k in keys])
                written.append("road.csv")
            if args.speeds is not None:
                _comfort_map_png(cmap, speeds, road_rows, boundary_text, args,
                                 out.file("comfort_map.png"))
                written.append("comfort_map.png")
    if args.json:
        print(_json(doc))
    else:
        where = point if isinstance(point, str) else f"x = {point:g} m forward of the CG"
        print(f"ISO 2631 comfort of {case_source} at {where}; exact steady state; exposure under "
              f"the ISO 2631:1978 {boundary_text} boundary over the 1-80 Hz one-third-octave "
              f"bands, a_w with the ISO 2631-1 {args.weighting} weighting")
        texts = _speed_texts(speeds)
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
        print(_text_table(["case", "U [km/h]", "f [Hz]", "band [Hz]", "band RMS [m/s^2]",
                           "allowed exposure", "a_w [m/s^2]", "comfort reaction"], table,
                          right=(1, 2, 3, 4, 6)))
        print("f: strongest line; band: the one-third-octave band that limits the exposure; "
              "band RMS: the RMS in that band")
        if road_rows:
            print()
            print(f"Random road, ISO 8608 class {args.road}, {args.weighting}-weighted a_w of "
                  f"{point} in closed form, two routes: exact wheelbase delay (frequency "
                  f"integral) and H2 norm of an LTI model with a Pade delay")
            print(_text_table(
                ["U [km/h]", "a_w exact, ISO 8608 band", "exact, all frequencies",
                 "H2 / Pade, all frequencies", "H2 vs exact", "Pade", "comfort reaction"],
                [[vtext[r["speed_kmh"]], f"{r['a_w_m_s2']:.4f}",
                  f"{r['a_w_all_frequencies_m_s2']:.4f}", f"{r['a_w_h2_pade_m_s2']:.4f}",
                  f"{100 * r['h2_relative_difference']:+.2g} %",
                  f"{r['pade_order']} x {r['pade_sections']}", r["reaction"]]
                 for r in road_rows], right=(0, 1, 2, 3, 4)))
            print("a_w [m/s^2]; the comfort reaction is that of the exact a_w over the ISO 8608 "
                  "band; 'H2 vs exact' compares the two all-frequency values (Pade order x "
                  "sections)")
    out.written(args, written)
    return 0


def _comfort_map_png(cmap, speeds, road_rows, boundary_text, args, path):
    from ..plotting import comfort_map_plot

    extra = ({f"ISO 8608 class {args.road} road": [r["a_w_m_s2"] for r in road_rows]}
             if road_rows else None)
    fig = comfort_map_plot(cmap, extra_a_w=extra, fig=_new_figure((10.5, 7.5)),
                           title=f"Comfort map over speed at {_point_words(cmap.point)} "
                                 f"[{args.coupling} coupling], exact steady state\nexposure "
                                 f"under the ISO 2631:1978 {boundary_text} boundary, "
                                 f"{args.weighting}-weighted a_w")
    fig.savefig(path, dpi=100)


def _point_words(point) -> str:
    return point if isinstance(point, str) else f"x = {point:g} m forward of the CG"


# ------------------------------------------------------------------- paper
class _Progress:
    """Progress display on a stream: a one-line bar on a terminal, plain lines otherwise."""

    def __init__(self, stream=None):
        self.stream = sys.stderr if stream is None else stream
        isatty = getattr(self.stream, "isatty", None)
        self.tty = bool(isatty and isatty())
        self._open = False

    def __call__(self, step: int, total: int, message: str) -> None:
        total = max(int(total), 1)
        step = min(max(int(step), 0), total)
        message = " ".join(str(message).split())
        if self.tty:
            width = shutil.get_terminal_size((80, 20)).columns
            bar_w = 24
            done = round(bar_w * step / total)
            line = f"[{'#' * done}{'-' * (bar_w - done)}] {step}/{total} {message}"
            line = line[: max(width - 1, 10)]
            self.stream.write("\r" + line.ljust(max(width - 1, 10)))
            self._open = True
        else:
            self.stream.write(f"motocontrol paper: [{step}/{total}] {message}\n")
        self.stream.flush()

    def close(self) -> None:
        if self._open:
            self.stream.write("\n")
            self.stream.flush()
            self._open = False


def _cmd_paper(args: argparse.Namespace) -> int:
    import shlex

    from ..report import reproduce_paper

    params = None if args.params is None else _load_params(args.params)
    out = Path(args.out)
    _check_out(out)

    command = "motocontrol paper"  # quoted in the report: how to regenerate it
    if args.params is not None:
        command += f" --params {shlex.quote(args.params)}"
    if args.coupling != "paper":
        command += f" --coupling {args.coupling}"
    progress = _Progress()
    try:
        # reproduce_paper builds everything in a temporary folder next to
        # out and moves it into place only on success (nothing partial).
        report = reproduce_paper(out, params, args.coupling, progress=progress,
                                 command=command)
    finally:
        progress.close()
    out = report.out_dir
    print(f"The paper reproduced: {len(report.files)} files in {out}{os.sep}")
    html, md = out / "report.html", out / "report.md"
    print(f"report: {html}  (open {html.absolute().as_uri()} in a browser)")
    print(f"        {md}  (Markdown)")
    return 0


# ------------------------------------------------------------------ parser
_EXC_HELP = ("wheel is 'front' (default) or 'rear'; repeat the option for several; angles in "
             "rad, the paper's conventions (theta of Eq 22, alpha of Eq 23)")


class _AppendExcitation(argparse.Action):
    """Collect excitation options as (type, text) pairs, in command-line order."""

    def __call__(self, parser, namespace, values, option_string=None):
        items = list(getattr(namespace, self.dest, None) or [])
        items.append((option_string.lstrip("-"), values))
        setattr(namespace, self.dest, items)


def _add_excitation_options(p, *, road: bool) -> None:
    g = p.add_argument_group("excitations (or --study FILE)")
    p.set_defaults(excitation_options=[])
    kw = dict(action=_AppendExcitation, dest="excitation_options")
    g.add_argument("--imbalance", metavar="MASS_KG[:WHEEL[:ANGLE_RAD]]", **kw,
                   help="mass imbalance (Eqs 20-22), e.g. 0.2 or 0.18:front:3.1416; " + _EXC_HELP)
    g.add_argument("--eccentricity", metavar="AMPL_M[:WHEEL[:ANGLE_RAD]]", **kw,
                   help="tire eccentricity (radial run-out, Eqs 23-25), e.g. 0.002")
    g.add_argument("--out-of-roundness", metavar="A_M:B_M[:WHEEL]", **kw,
                   help="elliptical tire (Eqs 26-28), semi-axes in m or as multiples of the "
                        "wheel radius R, e.g. 0.35481:0.3513 or 1.01R:R")
    if road:
        g.add_argument("--road", dest="road_excitation", metavar="CLASS",
                       help="a seeded synthetic ISO 8608 road of class A-H under both tires "
                            "(the rear p/U after the front)")
        g.add_argument("--seed", type=int, default=0,
                       help="seed of the synthetic road's random phases (default 0)")
    g.add_argument("--study", metavar="FILE",
                   help="TOML study file with [[excitation]] tables (schema below)")


_STUDY_EPILOG = """
study file (TOML; command-line options override its values):
  speed_kmh = 80.0                 # [km/h]
  duration = 2.0                   # [s]   (simulate)
  dt = 5e-4                        # [s]   (simulate)
  outputs = ["z_ddot"]             # output names (simulate)
  [[excitation]]
  type = "eccentricity"            # imbalance: mass [kg], wheel, angle [rad]
  amplitude = 0.002                # eccentricity: amplitude [m], wheel, angle [rad]
  wheel = "front"                  # out-of-roundness: a, b [m or "1.01R"], wheel
  [[excitation]]                   # road: class "A"-"H", seed, dx [m] (simulate)
  type = "imbalance"
  mass = 0.18
  angle = 3.1416
"""


class _Subparsers:
    """Adds subcommands with wrapped descriptions and verbatim example epilogs."""

    def __init__(self, parser, action):
        self.parser = parser
        self.action = action

    def add(self, name: str, *, help: str, description: str, epilog: str):
        import textwrap

        p = self.action.add_parser(name, help=help,
                                   description=textwrap.fill(description, width=88),
                                   epilog=epilog, formatter_class=_FORMATTER)
        self.parser.commands[name] = p
        return p


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of the ``motocontrol`` command."""
    from .._version import __version__

    parser = _Parser(
        prog="motocontrol",
        description="10-DOF motorcycle ride model with tire-wheel nonuniformities "
                    "(python-control system, modal analysis, ISO 2631 comfort).",
        epilog="examples:\n  motocontrol paper                      # reproduce the paper\n"
               "  motocontrol modes\n  motocontrol params --template my_bike.toml\n"
               "  motocontrol frf --speed 80 --out frf80\n"
               "  motocontrol simulate --eccentricity 0.002 --speed 80 --out ecc\n"
               "  motocontrol comfort --speeds 20:160:15 --out map\n\n"
               "'motocontrol COMMAND --help' shows each command's options.",
        formatter_class=_FORMATTER,
    )
    parser.add_argument("--version", action="version", version=f"motocontrol {__version__}")
    # Not required here: main() says which is missing, after unknown options are named.
    action = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub = _Subparsers(parser, action)

    # modes
    p = sub.add(
        "modes", help="natural frequencies, damping and mode shapes (the paper's Table 1)",
        description="Print the modal table: undamped natural frequency from (K, M), damped "
                    "frequency and damping ratio from the state matrix, dominant coordinates "
                    "and a description generated from each mode shape.",
        epilog="examples:\n  motocontrol modes\n  motocontrol modes --coupling absolute\n"
               "  motocontrol modes --params my_bike.toml --json",
    )
    _add_model_options(p)
    p.add_argument("--json", action="store_true", help="print JSON instead of a text table")
    p.set_defaults(func=_cmd_modes)

    # params
    p = sub.add(
        "params", help="show a parameter set with units, or write an editable parameter file",
        description="Show the parameters (SI units, with descriptions) of the shipped default "
                    "set (the paper's Pirelli motorcycle) or of --params FILE, or write them "
                    "as an editable TOML parameter file to start your own motorcycle from.",
        epilog="examples:\n  motocontrol params --show\n  motocontrol params --show --json\n"
               "  motocontrol params --template my_bike.toml\n"
               "  motocontrol params --show --params my_bike.toml\n\n"
               "The file has a [source] table (note) and a [parameters] table with every "
               "parameter;\nthe measured form of Eqs 29-32 ([measured]) is also accepted by "
               "--params.",
    )
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument("--show", action="store_true", help="print the parameters with units")
    g.add_argument("--template", metavar="FILE",
                   help="write an editable TOML parameter file (never overwrites a file)")
    p.add_argument("--params", metavar="FILE",
                   help="parameter file to show or copy (default: the paper's Pirelli "
                        "motorcycle)")
    p.add_argument("--json", action="store_true",
                   help="with --show: print name/value/unit/description records as JSON")
    p.set_defaults(func=_cmd_params)

    # frf
    p = sub.add(
        "frf", help="frequency responses (Eq 16), with the exact or Pade wheelbase delay (Eq 19)",
        description="Frequency response of chosen outputs. With --speed the input is one road "
                    "profile zg under the front tire that reaches the rear tire p/U later "
                    "(Eq 19): --delay exact (default with --speed) evaluates "
                    "H_f + H_r exp(-j w p/U) exactly, --delay pade uses an LTI model with a Pade "
                    "delay on the rear input. --delay none (default without --speed) gives the "
                    "plain FRF to each --input. Magnitudes are in output unit per input unit, "
                    "phases in degrees (wrapped).",
        epilog="examples:\n"
               "  motocontrol frf                                   # saddle accel. / zg_f\n"
               "  motocontrol frf --speed 80 --out fig2             # Fig 2 style, CSV + Bode\n"
               "  motocontrol frf --speed 80 --delay pade --pade-order 8 --json\n"
               "  motocontrol frf --output z_ddot --output mu_ddot --input zg_r --input zg_f\n"
               "  motocontrol frf --fmin 1 --fmax 30 --points 200 --output defl_f\n\n"
               "files in --out: frf.csv (frequency_hz, then per channel\n"
               "  <output>/<input>_magnitude_<unit>, e.g. z_saddle_ddot/zg_magnitude_m_s2_per_m, "
               "and\n  <output>/<input>_phase_deg), bode.png",
    )
    _add_model_options(p)
    p.add_argument("--output", action="append", metavar="NAME",
                   help="output name, repeatable (default z_saddle_ddot, the saddle vertical "
                        "acceleration of Fig 2; an unknown name lists the known ones)")
    p.add_argument("--input", action="append", metavar="NAME",
                   help=f"input name with --delay none, repeatable (default zg_f; one of "
                        f"{', '.join(INPUTS)})")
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
                   help="Pade order per section with --delay pade (default 6)")
    p.add_argument("--pade-sections", type=int, metavar="N",
                   help="cascaded Pade sections with --delay pade (default: the fewest, up to 64, "
                        "that keep the delay error within 0.01 over the band)")
    p.add_argument("--json", action="store_true", help="print the whole table as JSON")
    _add_out_option(p, "frf.csv and bode.png")
    p.set_defaults(func=_cmd_frf)

    # simulate
    p = sub.add(
        "simulate", help="forced time response to nonuniformities or a road (CSV and a plot)",
        description="Time response from rest (control.forced_response) to tire nonuniformities "
                    "and/or an ISO 8608 road at a forward speed. Prints the RMS of each output "
                    "over the last half of the record next to the exact steady-state RMS (no "
                    "time stepping) for periodic excitations. With the paper's zero tire damping "
                    "the tire modes decay slowly, so the two differ by what is left of the "
                    "start-up transient.",
        epilog="examples:\n"
               "  motocontrol simulate --eccentricity 0.002 --speed 80\n"
               "  motocontrol simulate --imbalance 0.2 --speed 120 --output z_ddot "
               "--output z_wf_ddot --out imb\n"
               "  motocontrol simulate --eccentricity 0.002 --imbalance 0.18:front:3.1416 "
               "--speed 80 --json\n"
               "  motocontrol simulate --out-of-roundness 1.01R:R --speed 50 --duration 4\n"
               "  motocontrol simulate --road C --seed 1 --speed 80 --output z_saddle_ddot\n"
               "  motocontrol simulate --study my_study.toml --out run1\n\n"
               "files in --out: simulate.csv (time_s, then one column per output named with "
               "its unit,\n  e.g. z_ddot_m_s2), simulate.png\n" + _STUDY_EPILOG,
    )
    _add_model_options(p)
    _add_excitation_options(p, road=True)
    p.add_argument("--speed", type=float, metavar="KMH", help="forward speed [km/h]")
    p.add_argument("--duration", type=float, metavar="S", help="simulated time [s] (default 2)")
    p.add_argument("--dt", type=float, metavar="S", help="time step [s] (default 5e-4)")
    p.add_argument("--output", action="append", metavar="NAME",
                   help="output name, repeatable (default z_ddot, the sprung-mass acceleration)")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    _add_out_option(p, "simulate.csv and simulate.png")
    p.set_defaults(func=_cmd_simulate)

    # comfort
    p = sub.add(
        "comfort", help="ISO 2631 comfort verdicts of nonuniformities over speed",
        description="ISO 2631 comfort of periodic tire nonuniformities, in closed form (exact "
                    "steady state): one-third-octave band RMS, the longest allowed exposure "
                    "under an ISO 2631:1978 boundary (default reduced comfort) and the ISO "
                    "2631-1:1997 weighted a_w with its comfort reaction. The nonuniformities "
                    "given act together as one case (--separate: one case each); without any, "
                    "the paper's six front-tire cases (Fig 9). Default speeds: the paper's 50, "
                    "80 and 120 km/h.",
        epilog="examples:\n"
               "  motocontrol comfort                               # the paper's Fig 9 cases\n"
               "  motocontrol comfort --speed 80 --eccentricity 0.002 --imbalance 0.18\n"
               "  motocontrol comfort --speeds 20:160:15 --out map  # 20, 30, ..., 160 km/h: "
               "CSV + PNG\n"
               "  motocontrol comfort --speed 80 --point z_saddle_ddot --road C --json\n"
               "  motocontrol comfort --speed 100 --point 0.3 --eccentricity 0.001:rear "
               "--eccentricity 0.001 --separate\n\n"
               "files in --out: comfort.csv (one row per case and speed), road.csv (with "
               "--road),\ncomfort_map.png (with --speeds)\n" + _STUDY_EPILOG,
    )
    _add_model_options(p)
    g = p.add_mutually_exclusive_group()
    g.add_argument("--speed", type=float, action="append", metavar="KMH",
                   help="forward speed [km/h], repeatable")
    g.add_argument("--speeds", metavar="FROM:TO:N",
                   help="a comfort map over N evenly spaced speeds from FROM to TO km/h, both "
                        "included (N is a count, not a step): 20:160:15 gives 20, 30, ..., "
                        "160 km/h")
    _add_excitation_options(p, road=False)
    p.add_argument("--separate", action="store_true",
                   help="evaluate each given nonuniformity as its own case")
    p.add_argument("--point", default="z_ddot",
                   help="evaluation point on the sprung mass: an acceleration output (default "
                        "z_ddot, the centre of gravity as in the paper; z_saddle_ddot, "
                        "z_susp_r_ddot, z_susp_f_ddot) or a position x [m] forward of the CG")
    p.add_argument("--boundary", default="reduced_comfort",
                   choices=("reduced_comfort", "fatigue_decreased_proficiency", "exposure_limit"),
                   help="ISO 2631:1978 boundary for the allowed exposure (default "
                        "reduced_comfort)")
    p.add_argument("--weighting", default="Wk", choices=("Wk", "Wd"),
                   help="ISO 2631-1 frequency weighting of a_w (default Wk, vertical)")
    p.add_argument("--road", metavar="CLASS",
                   help="also the a_w on a random ISO 8608 road of this class (A-H) at each "
                        "speed, closed form")
    p.add_argument("--json", action="store_true", help="print the verdict table as JSON")
    _add_out_option(p, "comfort.csv (and road.csv, comfort_map.png)")
    p.set_defaults(func=_cmd_comfort)

    # paper
    p = sub.add(
        "paper", help="reproduce the paper: every table and figure, and a report",
        description="Regenerate the paper's Table 1 and Figs 2, 6-8, 9 and 11b (PNG and SVG, "
                    "with the CSV data behind each figure) and a report (Markdown and a "
                    "self-contained HTML page) that puts the paper's numbers next to ours.",
        epilog="examples:\n  motocontrol paper\n  motocontrol paper --out results/pirelli\n"
               "  motocontrol paper --params my_bike.toml --out my_bike\n"
               "  motocontrol paper --coupling absolute --out absolute",
    )
    _add_model_options(p)
    p.add_argument("--out", metavar="DIR", default="motocontrol-paper",
                   help="folder for the report (default ./motocontrol-paper; must not exist or "
                        "be empty: to run again, delete it or pass another --out DIR)")
    p.set_defaults(func=_cmd_paper)
    return parser


_LONG_FLOAT = re.compile(r"(?<![\w.])-?\d+\.\d{7,}(?:e[-+]?\d+)?(?![\w.])")


def _tidy_numbers(text: str) -> str:
    """Round float noise in a message (0.8725499999999999 -> 0.87255): 6 significant digits."""
    return _LONG_FLOAT.sub(lambda m: f"{float(m.group(0)):.6g}", text)


def _one_line(exc: BaseException) -> str:
    text = "; ".join(line.strip() for line in str(exc).splitlines() if line.strip())
    return _tidy_numbers(text or type(exc).__name__)


def _interrupted() -> int:
    print("motocontrol: interrupted; nothing was written to --out", file=sys.stderr)
    return 130


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit status.

    Ctrl-C prints one line and returns 130 (nothing partial is left in
    ``--out``). The console script imports the package before this runs, so
    an interrupt during those first imports is outside its reach.
    """
    try:
        parser = build_parser()
        argv = list(sys.argv[1:] if argv is None else argv)
        args, extra = parser.parse_known_args(argv)
        if extra:
            # An unknown argument after the command is that command's to report.
            try:
                before = (args.command is None
                          or argv.index(extra[0]) < argv.index(args.command))
            except ValueError:  # not found verbatim: leave it to the command
                before = False
            (parser if before else parser.commands[args.command]).error(_unknown(extra))
        if args.command is None:
            parser.error(f"no COMMAND given; one of {', '.join(parser.commands)}")
        return args.func(args)
    except BrokenPipeError:  # e.g. piped into 'head': stop quietly
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 1
    except KeyboardInterrupt:
        return _interrupted()
    except (_UsageError, ValueError, TypeError, OSError) as exc:
        if os.environ.get("MOTOCONTROL_TRACEBACK"):
            raise
        if isinstance(exc, OSError) and exc.strerror and exc.filename:
            message = f"{exc.filename}: {exc.strerror}"
        else:
            message = _one_line(exc)
        print(f"motocontrol: error: {message}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
