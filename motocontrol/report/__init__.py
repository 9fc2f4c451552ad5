"""The paper's report: prose, rendering, and the files of ``motocontrol paper``.

* :mod:`~motocontrol.report.document`: the prose, from a
  :class:`~motocontrol.paper.PaperStudy`;
* :mod:`~motocontrol.report.render`: Markdown and self-contained HTML
  (markdown-it-py);
* :mod:`~motocontrol.report.write`: :func:`reproduce_paper`,
  :func:`write_report` and :func:`paper_command`.
"""

from . import render as _render_module
from . import write as _write_module
from . import render, write  # noqa: F401
from .document import __all__ as _document_all
from .document import *  # noqa: F401,F403
from .render import *  # noqa: F401,F403
from .write import *  # noqa: F401,F403

__all__ = ["document", "render", "write"] + _write_module.__all__ + [n for n in _document_all + _render_module.__all__
                                   if n not in _write_module.__all__]
