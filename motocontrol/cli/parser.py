"""The ``motocontrol`` parser and the dispatch to its commands.

Building the parser imports every command module, and every command module
is light: each imports the library (numpy, python-control, matplotlib) inside
its ``run`` function, so ``motocontrol --help`` and ``motocontrol COMMAND
--help`` answer without importing them.
"""

from __future__ import annotations

import argparse
import os
import signal
import sys
import textwrap
from typing import Sequence

from . import comfort, frf, modes, paper, params, simulate
from .common import UsageError, one_line

__all__ = ["build_parser", "main", "COMMANDS"]

#: The command modules, in the order ``--help`` lists them. Each has
#: ``NAME``, ``HELP``, ``DESCRIPTION``, ``EPILOG``, ``add_arguments(parser)``
#: and ``run(args) -> int``.
COMMANDS = (modes, params, frf, simulate, comfort, paper)

_FORMATTER = argparse.RawDescriptionHelpFormatter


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


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of the ``motocontrol`` command.

    Returns
    -------
    argparse.ArgumentParser
        The parser; its ``commands`` attribute maps each command name to its
        subparser, and a parsed namespace's ``func`` is the command's ``run``.

    See Also
    --------
    main : parse and run a command line.
    """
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
    for command in COMMANDS:
        p = action.add_parser(command.NAME, help=command.HELP,
                              description=textwrap.fill(command.DESCRIPTION, width=88),
                              epilog=command.EPILOG, formatter_class=_FORMATTER)
        command.add_arguments(p)
        p.set_defaults(func=command.run)
        parser.commands[command.NAME] = p
    return parser


def interrupted(out: str | None = None) -> int:
    """Report a Ctrl-C in one line on stderr.

    Parameters
    ----------
    out : str, optional
        The ``--out`` folder of the command, if any (nothing was written
        into it).

    Returns
    -------
    int
        The exit status, 130.
    """
    where = f"; nothing was written to --out {out}" if out else ""
    print(f"motocontrol: interrupted{where}", file=sys.stderr)
    return 130


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line.

    Parameters
    ----------
    argv : sequence of str, optional
        The arguments after the program name (default: ``sys.argv[1:]``).

    Returns
    -------
    int
        The exit status: 0 on success, 2 for an error in what the user gave
        (one line ``motocontrol: error: ...`` on stderr; set
        ``MOTOCONTROL_TRACEBACK=1`` for a traceback), 130 after Ctrl-C (one
        line; nothing partial is left in ``--out``), 1 for a closed pipe.

    See Also
    --------
    build_parser : the parser, with every command's options.
    """
    args = None
    try:
        if signal.getsignal(signal.SIGINT) is not signal.SIG_IGN:
            # From here on Ctrl-C is a KeyboardInterrupt: output folders clean up.
            signal.signal(signal.SIGINT, signal.default_int_handler)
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
        return interrupted(getattr(args, "out", None))
    except (UsageError, ValueError, TypeError, OSError) as exc:
        if os.environ.get("MOTOCONTROL_TRACEBACK"):
            raise
        if isinstance(exc, OSError) and exc.strerror and exc.filename:
            message = f"{exc.filename}: {exc.strerror}"
        else:
            message = one_line(exc)
        print(f"motocontrol: error: {message}", file=sys.stderr)
        return 2
