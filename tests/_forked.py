"""Run Python programs, each in a child forked from one process, and write the results as JSON.

Used by tests that need real processes (signals, exit statuses) of the
command line: this process imports the named modules once, then runs each
program in a child of its own, forked from it, one after the other, as
``python -c PROGRAM`` would run it (``__main__`` namespace, its own standard
output, error and exit status), without paying the imports again. A child
that runs longer than the timeout is killed.

Usage: python tests/_forked.py RESULT.json JOBS.json

``JOBS.json`` holds ``{"modules": [...], "timeout_s": T, "programs": {name: source}}``;
``RESULT.json`` maps each name to ``returncode`` (negative: the signal that
ended the child; ``null``: killed after the timeout), ``pid``, ``stdout`` and
``stderr``.
"""

import gc
import importlib
import json
import os
import signal
import sys
import tempfile
import time
import traceback

#: Garbage-collector thresholds of the test processes (``gc.set_threshold``): young
#: collections less often and full ones rarely. The suite allocates many short-lived
#: objects (figures, frames, models) and the defaults spend about 6 % of its time
#: collecting; memory is not the limit here. Set on import: conftest.py, the guide
#: pages' runner and the examples' runner import this module.
GC_THRESHOLD = (10_000, 50, 1_000)
gc.set_threshold(*GC_THRESHOLD)


def kill_group(pid: int) -> None:
    """Kill a child and its process group (SIGKILL); the child alone if it leads none yet."""
    for kill in (os.killpg, os.kill):
        try:
            kill(pid, signal.SIGKILL)
            return
        except (ProcessLookupError, PermissionError):
            continue


def run_child(run, logs) -> None:
    """In a forked child: standard output and error into ``logs``, ``run()``, then exit
    with the status the interpreter would give (tests/_examples.py runs scripts so too)."""
    for fd, log in zip((1, 2), logs):
        os.dup2(os.open(log, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600), fd)
    code = 0
    try:
        run()
    except SystemExit as exc:
        if exc.code is None or isinstance(exc.code, int):
            code = exc.code or 0
        else:
            print(exc.code, file=sys.stderr)
            code = 1
    except BaseException:  # noqa: BLE001 - reported as the interpreter would
        traceback.print_exc()
        code = 1
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)


def _child(source: str, logs) -> None:
    sys.argv = ["-c"]
    run_child(lambda: exec(compile(source, "<string>", "exec"), {"__name__": "__main__"}), logs)


def _run(source: str, timeout: float, logs) -> tuple:
    sys.stdout.flush()
    sys.stderr.flush()
    pid = os.fork()
    if pid == 0:
        _child(source, logs)
    deadline = time.monotonic() + timeout
    while True:
        done, status = os.waitpid(pid, os.WNOHANG)
        if done:
            return pid, os.waitstatus_to_exitcode(status)
        if time.monotonic() > deadline:
            os.kill(pid, signal.SIGKILL)
            os.waitpid(pid, 0)
            return pid, None
        time.sleep(0.01)


def main(argv):
    result, jobs = argv
    with open(jobs, encoding="utf-8") as fh:
        spec = json.load(fh)
    for name in spec.get("modules", ()):
        importlib.import_module(name)
    results = {}
    with tempfile.TemporaryDirectory(prefix="motocontrol-forked-") as tmp:
        for k, (name, source) in enumerate(spec["programs"].items()):
            logs = (os.path.join(tmp, f"{k}.out"), os.path.join(tmp, f"{k}.err"))
            pid, code = _run(source, float(spec["timeout_s"]), logs)
            with open(logs[0], errors="replace") as out, open(logs[1], errors="replace") as err:
                results[name] = dict(returncode=code, pid=pid, stdout=out.read(),
                                     stderr=err.read() + ("" if code is not None else
                                                          "\n(killed after the timeout)"))
    with open(result, "w", encoding="utf-8") as fh:
        json.dump(results, fh)


if __name__ == "__main__":
    main(sys.argv[1:])
