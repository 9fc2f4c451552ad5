"""Reports: the paper's (``motocontrol paper``) and a design study's (``motocontrol study``).

* :mod:`~motocontrol.report.document`: the paper report's prose, from a
  :class:`~motocontrol.paper.PaperStudy`;
* :mod:`~motocontrol.report.render`: Markdown and self-contained HTML
  (markdown-it-py);
* :mod:`~motocontrol.report.write`: :func:`reproduce_paper`,
  :func:`write_report` and :func:`paper_command`;
* :mod:`~motocontrol.report.files`: the files of a report folder (CSV,
  Parquet, figures, text), shared by both reports;
* :mod:`~motocontrol.report.study`: :func:`~motocontrol.report.study.write_study`,
  a design study's tables, metadata, figures and HTML summary.
"""

from . import document, files, render, study, write
from .document import *  # noqa: F401,F403
from .render import *  # noqa: F401,F403
from .write import *  # noqa: F401,F403

__all__ = (["document", "render", "write", "files", "study"] + write.__all__
           + [n for n in document.__all__ + render.__all__ if n not in write.__all__])
