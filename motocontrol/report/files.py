"""The files of a report folder: CSV, Parquet, figures and text, deterministic.

:class:`ReportFiles` writes under one (staged) root and records every file,
so a report can list and link them; the paper's report
(:mod:`~motocontrol.report.write`) and the design-study report
(:mod:`~motocontrol.report.study`) both write through it.
"""

from __future__ import annotations

import csv
import io
import math
import os
from pathlib import Path
from typing import Sequence

import numpy as np

__all__ = ["ReportFiles", "csv_number", "FIGURE_DPI"]

#: Resolution of the PNG figures [dots per inch].
FIGURE_DPI = 100


def csv_number(x, fmt: str | None = None) -> str:
    """A number for a CSV cell: full precision (repr) unless a format is given.

    Parameters
    ----------
    x : float, int, bool, str or None
        The value (None: an empty cell).
    fmt : str, optional
        A format spec for floats (default ``repr``, round-trip exact).

    Returns
    -------
    str
    """
    if x is None:
        return ""
    if isinstance(x, (bool, np.bool_)):
        return "true" if x else "false"
    if isinstance(x, (int, np.integer)):
        return str(int(x))
    if isinstance(x, (float, np.floating)):
        x = float(x)
        if math.isnan(x):
            return "nan"
        return repr(x) if fmt is None else format(x, fmt)
    return str(x)



def _can_fork() -> bool:
    """Whether a forked child may draw figures: Linux, 2 usable cores or more, one thread."""
    import sys
    import threading

    if not sys.platform.startswith("linux") or threading.active_count() != 1:
        return False
    try:
        return len(os.sched_getaffinity(0)) >= 2
    except (AttributeError, OSError):
        return False


class ReportFiles:
    """The files of a report folder, written under a root, with deterministic figures.

    Parameters
    ----------
    root : pathlib.Path
        The (empty, staged) folder; ``figures/`` and ``data/`` are made in it.

    Attributes
    ----------
    files : list of str
        Every file written, relative to the root.
    png : dict of str to bytes
        The PNG of each figure by stem, for :func:`~motocontrol.report.to_html`.
    """

    def __init__(self, root: Path):
        self.root = root
        self.files: list[str] = []
        self.png: dict[str, bytes] = {}
        for sub in ("figures", "data"):
            (root / sub).mkdir()

    def _path(self, rel: str) -> Path:
        self.files.append(rel)
        return self.root / rel

    def csv(self, stem: str, header: Sequence[str], rows) -> str:
        """Write ``data/<stem>.csv``, numbers at full precision.

        Parameters
        ----------
        stem : str
            The file stem.
        header : sequence of str
            The column names.
        rows : iterable of sequences
            The rows (strings as they are, numbers by :func:`csv_number`).

        Returns
        -------
        str
            The relative path.
        """
        rel = f"data/{stem}.csv"
        with open(self._path(rel), "w", newline="", encoding="utf-8") as fh:
            w = csv.writer(fh, lineterminator="\n")
            w.writerow(header)
            for r in rows:
                w.writerow([csv_number(v) if not isinstance(v, str) else v for v in r])
        return rel

    def figure(self, fig, stem: str) -> None:
        """Write ``figures/<stem>.png`` and ``.svg`` of a figure (no dates, fixed layout).

        Parameters
        ----------
        fig : matplotlib.figure.Figure
            The figure (its layout is frozen after one pass).
        stem : str
            The file stem.
        """
        self._record(stem, self._save(fig, stem))

    def figures(self, figures, meanwhile=None) -> None:
        """Write several figures as :meth:`figure` does, two at a time where that is safe.

        On Linux with two usable cores or more, in a process running one
        thread, a forked child and this process take the figures in turn from
        one queue; otherwise they are drawn one after the other. The files are
        the same.

        Parameters
        ----------
        figures : sequence of (str, callable)
            ``(stem, draw)``: ``draw()`` makes the figure of that file stem;
            taken in this order (the slowest first keeps both processes busy
            to the end).
        meanwhile : callable, optional
            Run once every figure has been taken, while the child may still
            be drawing (after the figures when they are drawn one by one).
        """
        figures = list(figures)
        if len(figures) < 2 or len(figures) > 255 or not _can_fork():
            for stem, draw in figures:
                self.figure(draw(), stem)
            if meanwhile is not None:
                meanwhile()
            return
        data = self._save_forked(figures, meanwhile)
        for stem, _ in figures:
            self._record(stem, data[stem])

    def _record(self, stem: str, png: bytes) -> None:
        self.files += [f"figures/{stem}.png", f"figures/{stem}.svg"]
        self.png[stem] = png

    def _save(self, fig, stem: str) -> bytes:
        """Write the PNG and the SVG of a figure; the PNG's bytes."""
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        from .._figures import freeze_layout

        # The layout pass and the PNG then draw with one renderer, which keeps
        # the text extents measured for the layout.
        FigureCanvasAgg(fig)
        # Lay out once (constrained layout is the slow part of saving): both
        # formats share the positions, and each is drawn once.
        freeze_layout(fig)
        buf = io.BytesIO()
        fig.savefig(buf, format="png", dpi=FIGURE_DPI, metadata={"Software": None})
        data = buf.getvalue()
        (self.root / f"figures/{stem}.png").write_bytes(data)
        fig.savefig(self.root / f"figures/{stem}.svg", format="svg",
                    metadata={"Date": None, "Creator": "motocontrol"})
        return data

    def _save_forked(self, figures, meanwhile) -> dict:
        """Save the figures here and in a forked child, from one queue; each PNG's bytes.

        The queue is a pipe holding one byte per figure, read one byte at a
        time by both processes. The child reports each figure it saved (one
        byte) and, on an exception, the pickled exception after a 255 byte,
        which is raised here. The child never returns into the caller's frames
        (it ends with ``os._exit``), takes the default action on SIGINT,
        SIGTERM and SIGHUP, and is killed if this process fails or is
        interrupted first, so it never writes into a folder being removed.
        """
        import pickle
        import signal

        queue_r, queue_w = os.pipe()
        os.write(queue_w, bytes(range(len(figures))))
        os.close(queue_w)
        sigs = {signal.SIGINT, signal.SIGTERM, signal.SIGHUP}
        mask = signal.pthread_sigmask(signal.SIG_BLOCK, sigs)  # no handler runs in the child
        try:
            done_r, done_w = os.pipe()
            pid = os.fork()
            if pid == 0:
                self._child(figures, queue_r, done_r, done_w, sigs, mask)  # does not return
        finally:
            signal.pthread_sigmask(signal.SIG_SETMASK, mask)
        os.close(done_w)
        data, report, status = {}, b"", None
        try:
            while k := os.read(queue_r, 1):
                stem, draw = figures[k[0]]
                data[stem] = self._save(draw(), stem)
            if meanwhile is not None:
                meanwhile()
            while chunk := os.read(done_r, 1 << 16):  # until the child ends
                report += chunk
            status = os.waitstatus_to_exitcode(os.waitpid(pid, 0)[1])
        finally:
            os.close(queue_r)
            os.close(done_r)
            if status is None:
                os.kill(pid, signal.SIGKILL)
                os.waitpid(pid, 0)
        done, _, err = report.partition(b"\xff")
        if err:
            raise pickle.loads(err)
        if status != 0:
            raise RuntimeError(f"drawing figures in a child process failed (exit status "
                               f"{status})")
        for k in done:
            stem = figures[k][0]
            data[stem] = (self.root / f"figures/{stem}.png").read_bytes()
        return data

    def _child(self, figures, queue_r, done_r, done_w, sigs, mask) -> None:
        import pickle
        import signal

        def send(msg: bytes) -> None:
            while msg:
                msg = msg[os.write(done_w, msg):]

        status = 1
        try:
            os.close(done_r)
            for s in sigs:
                signal.signal(s, signal.SIG_DFL)
            signal.pthread_sigmask(signal.SIG_SETMASK, mask)
            # A font file opened before the fork has one read offset for both
            # processes. matplotlib empties its font cache in a forked child;
            # cached mathtext layouts still hold such fonts.
            from matplotlib.mathtext import MathTextParser

            getattr(MathTextParser._parse_cached, "cache_clear", lambda: None)()
            while k := os.read(queue_r, 1):
                stem, draw = figures[k[0]]
                self._save(draw(), stem)
                send(k)
            status = 0
        except BaseException as exc:
            try:
                try:
                    msg = pickle.dumps(exc)
                except Exception:
                    msg = pickle.dumps(RuntimeError(f"{type(exc).__name__}: {exc}"))
                send(b"\xff" + msg)
            except BaseException:
                pass
        finally:
            os._exit(status)

    def text(self, rel: str, content: str) -> None:
        """Write a UTF-8 text file.

        Parameters
        ----------
        rel : str
            Its path relative to the root.
        content : str
            The text.
        """
        with open(self._path(rel), "w", newline="\n", encoding="utf-8") as fh:
            fh.write(content)

    def frame(self, stem: str, frame, *, csv: bool = True) -> tuple[str, ...]:
        """Write a pandas DataFrame as ``data/<stem>.parquet`` (pyarrow) and ``data/<stem>.csv``.

        Parameters
        ----------
        stem : str
            The file stem.
        frame : pandas.DataFrame
            The table (its index is not written).
        csv : bool
            Write the CSV too (floats round-trip exact).

        Returns
        -------
        tuple of str
            The relative paths written.
        """
        out = [f"data/{stem}.parquet"]
        frame.to_parquet(self._path(out[0]), engine="pyarrow", index=False)
        if csv:
            out.append(f"data/{stem}.csv")
            frame.to_csv(self._path(out[1]), index=False, lineterminator="\n",
                         float_format="%.17g")
        return tuple(out)
