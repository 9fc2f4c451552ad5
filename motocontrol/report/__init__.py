"""The paper's report: prose, rendering, and the files of ``motocontrol paper``.

* :mod:`~motocontrol.report.document`: the prose, from a
  :class:`~motocontrol.paper.PaperStudy`;
* :mod:`~motocontrol.report.render`: Markdown and self-contained HTML
  (markdown-it-py);
* :mod:`~motocontrol.report.write`: :func:`reproduce_paper`,
  :func:`write_report` and :func:`paper_command`.
"""

from . import document, render, write
from .document import *  # noqa: F401,F403
from .render import *  # noqa: F401,F403
from .write import *  # noqa: F401,F403

__all__ = (["document", "render", "write"] + write.__all__
           + [n for n in document.__all__ + render.__all__ if n not in write.__all__])
