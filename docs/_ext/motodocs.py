"""Sphinx directives that generate documentation from the library itself.

Every table here is computed from motocontrol at build time, so the docs
cannot drift from the code (one source of truth):

``.. motocontrol-readme-setup::``
    the README's two set-up commands (its first ``bash`` block), verbatim.
``.. motocontrol-parameter-table::``  (option ``:measured:``)
    every field of :data:`motocontrol.PARAMETER_INFO` (or ``MEASURED_INFO``)
    with unit, paper symbol, description and the shipped value.
``.. motocontrol-energy-elements::``
    every inertia, spring and damper term of Eqs 3-13 as assembled.
``.. motocontrol-outputs::``
    every named output of the model with unit and description.
``.. motocontrol-table1::``
    the paper's Table 1 next to ``modal_table`` for both couplings.
``.. motocontrol-fig9::``
    the Fig 9 verdicts and the comparison with the paper's claims (closed
    form, no time stepping).
``.. motocontrol-cli::``
    ``--help`` of the command and of every subcommand, from ``build_parser()``.
``.. motocontrol-examples::``
    every ``examples/*.py``: its docstring, the figures it draws and its code.
    The scripts run headless once per build (in parallel, when the builder
    starts: :func:`run_examples`) into the build side of the tree
    (``<doctreedir>/gallery/<script>/``, never the source tree); every PNG a
    script writes into its ``--out`` folder is shown, whatever its name.
    Outputs are reused only while the script and the library sources are
    unchanged (a content hash), so a clean clone always runs them. Where the
    scripts have just been run (the test suite runs them once per session),
    ``MOTOCONTROL_EXAMPLES_OUTPUT=DIR`` names that output, one ``--out``
    folder per script (``DIR/<script stem>/*.png``), and the build copies
    those PNGs instead of running the scripts.
``.. motocontrol-api:: MODULE``
    a summary table and the autodoc entries of a module's ``__all__``;
    ``motocontrol`` gives the table of the package namespace.

A ``missing-reference`` handler resolves ``motocontrol.NAME`` (the
re-exported name) to the module where ``NAME`` is documented, and the other
way round, so both spellings used in docstrings link.

``setup`` also makes the build cheaper without changing a byte of its
output (the test suite builds the docs beside its other tests): numpydoc
compiles its template once, Sphinx's module analyzer skips the definition
parse nobody reads, docutils makes parser states on demand, the search index
stems each word once, and the garbage collector runs less often while Sphinx
builds (the functions' docstrings below say why and how much). The two that
replace private internals of Sphinx and docutils apply only to the releases
they were checked with (``VERIFIED_INTERNALS``).
"""

from __future__ import annotations

import ast
import concurrent.futures
import gc
import hashlib
import os
import importlib
import inspect
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

from docutils.parsers.rst import directives
from sphinx.util import logging
from sphinx.util.docutils import SphinxDirective

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
#: Longest an example may run in the docs build [s].
EXAMPLE_TIMEOUT_S = 600
#: Names a folder with the examples' output (``<dir>/<script stem>/*.png``) to embed
#: instead of running the scripts (see :func:`run_examples`).
EXAMPLES_OUTPUT_ENV = "MOTOCONTROL_EXAMPLES_OUTPUT"

logger = logging.getLogger(__name__)

#: Modules of the API reference, in reading order.
MODULES = ("parameters", "model", "signals", "modal", "units", "limits", "excitation", "frequency",
           "simulation", "polezero", "standards", "standards.bands", "standards.iso2631_1978",
           "standards.weightings", "standards.iso2631_1997", "standards.periodic",
           "standards.exposure",
           "standards.iso8608", "ride", "control", "plotting", "paper",
           "paper.reference", "paper.cases", "paper.fig9", "paper.claims", "paper.study",
           "paper.figures", "report", "report.document", "report.render", "report.write",
           "cli", "cli.studyfile")


def _cell(text: str) -> str:
    """Text for one list-table cell (no line breaks, escaped backslashes)."""
    text = " ".join(str(text).split()).replace("\\", "\\\\")
    if text and text[0] in "-*+#":  # would start a list or a title: escape
        text = "\\" + text
    return text or " "


def _list_table(head, rows, *, widths=None, title=None) -> str:
    lines = [f".. list-table:: {title or ''}".rstrip(), "   :header-rows: 1"]
    if widths:
        lines.append("   :widths: " + " ".join(str(w) for w in widths))
    lines.append("")
    for row in [head] + list(rows):
        for i, c in enumerate(row):
            lines.append(("   * - " if i == 0 else "     - ") + c)
    return "\n".join(lines) + "\n"


class _Generated(SphinxDirective):
    """Base: render generated reStructuredText."""

    has_content = False

    def rst(self) -> str:  # pragma: no cover - abstract
        raise NotImplementedError

    def run(self):
        self.env.note_dependency(__file__)
        return self.parse_text_to_nodes(self.rst(), allow_section_headings=True)


# ------------------------------------------------------------------ README
class ReadmeSetup(_Generated):
    """The README's set-up commands: its first ``bash`` code block, verbatim."""

    def rst(self):
        readme = ROOT / "README.md"
        self.env.note_dependency(str(readme))
        lines = readme.read_text(encoding="utf-8").splitlines()
        start = lines.index("```bash") + 1
        block = lines[start:lines.index("```", start)]
        return "\n".join([".. code-block:: bash", ""] + ["   " + ln for ln in block]) + "\n"


# --------------------------------------------------------------- parameters
class ParameterTable(_Generated):
    option_spec = {"measured": directives.flag}

    def rst(self):
        import motocontrol as mc
        from motocontrol.parameters import tomllib

        if "measured" in self.options:
            info = mc.MEASURED_INFO
            ref = ROOT / "motocontrol" / "data" / "pirelli_measured.toml"
            self.env.note_dependency(str(ref))
            values = tomllib.loads(ref.read_text(encoding="utf-8"))["measured"]
            col = "pirelli_measured.toml"
        else:
            info = mc.PARAMETER_INFO
            values = mc.MotorcycleParameters.paper().as_dict()
            col = "pirelli_paper.toml"
        rows = []
        for name, i in info.items():
            rule = {"positive": "> 0", "nonnegative": ">= 0", "cg": "0 < b < p",
                    "saddle": "-b <= x_saddle <= p - b",
                    "rider": ">= 0, < m with a rider model", "position": "any sign"}[i.rule]
            if i.bounds is not None:
                rule = f"{rule}, {i.bounds[0]:g} ... {i.bounds[1]:g}" if i.bounds[0] else \
                    f"{rule}, <= {i.bounds[1]:g}"
            typical = "" if i.typical is None else f"{i.typical[0]:g} ... {i.typical[1]:g}"
            rows.append([f"``{name}``", _cell(i.unit), _cell(i.symbol), _cell(i.description),
                         f"``{rule}``", _cell(typical), f"{float(values[name])!r}"])
        return _list_table(["field", "unit", "paper symbol", "description", "valid",
                            "plausible", f"value in {col}"], rows,
                           widths=[12, 9, 9, 38, 12, 10, 10])


# ------------------------------------------------------------------- model
def _term(a, names, dot: str) -> str:
    """``a . names`` as text, the sprung-mass coordinates z, mu first."""
    order = sorted(range(len(names)), key=lambda i: (names[i] not in ("z", "mu"), i))
    parts = []
    for c, n in ((a[i], names[i]) for i in order):
        if c == 0:
            continue
        mag = abs(c)
        coef = "" if mag == 1 else f"{mag:.6g} "
        sign = "-" if c < 0 else "+"
        parts.append(f"{sign} {coef}{n}{dot}")
    text = " ".join(parts)
    return text[2:] if text.startswith("+ ") else text


class EnergyElements(_Generated):
    option_spec = {"coupling": directives.unchanged}

    def rst(self):
        import motocontrol as mc

        coupling = self.options.get("coupling", "paper")
        rows = []
        elements = mc.energy_elements(mc.MotorcycleParameters.paper(), coupling)
        for e in sorted(elements, key=lambda e: e.equation):  # stable: code order within an Eq
            dot = {"inertia": "'", "spring": "", "damper": "'"}[e.kind]
            expr = _term(e.a, mc.COORDINATES, dot)
            ground = _term(-e.g, mc.GROUND_INPUTS, dot)
            if ground:
                expr = f"{expr} {ground if ground.startswith('-') else '+ ' + ground}"
            half = {"inertia": "T", "spring": "V", "damper": "F"}[e.kind]
            rows.append([f"{e.equation}", half, f"``{e.parameter}``",
                         f"``1/2 {e.parameter} ({expr})^2``", _cell(e.name)])
        return _list_table(["Eq", "energy", "parameter", "term", "element"], rows,
                           widths=[5, 7, 12, 46, 30])


class Outputs(_Generated):
    def rst(self):
        import motocontrol as mc

        o = mc.build_model().outputs
        rows = [[f"``{n}``", _cell(u), _cell(d)]
                for n, u, d in zip(o.names, o.units, o.descriptions)]
        return _list_table(["output", "unit", "description"], rows, widths=[22, 12, 66])


class Table1(_Generated):
    def rst(self):
        import motocontrol as mc
        from motocontrol.paper import TABLE_1

        paper = mc.modal_table(mc.build_model(coupling="paper"))
        absolute = mc.modal_table(mc.build_model(coupling="absolute"))
        rows = []
        for t1, mp, ma in zip(TABLE_1, paper, absolute):
            diff = 100 * (mp.frequency_hz - t1.frequency_hz) / t1.frequency_hz
            rows.append([str(t1.index), f"{t1.frequency_hz:.2f}", f"{mp.frequency_hz:.2f}",
                         f"{diff:+.2f} %".replace("-0.00", "0.00").replace("+0.00", "0.00"),
                         f"{mp.damping_ratio:.4f}", f"{ma.frequency_hz:.2f}",
                         f"{ma.damping_ratio:.4f}", _cell(mp.description)])
        return _list_table(
            ["mode", "Table 1 [Hz]", '"paper" f_n [Hz]', "vs Table 1", '"paper" zeta [-]',
             '"absolute" f_n [Hz]', '"absolute" zeta [-]', "description (generated)"],
            rows, widths=[6, 10, 10, 10, 10, 10, 10, 34])


# ------------------------------------------------------------------- Fig 9
class Fig9(_Generated):
    def rst(self):
        from motocontrol.paper import fig9_study

        study = fig9_study(record_s=None)
        rows = [[_cell(r.label), f"{r.speed_kmh:.0f}", f"{r.frequency_hz:.2f}",
                 "-" if r.band_hz is None else f"{r.band_hz:g}",
                 "-" if r.band_rms is None else f"{r.band_rms:.4f}", f"{r.a_w:.4f}",
                 _cell(r.exposure_text)] for r in study.rows]
        out = _list_table(["case", "U [km/h]", "f [Hz]", "band [Hz]", "band RMS [m/s^2]",
                           "a_w (Wk) [m/s^2]", "exposure (reduced comfort)"], rows,
                          title="Fig 9 study, evaluation point z_ddot (closed form)")
        rows = [[_cell(f"{c.claim.label} at {c.claim.speed_kmh:.0f} km/h"),
                 _cell(c.claim.text), _cell(c.verdict),
                 "yes" if c.agrees else "no", _cell(c.explanation)] for c in study.comparisons]
        out += "\n" + _list_table(["case", "the paper says", "ours", "agrees", "why"], rows,
                                  widths=[12, 26, 18, 6, 38],
                                  title="The paper's Fig 9 claims against ours")
        rk = study.ranking
        rows = [[str(k), _cell(lab), f"{sev:.2f}", _cell(ex),
                 "yes" if lab in rk.claim.top else ""]
                for k, (lab, sev, ex) in enumerate(zip(rk.order, rk.severity,
                                                       rk.exposure_text), 1)]
        out += "\n" + _list_table(
            ["rank", "case", "severity [-]", "exposure", "named by the paper"], rows,
            title=f"Ranking at {rk.claim.speed_kmh:g} km/h (severity: band RMS over the "
                  f"24 h reduced comfort boundary of its band)")
        out += "\n" + _cell(rk.explanation) + "\n"
        rows = [[_cell(a.what), _cell(", ".join(a.top)), "yes" if a.agrees else "no",
                 _cell("; ".join(f"{lab} ({ex})" for lab, ex in zip(a.order, a.exposure_text)))]
                for a in (rk,) + tuple(study.ranking_alternatives)]
        out += "\n" + _list_table(
            ["evaluated as", "most severe two", "the paper's ranking", "order (exposure)"], rows,
            widths=[22, 18, 10, 50],
            title=f"The ranking at {rk.claim.speed_kmh:g} km/h under each alternative evaluation")
        out += "\n" + _cell(study.ranking_finding) + "\n"
        return out


# --------------------------------------------------------------------- CLI
class CommandLine(_Generated):
    def rst(self):
        import argparse

        from motocontrol.cli import build_parser

        for source in sorted((ROOT / "motocontrol" / "cli").glob("*.py")):
            self.env.note_dependency(str(source))
        parser = build_parser()
        old = os.environ.get("COLUMNS")
        os.environ["COLUMNS"] = "100"  # argparse wraps help text to $COLUMNS
        try:
            blocks = [("motocontrol", parser.format_help())]
            for action in parser._actions:
                if isinstance(action, argparse._SubParsersAction):
                    for name, sub in action.choices.items():
                        blocks.append((f"motocontrol {name}", sub.format_help()))
        finally:
            if old is None:
                os.environ.pop("COLUMNS", None)
            else:
                os.environ["COLUMNS"] = old
        rows = []
        for action in parser._actions:
            if isinstance(action, argparse._SubParsersAction):
                for choice in action._choices_actions:
                    rows.append([f":ref:`motocontrol {choice.dest} <cli-{choice.dest}>`",
                                 _cell(choice.help)])
        out = [_list_table(["command", "what it does"], rows, widths=[25, 75]), ""]
        for title, text in blocks:
            out += [f".. _cli-{title.split()[-1]}:", ""]
            out += [f"``{title}``", "-" * (len(title) + 4), "", ".. code-block:: text", ""]
            out += ["   " + line if line.strip() else "" for line in text.splitlines()]
            out.append("")
        return "\n".join(out)


# ---------------------------------------------------------------- examples
def example_scripts() -> list[Path]:
    """The gallery's scripts: every ``examples/*.py`` not starting with ``_``."""
    return sorted(p for p in EXAMPLES.glob("*.py") if not p.name.startswith("_"))


def gallery_dir(doctreedir) -> Path:
    """Build-side folder of the example outputs (one subfolder per script)."""
    return Path(doctreedir) / "gallery"


def _source_key(script: Path) -> str:
    """Hash of what an example's output depends on: the script and the library."""
    h = hashlib.sha256(script.read_bytes())
    for path in sorted((ROOT / "motocontrol").rglob("*")):
        if path.suffix in (".py", ".toml") and path.is_file():
            h.update(path.relative_to(ROOT).as_posix().encode())
            h.update(path.read_bytes())
    return h.hexdigest()


def _run_one(script: Path, folder: Path) -> tuple[Path, str | None]:
    """Run one example headless into ``folder/out``; (script, error text or None)."""
    key = _source_key(script)
    stamp = folder / "source.sha256"
    out = folder / "out"
    if stamp.is_file() and stamp.read_text() == key and any(out.glob("*.png")):
        return script, None  # same script and library: the figures are still right
    shutil.rmtree(folder, ignore_errors=True)
    folder.mkdir(parents=True)
    env = dict(os.environ, MPLBACKEND="Agg",  # one BLAS thread: the scripts run side by side
               OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1", MKL_NUM_THREADS="1",
               PYTHONPATH=os.pathsep.join([str(ROOT)] + [p for p in [
                   os.environ.get("PYTHONPATH")] if p]))
    try:
        proc = subprocess.run([sys.executable, str(script), "--out", str(out)], cwd=ROOT,
                              env=env, capture_output=True, text=True,
                              timeout=EXAMPLE_TIMEOUT_S)
    except subprocess.TimeoutExpired:
        return script, f"took longer than {EXAMPLE_TIMEOUT_S} s"
    if proc.returncode != 0:
        tail = " | ".join(proc.stderr.strip().splitlines()[-5:])
        return script, f"exit status {proc.returncode}: {tail}"
    if not any(out.glob("*.png")):
        return script, "wrote no PNG into --out"
    stamp.write_text(key)
    return script, None


def _copy_one(script: Path, given: Path, folder: Path) -> tuple[Path, str | None]:
    """Take the PNGs one example wrote into ``given`` as its output ``folder/out``."""
    pngs = sorted(given.glob("*.png"))
    if not pngs:
        return script, f"no PNG in {given} ({EXAMPLES_OUTPUT_ENV})"
    shutil.rmtree(folder, ignore_errors=True)  # no source.sha256: a later own run runs it
    out = folder / "out"
    out.mkdir(parents=True)
    for png in pngs:
        shutil.copyfile(png, out / png.name)
    return script, None


def run_examples(app) -> None:
    """``builder-inited``: run every example headless, in parallel, into the gallery folder.

    With ``MOTOCONTROL_EXAMPLES_OUTPUT=DIR`` set, the PNGs of
    ``DIR/<script stem>/`` (one ``--out`` folder per script, written by an
    earlier run such as the test suite's) are copied instead. A failing or
    missing script is a Sphinx warning (an error with ``-W``) naming the
    script and the end of its stderr.
    """
    scripts = example_scripts()
    root = gallery_dir(app.doctreedir)
    root.mkdir(parents=True, exist_ok=True)
    given = os.environ.get(EXAMPLES_OUTPUT_ENV)
    if given:
        logger.info(f"gallery: example figures from {EXAMPLES_OUTPUT_ENV}={given}")
        for script in scripts:
            _, error = _copy_one(script, Path(given) / script.stem, root / script.stem)
            if error:
                logger.warning(f"gallery: examples/{script.name}: {error}")
        return
    workers = max(1, min(len(scripts), os.cpu_count() or 1))
    with concurrent.futures.ThreadPoolExecutor(workers) as pool:
        jobs = [pool.submit(_run_one, s, root / s.stem) for s in scripts]
        for job in jobs:
            script, error = job.result()
            if error:
                logger.warning(f"gallery: examples/{script.name} failed: {error}")


class Examples(_Generated):
    def rst(self):
        out = []
        docdir = Path(self.env.doc2path(self.env.docname)).parent
        gallery = gallery_dir(self.env.doctreedir)
        for path in example_scripts():
            self.env.note_dependency(str(path))
            tree = ast.parse(path.read_text(encoding="utf-8"))
            doc = ast.get_docstring(tree) or ""
            # the code listing starts after the docstring, which is shown as prose
            start = tree.body[0].end_lineno + 1 if doc else 1
            first, _, rest = doc.partition("\n")
            title = f"``{path.name}``"
            rel = Path(os.path.relpath(path, docdir)).as_posix()
            out += [f".. _example-{path.stem}:", "", title, "-" * len(title), "",
                    f"**{first.strip()}**", "", textwrap.dedent(rest).strip(), ""]
            pngs = sorted((gallery / path.stem / "out").glob("*.png"))
            if pngs:
                out += [f"Figures written by ``python examples/{path.name} --out DIR`` "
                        f"(run when these pages were built):", ""]
            for png in pngs:
                self.env.note_dependency(str(png))
                img = Path(os.path.relpath(png, docdir)).as_posix()
                out += [f".. figure:: {img}", "   :width: 100%",
                        f"   :alt: {png.name}, written by examples/{path.name}", "",
                        f"   ``{png.name}``", ""]
            out += [f".. literalinclude:: {rel}", "   :language: python", "   :linenos:",
                    f"   :lines: {start}-", f"   :lineno-start: {start}",
                    f"   :caption: examples/{path.name}", ""]
        return "\n".join(out)


# --------------------------------------------------------------------- API
def _kind(obj) -> str:
    if inspect.ismodule(obj):
        return "module"
    if inspect.isclass(obj):
        return "exception" if issubclass(obj, BaseException) else "class"
    if inspect.isfunction(obj) or inspect.isbuiltin(obj):
        return "function"
    return "data"


def _attr_docs(module) -> dict[str, str]:
    from sphinx.pycode import ModuleAnalyzer

    try:
        docs = ModuleAnalyzer.for_module(module.__name__).find_attr_docs()
    except Exception:  # noqa: BLE001 - no source: no comments
        return {}
    return {name: " ".join(lines).strip() for (cls, name), lines in docs.items() if not cls}


def _summary(obj, module, name) -> str:
    if _kind(obj) == "data":
        text = _attr_docs(module).get(name, "")
    else:
        text = inspect.getdoc(obj) or ""
    # numpydoc: the first paragraph is the one-line summary (a #: comment
    # is short and taken whole).
    return " ".join(text.strip().split("\n\n")[0].split())


def defining_module(name: str):
    """The motocontrol submodule whose ``__all__`` defines a re-exported name."""
    import motocontrol as mc

    obj = getattr(mc, name)
    if _kind(obj) in ("class", "exception", "function"):
        return importlib.import_module(obj.__module__)
    for m in MODULES:
        mod = importlib.import_module(f"motocontrol.{m}")
        if name in getattr(mod, "__all__", ()) and getattr(mod, name) is obj:
            return mod
    raise LookupError(name)


class Api(_Generated):
    required_arguments = 1

    def rst(self):
        modname = self.arguments[0]
        module = importlib.import_module(modname)
        self.env.note_dependency(inspect.getsourcefile(module))
        if modname == "motocontrol":
            return self._package(module)
        names = list(module.__all__)
        rows, body = [], []
        for name in names:
            obj = getattr(module, name)
            kind = _kind(obj)
            full = f"{modname}.{name}"
            rows.append([f":py:obj:`{name} <{full}>`", kind, _cell(_summary(obj, module, name))])
            if kind == "class":
                body += [f".. autoclass:: {full}", "   :members:", ""]
            elif kind == "exception":
                body += [f".. autoexception:: {full}", ""]
            elif kind == "function":
                body += [f".. autofunction:: {full}", ""]
            elif kind == "data":
                body += [f".. autodata:: {full}"]
                if len(repr(obj)) > 70:
                    body += ["   :no-value:"]
                body += [""]
        table = _list_table(["name", "kind", "summary"], rows, widths=[28, 10, 62])
        return table + "\n" + "\n".join(body)

    def _package(self, module):
        rows = []
        for name in module.__all__:
            obj = getattr(module, name)
            if _kind(obj) == "module":
                rows.append([f":py:mod:`{name} <{obj.__name__}>`", "module",
                             f":py:mod:`{obj.__name__}`",
                             _cell(_summary(obj, obj, name))])
                continue
            mod = defining_module(name)
            rows.append([f":py:obj:`{name} <{mod.__name__}.{name}>`", _kind(obj),
                         f":py:mod:`{mod.__name__}`", _cell(_summary(obj, mod, name))])
        return _list_table(["``motocontrol.`` name", "kind", "documented in", "summary"], rows,
                           widths=[24, 8, 24, 44])


# ----------------------------------------------------- reference resolution
def _alternatives(target: str):
    """Other documented spellings of a motocontrol target."""
    import motocontrol as mc

    parts = target.split(".")
    if parts[0] != "motocontrol" or len(parts) < 2:
        return
    # motocontrol.NAME[.attr] -> motocontrol.module.NAME[.attr]
    if hasattr(mc, parts[1]) and parts[1] in mc.__all__:
        try:
            mod = defining_module(parts[1])
        except LookupError:
            mod = None
        if mod is not None and mod.__name__ != "motocontrol":
            yield ".".join([mod.__name__] + parts[1:])
    # motocontrol.module.NAME[.attr] -> the module that defines NAME
    if len(parts) >= 3 and parts[1] in MODULES:
        try:
            mod = importlib.import_module(f"motocontrol.{parts[1]}")
            obj = getattr(mod, parts[2])
        except (ImportError, AttributeError):
            return
        if _kind(obj) in ("class", "exception", "function") and obj.__module__ != mod.__name__:
            yield ".".join([obj.__module__] + parts[2:])


def _missing_reference(app, env, node, contnode):
    if node.get("refdomain") != "py":
        return None
    target = node.get("reftarget", "")
    domain = env.domains["py"]
    candidates = list(_alternatives(target))
    if not target.startswith("motocontrol"):
        # A name relative to the current module that lives in another one
        # (e.g. ``MotorcycleParameters.paper`` in a model.py docstring).
        candidates += [f"motocontrol.{target}"] + list(_alternatives(f"motocontrol.{target}"))
    for alt in candidates:
        new = node.deepcopy()
        new["reftarget"] = alt
        res = domain.resolve_xref(env, node.get("refdoc", ""), app.builder,
                                  node.get("reftype", "obj"), alt, new, contnode)
        if res is None and node.get("reftype") != "obj":
            res = domain.resolve_xref(env, node.get("refdoc", ""), app.builder, "obj", alt,
                                      new, contnode)
        if res is not None:
            return res
    return None


def _numpydoc_one_template(app):
    """Hand numpydoc one compiled docstring template for the whole build.

    numpydoc's ``get_doc_object`` builds a Jinja environment and compiles its
    ``numpydoc_docstring.rst`` template for every docstring (about 1500 per
    build, a tenth of its time); ``numpydoc.setup`` takes the function it
    uses as ``get_doc_object_``. This one loads the same template from the
    same folders once and passes it in ``config["template"]``, which
    numpydoc's docstring classes read.
    """
    import numpydoc.numpydoc as nd
    from jinja2.sandbox import SandboxedEnvironment
    from numpydoc import docscrape, docscrape_sphinx as ds
    from sphinx.jinja2glue import BuiltinTemplateLoader

    loader = BuiltinTemplateLoader()
    loader.init(app.builder, dirs=[os.path.join(os.path.dirname(ds.__file__), "templates")])
    template = SandboxedEnvironment(loader=loader).get_template("numpydoc_docstring.rst")

    def get_doc_object(obj, what=None, doc=None, config=None, builder=None):
        config = dict(config or {}, template=template)
        return docscrape.get_doc_object(obj, what=what, doc=doc, config=config,
                                        class_doc=ds.SphinxClassDoc,
                                        func_doc=ds.SphinxFunctionDoc,
                                        obj_doc=ds.SphinxObjDoc)

    nd.get_doc_object = get_doc_object


def _pycode_definitions_on_demand():
    """Let Sphinx's module analyzer find definition locations only when asked.

    ``ModuleAnalyzer.analyze`` (run by autodoc for every module it documents,
    about 90 per build) parses each module twice: once with :mod:`ast` for
    the ``#:`` comments, annotations, overloads and the source order of
    members (``autodoc_member_order = "bysource"``), and once with the
    tokenizer for the line ranges of every ``def`` and ``class``
    (``find_tags``), two thirds of its time. Only viewcode and the
    ``:pyobject:`` option of ``literalinclude`` read those line ranges
    (neither is used here); this defers that second parse to the first
    ``find_tags`` call, with Sphinx's own parser, so the answer is the same
    if one asks.
    """
    from sphinx import pycode
    from sphinx.pycode.parser import Parser

    class CommentsParser(Parser):
        def parse(self):
            self.parse_comments()  # the definitions: in find_tags below

    def find_tags(self):
        self.analyze()
        if not getattr(self, "_definitions_parsed", False):
            parser = Parser(self.code)
            parser.parse_definition()
            self.tags = parser.definitions
            self._definitions_parsed = True
        return self.tags

    pycode.Parser = CommentsParser
    pycode.ModuleAnalyzer.find_tags = find_tags


def _english_stemmed_once():
    """The English search language of Sphinx, each word stemmed once per build.

    The HTML search index stems every word of every page; Sphinx remembers
    the stems within one page only, so the build stemmed about 34000 words
    (a twentieth of its time) of which 6000 differ. Registered as the
    ``"en"`` language (``app.add_search_language``) it keeps the stems for
    the whole build: the same stemmer, so the same index.
    """
    from sphinx.search.en import SearchEnglish

    class SearchEnglishStemmedOnce(SearchEnglish):
        def __init__(self, options):
            super().__init__(options)
            self._stems = {}

        def stem(self, word):
            try:
                return self._stems[word]
            except KeyError:
                stem = self._stems[word] = super().stem(word)
                return stem

    return SearchEnglishStemmedOnce


def _docutils_states_on_demand():
    """Let a docutils state machine make each of its states when first used.

    Every nested block of reStructuredText that docutils parses as a list (a
    directive's options, a field list, a definition list, a bullet list, a
    run of explicit markup: about 8000 in these pages, most in the API
    pages' docstrings) gets a new state machine, which makes all 15 parser
    states up front, each with its table of transitions (pattern, bound
    method, next state), and then mostly uses one or two of them: about a
    tenth of the build's time. Here ``StateMachine.add_states`` registers the
    classes and ``StateMachine.states`` makes a state the first time it is
    looked up, initialised as ``run()`` would have; the parse is the same.
    """
    from docutils import statemachine

    class StatesOnDemand(dict):
        def __init__(self, machine, state_classes):
            super().__init__()
            self.machine = machine
            self.classes = {}
            for cls in state_classes:
                if cls.__name__ in self.classes:
                    raise statemachine.DuplicateStateError(cls.__name__)
                self.classes[cls.__name__] = cls

        def __contains__(self, name):
            return dict.__contains__(self, name) or name in self.classes

        def __missing__(self, name):
            state = self.classes.pop(name)(self.machine, self.machine.debug)  # KeyError: unknown
            dict.__setitem__(self, name, state)
            if self.machine.input_lines is not None:  # run() has initialised the others
                state.runtime_init()
            return state

    add_states = statemachine.StateMachine.add_states

    def add_states_on_demand(self, state_classes):
        if type(self.states) is dict and not self.states:  # a new machine
            self.states = StatesOnDemand(self, state_classes)
        else:
            add_states(self, state_classes)

    statemachine.StateMachine.add_states = add_states_on_demand


#: Garbage-collector thresholds during the build (``gc.set_threshold``).
BUILD_GC_THRESHOLD = (5000, 10, 100)


def _fewer_full_collections(app):
    """``builder-inited``: collect garbage less often while Sphinx builds.

    A build allocates millions of small objects (nodes, bound methods,
    tuples), most of which live to the end: the environment, the parsed
    docstrings, matplotlib and the library. With Python's default
    thresholds (700, 10, 10) the collector ran about 5500 times, 15 of them
    full collections that walk every live object, a sixth of the build's
    CPU time. Young collections every 5000 allocations instead of 700, and a
    full one after 100 middle ones instead of 10 (at most one in a build of
    these pages), still reclaim the doctrees' reference cycles as they die;
    the peak memory stays the same (about 450 MB). The old thresholds are
    back when the build ends (``build-finished``), for a Sphinx run inside
    another process.
    """
    old = gc.get_threshold()
    gc.set_threshold(*BUILD_GC_THRESHOLD)
    app.connect("build-finished", lambda app, exc: gc.set_threshold(*old))


#: The releases whose private internals the two build speed-ups below replace
#: (checked there to give the same HTML, byte for byte): with any other
#: release they are not applied and the build is only slower.
VERIFIED_INTERNALS = {"sphinx": "9.0.", "docutils": "0.22."}


def _verified(name: str) -> bool:
    """Whether the installed ``name`` is a release the speed-ups were checked with."""
    return importlib.import_module(name).__version__.startswith(VERIFIED_INTERNALS[name])


def setup(app):
    if _verified("sphinx"):
        _pycode_definitions_on_demand()
    if _verified("docutils"):
        _docutils_states_on_demand()
    app.connect("builder-inited", _fewer_full_collections)
    app.add_search_language(_english_stemmed_once())
    app.connect("builder-inited", _numpydoc_one_template)
    for name, cls in (("motocontrol-readme-setup", ReadmeSetup),
                      ("motocontrol-parameter-table", ParameterTable),
                      ("motocontrol-energy-elements", EnergyElements),
                      ("motocontrol-outputs", Outputs),
                      ("motocontrol-table1", Table1),
                      ("motocontrol-fig9", Fig9),
                      ("motocontrol-cli", CommandLine),
                      ("motocontrol-examples", Examples),
                      ("motocontrol-api", Api)):
        app.add_directive(name, cls)
    app.connect("missing-reference", _missing_reference)
    app.connect("builder-inited", run_examples)
    return {"parallel_read_safe": True, "parallel_write_safe": True, "version": "1"}
