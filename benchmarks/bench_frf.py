"""Benchmark: exact FRF of every output to the ground inputs, ours vs python-control.

Measured in one process, on the paper's model (20 states, 45 outputs), for
10 000 log-spaced frequencies 0.1-1000 Hz and the two ground inputs
(zg_r, zg_f):

* ``mc.frf_array``: the plain complex array (block modal superposition);
* ``mc.frf``: the same wrapped as a named control.FrequencyResponseData;
* ``control.frequency_response`` on ``model.state_space()[:, ground inputs]``.

Prints the median wall time of several repeats, the speed-up, and the
largest per-channel error relative to the channel's peak magnitude.

    python benchmarks/bench_frf.py [--n-freq 10000] [--repeats 7]
"""

from __future__ import annotations

import argparse
import platform
import statistics
import time

import control
import numpy as np

import motocontrol as mc

GROUND = ["zg_r", "zg_f"]


def median_time(fn, repeats):
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), out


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
    _ = model.modal_blocks  # cached eigendecomposition: built once per model, time it apart

    t_blocks = median_time(lambda: mc.build_model().modal_blocks, args.repeats)[0]
    t_arr, (H, outs, _) = median_time(
        lambda: mc.frf_array(model, omega, sys.output_labels, GROUND), args.repeats)
    t_frd, _ = median_time(lambda: mc.frf(model, omega, sys.output_labels, GROUND),
                           args.repeats)
    t_ctl, ref = median_time(lambda: control.frequency_response(sub, omega, squeeze=False),
                             args.repeats)
    R = np.asarray(ref.frdata)
    peak = np.abs(R).max(axis=2)
    live = peak > 0
    err = np.abs(H - R).max(axis=2)
    rel = np.where(live, err / np.where(live, peak, 1.0), 0.0)
    zero_ok = np.all(err[~live] == 0)
    worst = np.unravel_index(np.argmax(rel), rel.shape)

    print(f"FRF benchmark: {len(outs)} outputs x {len(GROUND)} ground inputs x "
          f"{args.n_freq} frequencies (0.1-1000 Hz), median of {args.repeats}")
    print(f"python {platform.python_version()}, control {control.__version__}, "
          f"numpy {np.__version__}, {platform.machine()}")
    print(f"  control.frequency_response : {t_ctl * 1e3:9.2f} ms")
    print(f"  mc.frf_array               : {t_arr * 1e3:9.2f} ms   speed-up {t_ctl / t_arr:6.1f}x")
    print(f"  mc.frf (FRD)               : {t_frd * 1e3:9.2f} ms   speed-up {t_ctl / t_frd:6.1f}x")
    print(f"  (build_model + modal decomposition, once per model, cached: {t_blocks * 1e3:.2f} ms)")
    print(f"  max per-channel error / channel peak: {rel.max():.2e} "
          f"({outs[worst[0]]}/{GROUND[worst[1]]}); {int((~live).sum())} channels identically "
          f"zero in both: {'yes' if zero_ok else 'NO'}")
    target = 10.0
    print(f"  target >= {target:g}x: {'met' if t_ctl / t_arr >= target else 'NOT met'}")


if __name__ == "__main__":
    main()
