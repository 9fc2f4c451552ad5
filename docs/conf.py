"""Sphinx configuration of the motocontrol documentation.

Build (warnings are errors, as in tests/test_docs.py; ``-j auto`` halves the
time on two cores)::

    python -m sphinx -W --keep-going -b html docs docs/_build/html

The generated tables (README set-up commands, parameters, energy terms,
outputs, Table 1, Fig 9 verdicts, command-line help) come from the directives
in docs/_ext/motodocs.py, which read the library. The example gallery runs
every ``examples/*.py`` headless when the builder starts (in parallel, about
half a minute on two cores; motodocs.run_examples) into the build side of the
tree (``<doctreedir>/gallery``) and shows the PNGs each writes; outputs are
reused while the scripts and the library are unchanged. With
``MOTOCONTROL_EXAMPLES_OUTPUT=DIR`` (one ``--out`` folder per script,
``DIR/<script stem>/``, as the test suite writes them) the build embeds those
PNGs instead of running the scripts. Nothing is written into the source tree.
"""

import os
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE / "_ext"))
sys.path.insert(0, str(HERE.parent))  # the checkout's motocontrol, even if not installed
os.environ.setdefault("MPLBACKEND", "Agg")  # importing the plotting module stays headless

import motocontrol  # noqa: E402

project = "motocontrol"
author = "the motocontrol developers"
copyright = "motocontrol developers, BSD-3-Clause"
release = motocontrol.__version__
version = release

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "matplotlib.sphinxext.plot_directive",
    "numpydoc",
    "motodocs",
]

root_doc = "index"
smartquotes = False  # quotes in generated text are code ('coupling="paper"')
exclude_patterns = ["_build", "_ext", "Thumbs.db", ".DS_Store"]
templates_path = []

# autodoc: signatures without type hints (the numpydoc sections give the
# types with units); members in source order.
autodoc_typehints = "none"
autodoc_member_order = "bysource"
# No ``# type:`` comments in the library (and no type hints shown): autodoc
# need not re-read and re-parse every function's source looking for them.
autodoc_use_type_comments = False
autodoc_default_options = {}
autosummary_generate = False

# numpydoc: the API pages list members themselves (motodocs' api directive),
# so numpydoc adds no class-member tables of its own.
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False
numpydoc_attributes_as_param_list = True

# matplotlib's plot directive draws the few figures of the guide pages at
# build time (about 4 s for the six; the getting-started page's frequency
# response takes longest); one PNG per figure, no links.
plot_include_source = True
plot_html_show_source_link = False
plot_html_show_formats = False
plot_formats = [("png", 90)]
plot_pre_code = ""
plot_rcparams = {"figure.max_open_warning": 0}

# Formulas are plain text, as in the docstrings: the site needs no network
# (no MathJax) to read.
html_theme = "alabaster"
html_title = f"motocontrol {release}"
html_theme_options = {
    "description": "10-DOF motorcycle ride model as a python-control system",
    "fixed_sidebar": True,
    "page_width": "1240px",
    "body_max_width": "none",
    "sidebar_width": "240px",
}
html_static_path = []
html_show_sourcelink = False
pygments_style = "sphinx"
