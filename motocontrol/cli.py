"""The ``motocontrol`` command.

Errors in what the user gave (a bad parameter file, an unknown option value)
print one line ``motocontrol: error: ...`` and exit with status 2, without a
traceback.
"""

from __future__ import annotations

import argparse
import sys
from typing import Sequence

from .model import COUPLINGS, build_model
from .modal import modal_table
from .parameters import MotorcycleParameters

__all__ = ["main", "build_parser"]


class _UsageError(Exception):
    """A user error: reported in one line, exit status 2."""


def _load_params(path: str | None) -> MotorcycleParameters:
    if path is None:
        return MotorcycleParameters.paper()
    try:
        return MotorcycleParameters.from_toml(path)
    except (ValueError, TypeError, FileNotFoundError, OSError) as exc:
        raise _UsageError(f"--params {path}: {exc}") from None


def _add_model_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--params", metavar="FILE",
                   help="parameter file (TOML); default: the paper's Pirelli motorcycle")
    p.add_argument("--coupling", choices=COUPLINGS, default="paper",
                   help="suspension coupling of Eq 10: 'paper' as printed (default, reproduces "
                        "Table 1) or 'absolute' wheel displacement")


def _cmd_modes(args: argparse.Namespace) -> int:
    model = build_model(_load_params(args.params), coupling=args.coupling)
    table = modal_table(model)
    print(table.to_json() if args.json else table.to_text())
    return 0


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of the ``motocontrol`` command."""
    parser = argparse.ArgumentParser(
        prog="motocontrol",
        description="10-DOF motorcycle ride model with tire-wheel nonuniformities "
                    "(python-control system, modal analysis, ISO 2631 comfort).",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True
    p = sub.add_parser(
        "modes", help="natural frequencies, damping and mode shapes (the paper's Table 1)",
        description="Print the modal table: undamped natural frequency from (K, M), damped "
                    "frequency and damping ratio from the state matrix, dominant coordinates "
                    "and a description generated from each mode shape.",
        epilog="examples:\n  motocontrol modes\n  motocontrol modes --coupling absolute\n"
               "  motocontrol modes --params my_bike.toml --json",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    _add_model_options(p)
    p.add_argument("--json", action="store_true", help="print JSON instead of a text table")
    p.set_defaults(func=_cmd_modes)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit status."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return args.func(args)
    except _UsageError as exc:
        print(f"motocontrol: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
