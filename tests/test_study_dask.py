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
    # workers=2: a LocalCluster of two processes started with one BLAS thread
    # each (their environment), closed afterwards
    envs = run_chunks(os.getenv, [(v,) for v in BLAS_ONE_THREAD] * 2, workers=2)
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
