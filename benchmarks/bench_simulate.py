"""Benchmark: the exact time simulation of ``mc.simulate`` vs control.forced_response.

Measured in one process, on the paper's model (20 states) driven by
nonuniformity inputs (an imbalance on the front wheel, an eccentricity on the
rear one and an out-of-roundness on the front one, at 80 km/h), at 2 kHz for
20 s and 200 s (40 001 and 400 001 points):

* ``mc.simulate(..., method="exact")`` (the default): block modal
  first-order-hold stepping by ``scipy.signal.lfilter``, the input signals
  built inside the call (their time is included);
* ``control.forced_response`` on ``control.ss`` of the same realization with
  the same, precomputed input samples (``return_states=True``: the same
  outputs, states and inputs come back).

Both return every output of the model (45) or, with ``--outputs z_ddot``, the
named ones. The two are timed interleaved (one call of each per round,
``--repeats`` rounds; the median and the fastest are printed), their peak
traced memory (``tracemalloc``, the Python-visible allocations numpy makes)
is measured in separate calls, and the largest difference of the outputs
relative to each output's peak is printed. BLAS is pinned to one thread
(threadpoolctl if installed, else the environment variables set below before
numpy is imported); the load average before and after is printed, because
the timings depend on it: run it on a quiet machine.

    python benchmarks/bench_simulate.py [--durations 20 200] [--repeats 5]
"""

from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")  # before numpy is imported

import argparse  # noqa: E402
import platform  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402
import tracemalloc  # noqa: E402

import control  # noqa: E402
import numpy as np  # noqa: E402
import scipy  # noqa: E402

from _common import load_average, thread_settings  # noqa: E402

import motocontrol as mc  # noqa: E402
from motocontrol.excitation import input_signals  # noqa: E402

TARGET = 5.0
FS = 2000.0  # sampling rate [Hz]


def _threads() -> str:
    try:
        from threadpoolctl import threadpool_info, threadpool_limits
    except ImportError:
        return "threadpoolctl not installed; " + thread_settings()
    threadpool_limits(1)
    return "threadpoolctl: " + ", ".join(
        f"{i['internal_api']} {i['num_threads']} thread(s)" for i in threadpool_info())



def _excitations(params):
    R = params.R_f
    return [mc.MassImbalance(0.1, "front"), mc.Eccentricity(0.001, "rear"),
            mc.OutOfRoundness(1.01 * R, R, "front")]


def _peak_mb(fn) -> tuple[float, object]:
    tracemalloc.start()
    tracemalloc.reset_peak()
    out = fn()
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    return peak / 1e6, out


def run(duration: float, repeats: int, outputs, model) -> dict:
    speed = mc.kmh(80)
    t = np.arange(int(round(duration * FS)) + 1) / FS
    ex = _excitations(model.params)
    names, A, B, C, D, E = model.realization(outputs)
    assert not np.any(E), "the paper's model has no input-rate outputs"
    sys = control.ss(A, B, C, D, inputs=list(mc.INPUTS), outputs=list(names),
                     states=list(model.state_names))
    u = input_signals(ex, model.params, speed, t).matrix(mc.INPUTS)

    fns = {
        "simulate (exact)": lambda: mc.simulate(model, ex, speed, t, outputs=outputs),
        "control.forced_response": lambda: control.forced_response(
            sys, t, u, return_states=True),
    }
    times = {k: [] for k in fns}
    outs = {}
    for _ in range(repeats):
        for k, fn in fns.items():
            t0 = time.perf_counter()
            outs[k] = fn()
            times[k].append(time.perf_counter() - t0)
            if k != "control.forced_response":
                outs[k] = outs[k].outputs  # keep only what is compared
    ref = outs["control.forced_response"].outputs
    fast = outs["simulate (exact)"]
    del outs
    peak = np.abs(ref).max(axis=1)
    err = float((np.abs(fast - ref).max(axis=1) / np.where(peak > 0, peak, 1.0)).max())
    del fast, ref
    mem = {k: _peak_mb(fn)[0] for k, fn in fns.items()}
    return {"n": t.size, "times": times, "mem": mem, "err": err}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--durations", type=float, nargs="+", default=[20.0, 200.0])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--outputs", nargs="*", default=None,
                    help="output names (default: all 45)")
    args = ap.parse_args(argv)

    print(f"Python {platform.python_version()}, numpy {np.__version__}, scipy "
          f"{scipy.__version__}, control {control.__version__}, "
          f"{os.cpu_count()} CPU(s), {platform.machine()}")
    print(f"BLAS threads: {_threads()}")
    print(f"load average (1/5/15 min) before: {load_average()}")
    model = mc.build_model()
    outputs = args.outputs or None
    n_out = len(model.output_names) if outputs is None else len(outputs)
    mc.simulate(model, _excitations(model.params), 20.0, np.arange(100) / FS)  # warm caches
    ok = True
    for dur in args.durations:
        r = run(dur, args.repeats, outputs, model)
        med = {k: statistics.median(v) for k, v in r["times"].items()}
        fast, ref = med["simulate (exact)"], med["control.forced_response"]
        ratio = ref / fast
        mem_ok = r["mem"]["simulate (exact)"] <= r["mem"]["control.forced_response"]
        ok &= ratio >= TARGET and mem_ok and r["err"] <= 1e-9
        print(f"\n{dur:g} s at {FS:g} Hz ({r['n']} points), {n_out} output(s), "
              f"median (fastest) of {args.repeats}, interleaved:")
        for k, v in r["times"].items():
            print(f"  {k:26s} {med[k]:8.3f} s ({min(v):.3f} s)   peak memory "
                  f"{r['mem'][k]:7.1f} MB")
        print(f"  speed-up {ratio:.1f}x (target >= {TARGET:g}x: "
              f"{'met' if ratio >= TARGET else 'NOT met'}); memory "
              f"{'not above' if mem_ok else 'ABOVE'} forced_response's; "
              f"max output difference / output peak {r['err']:.2e}")
    print(f"\nload average (1/5/15 min) after: {load_average()}")
    print("all targets met" if ok else "SOME TARGET NOT MET")
    return 0 if ok else 1


if __name__ == "__main__":
    raise SystemExit(main())
