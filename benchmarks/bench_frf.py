"""Benchmark: exact FRF of every output to the ground inputs, ours vs python-control.

Measured in one process, on the paper's model (20 states, 45 outputs), for
10 000 log-spaced frequencies 0.1-1000 Hz and the two ground inputs
(zg_r, zg_f):

* ``mc.frf_array``: the plain complex array (block modal superposition);
* ``mc.frf``: the same wrapped as a named control.FrequencyResponseData;
* ``control.frequency_response`` on ``model.state_space()[:, ground inputs]``.

The three are timed interleaved (one call of each per round, ``--repeats``
rounds), so a change of machine load hits all three alike. Prints the
median and the fastest wall time, the speed-up of the medians, the largest
per-channel error relative to the channel's peak magnitude, and the load
average and BLAS thread settings, because the timings depend on them:
run it on a quiet machine (load average well below the number of cores).

    python benchmarks/bench_frf.py [--n-freq 10000] [--repeats 7]
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import time

import control
import numpy as np

from _common import THREAD_VARIABLES, load_average

import motocontrol as mc

GROUND = ["zg_r", "zg_f"]
TARGET = 10.0


def interleaved_times(fns: dict, repeats: int) -> tuple[dict, dict]:
    """Wall times [s] of each function, one call of each per round."""
    times = {k: [] for k in fns}
    outs = {}
    for _ in range(repeats):
        for k, fn in fns.items():
            t0 = time.perf_counter()
            outs[k] = fn()
            times[k].append(time.perf_counter() - t0)
    return times, outs



def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n-freq", type=int, default=10_000)
    ap.add_argument("--repeats", type=int, default=7)
    args = ap.parse_args(argv)

    model = mc.build_model()
    sys = model.state_space()
    cols = [sys.input_labels.index(n) for n in GROUND]
    sub = sys[:, cols]
    omega = 2 * np.pi * np.logspace(-1, 3, args.n_freq)
    load_before = load_average()

    # Built once per model (cached), timed apart: the eigendecomposition, and
    # the first call (residues and output map of these outputs and inputs).
    t0 = time.perf_counter()
    fresh = mc.build_model()
    _ = fresh.modal_blocks
    t_setup = time.perf_counter() - t0
    t0 = time.perf_counter()
    mc.frf_array(fresh, omega[:1], sys.output_labels, GROUND)
    t_plan = time.perf_counter() - t0
    mc.frf_array(model, omega, sys.output_labels, GROUND)  # warm the caches of `model`
    control.frequency_response(sub, omega[:10], squeeze=False)

    fns = {
        "control.frequency_response": lambda: control.frequency_response(sub, omega,
                                                                          squeeze=False),
        "mc.frf_array": lambda: mc.frf_array(model, omega, sys.output_labels, GROUND),
        "mc.frf (FRD)": lambda: mc.frf(model, omega, sys.output_labels, GROUND),
    }
    times, outs = interleaved_times(fns, args.repeats)
    med = {k: statistics.median(v) for k, v in times.items()}
    fast = {k: min(v) for k, v in times.items()}
    load_after = load_average()

    H, out_names, _ = outs["mc.frf_array"]
    R = np.asarray(outs["control.frequency_response"].frdata)
    peak = np.abs(R).max(axis=2)
    live = peak > 0
    err = np.abs(H - R).max(axis=2)
    rel = np.where(live, err / np.where(live, peak, 1.0), 0.0)
    zero_ok = np.all(H[~live] == 0) and np.all(R[~live] == 0)
    worst = np.unravel_index(np.argmax(rel), rel.shape)

    ctl = med["control.frequency_response"]
    threads = ", ".join(f"{v}={os.environ[v]}" for v in THREAD_VARIABLES if v in os.environ)
    print(f"FRF benchmark: {len(out_names)} outputs x {len(GROUND)} ground inputs x "
          f"{args.n_freq} frequencies (0.1-1000 Hz), {args.repeats} interleaved rounds")
    print(f"python {platform.python_version()}, control {control.__version__}, "
          f"numpy {np.__version__}, {platform.machine()}, {os.cpu_count()} CPUs; "
          f"BLAS threads: {threads or 'library default'}")
    print(f"load average (1/5/15 min): {load_before} before, {load_after} after")
    print(f"  {'':28s} {'median':>10s} {'fastest':>10s}   speed-up (medians)")
    for k in fns:
        ratio = "" if k.startswith("control") else f"   {ctl / med[k]:6.1f}x"
        print(f"  {k:28s} {med[k] * 1e3:7.2f} ms {fast[k] * 1e3:7.2f} ms{ratio}")
    print(f"  (once per model, cached: build_model + modal decomposition {t_setup * 1e3:.2f} ms, "
          f"first frf_array call for these outputs/inputs {t_plan * 1e3:.2f} ms)")
    print(f"  max per-channel error / channel peak: {rel.max():.2e} "
          f"({out_names[worst[0]]}/{GROUND[worst[1]]}); {int((~live).sum())} channels "
          f"identically zero in both: {'yes' if zero_ok else 'NO'}")
    speedup = ctl / med["mc.frf_array"]
    print(f"  RESULT: mc.frf_array is {speedup:.1f}x faster than control.frequency_response; "
          f"target >= {TARGET:g}x {'MET' if speedup >= TARGET else 'NOT MET'}")
    ncpu = os.cpu_count() or 1
    try:
        busy = os.getloadavg()[0] > 0.5 * ncpu
    except OSError:  # pragma: no cover
        busy = False
    if busy:
        print(f"  NOTE: the 1-min load average exceeds half of the {ncpu} CPUs: other jobs "
              f"compete for the cores and memory bandwidth; repeat on a quiet machine")


if __name__ == "__main__":
    main()
