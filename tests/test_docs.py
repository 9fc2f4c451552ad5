"""The documentation builds with warnings as errors, and what it says is true.

* The Sphinx build (``sphinx-build -W --keep-going -b html docs <tmp>``) passes
  and writes the key pages: the index, the API reference with every public
  name, the parameter page listing every field of PARAMETER_INFO and
  MEASURED_INFO (generated from those tables at build time), the command-line
  page with every subcommand, the gallery with every example script; no page
  needs the network.
* Every ``>>>`` example on the guide pages runs and prints what the page says
  (:mod:`doctest`, in a temporary working directory).
* The gallery shows every example's figures: the build runs each script
  headless and embeds every PNG it wrote; nothing is written into the
  source tree.
* The numbers the README states (Table 1 agreement, the coupling table, the
  low-frequency doubling of the printed Eq 10 coupling and its class C road
  a_w) are what the library computes: reference values are modal_table,
  frf_array and random_road_comfort.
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


def _source_files() -> set[str]:
    return {p.relative_to(ROOT).as_posix() for folder in (DOCS, ROOT / "examples")
            for p in folder.rglob("*") if p.is_file() and "__pycache__" not in p.parts}


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    """Build the HTML site once; fail with Sphinx's own messages."""
    out = tmp_path_factory.mktemp("docs_html")
    env = dict(os.environ, MPLBACKEND="Agg")
    before = _source_files()
    proc = subprocess.run(
        [sys.executable, "-m", "sphinx", "-W", "--keep-going", "-j", "auto", "-q", "-b", "html",
         str(DOCS), str(out)],
        cwd=ROOT, env=env, capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, (
        f"sphinx-build -W failed (exit {proc.returncode}):\n{proc.stderr}\n{proc.stdout}")
    # the gallery's example runs write into the build folder, not the source tree
    # (files others add meanwhile are not ours: only new files under docs/ count)
    new = {f for f in _source_files() - before if f.startswith("docs/")}
    assert not new, new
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
    for module in ("parameters", "model", "signals", "modal", "units", "excitation", "frequency",
                   "simulation", "standards", "standards.bands", "standards.iso2631_1978",
                   "standards.iso2631_1997", "standards.iso8608", "ride", "control", "plotting",
                   "paper", "report", "cli", "cli.studyfile"):
        page = site / "api" / f"{module.replace('.', '_')}.html"
        assert page.is_file(), module
        mod = __import__(f"motocontrol.{module}", fromlist=["__all__"])
        page_text = page.read_text(encoding="utf-8")
        for name in mod.__all__:  # every documented member has its anchor
            if inspect.ismodule(getattr(mod, name)):
                continue  # a subpackage's modules have pages of their own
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


def test_gallery_shows_every_examples_figures(site):
    """Each example's section embeds every PNG the script wrote into its --out folder."""
    page = (site / "examples.html").read_text(encoding="utf-8")
    gallery = site / ".doctrees" / "gallery"
    for script in EXAMPLES:
        written = sorted((gallery / script.stem / "out").glob("*.png"))
        assert written, f"{script.name}: no figures in the gallery"
        imgs = re.findall(rf'<img alt="([^"]+), written by examples/{re.escape(script.name)}" '
                          rf'src="([^"]+)"', page)
        assert [a for a, _ in imgs] == [p.name for p in written], script.name
        for _, src in imgs:  # copied into the site, a real picture
            path = site / src
            assert path.is_file() and path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", src


# ------------------------------------------------------------ README is true
README = (ROOT / "README.md").read_text(encoding="utf-8")


def test_readme_keeps_the_two_commands_verbatim_and_says_how_to_rerun():
    lines = README.splitlines()
    start = lines.index("```bash") + 1
    assert lines[start:lines.index("```", start)] == [
        'python3 -m pip install . && motocontrol paper',
        'python3 -m pip install ".[test]" && python3 -m pytest']
    flat = " ".join(README.split())
    assert "python3 -m venv .venv && . .venv/bin/activate" in flat  # PEP 668 systems
    assert "PEP 668" in flat
    assert "delete the old one" in flat and "--out DIR" in flat  # running it twice


def test_readme_table1_statement_is_what_the_code_computes():
    modes = mc.modal_table(mc.build_model())
    from motocontrol.paper import TABLE_1

    rel = [(m.frequency_hz - t.frequency_hz) / t.frequency_hz for m, t in zip(modes, TABLE_1)]
    k = max(range(len(rel)), key=lambda i: abs(rel[i]))
    flat = " ".join(README.split())
    m = re.search(r"agree with Table 1 within ([\d.]+) %", flat)
    assert m and max(abs(r) for r in rel) <= float(m.group(1)) / 100
    assert (f"{modes[k].frequency_hz:.4f} Hz against the printed {TABLE_1[k].frequency_hz:.2f} "
            f"Hz ({100 * rel[k]:+.2f} %") in flat
    assert modes[k].description.lower().endswith("bounce") and "largest difference is the " \
        "bounce" in flat


def test_readme_coupling_table_and_doubling_are_what_the_code_computes():
    import numpy as np

    rows = {re.match(r'\| `"(\w+)"`', r).group(1): r.split("|")[3:7]
            for r in README.splitlines() if re.match(r'\| `"(paper|absolute)"`', r)}
    assert set(rows) == {"paper", "absolute"}
    flat = " ".join(README.split())
    for coupling, cells in rows.items():
        model = mc.build_model(coupling=coupling)
        f = {m.description: m.frequency_hz for m in mc.modal_table(model)}
        want = [f["Motorcycle bounce"], f["Motorcycle pitch"],
                f["Vertical displacement of rear wheel"], f["Vertical displacement of rear tire"]]
        assert [c.strip() for c in cells] == [f"{x:.2f} Hz" for x in want], coupling
        H, _, _ = mc.frf_array(model, np.array([2 * np.pi * 1e-4]), ["z_saddle"],
                               ["zg_r", "zg_f"])
        rise = abs(H[0, 0, 0] + H[0, 1, 0])
        aw = mc.random_road_comfort(model, "C", mc.kmh(80), h2=False).a_w
        assert f"{round(rise):d} omega^2" in flat, coupling
        assert f"{aw:.2f} m/s^2 with `\"{coupling}\"`" in flat, coupling
    assert "raises the sprung mass 2 m at DC" in flat


@pytest.mark.parametrize("page", PAGES, ids=[p.stem for p in PAGES])
def test_guide_page_examples_run(page, tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)  # pages may write files (e.g. a parameter file)
    monkeypatch.setenv("MPLBACKEND", "Agg")
    result = doctest.testfile(str(page), module_relative=False,
                              optionflags=doctest.ELLIPSIS, encoding="utf-8")
    report = capsys.readouterr().out
    assert result.failed == 0, report
