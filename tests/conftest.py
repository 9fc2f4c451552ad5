"""Fixtures shared by the test modules.

The suite runs in parallel: ``--numprocesses=auto --dist=loadgroup``
(pyproject.toml), one pytest-xdist worker per core. The expensive runs
happen once per test session, whatever the workers:

``examples_output``
    every ``examples/*.py`` run headless (``--out DIR``), two at a time, one
    BLAS thread each, each in a child forked from one process that made
    their imports once (tests/_examples.py); ``tests/test_examples.py``
    checks what they wrote and the docs build embeds those PNGs instead of
    running the scripts again.
``docs_build``
    the Sphinx build of ``docs/`` (warnings are errors), told through
    ``MOTOCONTROL_EXAMPLES_OUTPUT`` where the examples' output is.
``doc_pages``
    the doctests of the guide pages (``docs/*.rst``), in one process.
``paper_run``
    ``motocontrol.report.reproduce_paper`` on the defaults, for the tests that
    only read its output.

The tests that use them are put in one ``xdist_group`` per run ("docs" for
the first three, which share the examples' output, "paper" for the last),
so with ``--dist loadgroup`` a single worker runs each group while the
others run the rest of the suite. Each run is also shared through the
session's temporary folder: under a file lock the first worker to ask
runs it and stores the result, a later one reads it (another ``--dist``
mode may spread a group over several workers). Likewise the tests of a file
that use one of its module fixtures form a group of that file, so the
fixture is made once.

The examples, the guide pages and the docs build are child processes, each
forked from one process that imported what they all need once
(tests/_forkserver.py), started together in threads as soon as collection
ends if a collected test needs them (under xdist by the first worker to get there), so they run beside the
other tests; in a single process (``-n 0`` or ``-p no:xdist``) the tests that
wait for them run last. A worker that started them waits for them at its
end, since another worker may still need them.
"""

from __future__ import annotations

import os

# One BLAS thread in this process too, set before numpy is first imported: the
# workers and the background processes run side by side on a 2-core machine, and
# a threaded BLAS on busy cores waits for its own threads (benchmarks/README.md).
for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

from _forked import kill_group  # noqa: E402 - importing it sets the GC thresholds too
import concurrent.futures  # noqa: E402
import json
import pickle
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import dataclass
from pathlib import Path

import matplotlib
import matplotlib.pyplot as plt
import pytest

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples"
DOCS = ROOT / "docs"
#: Processes running the examples side by side.
EXAMPLE_WORKERS = 2
#: Longest one example may run [s]; the docs build [s].
EXAMPLE_TIMEOUT_S = 600
DOCS_TIMEOUT_S = 900
#: The environment variable through which the docs build takes the examples' output
#: (``<dir>/<script stem>/*.png``; docs/_ext/motodocs.py reads it).
EXAMPLES_OUTPUT_ENV = "MOTOCONTROL_EXAMPLES_OUTPUT"
#: One BLAS/OpenMP thread per process: the processes run side by side.
SINGLE_THREADED = {"OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
#: Whether the background runs are children of the fork server (tests/_forkserver.py):
#: on Linux, where forking a process that imported numpy, matplotlib and Sphinx is safe.
FORK_SERVER = sys.platform.startswith("linux") and hasattr(os, "fork")
#: Longest the fork server may take to start a run, or to end [s].
SERVER_START_TIMEOUT_S = 120
#: What the fork server imports before it forks the background runs (tests/_forkserver.py):
#: what the examples, the guide pages and the docs build all import.
SERVER_IMPORTS = ("numpy", "scipy.linalg", "pandas", "control", "motocontrol", "doctest",
                  "sphinx.application", "sphinx.cmd.build", "sphinx.ext.autodoc",
                  "sphinx.builders.html", "numpydoc", "matplotlib.sphinxext.plot_directive")
#: The xdist group of the tests that use each session run, by the fixture every one of
#: them goes through: ``_background`` (the examples, the docs build and the guide
#: pages, which share the examples' output) and ``_paper`` (the paper run).
GROUPS = {"_background": "docs", "_paper": "paper"}


def guide_pages() -> list[Path]:
    """Every guide page ``docs/*.rst``, whose examples are doctests."""
    return sorted(DOCS.glob("*.rst"))


def example_scripts() -> list[Path]:
    """Every ``examples/*.py`` not starting with ``_`` (as the docs gallery has them)."""
    return sorted(p for p in EXAMPLES.glob("*.py") if not p.name.startswith("_"))


@dataclass(frozen=True)
class ExampleRun:
    """One example script run headless into its own ``--out`` folder."""

    script: Path
    out: Path
    returncode: int | None  # None: killed after EXAMPLE_TIMEOUT_S
    stdout: str
    stderr: str
    seconds: float


@dataclass(frozen=True)
class DocsBuild:
    """The Sphinx HTML build: its folder, exit status, messages and files it left in docs/."""

    out: Path
    returncode: int | None  # None: killed after DOCS_TIMEOUT_S
    stdout: str
    stderr: str
    new_source_files: frozenset


def _env(**extra) -> dict:
    """The environment of a child: headless, one BLAS thread, this checkout's motocontrol."""
    path = os.pathsep.join([str(ROOT)] + [p for p in [os.environ.get("PYTHONPATH")] if p])
    return dict(os.environ, MPLBACKEND="Agg", PYTHONPATH=path, **SINGLE_THREADED, **extra)


def _source_files() -> set[str]:
    return {p.relative_to(ROOT).as_posix() for folder in (DOCS, EXAMPLES)
            for p in folder.rglob("*") if p.is_file() and "__pycache__" not in p.parts}


def _kill(proc: subprocess.Popen) -> None:
    """Kill a child started by :class:`_Background` and its process group."""
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        proc.kill()


def _is_worker(config) -> bool:
    """Whether this process is a pytest-xdist worker."""
    return hasattr(config, "workerinput")


def _shared_folder(tmp_path_factory) -> Path:
    """The folder every worker of this session sees (the workers' temporary folders' parent)."""
    return tmp_path_factory.getbasetemp().parent


class _Shared:
    """Runs computed once per session in a folder the workers share, under a file lock.

    ``get(name, compute)`` returns the stored result of ``name`` if a process
    of this session stored it, otherwise ``compute(folder)``'s, and stores
    it (pickled) for the others. A run interrupted by the end of this process
    (``discard``) is not stored: another process runs it again.
    """

    def __init__(self, root: Path):
        self.root = root
        self.discard = False

    def get(self, name: str, compute):
        from filelock import FileLock

        done = self.root / f"{name}.pickle"
        with FileLock(str(self.root / f"{name}.lock")):
            if done.is_file():
                return pickle.loads(done.read_bytes())
            value = compute(self.root / name)
            if not self.discard:
                done.write_bytes(pickle.dumps(value))
            return value


class _Background:
    """The session's subprocess work, started at most once and waited for by the fixtures.

    Each run is a job in a thread of its own. In a single process its
    folder is a fresh temporary one (removed at the end); in an xdist worker
    it is the session's shared folder and each job goes through
    :class:`_Shared`, so that it runs once however many workers ask.
    """

    def __init__(self):
        self._lock = threading.Lock()
        self._root: Path | None = None
        self._own_root = False
        self._shared: _Shared | None = None
        self._pools: list[concurrent.futures.ThreadPoolExecutor] = []
        self._jobs: dict[str, concurrent.futures.Future] = {}
        self._procs: set[subprocess.Popen] = set()
        self._closing = False
        self._starter = None
        self._server: subprocess.Popen | None = None
        self._reader: threading.Thread | None = None
        self._server_gone = False
        self._answers = threading.Condition()
        self._replies: dict[int, dict] = {}
        self._next_id = 0
        self._pids: set[int] = set()

    def use_shared_folder(self, root: Path) -> None:
        """Run in (and share through) ``root``: an xdist worker's, before any job starts."""
        with self._lock:
            if self._root is None:
                self._root, self._shared = root, _Shared(root)

    def _folder(self, name: str) -> Path:
        if self._root is None:
            self._root, self._own_root = Path(tempfile.mkdtemp(prefix="motocontrol-tests-")), True
        return self._root / name

    def _run(self, argv, timeout, *, cwd, env) -> tuple[int | None, str, str]:
        """Run ``python ARGV...`` in ``cwd`` with ``env``: ``(exit status, stdout, stderr)``.

        On Linux as a child of the fork server (below); elsewhere as a
        process of its own (forking after these imports is not safe on every
        platform: macOS's system libraries).
        """
        if FORK_SERVER:
            return self._run_forked(argv, timeout, cwd, env)
        # a process group of its own, so that a kill reaches Sphinx's worker processes too
        with subprocess.Popen([sys.executable] + argv, stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True, start_new_session=True,
                              cwd=cwd, env=env) as proc:
            with self._lock:
                if self._closing:
                    _kill(proc)
                self._procs.add(proc)
            try:
                out, err = proc.communicate(timeout=timeout)
                code = proc.returncode
            except subprocess.TimeoutExpired:
                _kill(proc)
                out, err = proc.communicate()
                code, err = None, err + f"\n(killed after {timeout} s)"
            finally:
                with self._lock:
                    self._procs.discard(proc)
        return code, out, err

    # ------------------------------------------------------- the fork server
    # The examples' runner, the guide pages and the docs build each need numpy, scipy,
    # python-control, matplotlib and motocontrol (the docs build Sphinx too): one
    # process (tests/_forkserver.py) imports them once and forks a child per run.
    def _server_process(self) -> subprocess.Popen:
        with self._lock:
            if self._server is None:
                self._server = subprocess.Popen(
                    [sys.executable, str(ROOT / "tests" / "_forkserver.py"), *SERVER_IMPORTS],
                    stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, bufsize=1,
                    start_new_session=True, cwd=ROOT, env=_env())
                self._reader = threading.Thread(target=self._read_server,
                                                args=(self._server,), daemon=True)
                self._reader.start()
            return self._server

    def _read_server(self, server: subprocess.Popen) -> None:
        try:
            for line in server.stdout:
                try:
                    message = json.loads(line)
                    key = message["id"]
                except (ValueError, TypeError, KeyError):  # not an answer: not ours to read
                    continue
                with self._answers:
                    self._replies.setdefault(key, {}).update(message)
                    self._answers.notify_all()
        finally:
            with self._answers:  # the server ended (or this thread did): nothing more comes
                self._server_gone = True
                self._answers.notify_all()

    def _reply(self, key: int, field: str, deadline: float | None):
        with self._answers:
            while field not in self._replies.get(key, {}):
                left = None if deadline is None else deadline - time.monotonic()
                if self._server_gone or (left is not None and left <= 0):
                    return None
                self._answers.wait(left)
            return self._replies[key][field]

    def _run_forked(self, argv, timeout, cwd, env) -> tuple[int | None, str, str]:
        server = self._server_process()
        with tempfile.TemporaryDirectory(prefix="motocontrol-run-") as logs:
            out, err = Path(logs) / "stdout", Path(logs) / "stderr"
            with self._lock:
                self._next_id += 1
                key = self._next_id
                if self._closing:
                    return None, "", "(the session was ending)"
                server.stdin.write(json.dumps(dict(id=key, argv=argv, cwd=str(cwd), env=env,
                                                   stdout=str(out), stderr=str(err))) + "\n")
                server.stdin.flush()
            pid = self._reply(key, "pid", time.monotonic() + SERVER_START_TIMEOUT_S)
            if pid is None:
                return None, "", "the fork server did not start the run"
            with self._lock:
                self._pids.add(pid)
            try:
                code = self._reply(key, "returncode", time.monotonic() + timeout)
                note = ""
                if code is None:
                    kill_group(pid)
                    self._reply(key, "returncode", None)
                    note = f"\n(killed after {timeout} s)"
            finally:
                with self._lock:
                    self._pids.discard(pid)
            return (code, out.read_text(errors="replace"),
                    err.read_text(errors="replace") + note)

    def _start(self, name: str, compute) -> concurrent.futures.Future:
        """Submit ``compute(folder)`` once as job ``name``, in a thread of its own."""
        with self._lock:
            if name not in self._jobs:
                folder = self._folder(name)  # made now, in the calling thread
                shared = self._shared
                job = (lambda: shared.get(name, compute)) if shared else (lambda: compute(folder))
                pool = concurrent.futures.ThreadPoolExecutor(1)
                self._pools.append(pool)
                self._jobs[name] = pool.submit(job)
            return self._jobs[name]

    # ------------------------------------------------------------ the examples
    # The jobs return plain data (a dataclass of this module may not unpickle in
    # another worker: conftest modules share one name); the accessors wrap it.
    def _run_examples(self, root: Path) -> dict[str, dict]:
        # one process (tests/_examples.py) imports what the scripts import, then
        # runs each in a child of its own, EXAMPLE_WORKERS at a time
        root.mkdir(parents=True, exist_ok=True)
        result = root / "examples.json"
        scripts = example_scripts()
        code, stdout, stderr = self._run(
            [str(ROOT / "tests" / "_examples.py"), str(result),
             str(EXAMPLE_WORKERS), str(EXAMPLE_TIMEOUT_S), str(root)] + [str(p) for p in scripts],
            EXAMPLE_TIMEOUT_S * len(scripts), cwd=ROOT, env=_env())
        if code != 0 or not result.is_file():
            raise RuntimeError(f"the examples did not run (exit {code}):\n{stderr}\n{stdout}")
        runs = json.loads(result.read_text(encoding="utf-8"))
        return {p.stem: dict(runs[p.stem], script=p, out=Path(runs[p.stem]["out"]))
                for p in scripts}

    def start_examples(self) -> None:
        self._start("examples", self._run_examples)

    def examples(self) -> dict[str, ExampleRun]:
        runs = self._start("examples", self._run_examples).result()
        return {stem: ExampleRun(**run) for stem, run in runs.items()}

    # ---------------------------------------------------------- the docs build
    def _build_docs(self, out: Path) -> dict:
        before = _source_files()
        self.examples()  # the gallery embeds their figures
        given = self._folder("examples")
        code, stdout, stderr = self._run(
            # one process: beside the tests, parallel reading costs more CPU than it saves
            ["-m", "sphinx", "-W", "--keep-going", "-j", "1", "-q",
             "-b", "html", str(DOCS), str(out)],
            DOCS_TIMEOUT_S, cwd=ROOT, env=_env(**{EXAMPLES_OUTPUT_ENV: str(given)}))
        # files others add meanwhile are not ours: only new files under docs/ count
        new = frozenset(f for f in _source_files() - before if f.startswith("docs/"))
        return dict(out=out, returncode=code, stdout=stdout, stderr=stderr, new_source_files=new)

    def start_docs(self) -> None:
        self.start_examples()
        self._start("docs_html", self._build_docs)

    def docs(self) -> DocsBuild:
        self.start_docs()
        return DocsBuild(**self._jobs["docs_html"].result())

    # ------------------------------------------------- the guide pages' doctests
    def _run_pages(self, folder: Path) -> dict:
        folder.mkdir(parents=True, exist_ok=True)
        result = folder / "doc_pages.json"
        code, stdout, stderr = self._run(
            [str(ROOT / "tests" / "_doc_pages.py"), str(result)]
            + [str(p) for p in guide_pages()], DOCS_TIMEOUT_S, cwd=ROOT, env=_env())
        if code != 0 or not result.is_file():
            raise RuntimeError(f"the guide pages' doctests did not run (exit {code}):\n"
                               f"{stderr}\n{stdout}")
        return json.loads(result.read_text(encoding="utf-8"))

    def start_pages(self) -> None:
        self._start("doc_pages", self._run_pages)

    def pages(self) -> dict:
        return self._start("doc_pages", self._run_pages).result()

    def start_needed(self, items) -> None:
        """Start every run that a test of ``items`` needs (idempotent)."""
        needs = set()
        for item in items:
            needs.update(getattr(item, "fixturenames", ()))
        if "doc_pages" in needs:  # first: it needs nothing else
            self.start_pages()
        if "docs_build" in needs:
            self.start_docs()
        elif "examples_output" in needs:
            self.start_examples()

    def claim_start(self) -> bool:
        """Whether this worker is the one of the session that starts the runs (the first to ask).

        It holds a lock in the shared folder for the rest of its session.
        """
        from filelock import FileLock, Timeout

        self._starter = FileLock(str(self._root / "starter.lock"))
        try:
            self._starter.acquire(timeout=0)
        except Timeout:
            return False
        return True

    def finish(self) -> None:
        """Wait for the runs this process started: another worker may still need them."""
        for job in list(self._jobs.values()):
            try:
                job.result()
            except Exception:  # noqa: BLE001 - reported by the fixtures that read it
                pass

    def close(self) -> None:
        """Kill what still runs (an interrupted session); remove a folder of our own."""
        with self._lock:
            self._closing = True
            if self._shared is not None:
                self._shared.discard = True  # a killed run is not a result
            for proc in self._procs:
                _kill(proc)
            for pid in self._pids:
                kill_group(pid)
            server = self._server
        if server is not None:  # it kills what still runs and ends once its children have
            server.stdin.close()
            try:
                server.wait(timeout=SERVER_START_TIMEOUT_S)
            except subprocess.TimeoutExpired:
                _kill(server)
                server.wait()
            self._reader.join()
            server.stdout.close()
        for pool in self._pools:
            pool.shutdown(wait=True, cancel_futures=True)
        if self._own_root:
            shutil.rmtree(self._root, ignore_errors=True)
        if self._starter is not None:
            self._starter.release()


_BACKGROUND = _Background()


def _uses_a_module_fixture(item) -> bool:
    """Whether a test uses a fixture of module, class or package scope."""
    info = getattr(item, "_fixtureinfo", None)  # pytest's, with each fixture's definitions
    return info is not None and any(
        defs and defs[-1].scope in ("module", "class", "package")
        for defs in info.name2fixturedefs.values())


@pytest.hookimpl(tryfirst=True)
def pytest_collection_modifyitems(session, config, items):
    """Group the tests that share work; in one process run the session runs' tests last.

    Under xdist every test that uses a session run gets that run's
    ``xdist_group`` mark (GROUPS), so that ``--dist loadgroup`` sends all of
    them to one worker; the other tests of a file that use one of its module
    (or class) fixtures are grouped by file, so that the fixture is made once,
    not once per worker. The rest go to whichever worker is free. In a single process the examples and the docs build
    start when collection ends and take tens of seconds beside the other
    tests; the tests that read them, run last (otherwise in file order), find
    them finished instead of waiting idle. The relative order of the tests
    within each group is kept.
    """
    if _is_worker(config):
        for item in items:
            used = set(getattr(item, "fixturenames", ()))
            names = {GROUPS[f] for f in used & set(GROUPS)}
            if not names and _uses_a_module_fixture(item):
                names = {item.nodeid.split("::")[0]}
            for name in sorted(names):
                item.add_marker(pytest.mark.xdist_group(name))
        return
    waits = [it for it in items if set(getattr(it, "fixturenames", ())) & set(GROUPS)]
    if waits:
        waiting = set(waits)
        items[:] = [it for it in items if it not in waiting] + waits


def pytest_collection_finish(session):
    """Start the examples (and the docs build, the guide pages) if a collected test needs them.

    Under xdist the first worker to get here starts them, in the session's
    shared folder, whichever worker will run the tests that read them.
    """
    config = session.config
    if config.option.collectonly:
        return
    if _is_worker(config):
        # xdist gives each worker <session folder>/popen-gwN as its own
        _BACKGROUND.use_shared_folder(Path(config.option.basetemp).resolve().parent)
        if not _BACKGROUND.claim_start():
            return
    _BACKGROUND.start_needed(session.items)


def pytest_sessionfinish(session, exitstatus):
    if _is_worker(session.config) and exitstatus != pytest.ExitCode.INTERRUPTED:
        _BACKGROUND.finish()  # another worker's tests may wait for them
    _BACKGROUND.close()


@pytest.fixture(scope="session")
def _background() -> _Background:
    """The session's background runs (started when collection ended, see above)."""
    return _BACKGROUND


@pytest.fixture(scope="session")
def examples_output(_background) -> dict[str, ExampleRun]:
    """Every example script's run (stem -> :class:`ExampleRun`), once per session."""
    return _background.examples()


@pytest.fixture(scope="session")
def docs_build(examples_output, _background) -> DocsBuild:
    """The Sphinx HTML build of docs/, reusing the session's example output, once."""
    return _background.docs()


@pytest.fixture(scope="session")
def doc_pages(_background) -> dict:
    """The doctests of every guide page (``docs/*.rst``), run once in the background.

    Maps the page's file name to ``failed``, ``attempted``, ``report`` (the
    doctest output) and ``seconds``.
    """
    return _background.pages()


def _reproduce_paper(folder: Path) -> tuple:
    """``reproduce_paper`` into ``folder/out``: (the PaperReport, its progress calls)."""
    from motocontrol.report import reproduce_paper

    calls = []
    folder.mkdir(parents=True, exist_ok=True)
    out = folder / "out"  # absent: reproduce_paper creates it
    report = reproduce_paper(out, progress=lambda *a: calls.append(a))
    return report, tuple(calls)


@pytest.fixture(scope="session")
def _paper(request, tmp_path_factory) -> tuple:
    """The session's paper run, shared by the workers: (PaperReport, progress calls)."""
    if _is_worker(request.config):
        return _Shared(_shared_folder(tmp_path_factory)).get("paper_run", _reproduce_paper)
    return _reproduce_paper(tmp_path_factory.mktemp("paper_run"))


@pytest.fixture(scope="session")
def paper_run(_paper):
    """``motocontrol.report.reproduce_paper`` on the defaults, once per session.

    Returns the :class:`~motocontrol.report.PaperReport`; its ``out_dir`` holds
    the report. Tests must only read that folder (copy it to change it). The
    progress calls of the run are in the ``paper_run_progress`` fixture.
    """
    return _paper[0]


@pytest.fixture(scope="session")
def paper_run_progress(_paper):
    """The ``(step, total, message)`` progress calls of the ``paper_run`` run."""
    return _paper[1]


@pytest.fixture
def no_show_and_close(monkeypatch):
    """Fail if library plotting code calls show(); close every figure afterwards."""
    def show(*args, **kwargs):
        raise AssertionError("library plotting code must not call plt.show()")

    monkeypatch.setattr(plt, "show", show)
    monkeypatch.setattr(matplotlib.figure.Figure, "show", show)
    yield
    plt.close("all")
