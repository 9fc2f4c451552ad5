"""Test-session setup: headless plotting, modules that must not be imported by doctest,
and the number of pytest-xdist workers."""

import os
from pathlib import Path

import pytest

os.environ.setdefault("MPLBACKEND", "Agg")

collect_ignore = ["motocontrol/__main__.py", "docs"]  # docs/conf.py is no test module


def pytest_addoption(parser, pluginmanager):
    """Without pytest-xdist (``-p no:xdist``, or not installed) the suite runs in this process.

    The ``--numprocesses`` and ``--dist`` of ``addopts`` (pyproject.toml) are
    then accepted and ignored, so that ``python3 -m pytest -p no:xdist ...``
    works as it would without them.
    """
    if not pluginmanager.has_plugin("xdist"):
        group = parser.getgroup("xdist", "distributed testing (pytest-xdist is off)")
        group.addoption("--numprocesses", default=None, help="ignored: pytest-xdist is off")
        group.addoption("--dist", default="no", help="ignored: pytest-xdist is off")


@pytest.hookimpl(optionalhook=True)
def pytest_xdist_auto_num_workers(config):
    """``--numprocesses=auto``: one worker per core for the suite or a folder, none for files.

    Named test files and tests (``tests/test_x.py``, ``file::test``) run in
    this process, as fast as before: starting the workers (each imports and
    collects on its own) costs more than a file's share of a second core.
    The whole suite, or a folder, runs on one worker per core (xdist counts
    them); ``-n N`` still chooses for itself.
    """
    here = Path(config.invocation_params.dir)
    paths = [a.split("::")[0] for a in config.args if not a.startswith("-")]
    if paths and not any((here / p).is_dir() for p in paths):
        return 0
    return None


PACKAGE = Path(__file__).resolve().parent / "motocontrol"


def pytest_ignore_collect(collection_path, config):
    """A module of the package without an example (no ``>>>``) has no doctest to collect.

    ``--doctest-modules`` would import it and search every object's docstring
    for none; tests/test_docstrings.py imports every module anyway.
    """
    path = Path(collection_path)
    if path.suffix == ".py" and path.resolve().is_relative_to(PACKAGE):
        try:
            return ">>>" not in path.read_text(encoding="utf-8") or None
        except OSError:
            return None
    return None
