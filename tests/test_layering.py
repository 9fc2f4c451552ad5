"""The package's layering, read from the source with ``ast`` and from its folders.

Every ``import`` and ``from ... import`` in every module of ``motocontrol``
counts, those inside functions and methods included. A module's layer is
its folder: the files at the top of the package are the core, each
subpackage is the layer :data:`FOLDER_LAYERS` names for it (a folder it does
not name fails the test: there is no default). From the bottom up:

1. core: the top-level modules (the model, its responses, the system
   protocol, the shared helpers) and ``plotting/`` (generic plots of core
   data, which the core's results draw with);
2. ``standards/``: IEC 61260 bands, ISO 2631:1978, ISO 2631-1:1997, ISO 8608;
3. ``ride/``: the comfort of the model and of any system of it;
4. ``control/``: suspension controllers and closed loops;
5. ``study/``: design studies over many motorcycles;
6. ``paper/``: the paper's reference data, cases, studies and figures;
7. ``report/``: the reports and their atomic output folders;
8. ``cli/``: the command line (and ``__main__``).

The README's layer table lists every module in its layer's row. The
package's ``__init__`` is the facade above them all. The rules:

* no module imports from a layer above its own;
* the module graph has no cycles;
* no module uses a leading-underscore name of another module, imported
  (``from .x import _y``) or as an attribute (``x._y``); shared helpers live
  in the top-level underscore modules (``_validate``, ``_figures`` ...) under
  public names, and an underscore module inside a subpackage
  (``control._checks``) is private to that subpackage;
* modules import each other relatively and by name: no absolute
  ``import motocontrol...``, no names from the facade, no dynamic imports
  (``importlib.import_module``, ``__import__``), which would hide a
  dependency from these checks.
"""

import ast
import functools
import sys
from pathlib import Path

import pytest

# In parallel runs the tests share one parse of every module (cached): one worker runs them.
pytestmark = pytest.mark.xdist_group("test_layering.py")

PACKAGE = Path(__file__).resolve().parent.parent / "motocontrol"

LAYERS = ("core", "standards", "ride", "control", "study", "paper", "report", "cli")
#: Each subpackage's layer; the top-level modules are the core.
FOLDER_LAYERS = {"plotting": "core", "standards": "standards", "ride": "ride",
                 "control": "control", "study": "study", "paper": "paper", "report": "report",
                 "cli": "cli"}


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


MODULES = {_module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}


def _layer(module: str) -> str:
    """The layer of a ``motocontrol`` module, from its folder (the facade is ``"facade"``)."""
    parts = module.split(".")
    if len(parts) == 1:
        return "facade"
    if module == "motocontrol.__main__":
        return "cli"  # ``python -m motocontrol``: the command line
    folder = MODULES[module].parent
    if folder == PACKAGE:
        return "core"
    name = folder.relative_to(PACKAGE).parts[0]
    if name not in FOLDER_LAYERS:
        return f"unlayered folder {name}/"
    return FOLDER_LAYERS[name]


def _is_package(module: str) -> bool:
    return MODULES[module].name == "__init__.py"


def _resolve(module: str, level: int, target: str | None) -> str:
    """Absolute name of a relative import ``from .[.]target import ...`` in ``module``."""
    if level == 0:
        return target
    base = module.split(".")
    if not _is_package(module):
        base = base[:-1]
    base = base[: len(base) - (level - 1)]
    return ".".join(base + ([target] if target else []))


@functools.lru_cache(maxsize=None)
def _parsed(path: Path) -> ast.Module:
    """The syntax tree of a source file, parsed once per session (the tests only read it)."""
    return ast.parse(path.read_text(encoding="utf-8"))


#: The node types the checks read: imports, attributes and calls.
_READ = (ast.Import, ast.ImportFrom, ast.Attribute, ast.Call)


@functools.lru_cache(maxsize=None)
def _nodes(path: Path) -> tuple:
    """The nodes of :data:`_READ` types in a source file, in ``ast.walk`` order.

    One walk of the tree per session instead of one per check: each check
    filters these as it filtered the whole walk.
    """
    return tuple(node for node in ast.walk(_parsed(path)) if isinstance(node, _READ))


def _imports(module: str) -> tuple:
    """(imported module, imported name or None, line) for each import in ``module``."""
    return _imports_of(module, MODULES[module], frozenset(MODULES))


@functools.lru_cache(maxsize=None)
def _imports_of(module: str, path: Path, modules: frozenset) -> tuple:
    """:func:`_imports` of one package layout, read once (a planted package is another)."""
    return tuple(_walk_imports(module, path, modules))


def _walk_imports(module: str, path: Path, modules: frozenset):
    for node in _nodes(path):
        if isinstance(node, ast.Import):
            for a in node.names:
                if a.name.split(".")[0] == "motocontrol":
                    yield a.name, None, node.lineno
        elif isinstance(node, ast.ImportFrom):
            target = _resolve(module, node.level, node.module)
            if target is None or target.split(".")[0] != "motocontrol":
                continue
            for a in node.names:
                sub = f"{target}.{a.name}"
                if sub in modules:  # "from package import submodule"
                    yield sub, None, node.lineno
                else:
                    yield target, a.name, node.lineno


def _module_aliases(module: str) -> dict[str, str]:
    """Local name -> motocontrol module, for every module bound by an import in ``module``."""
    return _aliases_of(module, MODULES[module], frozenset(MODULES))


@functools.lru_cache(maxsize=None)
def _aliases_of(module: str, path: Path, modules: frozenset) -> dict[str, str]:
    aliases = {}
    for node in _nodes(path):
        if isinstance(node, ast.ImportFrom):
            target = _resolve(module, node.level, node.module)
            if target is None or target.split(".")[0] != "motocontrol":
                continue
            for a in node.names:
                if f"{target}.{a.name}" in modules:
                    aliases[a.asname or a.name] = f"{target}.{a.name}"
    return aliases


def _tree_nodes(module: str) -> tuple:
    """The imports, attributes and calls of ``module`` (:func:`_nodes`)."""
    return _nodes(MODULES[module])


def _edges():
    """module -> set of modules it imports (the facade excluded from targets)."""
    return {m: {t for t, _, _ in _imports(m) if t in MODULES} for m in MODULES}


def test_every_module_is_in_a_layer():
    bad = {m: _layer(m) for m in MODULES if _layer(m) not in set(LAYERS) | {"facade"}}
    assert not bad, bad
    assert "motocontrol.ride" in MODULES and "motocontrol.standards" in MODULES
    folders = {p.name for p in PACKAGE.iterdir() if (p / "__init__.py").is_file()}
    assert folders == set(FOLDER_LAYERS), "name the layer of each subpackage"


def test_the_readme_lists_every_module_in_its_layer():
    import re

    readme = (PACKAGE.parent / "README.md").read_text(encoding="utf-8")
    rows = {}
    for line in readme.splitlines():
        m = re.match(r"\| (\w+) \| (.*) \|$", line)
        if m and m.group(1) in LAYERS:
            rows[m.group(1)] = set(re.findall(r"`([\w/.]+)`", m.group(2)))
    assert set(rows) == set(LAYERS), rows.keys()
    missing = []
    for m in MODULES:
        layer = _layer(m)
        if layer in ("facade",) or m.endswith("__main__") or m.split(".")[-1] == "_version":
            continue
        # a subpackage's modules are listed as "folder/module", its face as "folder/"
        name = "/".join(m.split(".")[1:]) + ("/" if _is_package(m) else "")
        if name not in rows[layer]:
            missing.append(f"{m} ({layer}) as `{name}`")
    assert not missing, "README layer table lacks:\n" + "\n".join(missing)


def test_no_module_imports_a_higher_layer():
    bad = []
    for m in MODULES:
        if _layer(m) == "facade":
            continue
        rank = LAYERS.index(_layer(m))
        for target, name, line in _imports(m):
            if target not in MODULES:
                bad.append(f"{m}:{line} imports unknown module {target}")
                continue
            if _layer(target) == "facade":
                continue  # checked by test_no_module_imports_names_from_the_facade
            if LAYERS.index(_layer(target)) > rank:
                bad.append(f"{m} ({_layer(m)}):{line} imports {target} ({_layer(target)})")
    assert not bad, "\n".join(bad)


def test_no_module_imports_names_from_the_facade():
    bad = [f"{m}:{line} imports {name!r} from the package facade"
           for m in MODULES if _layer(m) != "facade"
           for target, name, line in _imports(m)
           if target == "motocontrol" and name is not None and name != "__version__"]
    assert not bad, "\n".join(bad)


def _dunder(name: str) -> bool:
    return name.startswith("__") and name.endswith("__")


def test_no_private_name_crosses_a_module():
    bad = [f"{m}:{line} imports {name} from {target}"
           for m in MODULES for target, name, line in _imports(m)
           if name is not None and name.startswith("_") and not _dunder(name) and target != m]
    assert not bad, "\n".join(bad)


def test_no_private_attribute_of_another_module_is_used():
    bad = []
    for m in MODULES:
        aliases = _module_aliases(m)
        for node in _tree_nodes(m):
            if (isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name)
                    and node.value.id in aliases and node.attr.startswith("_")
                    and not _dunder(node.attr)):
                bad.append(f"{m}:{node.lineno} uses {node.value.id}.{node.attr} "
                           f"({aliases[node.value.id]})")
    assert not bad, "\n".join(bad)


def _private_subpackage_module(target: str) -> str | None:
    """The subpackage whose private module ``target`` is (``motocontrol.control._checks``)."""
    parts = target.split(".")
    if len(parts) >= 3 and any(p.startswith("_") and not _dunder(p) for p in parts[2:]):
        return ".".join(parts[:2])
    return None


def test_private_modules_of_a_subpackage_stay_inside_it():
    bad = []
    for m in MODULES:
        for target, _, line in _imports(m):
            owner = _private_subpackage_module(target)
            if owner is not None and not (m == owner or m.startswith(owner + ".")):
                bad.append(f"{m}:{line} imports {target}, private to {owner}")
    assert not bad, "\n".join(bad)


def test_imports_are_relative_static_and_not_of_the_facade():
    bad = []
    for m in MODULES:
        if _layer(m) == "facade":
            continue
        for node in _tree_nodes(m):
            if isinstance(node, ast.Import):
                bad += [f"{m}:{node.lineno} imports {a.name} absolutely (import it relatively)"
                        for a in node.names if a.name.split(".")[0] == "motocontrol"]
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module \
                    and node.module.split(".")[0] == "motocontrol":
                bad.append(f"{m}:{node.lineno} imports from {node.module} absolutely")
            elif isinstance(node, ast.Call):
                f = node.func
                name = f.attr if isinstance(f, ast.Attribute) else getattr(f, "id", None)
                if name in ("import_module", "__import__"):
                    bad.append(f"{m}:{node.lineno} imports dynamically ({name})")
    assert not bad, "\n".join(bad)


def test_the_module_graph_has_no_cycle():
    edges = _edges()
    state: dict[str, int] = {}
    stack: list[str] = []
    cycles = []

    def visit(m):
        state[m] = 1
        stack.append(m)
        for t in sorted(edges[m]):
            if _layer(t) == "facade" or t == m:
                continue
            if state.get(t) == 1:
                cycles.append(" -> ".join(stack[stack.index(t):] + [t]))
            elif t not in state:
                visit(t)
        stack.pop()
        state[m] = 2

    for m in sorted(edges):
        if m not in state:
            visit(m)
    assert not cycles, "\n".join(cycles)


@pytest.mark.parametrize("source, expected", [
    # the checks themselves: a relative import resolves as Python does
    (("motocontrol.standards.bands", 2, "_validate"), "motocontrol._validate"),
    (("motocontrol.standards", 1, "bands"), "motocontrol.standards.bands"),
    (("motocontrol.ride.road", 2, "frequency"), "motocontrol.frequency"),
])
def test_relative_imports_resolve(source, expected):
    assert _resolve(*source) == expected


def test_a_planted_violation_is_found(tmp_path, monkeypatch):
    """The checks fail on an upward import, a private import and a cycle."""
    pkg = tmp_path / "motocontrol"
    (pkg / "standards").mkdir(parents=True)
    (pkg / "__init__.py").write_text("")
    (pkg / "standards" / "__init__.py").write_text("")
    (pkg / "control").mkdir()
    (pkg / "control" / "__init__.py").write_text("")
    (pkg / "control" / "_checks.py").write_text("")
    (pkg / "model.py").write_text("def f():\n    from .ride import g\n")  # upward, in a function
    (pkg / "ride").mkdir()  # a layer is a folder
    (pkg / "ride" / "__init__.py").write_text("from ..model import _secret\nfrom .. import model\n"
                                              "x = model._hidden\n"
                                              "from ..control._checks import gain\n")
    (pkg / "modal.py").write_text("import importlib\n"
                                  "def f():\n    import motocontrol\n"
                                  "    return importlib.import_module('motocontrol.cli')\n")
    monkeypatch.setattr(sys.modules[__name__], "PACKAGE", pkg)
    monkeypatch.setattr(sys.modules[__name__], "MODULES",
                        {_module_name(p): p for p in sorted(pkg.rglob("*.py"))})
    with pytest.raises(AssertionError, match="motocontrol.model .core.:2 imports motocontrol.ride"):
        test_no_module_imports_a_higher_layer()
    with pytest.raises(AssertionError, match="imports _secret from motocontrol.model"):
        test_no_private_name_crosses_a_module()
    with pytest.raises(AssertionError, match="motocontrol.model -> motocontrol.ride -> "
                                             "motocontrol.model"):
        test_the_module_graph_has_no_cycle()
    with pytest.raises(AssertionError, match="uses model._hidden"):
        test_no_private_attribute_of_another_module_is_used()
    with pytest.raises(AssertionError, match="imports motocontrol.control._checks, private to "
                                             "motocontrol.control"):
        test_private_modules_of_a_subpackage_stay_inside_it()
    with pytest.raises(AssertionError, match=r"(?s)modal:3 imports motocontrol absolutely.*"
                                             r"modal:4 imports dynamically"):
        test_imports_are_relative_static_and_not_of_the_facade()
