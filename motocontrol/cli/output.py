"""What the commands write: the ``--out`` folder, CSV and JSON, units in names, progress.

Nothing here imports a heavy dependency at module level (``motocontrol
--help`` must not pay for numpy or matplotlib).
"""

from __future__ import annotations

import argparse
import csv
import json
import shutil
import sys
from pathlib import Path
from typing import Sequence

from ..report.staging import raise_lost_interrupt

__all__ = ["OUT_HINT", "status", "to_json", "out_stage", "written", "write_csv", "paren",
           "unit_suffix", "with_unit", "Progress"]


#: What an error about ``--out`` tells the user to do.
OUT_HINT = "delete it or pass --out DIR with a new or empty folder"


# ---------------------------------------------------------------- output
def status(args: argparse.Namespace, text: str) -> None:
    """Print an informational line: stdout, or stderr when stdout carries JSON.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed options (``json`` decides the stream).
    text : str
        The line.
    """
    print(text, file=sys.stderr if getattr(args, "json", False) else sys.stdout)


def to_json(doc) -> str:
    """JSON text of a result document (no NaN allowed).

    Parameters
    ----------
    doc : dict
        The document.

    Returns
    -------
    str
        Indented JSON.
    """
    return json.dumps(doc, indent=2, allow_nan=False)


class _NoOut:
    """Stands in for a staged folder when no ``--out`` was given."""

    out = None
    path = None

    def __enter__(self) -> "_NoOut":
        return self

    def __exit__(self, *exc) -> bool:
        return False


def out_stage(out: str | None):
    """The staged ``--out`` folder, checked now, written on ``with``.

    Parameters
    ----------
    out : str or None
        The ``--out`` value.

    Returns
    -------
    motocontrol.report.staging.StagedDir or a stand-in
        A context manager whose ``path`` is the folder to write into (None
        without ``--out``).

    Raises
    ------
    ValueError
        If ``--out`` is not a new or empty folder (one line, exit status 2).
    """
    if out is None:
        return _NoOut()
    from ..report.staging import StagedDir

    return StagedDir(out, name="--out", hint=OUT_HINT)


def written(args: argparse.Namespace, stage, names: Sequence[str]) -> None:
    """Say which files were written into ``--out``.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed options.
    stage : StagedDir or stand-in
        From :func:`out_stage`.
    names : sequence of str
        The file names.
    """
    if stage.out is not None and names:
        status(args, "wrote " + ", ".join(str(Path(stage.out) / n) for n in names))


def write_csv(path: Path, header: Sequence[str], columns: Sequence[Sequence]) -> None:
    """Write columns as CSV, floats with ``repr`` (round-trip exact).

    Parameters
    ----------
    path : pathlib.Path
        The file.
    header : sequence of str
        Column names.
    columns : sequence of sequences
        Column values (str, None for an empty cell, or numbers).
    """
    with path.open("w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(header)
        for row in zip(*columns):
            w.writerow([_cell(v) for v in row])


def _cell(v):
    if isinstance(v, str) or v is None:
        return "" if v is None else v
    return repr(float(v))


def paren(unit: str) -> str:
    """A unit in parentheses when it is compound (``(m/s^2)``).

    Parameters
    ----------
    unit : str
        The unit.

    Returns
    -------
    str
        The unit, parenthesized if it holds "/" or a space.
    """
    return f"({unit})" if ("/" in unit or " " in unit) else unit


def unit_suffix(unit: str) -> str:
    """A unit for a CSV column name: m/s^2 -> m_s2, N m -> N_m; "" for dimensionless.

    Parameters
    ----------
    unit : str
        The unit.

    Returns
    -------
    str
        The suffix.
    """
    if unit in ("", "-", "1"):
        return ""
    return unit.replace("(", "").replace(")", "").replace("^", "").replace("/", "_") \
        .replace(" ", "_")


def with_unit(name: str, unit: str) -> str:
    """A column name with its unit suffix (``z_ddot_m_s2``).

    Parameters
    ----------
    name : str
        The signal name.
    unit : str
        Its unit.

    Returns
    -------
    str
        The column name.
    """
    suffix = unit_suffix(unit)
    return f"{name}_{suffix}" if suffix else name


class Progress:
    """Progress display on a stream: a one-line bar on a terminal, plain lines otherwise.

    Call it as ``progress(step, total, message)`` (the ``progress`` callback
    of :func:`motocontrol.report.reproduce_paper`, and of the Monte Carlo's
    chunks in ``motocontrol study``); :meth:`close` ends the bar's line.

    Parameters
    ----------
    stream : file-like, optional
        Where to write (default ``sys.stderr``).
    prefix : str
        What starts each plain line (the command).
    """

    def __init__(self, stream=None, prefix: str = "motocontrol paper"):
        self.stream = sys.stderr if stream is None else stream
        self.prefix = prefix
        isatty = getattr(self.stream, "isatty", None)
        self.tty = bool(isatty and isatty())
        self._open = False

    def __call__(self, step: int, total: int, message: str) -> None:
        raise_lost_interrupt()  # a stop signal whose exception was dropped: stop at this step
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
            self.stream.write(f"{self.prefix}: [{step}/{total}] {message}\n")
        self.stream.flush()

    def close(self) -> None:
        """End the progress bar's line (nothing to do for plain lines)."""
        if self._open:
            self.stream.write("\n")
            self.stream.flush()
            self._open = False
