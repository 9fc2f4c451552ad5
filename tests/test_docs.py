"""The documentation builds with warnings as errors, and what it says is true.

* The Sphinx build (``sphinx-build -W --keep-going -b html docs <tmp>``) passes
  and writes the key pages: the index, the API reference with every public
  name, the parameter page listing every field of PARAMETER_INFO and
  MEASURED_INFO (generated from those tables at build time), the command-line
  page with every subcommand, the gallery with every example script; no page
  needs the network.
* Every ``>>>`` example on the guide pages runs and prints what the page says
  (:mod:`doctest`, in a temporary working directory).
"""

import doctest
import html
import inspect
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

import motocontrol as mc
from motocontrol.cli import build_parser

ROOT = Path(__file__).resolve().parent.parent
DOCS = ROOT / "docs"
PAGES = sorted(DOCS.glob("*.rst"))
EXAMPLES = sorted(p for p in (ROOT / "examples").glob("*.py") if not p.name.startswith("_"))


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    """Build the HTML site once; fail with Sphinx's own messages."""
    out = tmp_path_factory.mktemp("docs_html")
    env = dict(os.environ, MPLBACKEND="Agg")
    proc = subprocess.run(
        [sys.executable, "-m", "sphinx", "-W", "--keep-going", "-j", "auto", "-q", "-b", "html",
         str(DOCS), str(out)],
        cwd=ROOT, env=env, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, (
        f"sphinx-build -W failed (exit {proc.returncode}):\n{proc.stderr}\n{proc.stdout}")
    return out


def _text(path: Path) -> str:
    """Page text with tags removed and entities decoded (for substring checks)."""
    raw = path.read_text(encoding="utf-8")
    return html.unescape(re.sub(r"<[^>]+>", "", raw))


def test_docs_build_passes_and_writes_key_pages(site):
    for page in ("index", "getting_started", "model", "nonuniformities", "comfort", "control",
                 "parameters", "cli", "examples", "api/index"):
        assert (site / f"{page}.html").is_file(), page


def test_site_reads_offline(site):
    """No page fetches a script or style sheet from the network (formulas are plain text)."""
    for page in site.rglob("*.html"):
        raw = page.read_text(encoding="utf-8")
        assert "mathjax" not in raw.lower(), page
        assert not re.search(r"<(script|link)[^>]+(src|href)=\"(https?:)?//", raw), page


def test_getting_started_shows_the_readme_commands_verbatim(site):
    readme = (ROOT / "README.md").read_text(encoding="utf-8").splitlines()
    start = readme.index("```bash") + 1
    commands = readme[start:readme.index("```", start)]
    assert commands, "the README has no set-up commands"
    text = _text(site / "getting_started.html")
    for line in commands:
        assert line in text, line


def test_parameter_page_lists_every_field_with_its_unit(site):
    text = _text(site / "parameters.html")
    for table in (mc.PARAMETER_INFO, mc.MEASURED_INFO):
        for name, info in table.items():
            assert re.search(rf"\b{re.escape(name)}\b", text), name
            assert info.description in text, name
            assert info.unit in text, name


def test_api_reference_lists_every_public_name(site):
    index = (site / "api" / "index.html").read_text(encoding="utf-8")
    for name in mc.__all__:  # each re-exported name links to where it is documented
        if inspect.ismodule(getattr(mc, name)):
            assert f'href="{name}.html#module-motocontrol.{name}"' in index, name
        else:
            assert re.search(rf'href="\w+\.html#motocontrol\.\w+\.{name}"', index), name
    for module in ("parameters", "model", "modal", "units", "excitation", "frequency",
                   "simulation", "comfort", "road", "ride", "control_design", "plotting",
                   "paper", "report", "studyfile", "cli"):
        page = site / "api" / f"{module}.html"
        assert page.is_file(), module
        mod = __import__(f"motocontrol.{module}", fromlist=["__all__"])
        page_text = page.read_text(encoding="utf-8")
        for name in mod.__all__:  # every documented member has its anchor
            assert f'id="motocontrol.{module}.{name}"' in page_text, f"{module}.{name}"


def test_cli_page_has_every_subcommand(site):
    text = _text(site / "cli.html")
    parser = build_parser()
    sub = next(a for a in parser._actions if a.__class__.__name__ == "_SubParsersAction")
    for name in sub.choices:
        assert f"usage: motocontrol {name}" in text, name


def test_gallery_shows_every_example(site):
    text = _text(site / "examples.html")
    for script in EXAMPLES:
        assert script.name in text, script.name
        assert "def main(" in text


@pytest.mark.parametrize("page", PAGES, ids=[p.stem for p in PAGES])
def test_guide_page_examples_run(page, tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)  # pages may write files (e.g. a parameter file)
    monkeypatch.setenv("MPLBACKEND", "Agg")
    result = doctest.testfile(str(page), module_relative=False,
                              optionflags=doctest.ELLIPSIS, encoding="utf-8")
    report = capsys.readouterr().out
    assert result.failed == 0, report
