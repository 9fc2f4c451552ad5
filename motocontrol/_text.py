"""Plain-text tables shared by the result objects and the command line."""

from __future__ import annotations

from typing import Sequence


def text_table(head: Sequence[str], rows: Sequence[Sequence[object]], right=()) -> str:
    """Columns padded to their widest cell, a dashed rule under the header.

    Parameters
    ----------
    head : sequence of str
        Column titles.
    rows : sequence of sequences
        Cells (turned into text with ``str``).
    right : collection of int
        Indices of the columns to right-align (numbers).

    Returns
    -------
    str
        The table, one line per row (no trailing newline).

    Examples
    --------
    >>> print(text_table(["mode", "f [Hz]"], [["bounce", "1.87"], ["pitch", "2.67"]], right=(1,)))
    mode    f [Hz]
    ------  ------
    bounce    1.87
    pitch     2.67
    """
    rows = [list(map(str, r)) for r in rows]
    w = [max(len(x) for x in col) for col in zip(head, *rows)]

    def fmt(r):
        return "  ".join(c.rjust(wi) if i in right else c.ljust(wi)
                         for i, (c, wi) in enumerate(zip(r, w))).rstrip()

    return "\n".join([fmt(head), "  ".join("-" * wi for wi in w)] + [fmt(r) for r in rows])
