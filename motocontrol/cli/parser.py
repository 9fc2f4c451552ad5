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
import warnings
from pathlib import Path
from typing import Sequence

from ..report import staging as _staging
from . import comfort, frf, modes, paper, params, simulate, study
from .errors import Terminated, UsageError, one_line

__all__ = ["build_parser", "main", "COMMANDS"]

#: The command modules, in the order ``--help`` lists them. Each has
#: ``NAME``, ``HELP``, ``DESCRIPTION``, ``EPILOG``, ``add_arguments(parser)``
#: and ``run(args) -> int``.
COMMANDS = (modes, params, frf, simulate, comfort, study, paper)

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


def _nothing_written(out: str | None) -> str:
    """``"; nothing was written to --out X"`` when that is so, else ``""``."""
    if not out:
        return ""
    try:
        path = Path(out)
        if path.is_dir() and any(path.iterdir()):
            return ""  # it existed and held files, or the results were just moved in
    except OSError:
        return ""
    return f"; nothing was written to --out {out}"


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
    print(f"motocontrol: interrupted{_nothing_written(out)}", file=sys.stderr)
    return 130


def terminated(exc: Terminated, out: str | None = None) -> int:
    """Report a SIGTERM or SIGHUP in one line on stderr.

    Parameters
    ----------
    exc : Terminated
        The signal, as raised by the handler.
    out : str, optional
        The ``--out`` folder of the command, if any.

    Returns
    -------
    int
        The exit status, 128 + the signal's number (143 for SIGTERM, 129 for
        SIGHUP), as a shell reports a process ended by that signal.
    """
    print(f"motocontrol: terminated by {exc.name}{_nothing_written(out)}", file=sys.stderr)
    return 128 + exc.signum


#: The signals that stop a command cleanly (those the system knows).
STOP_SIGNALS = tuple(getattr(signal, n) for n in ("SIGINT", "SIGTERM", "SIGHUP")
                     if hasattr(signal, n))
_stopping = False  # a stop signal was raised: later ones are ignored while unwinding
#: The exception a stop signal raised, kept: code the signal interrupts (a C
#: extension calling back into Python, e.g. matplotlib while it draws) may turn
#: it into an error of its own, which must still be reported as the stop.
_received: BaseException | None = None


def _on_stop_signal(signum, frame) -> None:
    """Turn a stop signal into an exception (held back in a critical step)."""
    global _stopping, _received
    if _stopping:
        return  # already unwinding: a second Ctrl-C must not cut the cleanup short
    _stopping = True
    _received = KeyboardInterrupt() if signum == signal.SIGINT else Terminated(signum)
    _staging.interrupt(_received, keep=True)  # raised again if dropped on its way


def _stopped(args) -> int | None:
    """The exit status of a stop signal received during the command, or None."""
    if isinstance(_received, KeyboardInterrupt):
        return interrupted(getattr(args, "out", None))
    if isinstance(_received, Terminated):
        return terminated(_received, getattr(args, "out", None))
    return None


def _install_signal_handlers(saved: dict) -> None:
    """Handle SIGINT, SIGTERM and SIGHUP; record the handlers replaced in ``saved``.

    A signal that is ignored (``nohup``, a background job's SIGINT) stays
    ignored. Outside the main thread nothing is installed. Each handler is
    recorded before it is replaced, so that a signal arriving while the
    later ones are installed (the first handler raising) leaves ``saved``
    complete for the restore.
    """
    global _stopping, _received
    _stopping, _received = False, None
    for signum in STOP_SIGNALS:
        try:
            old = signal.getsignal(signum)
            if old is signal.SIG_IGN:
                continue
            saved[signum] = old
            signal.signal(signum, _on_stop_signal)
        except (ValueError, OSError):  # not the main thread
            saved.pop(signum, None)
            continue


def _restore_signal_handlers(saved: dict) -> None:
    for signum, old in saved.items():
        try:
            signal.signal(signum, signal.SIG_DFL if old is None else old)
        except (ValueError, OSError):
            pass


def _error(exc: BaseException) -> str:
    """The one-line message of a user error."""
    if isinstance(exc, OSError) and exc.strerror and exc.filename:
        return f"{exc.filename}: {exc.strerror}"
    if isinstance(exc, MemoryError):
        return ("not enough memory for what was asked (MemoryError); ask for less (e.g. fewer "
                "--points, a shorter --duration, a larger --dt)")
    if isinstance(exc, (ArithmeticError, RuntimeWarning)):
        return (f"a value given is too large or too small to compute with ({type(exc).__name__}"
                f": {one_line(exc)}); check the values of the options and the parameter file")
    return one_line(exc)


#: The messages of numpy's floating-point warnings, which the commands raise as errors.
_FP_WARNINGS = r"(overflow|invalid value|divide by zero|underflow) encountered"


def _internal_error(exc: BaseException) -> str:
    """The one-line report of an unexpected exception: a bug, with where it was raised."""
    import traceback

    package = Path(__file__).resolve().parent.parent  # the motocontrol folder
    where = ""
    for frame in reversed(traceback.extract_tb(exc.__traceback__)):  # innermost in motocontrol
        try:
            rel = Path(frame.filename).resolve().relative_to(package.parent)
        except (ValueError, OSError):
            continue
        if rel.parts[:1] == (package.name,):
            where = f" at {rel.as_posix()}:{frame.lineno}"
            break
    return (f"motocontrol: internal error{where}: {type(exc).__name__}: {one_line(exc)} (a bug "
            f"in motocontrol, not in what you gave: please report it with the command line; "
            f"MOTOCONTROL_TRACEBACK=1 shows the traceback)")


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line.

    Parameters
    ----------
    argv : sequence of str, optional
        The arguments after the program name (default: ``sys.argv[1:]``).

    Returns
    -------
    int
        The exit status: 0 on success; 2 for an error in what the user gave
        (one line ``motocontrol: error: ...`` on stderr; set
        ``MOTOCONTROL_TRACEBACK=1`` for a traceback), including a
        ValueError, TypeError, OverflowError, ZeroDivisionError or
        MemoryError raised by the library; 130 after Ctrl-C and 128 + the
        signal's number after SIGTERM (143) or SIGHUP (129), with one line,
        nothing partial left in ``--out`` and the temporary folder removed;
        141 (128 + SIGPIPE) for a closed pipe (output piped into ``head``:
        no message), and 1 for an internal error (a bug: one line
        ``motocontrol: internal error at FILE:LINE: ...`` asking for a
        report; ``MOTOCONTROL_TRACEBACK=1`` shows the traceback).

    See Also
    --------
    build_parser : the parser, with every command's options.
    """
    args = None
    saved: dict = {}
    try:
        # inside the try: a stop signal arriving between two of the handlers
        # (the first one installed raises) is reported like any other
        _install_signal_handlers(saved)
        parser = build_parser()
        program = argv is None  # the whole process: it exits when this returns
        argv = list(sys.argv[1:] if argv is None else argv)
        args, extra = parser.parse_known_args(argv)
        args.program = program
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
        with warnings.catch_warnings():
            # numpy's floating-point warnings (an overflow, 0/0) mean a value out of
            # range: an error in one line, not a warning and a wrong number
            warnings.filterwarnings("error", category=RuntimeWarning, message=_FP_WARNINGS)
            status = args.func(args)
        # a stop signal whose exception was dropped on its way (Python ignores one raised
        # in a garbage-collector callback or __del__): the command still reports the stop
        stopped = _stopped(args)
        return status if stopped is None else stopped
    except BrokenPipeError:  # e.g. piped into 'head': stop quietly, as SIGPIPE would
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 128 + signal.SIGPIPE if hasattr(signal, "SIGPIPE") else 1
    except KeyboardInterrupt:
        return interrupted(getattr(args, "out", None))
    except Terminated as exc:
        return terminated(exc, getattr(args, "out", None))
    except (UsageError, ValueError, TypeError, OSError, ArithmeticError, MemoryError,
            RuntimeWarning) as exc:
        stopped = _stopped(args)  # the stop signal, turned into this error by other code
        if stopped is not None:
            return stopped
        if os.environ.get("MOTOCONTROL_TRACEBACK"):
            raise
        print(f"motocontrol: error: {_error(exc)}", file=sys.stderr)
        return 2
    except Exception as exc:  # noqa: BLE001 - a bug: one line and a hint, not a traceback
        stopped = _stopped(args)
        if stopped is not None:
            return stopped
        if os.environ.get("MOTOCONTROL_TRACEBACK"):
            raise
        print(_internal_error(exc), file=sys.stderr)
        return 1
    finally:
        _restore_signal_handlers(saved)
        _staging.forget_interrupt()
