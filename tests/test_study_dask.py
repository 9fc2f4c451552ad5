"""Studies on a real Dask cluster: the same results as in this process.

A LocalCluster of two worker processes (one thread and one BLAS thread
each) is started here; the reference is the in-process run of the same
study (the draws come from the seed before any chunk runs, so any engine
must give identical numbers).
"""

import os

import numpy as np
import pytest

import motocontrol as mc
from motocontrol import study
from motocontrol.study.engine import BLAS_ONE_THREAD, run_chunks

distributed = pytest.importorskip("distributed")

SPEC = dict(
    parameters={"k_tvr": study.Normal(0.0, 0.05, relative=True)},
    nonuniformities=[study.Nonuniformity("imbalance", "rear", study.Uniform(0.0, 0.05)),
                     study.Nonuniformity("runout", "rear", study.Uniform(0.0, 0.001))],
    point="z_ddot", seed=11)
SPEEDS = mc.kmh(np.array([50.0, 90.0]))


@pytest.fixture(scope="module")
def cluster():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=":0", env=dict(BLAS_ONE_THREAD)) as c:
        yield c


def test_monte_carlo_on_a_cluster_equals_the_in_process_run(cluster):
    here = study.monte_carlo(256, speeds=SPEEDS, chunk_size=64, **SPEC)
    seen = []
    there = study.monte_carlo(256, speeds=SPEEDS, chunk_size=64,
                              scheduler=cluster.scheduler_address,
                              progress=lambda done, total, label: seen.append((done, total)),
                              **SPEC)
    assert np.array_equal(here.a_w, there.a_w)
    assert np.array_equal(here.exposure_h, there.exposure_h)
    assert np.array_equal(here.probability_below, there.probability_below)
    assert seen[-1] == (4, 4) and there.engine.startswith("dask: tcp://")
    # the chunks ran in the worker processes (functions of the os module: nothing
    # of this test file is imported there)
    pids = run_chunks(os.getpid, [()] * 8, scheduler=cluster.scheduler_address)
    assert os.getpid() not in pids


def test_local_workers_have_one_blas_thread_each():
    # workers=N: a LocalCluster of N processes, each started with one BLAS thread (its
    # environment), closed afterwards; one worker shows it (the module's cluster has two)
    envs = run_chunks(os.getenv, [(v,) for v in BLAS_ONE_THREAD] * 2, workers=1)
    assert envs == ["1"] * 6


def test_engine_errors():
    with pytest.raises(ValueError, match="not both"):
        run_chunks(os.getpid, [()], workers=2, scheduler="tcp://127.0.0.1:1")
    with pytest.raises(OSError, match="could not reach the Dask scheduler"):
        run_chunks(os.getpid, [()], scheduler="tcp://127.0.0.1:9", connect_timeout_s=0.5)
    with pytest.raises(TypeError, match="progress"):
        run_chunks(os.getpid, [()], progress="yes")


STUDY_FILE = """
seed = 5
[speeds]
kmh = [50.0, 90.0]
[monte_carlo]
samples = 256
chunk_size = 64
[[monte_carlo.nonuniformity]]
kind = "out_of_roundness"
wheel = "rear"
amplitude = { distribution = "uniform", low = 0.0, high = 0.003 }
"""


def test_study_command_on_a_scheduler_writes_the_in_process_results(cluster, tmp_path):
    # motocontrol study --scheduler ADDR: the same per-sample table (bytes of
    # the Parquet file's data, read back) as the run in this process
    import pandas as pd

    from motocontrol.cli import main

    path = tmp_path / "s.toml"
    path.write_text(STUDY_FILE, encoding="utf-8")
    assert main(["study", str(path), "--out", str(tmp_path / "here"), "--quiet"]) == 0
    assert main(["study", str(path), "--out", str(tmp_path / "there"), "--quiet",
                 "--scheduler", cluster.scheduler_address]) == 0
    here = pd.read_parquet(tmp_path / "here/data/monte_carlo_samples.parquet")
    there = pd.read_parquet(tmp_path / "there/data/monte_carlo_samples.parquet")
    pd.testing.assert_frame_equal(here, there, check_exact=True)
    meta = (tmp_path / "there/metadata.json").read_text(encoding="utf-8")
    assert cluster.scheduler_address in meta  # the engine is recorded


# ------------------------------------------------ what answers at a scheduler address
class _Server:
    """A TCP server on loopback that answers each connection with ``reply`` (or stays silent)."""

    def __init__(self, reply: bytes | None, close: bool = False):
        import socket
        import threading

        self.sock = socket.socket()
        self.sock.bind(("127.0.0.1", 0))
        self.sock.listen(8)
        self.address = f"tcp://127.0.0.1:{self.sock.getsockname()[1]}"
        self.conns = []
        self.reply, self.close_at_once = reply, close
        self.thread = threading.Thread(target=self._serve, daemon=True)
        self.thread.start()

    def _serve(self):
        while True:
            try:
                conn, _ = self.sock.accept()
            except OSError:
                return
            self.conns.append(conn)
            if self.reply:
                conn.sendall(self.reply)
            if self.close_at_once:
                conn.close()

    def stop(self):
        self.sock.close()
        for c in self.conns:
            c.close()


@pytest.mark.parametrize("reply, close, words", [
    (None, False, "accepted the connection and sent nothing within 1 s"),
    (b"HTTP/1.0 400 Bad request\r\n\r\n", True, "answered 'HTTP/1.0 400 Bad request"),
    (b"\xff" * 8, False, "another protocol"),     # a frame of 18 EiB, as Dask would read it
    (None, True, "accepted the connection and closed the connection"),
    (b"\x10\x00\x00\x00\x00\x00\x00\x00" + b"garbage!" * 2, False, "garbage!garbage!"),
])
def test_a_server_that_is_not_a_dask_scheduler_is_named_in_bounded_time(reply, close, words):
    # the regression: a silent server kept the command waiting past 150 s, and garbage
    # made Dask allocate exabytes; now the handshake is read with the timeout
    import time

    from motocontrol.study.engine import Engine

    server = _Server(reply, close)
    try:
        t0 = time.monotonic()
        with pytest.raises(OSError, match="is not a Dask scheduler") as err:
            with Engine(scheduler=server.address, connect_timeout_s=1.0):
                pass
        assert time.monotonic() - t0 < 5.0
        assert words in str(err.value) and "expected a Dask scheduler's handshake" in str(
            err.value)
    finally:
        server.stop()


@pytest.mark.parametrize("address, words", [
    ("inproc://x", "in-process address"),
    ("ucx://10.0.0.1:13337", "UCX needs"),
    ("tls://10.0.0.1:8786", "TLS needs certificates"),
    ("ws://10.0.0.1:8786", "websocket"),
    ("http://10.0.0.1:8786", "'http' is not a Dask protocol"),
    ("tcp://127.0.0.1", "has no host and port"),
    ("tcp://127.0.0.1:70000", "Port out of range"),
    ("tcp://:8786", "has no host and port"),
])
def test_a_malformed_address_is_refused_before_any_connection(address, words):
    from motocontrol.study.engine import Engine

    with pytest.raises(ValueError, match=f"scheduler address {address!r}") as err:
        Engine(scheduler=address)
    assert words in str(err.value)


def test_local_workers_are_bounded_by_cores_and_memory(monkeypatch):
    from motocontrol.study import engine

    cores = engine.usable_cores()
    with pytest.raises(ValueError, match=f"{cores} usable core"):
        engine.Engine(workers=cores + 1)
    with pytest.raises(ValueError, match="at most"):
        study.monte_carlo(16, speeds=SPEEDS, workers=1000, **SPEC)  # before any draw
    # 600 MiB available holds one worker of 512 MiB
    monkeypatch.setattr(engine, "available_memory", lambda: 600 * 2**20)
    assert engine.max_local_workers()[0] == 1
    with pytest.raises(ValueError, match="GiB of memory available holds 1 worker"):
        engine.Engine(workers=2)


def test_the_scheduler_is_reached_before_any_study_runs(tmp_path, monkeypatch, capsys):
    # the regression: the quick studies ran (33 s) before "could not reach"
    from motocontrol.cli import main
    from motocontrol.study import plan as study_plan

    def forbidden(*args, **kwargs):
        raise AssertionError("a study ran before the scheduler was reached")

    # (the file's check runs the Monte Carlo on one sample in this process: a check)
    for name in ("sensitivity", "tolerance_spec", "match_mounting"):
        monkeypatch.setattr(study_plan, name, forbidden)
    path = tmp_path / "s.toml"
    path.write_text(STUDY_FILE + "\n[sensitivity]\n", encoding="utf-8")
    # a server that answers at once (a silent one is named only after the 10 s
    # timeout; the test below checks that case with a short timeout)
    server = _Server(b"HTTP/1.0 400 Bad request\r\n\r\n", close=True)
    try:
        code = main(["study", str(path), "--out", str(tmp_path / "out"), "--quiet",
                     "--scheduler", server.address])
    finally:
        server.stop()
    assert code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "is not a Dask scheduler" in err[0], err
    assert not (tmp_path / "out").exists()
    assert main(["study", str(path), "--out", str(tmp_path / "out"), "--scheduler",
                 "inproc://x"]) == 2
    err = capsys.readouterr().err
    assert "--scheduler: scheduler address 'inproc://x'" in err and "study file" not in err


@pytest.mark.skipif(os.name != "posix", reason="process groups and signals are POSIX")
def test_ctrl_c_with_local_workers_is_one_line(tmp_path):
    # a terminal's Ctrl-C reaches the whole process group, the worker process too (one
    # is enough to show it, and costs one interpreter less than two);
    # the user sees one line, nothing is written and no process is left.
    # The signal comes as the study starts: the cluster is up by then (the engine is
    # entered first) and its worker is busy, importing the library for its first chunk
    import signal
    import subprocess
    import sys
    import time

    path = tmp_path / "s.toml"
    # 1024 small chunks: far from done when the study's first progress line is read,
    # without drawing and scattering tens of thousands of samples first
    path.write_text(STUDY_FILE.replace("samples = 256\nchunk_size = 64",
                                       "samples = 2048\nchunk_size = 2"), encoding="utf-8")
    out = tmp_path / "out"
    env = dict(os.environ, **BLAS_ONE_THREAD)
    proc = subprocess.Popen([sys.executable, "-m", "motocontrol", "study", str(path), "--out",
                             str(out), "--workers", "1"], stderr=subprocess.PIPE, text=True,
                            start_new_session=True, env=env)
    lines = []
    deadline = time.monotonic() + 90
    for line in proc.stderr:  # "[0/1] monte_carlo (study 1 of 1)": the cluster is up
        lines.append(line)
        if "monte_carlo" in line or time.monotonic() > deadline:
            break
    os.killpg(proc.pid, signal.SIGINT)
    rest = proc.stderr.read()
    proc.wait(timeout=60)
    progress = [ln for ln in lines + rest.splitlines(keepends=True)
                if not ln.startswith("motocontrol study: [")]
    assert proc.returncode == 130, rest
    assert [ln.strip() for ln in progress] == [
        f"motocontrol: interrupted; nothing was written to --out {out}"], rest
    assert list(tmp_path.iterdir()) == [path]
    for _ in range(100):  # the group is gone: no worker left behind
        try:
            os.killpg(proc.pid, 0)
        except ProcessLookupError:
            break
        time.sleep(0.1)
    else:
        raise AssertionError("a process of the command's group is still running after 10 s")


def _serve_once(behaviour):
    """A loopback server that treats each connection with ``behaviour(conn)`` in a thread."""
    import socket
    import threading

    sock = socket.socket()
    sock.bind(("127.0.0.1", 0))
    sock.listen(4)

    def loop():
        while True:
            try:
                conn, _ = sock.accept()
            except OSError:
                return
            threading.Thread(target=behaviour, args=(conn,), daemon=True).start()

    threading.Thread(target=loop, daemon=True).start()
    return sock, f"tcp://127.0.0.1:{sock.getsockname()[1]}"


def _dribble(conn):
    import time

    try:
        for byte in b"\x10" + b"\x00" * 7 + b"x" * 16:  # a plausible length, then slowly
            conn.sendall(bytes([byte]))
            time.sleep(0.4)
    except OSError:
        pass


def _reset(conn):
    import socket
    import struct

    conn.setsockopt(socket.SOL_SOCKET, socket.SO_LINGER, struct.pack("ii", 1, 0))
    conn.close()  # an RST instead of a FIN


@pytest.mark.parametrize("behaviour, words", [
    (_dribble, "within 1 s"),          # one deadline for the whole handshake
    # a reset as the connection opens or after: either way one line naming the address
    (_reset, "(is not a Dask scheduler|could not reach the Dask scheduler)"),
])
def test_the_probe_has_one_deadline_and_names_a_reset(behaviour, words):
    import time

    from motocontrol.study.engine import Engine

    sock, address = _serve_once(behaviour)
    try:
        t0 = time.monotonic()
        with pytest.raises(OSError, match=words) as err:
            with Engine(scheduler=address, connect_timeout_s=1.0):
                pass
        assert time.monotonic() - t0 < 3.0 and address in str(err.value)
    finally:
        sock.close()


def test_a_scheduler_without_workers_is_named(tmp_path):
    # the regression: the study waited at its Monte Carlo for workers that never came
    from motocontrol.study.engine import Engine

    with distributed.LocalCluster(n_workers=0, processes=True, dashboard_address=":0") as c:
        with pytest.raises(OSError, match="has no workers"):
            with Engine(scheduler=c.scheduler_address, connect_timeout_s=1.0):
                pass
