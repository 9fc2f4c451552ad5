"""Every public function documents every parameter and what it returns (numpydoc).

In the spirit of python-control's ``docstrings_test.py``: for each public
function a module defines (every top-level function whose name has no
leading underscore, in ``__all__`` or not) and each public method of its
public classes, the numpydoc ``Parameters`` section names every parameter
of the signature (``*args`` and ``**kwargs`` as such; a combined entry
``a, b : float`` counts for both), each with a description, and no name the
signature does not have; a function with a ``return value`` statement has a
``Returns`` section, a generator a ``Yields`` section. The main entry points
also have a ``See Also`` section, and every exception a ``Raises`` section names
is raised by the function or by what it calls. Nothing in the repository (code, tests,
docs, examples, benchmarks) cites a file outside it or an issue number.
"""

import ast
import collections
import functools
import importlib
import inspect
import pathlib
import pkgutil
import re
import textwrap

import pytest
from numpydoc.docscrape import FunctionDoc

import motocontrol

# In parallel runs one worker runs these tests: they share one numpydoc reading and
# one parse of each function (cached).
pytestmark = pytest.mark.xdist_group("test_docstrings.py")

ENTRY_POINTS = ["motocontrol.model.build_model", "motocontrol.modal.modal_table",
                "motocontrol.frequency.frf", "motocontrol.reduction.reduce_system",
                "motocontrol.wheelbase.wheelbase_frf",
                "motocontrol.simulation.simulate", "motocontrol.simulation.steady_state",
                "motocontrol.ride.road.road_response", "motocontrol.ride.road.random_road_comfort",
                "motocontrol.ride.nonuniformity.nonuniformity_comfort",
                "motocontrol.ride.map.comfort_map",
                "motocontrol.standards.bands.band_rms",
                "motocontrol.standards.iso2631_1978.iso2631_1978_exposure",
                "motocontrol.standards.iso2631_1997.weighted_vibration",
                "motocontrol.standards.iso8608.road_profile",
                "motocontrol.control.loop.close_loop", "motocontrol.control.compare.compare_controllers",
                "motocontrol.control.lqg.lqg_design", "motocontrol.control.preview.wheelbase_preview",
                "motocontrol.control.tradeoff.lqr_tradeoff",
                "motocontrol.control.diagnostics.loop_diagnostics",
                "motocontrol.control.diagnostics.loop_transfer",
                "motocontrol.control.diagnostics.disk_margin",
                "motocontrol.control.diagnostics.static_compliance",
                "motocontrol.control.diagnostics.check_disk_margin",
                "motocontrol.control.norms.road_norms",
                "motocontrol.control.loop.simulate_closed_loop",
                "motocontrol.control.actuator.actuator_power",
                "motocontrol.paper.study.paper_study", "motocontrol.paper.fig9.fig9_study",
                "motocontrol.report.write.reproduce_paper", "motocontrol.report.write.write_report"]


def _modules():
    names = ["motocontrol"] + [m.name for m in pkgutil.walk_packages(motocontrol.__path__,
                                                                      "motocontrol.")]
    return [importlib.import_module(n) for n in sorted(names)
            if n != "motocontrol.__main__"]


def _public_callables():
    seen = set()
    for mod in _modules():
        names = set(getattr(mod, "__all__", ())) | {
            n for n, o in vars(mod).items()
            if not n.startswith("_") and (inspect.isfunction(o) or inspect.isclass(o))}
        for name in sorted(names):
            obj = getattr(mod, name)
            if inspect.ismodule(obj) or getattr(obj, "__module__", None) != mod.__name__:
                continue  # documented where it is defined
            if inspect.isfunction(obj):
                key = f"{mod.__name__}.{name}"
                if key not in seen:
                    seen.add(key)
                    yield key, obj
            elif inspect.isclass(obj):
                for attr, member in vars(obj).items():
                    if attr.startswith("_") or not inspect.isfunction(member):
                        continue
                    key = f"{mod.__name__}.{name}.{attr}"
                    if key not in seen:
                        seen.add(key)
                        yield key, member


CALLABLES = dict(_public_callables())


@functools.lru_cache(maxsize=None)
def _doc(func) -> FunctionDoc:
    """The numpydoc reading of a docstring, once per function (the checks only read it)."""
    return FunctionDoc(func)


@functools.lru_cache(maxsize=None)
def _file_tree(path: str) -> ast.Module:
    """The syntax tree of a source file, parsed once (the checks only read it)."""
    return ast.parse(pathlib.Path(path).read_text(encoding="utf-8"))


def _statements(tree):
    """The module, class and function nodes of a tree, in ``ast.walk`` order.

    The walk goes through statements only: a definition is a statement, and no
    statement lies inside an expression, so skipping the expressions skips no
    definition (and keeps the breadth-first order of ``ast.walk``).
    """
    todo = collections.deque([tree])
    while todo:
        node = todo.popleft()
        if isinstance(node, (ast.Module, ast.FunctionDef, ast.ClassDef, ast.AsyncFunctionDef)):
            yield node
        todo.extend(c for c in ast.iter_child_nodes(node)
                    if isinstance(c, (ast.stmt, ast.excepthandler, ast.match_case)))


@functools.lru_cache(maxsize=None)
def _definitions(path: str) -> dict:
    """(first line, name) -> the function definitions of a source file.

    The first line is that of the first decorator, if any, as a code object's
    ``co_firstlineno`` has it.
    """
    out = {}
    for node in _statements(_file_tree(path)):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            first = node.decorator_list[0].lineno if node.decorator_list else node.lineno
            out.setdefault((first, node.name), node)
    return out


def _function_tree(func):
    """The definition of a function: ``ast.parse(dedent(inspect.getsource(func))).body[0]``.

    Read from its file's tree, parsed once, instead of parsing the function's
    source again for each function: the same tree but for the positions and
    the indentation inside string literals (which ``dedent`` changes and no
    check reads). What that lookup does not find (a lambda, code without a
    file) is parsed from ``inspect.getsource`` as before, with its errors.
    """
    code = getattr(inspect.unwrap(func), "__code__", None)
    path = pathlib.Path(code.co_filename).resolve() if code is not None else None
    if path is not None and path.is_file():
        node = _definitions(str(path)).get((code.co_firstlineno, code.co_name))
        if node is not None:
            return node
    return ast.parse(textwrap.dedent(inspect.getsource(func))).body[0]


def _returns_a_value(func) -> bool:
    try:
        fn = _function_tree(func)
    except (OSError, TypeError):
        return False
    for node in ast.walk(fn):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)) \
                and node is not fn:
            continue
        if isinstance(node, ast.Return) and node.value is not None:
            if not (isinstance(node.value, ast.Constant) and node.value.value is None):
                return True
    return False


def _documented(doc: FunctionDoc) -> dict[str, bool]:
    """Documented parameter name -> whether it has a description."""
    names = {}
    for p in doc["Parameters"] + doc["Other Parameters"]:
        for n in p.name.split(","):
            names[n.strip().lstrip("*")] = any(line.strip() for line in p.desc)
    return names


def _is_generator(func) -> bool:
    return inspect.isgeneratorfunction(func)


def test_there_are_callables_to_check():
    assert len(CALLABLES) > 100
    assert "motocontrol.model.build_model" in CALLABLES


@pytest.mark.parametrize("name", sorted(CALLABLES))
def test_every_parameter_and_the_return_are_documented(name):
    func = CALLABLES[name]
    assert func.__doc__, f"{name} has no docstring"
    doc = _doc(func)
    params = [p for p in inspect.signature(func).parameters.values()
              if p.name not in ("self", "cls")]
    documented = _documented(doc)
    missing = [p.name for p in params if p.name not in documented]
    assert not missing, f"{name}: parameters not in its Parameters section: {missing}"
    empty = [p.name for p in params if not documented[p.name]]
    assert not empty, f"{name}: parameters without a description: {empty}"
    extra = sorted(set(documented) - {p.name for p in params})
    assert not extra, f"{name}: documents parameters its signature does not have: {extra}"
    if _is_generator(func):
        assert doc["Yields"], f"{name} is a generator but has no Yields section"
    elif _returns_a_value(func) and not isinstance(inspect.getattr_static(
            _owner(name), name.rsplit(".", 1)[1], None), property):
        assert doc["Returns"], f"{name} returns a value but has no Returns section"


def _owner(name):
    mod, _, rest = name.partition(".")
    parts = name.split(".")
    for k in range(len(parts) - 1, 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:k]))
        except ImportError:
            continue
        for p in parts[k:-1]:
            obj = getattr(obj, p)
        return obj
    raise LookupError(name)


@pytest.mark.parametrize("name", ENTRY_POINTS)
def test_entry_points_have_see_also(name):
    assert _doc(CALLABLES[name])["See Also"], f"{name} has no See Also section"


ROOT = pathlib.Path(__file__).resolve().parent.parent
#: Citations a reader of the repository cannot follow: files outside it, issue
#: trackers' numbers, briefs.
# (The pattern is spelled in pieces so that this file does not match it itself.)
CITATION = re.compile(r"DESIGN\.md|design" r" notes|the" r" brief|\.\./shared|\bissue\s*#?\d+|\bgh-\d+"
                      r"|\bissues?/\d+", re.IGNORECASE)
#: A word each match of CITATION holds (its alternatives' literal parts, the same flags):
#: a line without one is not searched with the slower pattern (its leading \b keeps the
#: regex engine from skipping ahead).
MAY_CITE = re.compile(r"design|brief|\.\./shared|issue|gh-", re.IGNORECASE)


def _repository_text_files():
    for folder in ("motocontrol", "tests", "docs", "examples", "benchmarks"):
        for path in (ROOT / folder).rglob("*"):
            if path.suffix in (".py", ".rst", ".md", ".toml", ".txt") and "_build" not in path.parts:
                yield path
    for name in ("README.md", "CHANGELOG.md", "pyproject.toml"):
        yield ROOT / name


def test_nothing_cites_a_file_outside_the_repository_or_an_issue():
    bad = []
    for path in _repository_text_files():
        for k, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            if MAY_CITE.search(line) and CITATION.search(line):
                bad.append(f"{path.relative_to(ROOT)}:{k}: {line.strip()}")
    assert not bad, "\n".join(bad)


def test_the_citation_check_finds_what_it_must():
    for text in ("see DESIGN" ".md", "as issue" " 10 asks", "(issue" " #12)", "gh" "-10",
                 "../" "shared/paper", "the" " brief says"):
        assert CITATION.search(text) and MAY_CITE.search(text), text
    for text in ("claim #15", "Eq 10 as printed", "ISO 2631-1:1997 Table 3"):
        assert not CITATION.search(text), text


# ------------------------------------------------------------------ Raises
def _documented_raises(func) -> list[str]:
    names = []
    for r in _doc(func)["Raises"]:
        names += [n.strip() for n in r.type.split(",") if n.strip()]
    return names


#: Public callables by their last name (a method called on an object of unknown type
#: may be any of them).
_BY_NAME: dict[str, list] = {}
for _key, _func in CALLABLES.items():
    _BY_NAME.setdefault(_key.rsplit(".", 1)[1], []).append(_func)


def _function_imports(nodes, module) -> dict:
    """Names bound by ``from ... import`` inside a function body (``nodes``: its walk)."""
    local = {}
    for node in nodes:
        if isinstance(node, ast.ImportFrom) and module is not None:
            package = module.__name__ if hasattr(module, "__path__") else module.__package__
            try:
                base = importlib.import_module("." * node.level + (node.module or ""), package)
            except ImportError:
                continue
            for a in node.names:
                local[a.asname or a.name] = getattr(base, a.name, None)
    return local


def _overrides(func) -> list:
    """The same method in the subclasses of its class (a documented protocol method)."""
    qual = func.__qualname__.split(".")
    cls = getattr(func, "__globals__", {}).get(qual[0]) if len(qual) == 2 else None
    out, todo = [], list(cls.__subclasses__()) if inspect.isclass(cls) else []
    while todo:
        sub = todo.pop()
        todo += sub.__subclasses__()
        if qual[1] in vars(sub):
            out.append(vars(sub)[qual[1]])
    return out


@functools.lru_cache(maxsize=None)
def _body(func):
    """(exception names the body raises, the package's callables it calls)."""
    try:
        fn = _function_tree(func)
    except (OSError, TypeError, SyntaxError):
        return frozenset(), ()
    nodes = list(ast.walk(fn))  # walked once for both readings
    g = func.__globals__
    local = _function_imports(nodes, inspect.getmodule(func))
    owner = g.get(func.__qualname__.split(".")[0]) if "." in func.__qualname__ else None

    def resolve(name):
        return local.get(name, g.get(name))

    raised, calls = set(), list(_overrides(func))
    for node in nodes:
        if isinstance(node, ast.Raise) and node.exc is not None:
            exprs = [node.exc]
            while any(isinstance(x, ast.IfExp) for x in exprs):  # raise a(...) if c else b(...)
                exprs = [y for x in exprs for y in (
                    (x.body, x.orelse) if isinstance(x, ast.IfExp) else (x,))]
            for exc in exprs:
                e = exc.func if isinstance(exc, ast.Call) else exc
                if isinstance(e, ast.Call):  # raise type(exc)(...): what it caught
                    raised.add("*")
                    continue
                name = e.id if isinstance(e, ast.Name) else getattr(e, "attr", None)
                target = resolve(name) if isinstance(e, ast.Name) else None
                if inspect.isfunction(target):  # raise make_error(...): what it returns
                    name = getattr(inspect.signature(target).return_annotation, "__name__",
                                   str(inspect.signature(target).return_annotation))
                assert name is not None, f"{func.__qualname__}: raise {ast.unparse(exc)}"
                raised.add(name)
        elif isinstance(node, ast.ExceptHandler):
            if any(isinstance(b, ast.Raise) and b.exc is None for b in node.body):
                raised.add("*")  # a bare re-raise
        elif isinstance(node, (ast.With, ast.AsyncWith)):
            for item in node.items:
                ctx = item.context_expr
                cls = resolve(ctx.func.id) if isinstance(ctx, ast.Call) and isinstance(
                    ctx.func, ast.Name) else None
                if inspect.isclass(cls):
                    calls += [vars(cls)[m] for m in ("__enter__", "__exit__") if m in vars(cls)]
        elif isinstance(node, ast.Call):
            f, target = node.func, None
            if isinstance(f, ast.Name):
                target = resolve(f.id)
            elif isinstance(f, ast.Attribute) and isinstance(f.value, ast.Name):
                if f.value.id in ("self", "cls") and owner is not None:
                    target = inspect.getattr_static(owner, f.attr, None)
                    target = getattr(target, "__func__", getattr(target, "fget", target))
                else:
                    base = resolve(f.value.id)
                    target = getattr(base, f.attr, None) if base is not None else None
                    if base is None:  # a method of an object of unknown type
                        calls += _BY_NAME.get(f.attr, [])
            if inspect.isclass(target):
                target = vars(target).get("__init__", vars(target).get("__post_init__"))
            if callable(target) and str(getattr(target, "__module__", "")).startswith(
                    "motocontrol"):
                calls.append(target)
    return frozenset(raised), tuple(calls)


def _can_raise(func, seen=None) -> set:
    """What a function may raise: its own raises, and its callees' documented and own."""
    seen = set() if seen is None else seen
    func = inspect.unwrap(func)
    if func in seen or not hasattr(func, "__globals__"):
        return set()
    seen.add(func)
    raised, calls = _body(func)
    out = set(raised)
    for c in calls:
        if getattr(c, "__doc__", None):
            try:
                out |= set(_documented_raises(c))
            except Exception:  # a docstring numpydoc cannot read is checked elsewhere
                pass
        out |= _can_raise(c, seen)
    return out


def _is_covered(name: str, possible: set, scope: dict) -> bool:
    import builtins

    want = scope.get(name, getattr(builtins, name, None))
    for p in possible:
        if p in (name, "*"):
            return True
        got = scope.get(p, getattr(builtins, p, None))
        if inspect.isclass(got) and inspect.isclass(want) and issubclass(got, want):
            return True
    return False


@pytest.mark.parametrize("name", sorted(n for n, f in CALLABLES.items() if f.__doc__
                                        and _doc(f)["Raises"]))
def test_every_documented_exception_can_be_raised(name):
    # what a Raises section names is raised by the function, or by what it calls
    # (their own Raises sections, followed through the package)
    func = CALLABLES[name]
    possible = _can_raise(func)
    missing = [e for e in _documented_raises(func)
               if not _is_covered(e, possible, func.__globals__)]
    assert not missing, (f"{name} documents {missing} in Raises, which neither it nor what "
                         f"it calls raises")


def test_the_raises_check_finds_a_false_claim():
    def claims_too_much(x):
        """A function.

        Parameters
        ----------
        x : int
            A number.

        Raises
        ------
        KeyError
            Never.
        """
        if x < 0:
            raise ValueError("negative")

    assert _can_raise(claims_too_much) == {"ValueError"}
    assert not _is_covered("KeyError", {"ValueError"}, {})
    assert _is_covered("ValueError", {"UnstableSystemError"},
                       {"UnstableSystemError": motocontrol.UnstableSystemError})


#: Longest module docstring [lines]: a module's summary; the method and its history
#: belong to its functions' Notes, the documentation and benchmarks/README.md.
MODULE_DOCSTRING_LINES = 40


def test_module_docstrings_are_short_and_cite_no_test_or_benchmark():
    long_, cited = [], []
    for path in sorted((ROOT / "motocontrol").rglob("*.py")):
        tree = _file_tree(str(path.resolve()))
        doc = ast.get_docstring(tree) or ""
        if doc.count("\n") + 1 > MODULE_DOCSTRING_LINES:
            long_.append(f"{path.relative_to(ROOT)}: {doc.count(chr(10)) + 1} lines")
        for node in _statements(tree):
            if isinstance(node, (ast.Module, ast.FunctionDef, ast.ClassDef,
                                 ast.AsyncFunctionDef)):
                d = ast.get_docstring(node) or ""
                if re.search(r"\b(tests|benchmarks)/", d):
                    cited.append(f"{path.relative_to(ROOT)}: {getattr(node, 'name', 'module')}")
    assert not long_, "module docstrings over the limit:\n" + "\n".join(long_)
    assert not cited, "docstrings citing a test or benchmark file:\n" + "\n".join(cited)
