"""The atomic output folder, used by the command line and the paper report.

Results are written into a temporary folder beside the destination (same
file system, so the final move is one rename) and moved into place only when
everything was written; on any exception, ``KeyboardInterrupt`` included, the
temporary folder and every parent folder the call created are removed and the
destination is left as it was. Results are never overwritten: the
destination must be absent or an empty folder.

Stopping the program leaves nothing behind either:

* the command line turns SIGTERM and SIGHUP (and SIGINT) into exceptions
  through :func:`interrupt`, so the temporary folder is removed like on any
  error; the steps that must not be cut in half (creating the temporary
  folder, the final move, the removal) run in :func:`critical`, which holds a
  signal back until the step is done;
* a temporary folder left by a process that could not clean up (SIGKILL, a
  power cut) carries the creating process's id in its name; the next
  :class:`StagedDir` writing into the same parent folder removes those whose
  process no longer runs (only folders of this library's own prefix and of
  this host).
"""

from __future__ import annotations

import contextlib
import os
import re
import shutil
from pathlib import Path

__all__ = ["StagedDir", "check_out_dir", "critical", "interrupt", "remove_stale"]

#: Prefix of the temporary folders. Their names do not depend on the
#: destination's name, so any legal destination name works; the full name is
#: ``TMP_PREFIX + "<host>-<pid>-" + random`` (see :func:`remove_stale`).
TMP_PREFIX = ".motocontrol-tmp-"
_STALE = re.compile(re.escape(TMP_PREFIX) + r"([0-9a-f]{8})-([0-9]+)-[A-Za-z0-9_]+\Z")


def _host_tag() -> str:
    """8 hex digits naming this host (process ids mean something only on their host)."""
    import hashlib
    import socket

    return hashlib.sha1(socket.gethostname().encode("utf-8", "replace")).hexdigest()[:8]


# ------------------------------------------------------------- signals
_depth = 0        # nesting of critical()
_pending = None   # the exception a signal raised inside critical(), raised at its end
_kept = None      # interrupt(keep=True): the exception, until forget_interrupt()


def interrupt(exc: BaseException, *, keep: bool = False) -> None:
    """Raise ``exc`` now, or at the end of the current :func:`critical` step.

    Signal handlers call this (e.g. the command line's, with
    ``KeyboardInterrupt()`` for SIGINT): a signal then unwinds the program
    like an error, and every :class:`StagedDir` removes its temporary folder,
    but never in the middle of creating, moving or removing one.

    Python drops an exception raised where it cannot propagate (a garbage
    collector callback, ``__del__``, a weak reference's callback: "Exception
    ignored in ..."), and a signal handler runs wherever the program is. With
    ``keep=True`` the exception is kept until :func:`forget_interrupt`, and
    :func:`raise_lost_interrupt` (called before a :class:`StagedDir` moves
    its folder into place) raises it again, so a dropped stop still stops
    the program before it writes anything.

    Parameters
    ----------
    exc : BaseException
        The exception to raise. Inside :func:`critical` only the first one is
        kept.
    keep : bool
        Keep ``exc`` for :func:`raise_lost_interrupt` (the command line's
        handler, for the rest of its command).
    """
    global _pending, _kept
    if keep:
        _kept = exc
    if _depth:
        if _pending is None:
            _pending = exc
        return
    raise exc


def raise_lost_interrupt() -> None:
    """Raise the exception kept by ``interrupt(keep=True)`` again, if there is one.

    Called where the program goes on normally; the exception (the command
    line's ``KeyboardInterrupt`` or ``Terminated``), had it propagated,
    would have ended it before: it was dropped on its way.
    """
    if _kept is not None:
        raise _kept


def forget_interrupt() -> None:
    """Forget the exception kept by ``interrupt(keep=True)`` (its program has seen it)."""
    global _kept
    _kept = None


@contextlib.contextmanager
def critical():
    """A step that a signal (through :func:`interrupt`) must not cut in half.

    Yields
    ------
    None
        Inside, :func:`interrupt` holds its exception back; it is raised when
        the outermost critical step ends.
    """
    global _depth, _pending
    _depth += 1
    try:
        yield
    finally:
        _depth -= 1
        if _depth == 0 and _pending is not None:
            exc, _pending = _pending, None
            raise exc


def _process_gone(pid: int) -> bool:
    """Whether no process ``pid`` runs on this host (False when unsure)."""
    if os.name != "posix" or pid <= 0:
        return False
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return True
    except OSError:  # e.g. PermissionError: it runs, as another user
        return False
    return False


def remove_stale(parent) -> list[Path]:
    """Remove the temporary folders in ``parent`` left by processes that are gone.

    Only folders named like this library's own (:data:`TMP_PREFIX`, this
    host's tag and a process id) are considered, and only those whose
    process no longer runs are removed; a folder of a running process, of
    another host, or named otherwise is left alone. Errors are ignored (the
    folder stays for a later run).

    Parameters
    ----------
    parent : str or os.PathLike
        The folder to clean up.

    Returns
    -------
    list of pathlib.Path
        The folders removed.
    """
    removed = []
    host = _host_tag()
    try:
        entries = list(os.scandir(parent))
    except OSError:
        return removed
    for entry in entries:
        match = _STALE.match(entry.name)
        if match is None or match.group(1) != host:
            continue
        try:
            if not entry.is_dir(follow_symlinks=False):
                continue
        except OSError:
            continue
        if _process_gone(int(match.group(2))):
            with critical():
                shutil.rmtree(entry.path, ignore_errors=True)
            if not os.path.lexists(entry.path):
                removed.append(Path(entry.path))
    return removed


def check_out_dir(out, *, name: str = "out_dir",
                  hint: str = "delete it or give a new or empty folder") -> Path:
    """``out`` as a Path, checked to be a new or empty folder under a folder.

    Parameters
    ----------
    out : str or os.PathLike
        The destination folder.
    name : str
        How errors name the argument (``"out_dir"``, ``"--out"``).
    hint : str
        What errors tell the user to do.

    Returns
    -------
    pathlib.Path
        The destination.

    Raises
    ------
    TypeError
        If ``out`` is not a path.
    ValueError
        If a parent of ``out`` is a file, or ``out`` is a symbolic link,
        exists and is a file or a folder that is not empty.
    """
    if not isinstance(out, (str, os.PathLike)):
        raise TypeError(f"{name} must be a path, got {type(out).__name__}")
    out = Path(out)
    if str(out) == "":
        raise ValueError(f"{name} is empty; {hint}")
    if out.is_symlink():
        target = os.readlink(out)
        state = "" if out.exists() else ", which does not exist"
        raise ValueError(f"{name} {out}: is a symbolic link (to {target}{state}); results are "
                         f"moved into place by one rename, which replaces no link: give the "
                         f"folder itself or a new one")
    for parent in out.absolute().parents:  # the nearest existing folder above out
        if parent.exists():
            if not parent.is_dir():
                raise ValueError(f"{name} {out}: {parent} is a file, not a folder, so nothing "
                                 f"can be written under it; {hint}")
            break
    if out.exists() and not out.is_dir():
        raise ValueError(f"{name} {out}: exists and is not a folder; {hint}")
    if out.is_dir() and any(out.iterdir()):
        raise ValueError(f"{name} {out}: folder is not empty (results are never overwritten); "
                         f"{hint}")
    return out


class StagedDir:
    """Write results into a temporary folder; move it to ``out`` on success.

    Use as a context manager: ``path`` is the folder to write into (created
    on entry). On a normal exit it becomes ``out``; on an exception it is
    deleted, with the folders above ``out`` that were created for it.

    Parameters
    ----------
    out : str or os.PathLike
        The destination folder, absent or empty (checked on construction and
        again before the final move).
    name, hint : str
        How errors name the destination and what they tell the user to do
        (see :func:`check_out_dir`).

    Examples
    --------
    >>> import pathlib, tempfile
    >>> dest = pathlib.Path(tempfile.mkdtemp()) / "results"
    >>> with StagedDir(dest) as stage:
    ...     _ = stage.file("a.txt").write_text("done")
    >>> sorted(p.name for p in dest.iterdir())
    ['a.txt']
    """

    def __init__(self, out, *, name: str = "out_dir",
                 hint: str = "delete it or give a new or empty folder"):
        self.name, self.hint = name, hint
        self.out = check_out_dir(out, name=name, hint=hint)
        self._tmp: Path | None = None
        self._created: list[Path] = []
        self.path: Path | None = None

    def __enter__(self) -> "StagedDir":
        if self.out.absolute().parent.is_dir():
            remove_stale(self.out.absolute().parent)  # left by a process that was killed
        try:
            with critical():  # a signal here: after the folder exists, then removed below
                self._create()
        except OSError as exc:
            self._discard()
            raise ValueError(f"{self.name} {self.out}: cannot write in {exc.filename}: "
                             f"{exc.strerror}") from None
        except BaseException:
            self._discard()
            raise
        return self

    def _create(self) -> None:
        parent = self.out.absolute().parent
        missing = []
        while not parent.exists():
            missing.append(parent)
            parent = parent.parent
        for d in reversed(missing):
            try:
                d.mkdir()
            except OSError as exc:
                raise OSError(exc.errno, exc.strerror, str(parent)) from None
            self._created.append(d)
        parent = self.out.absolute().parent
        import tempfile  # here: the command line imports this module at start-up

        try:
            self._tmp = Path(tempfile.mkdtemp(prefix=f"{TMP_PREFIX}{_host_tag()}-{os.getpid()}-",
                                              dir=parent))
        except OSError as exc:
            raise OSError(exc.errno, exc.strerror, str(parent)) from None
        mask = os.umask(0)
        os.umask(mask)
        self._tmp.chmod(0o777 & ~mask)  # mkdtemp made it private (0700)
        self.path = self._tmp

    def __exit__(self, exc_type, exc, tb) -> bool:
        try:
            if exc_type is None:
                raise_lost_interrupt()  # a stop signal whose exception was dropped
                with critical():
                    self._commit()
        except BaseException:
            self._discard()
            raise
        if exc_type is not None:
            self._discard()
        return False

    def file(self, name: str) -> Path:
        """The path of a file ``name`` inside the staged folder.

        Parameters
        ----------
        name : str
            The file's name, relative to the staged folder.

        Returns
        -------
        pathlib.Path
            ``path / name`` (the file itself is not created).
        """
        return self.path / name

    def _commit(self) -> None:
        check_out_dir(self.out, name=self.name, hint=self.hint)  # still absent or empty
        if self.out.is_dir():
            self.out.rmdir()
        os.replace(self._tmp, self.out)
        self._tmp = None

    def _discard(self) -> None:
        with critical():  # a signal now waits until everything is removed
            if self._tmp is not None:
                shutil.rmtree(self._tmp, ignore_errors=True)
                self._tmp = None
            self._remove_created()

    def _remove_created(self) -> None:
        for d in reversed(self._created):
            try:
                d.rmdir()
            except OSError:
                pass
        self._created = []
