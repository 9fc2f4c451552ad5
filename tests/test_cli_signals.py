"""Stop signals on the command line: one line, exit 128 + signal number, nothing left behind.

The reference is the project's command-line rule: SIGINT, SIGTERM and SIGHUP
end a command with one line ``motocontrol: terminated by ...`` (or
``interrupted``) and status 128 + the signal's number, never a traceback, and
nothing is written to ``--out``; the staged folder a hard kill leaves is
removed by the next run. The real-process cases are children forked from one
process that imported the command line once (tests/_forked.py); each gets a
real signal at its moment (sent by itself, so the moment is exact).
"""

import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from motocontrol.cli import main
from motocontrol.cli import modes as modes_cmd
from motocontrol.cli.errors import Terminated
from motocontrol.report import staging as _staging

ROOT = Path(__file__).resolve().parent.parent
POSIX = pytest.mark.skipif(os.name != "posix", reason="POSIX signals")


def _env():
    return {**os.environ, "MPLBACKEND": "Agg",
            "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")])}


# ------------------------------------------------------------------- in process
def test_terminated_in_process_is_one_line_128_plus_signum(monkeypatch, capsys):
    for signum, name in ((signal.SIGTERM, "SIGTERM"), (getattr(signal, "SIGHUP", 1), "SIGHUP")):
        def run(args, signum=signum):
            raise Terminated(signum)

        monkeypatch.setattr(modes_cmd, "run", run)
        assert main(["modes"]) == 128 + signum
        assert capsys.readouterr().err.strip().splitlines() == [
            f"motocontrol: terminated by {name}"]


def test_handlers_are_restored_after_main(capsys):
    before = {s: signal.getsignal(s) for s in (signal.SIGINT, signal.SIGTERM)}
    assert main(["params", "--show"]) == 0
    assert {s: signal.getsignal(s) for s in before} == before


def test_remove_stale_keeps_what_is_not_a_dead_process_of_this_host(tmp_path):
    host = _staging._host_tag()
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"],
                          capture_output=True, text=True, check=True)
    dead_pid = int(dead.stdout)
    keep = [f"{_staging.TMP_PREFIX}{host}-{os.getpid()}-abc_1",   # this (running) process
            f"{_staging.TMP_PREFIX}00000000-{dead_pid}-abc",       # another host
            f"{_staging.TMP_PREFIX}abc123",                        # no process id
            f".other-tmp-{host}-{dead_pid}-abc",                   # not our prefix
            "results"]
    gone = f"{_staging.TMP_PREFIX}{host}-{dead_pid}-xyz9"
    for name in keep + [gone]:
        (tmp_path / name).mkdir()
        (tmp_path / name / "partial.csv").write_text("1,2\n")
    link = tmp_path / f"{_staging.TMP_PREFIX}{host}-{dead_pid}-link"
    link.symlink_to(tmp_path / "results")  # a symbolic link is never followed or removed
    if os.name == "posix":
        assert _staging.remove_stale(tmp_path) == [tmp_path / gone]
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(keep + [link.name])
    assert (tmp_path / "results" / "partial.csv").exists()


def test_interrupt_is_held_back_inside_a_critical_step():
    seen = []
    with pytest.raises(KeyboardInterrupt):
        with _staging.critical():
            _staging.interrupt(KeyboardInterrupt())
            _staging.interrupt(Terminated(signal.SIGTERM))  # only the first is kept
            seen.append("finished")
    assert seen == ["finished"]
    with pytest.raises(Terminated):
        _staging.interrupt(Terminated(signal.SIGTERM))  # outside: at once


@POSIX
def test_a_stop_signal_turned_into_an_error_by_other_code_is_still_the_stop(monkeypatch, capsys):
    # A signal can arrive while a C extension calls back into Python (matplotlib
    # drawing a figure): the handler's exception is then replaced by the
    # extension's own error ("Invalid affine transformation matrix"). The command
    # line must still report the stop (exit 128 + 15, one line), not a user error.
    from motocontrol.cli import parser as cli_parser

    def run(args):
        try:
            cli_parser._on_stop_signal(signal.SIGTERM, None)
        except Terminated:
            raise ValueError("Invalid affine transformation matrix") from None
        return 0

    monkeypatch.setattr(modes_cmd, "run", run)
    assert main(["modes"]) == 128 + signal.SIGTERM
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "terminated by SIGTERM" in err
    assert main(["modes", "--json"]) == 128 + signal.SIGTERM  # the next command starts afresh
    capsys.readouterr()


@POSIX
@pytest.mark.parametrize("moment", ["computing", "writing"])
def test_a_stop_whose_exception_python_dropped_still_stops(monkeypatch, tmp_path, capsys, moment):
    # A signal handler runs wherever the program is; in a garbage-collector callback
    # (Dask's GC diagnosis has one) Python prints "Exception ignored in ..." and drops the
    # handler's exception. The command must still stop: 128 + 15, one line, nothing written.
    import gc

    from motocontrol.cli import frf as frf_cmd
    from motocontrol.cli import parser as cli_parser

    def in_a_gc_callback(phase, info):
        gc.callbacks.remove(in_a_gc_callback)
        cli_parser._on_stop_signal(signal.SIGTERM, None)

    dropped = []  # what Python dropped (sys.unraisablehook): the stop's exception
    monkeypatch.setattr(sys, "unraisablehook", lambda u: dropped.append(u.exc_type))

    def drop_a_stop():
        gc.callbacks.append(in_a_gc_callback)
        gc.collect(0)  # the callback's Terminated is dropped here ("Exception ignored")

    if moment == "computing":
        compute = frf_cmd._responses

        def responses(*args, **kwargs):
            drop_a_stop()  # before anything is staged
            return compute(*args, **kwargs)
        monkeypatch.setattr(frf_cmd, "_responses", responses)
    else:
        write = frf_cmd.write_csv

        def write_csv(*args, **kwargs):
            write(*args, **kwargs)  # a file in the staged folder, then the dropped stop
            drop_a_stop()
        monkeypatch.setattr(frf_cmd, "write_csv", write_csv)
    out = tmp_path / "X"
    assert main(["frf", "--points", "5", "--out", str(out)]) == 128 + signal.SIGTERM
    err = capsys.readouterr().err
    assert f"motocontrol: terminated by SIGTERM; nothing was written to --out {out}" in err
    assert list(tmp_path.iterdir()) == []
    assert dropped == [Terminated]
    _staging.raise_lost_interrupt()  # forgotten with its command: the next one starts free


# ------------------------------------------------------------ real processes
def _tmp_folders(parent: Path):
    try:
        return [p for p in parent.iterdir() if p.name.startswith(_staging.TMP_PREFIX)]
    except FileNotFoundError:
        return []


_PAPER_SIGNAL = """
import os, pickle, signal, sys, time
from motocontrol.report import files, write
moment, sig = {moment!r}, signal.{sig}

def stop():
    os.kill(os.getpid(), sig)
    time.sleep(5)                           # the handler raises here
    print("not stopped", file=sys.stderr)

if moment == "computing":                   # before anything is staged
    compute = write.paper_study
    def paper_study(*args, **kwargs):
        stop()
        return compute(*args, **kwargs)
    write.paper_study = paper_study
else:                                       # the session's study, not computed again,
    with open({study!r}, "rb") as fh:       # and blank figures: the moments are the files'
        study = pickle.load(fh)
    write.paper_study = lambda *args, **kwargs: study
    import types
    import matplotlib.pyplot as plt
    write.paper_figure = lambda study, name: types.SimpleNamespace(
        figure=plt.figure(figsize=(1.0, 1.0)))
    path, calls = files.ReportFiles._path, []
    def next_file(self, rel):               # staging: the folder made, no file in it yet;
        calls.append(rel)                   # writing: three files written
        if len(calls) == {{"staging": 1, "writing": 4}}[moment]:
            stop()
        return path(self, rel)
    files.ReportFiles._path = next_file
from motocontrol.cli import main
sys.exit(main(["paper", "--out", {out!r}]))
"""


PAPER_CASES = [("computing", "SIGTERM"), ("staging", "SIGHUP"), ("writing", "SIGTERM")]
WRITE_CASES = [(["frf", "--points", "5"], "SIGTERM"),
               (["simulate", "--speed", "80", "--eccentricity", "0.002", "--duration", "0.1"],
                "SIGHUP"),
               (["comfort", "--speed", "80"], "SIGINT")]
SIGKILL_ARGV = ["frf", "--points", "5"]
#: Imported once by the process the cases are forked from (tests/_forked.py).
_MODULES = ["matplotlib.pyplot", "control", "scipy.signal", "motocontrol.cli",
            "motocontrol.cli.frf", "motocontrol.cli.simulate", "motocontrol.cli.comfort",
            "motocontrol.cli.paper", "motocontrol.report.write", "motocontrol.ride",
            "motocontrol.plotting", "motocontrol.paper", "motocontrol.frequency",
            "motocontrol.simulation"]


def _case(item):
    """The real-process case a collected test of this file reads, or None."""
    params = getattr(getattr(item, "callspec", None), "params", {})
    if item.name.startswith("test_stop_signal_during_paper"):
        return ("paper", params["moment"], params["signame"])
    if item.name.startswith("test_stop_signal_while_writing"):
        return ("write", " ".join(params["argv"]), params["signame"])
    if item.name.startswith("test_sigkill_leftover"):
        return ("sigkill",)
    if item.name.startswith("test_output_into_a_closed_pipe"):
        return ("pipe",)
    return None


@pytest.fixture(scope="module")
def stopped(request, tmp_path_factory, paper_run):
    """Each real-process case of the collected tests: (its result, its folder).

    Every case is a child forked from one process that imported the command
    line and its libraries once (tests/_forked.py): a real process that gets
    a real signal, without an interpreter start and python-control import
    each. The paper cases write the session's paper study (pickled), not a
    new one; using ``paper_run`` puts these tests in the worker that makes it
    (conftest.py), so none waits for another's.
    """
    import json
    import pickle

    cases = {c for c in map(_case, request.session.items) if c is not None}
    root = tmp_path_factory.mktemp("stopped")
    programs, folders = {}, {}
    study = None
    for k, case in enumerate(sorted(cases)):
        folder = folders[case] = root / f"case{k}"
        folder.mkdir()
        if case[0] == "paper":
            if study is None:
                study = root / "study.pickle"
                study.write_bytes(pickle.dumps(paper_run.study))
            code = _PAPER_SIGNAL.format(moment=case[1], sig=case[2], study=str(study),
                                        out=str(folder / "X"))
        elif case[0] == "write":
            argv = case[1].split() + ["--out", str(folder / "sub" / "out")]
            code = _SELF_SIGNAL.format(sig=case[2], argv=argv)
        elif case[0] == "pipe":
            code = _CLOSED_PIPE
        else:
            code = _SELF_SIGNAL.format(sig="SIGKILL", argv=SIGKILL_ARGV + [
                "--out", str(folder / "X")])
        programs[repr(case)] = code
    jobs, result = root / "jobs.json", root / "result.json"
    jobs.write_text(json.dumps({"modules": _MODULES, "timeout_s": 120, "programs": programs}),
                    encoding="utf-8")
    proc = subprocess.run([sys.executable, str(ROOT / "tests" / "_forked.py"), str(result),
                           str(jobs)], capture_output=True, text=True, timeout=900, env=_env())
    assert proc.returncode == 0 and result.is_file(), proc.stderr
    results = json.loads(result.read_text(encoding="utf-8"))
    return {case: (results[repr(case)], folders[case]) for case in cases}


@POSIX
# Each moment and each signal once: the stop signal arrives while the study is computed,
# once the staged folder exists, and while the files are written.
@pytest.mark.parametrize("moment, signame", PAPER_CASES)
def test_stop_signal_during_paper_leaves_nothing(stopped, signame, moment):
    # once SIGTERM/SIGHUP killed the process and left .motocontrol-tmp-* with files
    res, folder = stopped["paper", moment, signame]
    signum = getattr(signal, signame)
    assert res["returncode"] == 128 + signum, res["stderr"]
    lines = [ln for ln in res["stderr"].splitlines() if not ln.startswith("motocontrol paper: [")]
    assert lines == [f"motocontrol: terminated by {signame}; nothing was written to --out "
                     f"{folder / 'X'}"], res["stderr"]
    assert list(folder.iterdir()) == []


_SELF_SIGNAL = """
import os, signal, sys
from motocontrol.cli import output
write = output.write_csv
def write_then_stop(path, *a, **k):
    write(path, *a, **k)                    # a file in the staged folder, then the signal
    os.kill(os.getpid(), signal.{sig})
    import time; time.sleep(5)              # the handler raises here
    print("not stopped", file=sys.stderr)
output.write_csv = write_then_stop
for name in ("frf", "simulate", "comfort"):
    mod = __import__("motocontrol.cli." + name, fromlist=["write_csv"])
    mod.write_csv = write_then_stop
from motocontrol.cli import main
sys.exit(main({argv!r}))
"""


@POSIX
# Each command and each signal once.
@pytest.mark.parametrize("argv, signame", WRITE_CASES)
def test_stop_signal_while_writing_out_leaves_nothing(stopped, signame, argv):
    res, folder = stopped["write", " ".join(argv), signame]
    out = folder / "sub" / "out"  # its parent is created, and removed again
    signum = getattr(signal, signame)
    word = "interrupted" if signame == "SIGINT" else f"terminated by {signame}"
    assert res["returncode"] == 128 + signum, res["stderr"]
    assert res["stderr"].strip().splitlines() == [
        f"motocontrol: {word}; nothing was written to --out {out}"], res["stderr"]
    assert list(folder.iterdir()) == []


@POSIX
def test_sigkill_leftover_is_removed_by_the_next_run(stopped, capsys):
    # a hard kill (no handler runs) once the staged folder holds a file
    res, folder = stopped["sigkill",]
    assert res["returncode"] == -signal.SIGKILL, res["stderr"]
    left = _tmp_folders(folder)  # what a hard kill leaves: the staged folder, a file in it
    assert len(left) == 1 and str(res["pid"]) in left[0].name and any(left[0].iterdir()), left
    assert main(["frf", "--points", "3", "--out", str(folder / "Y")]) == 0  # the next run
    assert sorted(p.name for p in folder.iterdir()) == ["Y"]


_CLOSED_PIPE = """
import os, sys
r, w = os.pipe(); os.close(r); os.dup2(w, 1)
from motocontrol.cli import main
sys.exit(main(["modes"]))
"""


@POSIX
def test_output_into_a_closed_pipe_ends_quietly_with_141(stopped):
    # 'motocontrol modes | head -1' when head has gone: the command's stdout is a pipe
    # whose reading end is closed (EPIPE on the first write), in a child process
    res, _ = stopped["pipe",]
    assert res["returncode"] == 128 + signal.SIGPIPE and res["stderr"] == "", res["stderr"]
