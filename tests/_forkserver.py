"""Start Python programs as children forked from one process that made their imports once.

Run by tests/conftest.py for the session's background runs (the examples'
runner, the guide pages' doctests, the docs build): each of them would
otherwise start an interpreter of its own and import numpy, scipy,
python-control, matplotlib, motocontrol (and Sphinx) again, seconds of CPU
each. This process imports the modules named on its command line
(``motocontrol`` with every submodule), then reads requests from standard
input, one JSON object a line::

    {"id": 1, "argv": ["SCRIPT.py" or "-m", ...], "cwd": DIR, "env": {...},
     "stdout": PATH, "stderr": PATH}

For each it forks a child that starts a session of its own (so that its
process group can be killed), takes ``cwd``, ``env`` and ``argv``, sends its
standard output and error to the two files and runs the script (or ``-m
MODULE``) as ``__main__``, as ``python ARGV...`` would. This process answers
``{"id": 1, "pid": PID}`` at once and ``{"id": 1, "returncode": CODE}``
(negative: the signal that ended it) when the child ends. When its
standard input closes (the session ends) it kills the children still
running, with their process groups, and ends once they have.

Usage: python tests/_forkserver.py MODULE [MODULE ...]
"""

import gc
import importlib
import json
import os
import pkgutil
import runpy
import select
import sys

from _forked import kill_group, run_child


def _preimport(names) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot  # noqa: F401

    for name in names:
        try:
            module = importlib.import_module(name)
        except ImportError:  # a run that needs it fails, and says so, by itself
            continue
        if name == "motocontrol":  # and every submodule, as the docs build imports them
            for info in pkgutil.walk_packages(module.__path__, "motocontrol."):
                if not info.name.endswith("__main__"):
                    try:
                        importlib.import_module(info.name)
                    except ImportError:  # likewise
                        pass


def _child(request, answers: int) -> None:
    """In the forked child: the request's session, folder, environment and program."""
    os.setsid()
    os.close(answers)  # the server's answers are not the child's to hold open
    null = os.open(os.devnull, os.O_RDONLY)  # nor are the requests on standard input
    os.dup2(null, 0)
    os.close(null)
    os.chdir(request["cwd"])
    os.environ.clear()
    os.environ.update(request["env"])
    argv = list(request["argv"])
    if argv[0] == "-m":
        sys.argv = argv[1:]
        sys.path[0] = request["cwd"]

        def run():
            runpy.run_module(argv[1], run_name="__main__", alter_sys=True)
    else:
        sys.argv = argv
        sys.path[0] = os.path.dirname(os.path.abspath(argv[0]))

        def run():
            runpy.run_path(argv[0], run_name="__main__")
    run_child(run, (request["stdout"], request["stderr"]))


def main(argv) -> None:
    # the answers go out on a descriptor of their own: whatever an import prints on
    # standard output goes to standard error instead, never into the answers
    answers = os.dup(1)
    os.dup2(2, 1)

    def answer(message: dict) -> None:
        os.write(answers, (json.dumps(message) + "\n").encode())

    _preimport(argv)
    # the imported objects live as long as the children: out of their garbage collections
    # (which would otherwise walk them again and again, and touch their pages)
    gc.collect()
    gc.freeze()
    sys.stdout.flush()
    sys.stderr.flush()
    running: dict[int, int] = {}  # pid -> request id
    pending, stdin, open_ = b"", sys.stdin.fileno(), True
    while open_ or running:
        if open_ and select.select([stdin], [], [], 0.05)[0]:
            data = os.read(stdin, 65536)
            if not data:  # the session ends: what still runs is not needed any more
                open_ = False
                for pid in running:
                    kill_group(pid)
            pending += data
            while open_ and b"\n" in pending:
                line, pending = pending.split(b"\n", 1)
                request = json.loads(line)
                pid = os.fork()
                if pid == 0:
                    _child(request, answers)
                running[pid] = request["id"]
                answer({"id": request["id"], "pid": pid})
        elif not open_:
            select.select([], [], [], 0.05)
        while running:
            pid, status = os.waitpid(-1, os.WNOHANG)
            if pid == 0:
                break
            answer({"id": running.pop(pid), "returncode": os.waitstatus_to_exitcode(status)})


if __name__ == "__main__":
    main(sys.argv[1:])
