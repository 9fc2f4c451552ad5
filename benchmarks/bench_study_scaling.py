"""Benchmark: a Monte Carlo study in this process, on 1 and on 2 local Dask workers.

The study: ``--samples`` motorcycles (front tread stiffness and sprung mass
varied, +-5 % normal and +-10 % uniform), each with a front imbalance
(uniform 0-50 g) and a front run-out (truncated normal around 0.5 mm) at
random mounting angles, at 30 speeds from 20 to 200 km/h: a_w and the ISO
2631:1978 exposure of every sample, the probabilities of falling below 8,
2.5 and 1 h (``motocontrol.study.monte_carlo``).

Timed in one process: in-process (no Dask), then ``workers=1`` and
``workers=2`` (a LocalCluster started and closed by the call, one BLAS
thread per worker; its start-up is in the time), ``--repeats`` rounds,
median. The results of every engine are checked identical to the
in-process run. BLAS is pinned to one thread before numpy is imported;
versions, load and thread settings are printed.

    python benchmarks/bench_study_scaling.py [--samples 100000] [--repeats 3]
"""

from __future__ import annotations

import os

for _v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_v, "1")

import argparse  # noqa: E402
import platform  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

from _common import load_average, thread_settings  # noqa: E402

import motocontrol as mc  # noqa: E402
from motocontrol import study  # noqa: E402




def run(n: int, **engine):
    return study.monte_carlo(
        n, speeds=mc.kmh(np.linspace(20.0, 200.0, 30)), seed=1, chunk_size=8192,
        parameters={"k_tvf": study.Normal(0.0, 0.05, relative=True),
                    "m": study.Uniform(-0.1, 0.1, relative=True)},
        nonuniformities=[study.Nonuniformity("imbalance", "front", study.Uniform(0.0, 0.05)),
                         study.Nonuniformity("runout", "front",
                                             study.Normal(5e-4, 3e-4, low=0.0, high=2e-3))],
        point="z_saddle_ddot", **engine)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=100_000)
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args(argv)
    import dask
    import distributed

    print(f"python {platform.python_version()}, numpy {np.__version__}, dask {dask.__version__}, "
          f"distributed {distributed.__version__}, motocontrol {mc.__version__}")
    print("threads: " + thread_settings())
    print(f"load average before: {load_average()} ({os.cpu_count()} cores)")
    engines = {"in-process": {}, "1 worker": {"workers": 1}, "2 workers": {"workers": 2}}
    times = {k: [] for k in engines}
    ref = None
    for _ in range(args.repeats):
        for name, kw in engines.items():
            t0 = time.perf_counter()
            res = run(args.samples, **kw)
            times[name].append(time.perf_counter() - t0)
            if ref is None:
                ref = res
            elif not (np.array_equal(res.a_w, ref.a_w)
                      and np.array_equal(res.exposure_h, ref.exposure_h)):
                raise SystemExit(f"{name}: results differ from the in-process run")
    base = statistics.median(times["in-process"])
    print(f"\n{args.samples} samples x 30 speeds, median of {args.repeats}:")
    for name in engines:
        med = statistics.median(times[name])
        print(f"  {name:10s} {med:7.2f} s (fastest {min(times[name]):.2f} s), "
              f"speed-up over in-process {base / med:.2f}x")
    w1, w2 = (statistics.median(times[k]) for k in ("1 worker", "2 workers"))
    print(f"  scaling 1 -> 2 workers: {w1 / w2:.2f}x; results identical on every engine")
    print(f"\nload average after: {load_average()}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
