"""The atomic output folder, used by the command line and the paper report.

Results are written into a temporary folder beside the destination (same
file system, so the final move is one rename) and moved into place only when
everything was written; on any exception, ``KeyboardInterrupt`` included, the
temporary folder and every parent folder the call created are removed and the
destination is left as it was. Results are never overwritten: the
destination must be absent or an empty folder.
"""

from __future__ import annotations

import os
import shutil
import tempfile
from pathlib import Path

__all__ = ["StagedDir", "check_out_dir"]

#: Prefix of the temporary folders (short, so that a long legal destination
#: name still fits the file system's name limit once the suffix is added).
TMP_PREFIX = ".motocontrol-tmp-"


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
        If a parent of ``out`` is a file, or ``out`` exists and is a file or
        a folder that is not empty.
    """
    if not isinstance(out, (str, os.PathLike)):
        raise TypeError(f"{name} must be a path, got {type(out).__name__}")
    out = Path(out)
    if str(out) == "":
        raise ValueError(f"{name} is empty; {hint}")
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
        parent = self.out.absolute().parent
        missing = []
        while not parent.exists():
            missing.append(parent)
            parent = parent.parent
        try:
            for d in reversed(missing):
                d.mkdir()
                self._created.append(d)
            self._tmp = Path(tempfile.mkdtemp(prefix=TMP_PREFIX, dir=self.out.absolute().parent))
        except OSError as exc:
            self._remove_created()
            raise ValueError(f"{self.name} {self.out}: cannot write in {parent}: "
                             f"{exc.strerror}") from None
        mask = os.umask(0)
        os.umask(mask)
        self._tmp.chmod(0o777 & ~mask)  # mkdtemp made it private (0700)
        self.path = self._tmp
        return self

    def __exit__(self, exc_type, exc, tb) -> bool:
        try:
            if exc_type is None:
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
