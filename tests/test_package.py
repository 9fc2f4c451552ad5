"""The package namespace: the core API, documented, lazily imported; subpackages as attributes."""

import importlib
import inspect
import pkgutil
import re
import subprocess
import sys
from pathlib import Path

import motocontrol as mc

ROOT = Path(__file__).resolve().parent.parent


def _defining_module(name, obj):
    """The submodule that documents a re-exported name: its own module, or for data the
    module whose ``__all__`` has the same object (the API page documents it there)."""
    if inspect.isclass(obj) or inspect.isfunction(obj):
        return importlib.import_module(obj.__module__)
    for info in pkgutil.walk_packages(mc.__path__, "motocontrol."):
        if info.name == "motocontrol.__main__":
            continue
        mod = importlib.import_module(info.name)
        if name in getattr(mod, "__all__", ()) and getattr(mod, name) is obj:
            return mod
    raise AssertionError(f"{name}: no submodule's __all__ defines it")


def _summary(name, obj, module):
    """The first paragraph of the docstring, or of the ``#:`` comment of a constant."""
    from sphinx.pycode import ModuleAnalyzer

    if inspect.isclass(obj) or inspect.isfunction(obj):
        text = obj.__doc__ or ""  # its own docstring, not one inherited
    else:
        comments = ModuleAnalyzer.for_module(module.__name__).find_attr_docs()
        text = "\n".join(comments.get(("", name), []))
    return " ".join(inspect.cleandoc(text).split("\n\n")[0].split())


def _toctree_entries(folder):
    """Every page a ``.. toctree::`` of ``folder/*.rst`` lists."""
    entries = set()
    for rst in folder.glob("*.rst"):
        inside = False
        for line in rst.read_text(encoding="utf-8").splitlines():
            if line.startswith(".. toctree::"):
                inside = True
            elif inside and line and not line[0].isspace():
                inside = False
            elif inside and line.strip() and not line.strip().startswith(":"):
                entries.add(line.strip())
    return entries


def test_every_core_name_is_documented_where_defined():
    api = ROOT / "docs" / "api"
    toctree = _toctree_entries(api)
    for name in mc.__all__:
        obj = getattr(mc, name)
        module = _defining_module(name, obj)
        assert name in module.__all__, (name, module.__name__)
        summary = _summary(name, obj, module)
        # a sentence: starts with a capital, a digit or markup, ends with a full stop
        assert re.match(r"[A-Z0-9`:(\"]", summary) and summary.endswith("."), (name, summary)
        # the module's API page renders its __all__ (docs/_ext/motodocs.py) and is listed
        page = module.__name__.removeprefix("motocontrol.").replace(".", "_")
        text = (api / f"{page}.rst").read_text(encoding="utf-8")
        assert f".. motocontrol-api:: {module.__name__}" in text.splitlines(), (name, page)
        assert page in toctree, (name, page)


def test_the_core_api_is_small_and_subpackages_are_attributes():
    assert {"standards", "control", "plotting", "paper", "report"} <= set(dir(mc))
    assert mc.standards.band_rms is mc.standards.bands.band_rms
    assert len(mc.__all__) <= 64  # the core API, not every name of every layer
    assert len(set(mc.__all__)) == len(mc.__all__)


def test_import_is_lazy():
    # a fresh interpreter: importing the package loads neither python-control nor numpy
    code = ("import sys\nimport motocontrol\n"
            "assert 'control' not in sys.modules and 'numpy' not in sys.modules, 'heavy import'\n")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode == 0, proc.stderr


def test_star_import_keeps_python_control():
    # "from motocontrol import *" after "import control" leaves the name control bound to
    # python-control (the subpackage motocontrol.control is no star name), and gives the API;
    # in a namespace of its own, as a user's script or notebook would have it
    import control

    namespace = {}
    exec("import control\nfrom motocontrol import *\n", namespace)  # noqa: S102
    assert namespace["control"] is control
    assert namespace["build_model"]().state_space().nstates == 20
    assert set(mc.__all__) <= set(namespace)


def test_unknown_attribute_is_an_attribute_error():
    try:
        mc.no_such_name
    except AttributeError as exc:
        assert "no_such_name" in str(exc)
    else:
        raise AssertionError("mc.no_such_name did not raise")
