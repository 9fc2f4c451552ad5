"""Every public function documents every parameter and what it returns (numpydoc).

In the spirit of python-control's ``docstrings_test.py``: for each public
function of every module (the names in its ``__all__``) and each public
method of its public classes, the numpydoc ``Parameters`` section names
every parameter of the signature (``*args`` and ``**kwargs`` as such; a
combined entry ``a, b : float`` counts for both), and a function with a
``return value`` statement has a ``Returns`` section. The main entry points
also have a ``See Also`` section. Docstrings cite the paper, the standards
and the literature, never files outside the repository.
"""

import ast
import importlib
import inspect
import pkgutil
import re
import textwrap

import pytest
from numpydoc.docscrape import FunctionDoc

import motocontrol

ENTRY_POINTS = ["motocontrol.model.build_model", "motocontrol.frequency.frf",
                "motocontrol.frequency.wheelbase_frf", "motocontrol.simulation.simulate",
                "motocontrol.simulation.steady_state", "motocontrol.ride.road_response",
                "motocontrol.ride.random_road_comfort", "motocontrol.ride.nonuniformity_comfort",
                "motocontrol.ride.comfort_map"]


def _modules():
    names = ["motocontrol"] + [m.name for m in pkgutil.walk_packages(motocontrol.__path__,
                                                                      "motocontrol.")]
    return [importlib.import_module(n) for n in sorted(names)
            if n != "motocontrol.__main__"]


def _public_callables():
    seen = set()
    for mod in _modules():
        for name in getattr(mod, "__all__", ()):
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


def _returns_a_value(func) -> bool:
    try:
        src = textwrap.dedent(inspect.getsource(func))
    except (OSError, TypeError):
        return False
    tree = ast.parse(src)
    fn = tree.body[0]
    for node in ast.walk(fn):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)) \
                and node is not fn:
            continue
        if isinstance(node, ast.Return) and node.value is not None:
            if not (isinstance(node.value, ast.Constant) and node.value.value is None):
                return True
    return False


def _documented_names(doc: FunctionDoc) -> set[str]:
    names = set()
    for p in doc["Parameters"] + doc["Other Parameters"]:
        for n in p.name.split(","):
            names.add(n.strip().lstrip("*"))
    return names


def test_there_are_callables_to_check():
    assert len(CALLABLES) > 100
    assert "motocontrol.model.build_model" in CALLABLES


@pytest.mark.parametrize("name", sorted(CALLABLES))
def test_every_parameter_and_the_return_are_documented(name):
    func = CALLABLES[name]
    assert func.__doc__, f"{name} has no docstring"
    doc = FunctionDoc(func)
    params = [p for p in inspect.signature(func).parameters.values()
              if p.name not in ("self", "cls")]
    missing = [p.name for p in params if p.name not in _documented_names(doc)]
    assert not missing, f"{name}: parameters not in its Parameters section: {missing}"
    if _returns_a_value(func) and not isinstance(inspect.getattr_static(
            _owner(name), name.rsplit(".", 1)[1], None), property):
        assert doc["Returns"] or doc["Yields"], f"{name} returns a value but has no Returns"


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
    assert FunctionDoc(CALLABLES[name])["See Also"], f"{name} has no See Also section"


def test_no_docstring_cites_a_file_outside_the_repository():
    pattern = re.compile(r"DESIGN\.md|design notes|the brief|issue \d+", re.IGNORECASE)
    bad = []
    for mod in _modules():
        src = inspect.getsource(mod)
        for k, line in enumerate(src.splitlines(), 1):
            if pattern.search(line):
                bad.append(f"{mod.__name__}:{k}: {line.strip()}")
    assert not bad, "\n".join(bad)
