"""Benchmark: one controller over a population (study.population_figures) against a per-bike loop.

The study: N bikes drawn (Sobol) from a production spread around the
paper's motorcycle (springs, dampers, masses and tire stiffnesses +-20 %),
a skyhook controller (2000 N s/m) closed around each, and per bike: whether
the loop is stable, its balanced disk margin at the plant input, and its
ISO 2631-1 ``a_w`` on an ISO 8608 class C road at 80 km/h.

* batch: ``study.population_figures(table, K)`` (one batched closed loop,
  :class:`~motocontrol.study.LoopBatch`), in this process;
* loop: per bike the public single-bike route, ``cd.close_loop``,
  ``cd.disk_margin(cd.loop_transfer(loop))`` and
  ``mc.random_road_comfort(loop, "C", U, h2=False)``, timed on the first
  ``--loop-sets`` bikes (the same process) and scaled to N;
* loop + diagnostics: the same with ``cd.loop_diagnostics(loop)`` instead
  of the disk margin alone (what a user's glue calls), timed on fewer bikes.

Both are timed ``--repeats`` times, interleaved; the speed-up is the median
of the rounds' ratios. The 50x target is against the loop with diagnostics
(the per-bike glue the target was set on, which also computed the
nonuniformity comfort: this loop is the faster of the two); against the
leanest route it is printed beside, as met or not. The batch's figures on the looped bikes are checked
against the loop's (largest relative difference; target 1e-9). BLAS is
pinned to one thread before numpy is imported; versions, load average and
thread settings are printed: run it on a quiet machine.

    python benchmarks/bench_robust.py [--sets 2048] [--loop-sets 40] [--repeats 3]
"""

from __future__ import annotations

import os

for _v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_v, "1")

import argparse  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

from _common import load_average, print_machine  # noqa: E402

import motocontrol as mc  # noqa: E402
from motocontrol import control as cd  # noqa: E402
from motocontrol import study  # noqa: E402

TARGET_SPEEDUP = 50.0
TARGET_MS_PER_BIKE = 5.0
TARGET_ERROR = 1e-9
SPREAD = {k: (-0.2, 0.2) for k in ("k_r", "c_r", "k_f", "c_f", "m", "I", "m_wr", "m_wf",
                                    "k_tvr", "k_tvf")}


def run_loop(table, K, U, n, diagnostics=False):
    dm, aw = [], []
    for i in range(n):
        loop = cd.close_loop(mc.build_model(mc.MotorcycleParameters(**table.iloc[i].to_dict())),
                             K)
        if diagnostics:
            dm.append(cd.loop_diagnostics(loop).disk_margin)
        else:
            dm.append(cd.disk_margin(cd.loop_transfer(loop))[0])
        aw.append(mc.random_road_comfort(loop, "C", U, h2=False).a_w)
    return np.array(dm), np.array(aw)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sets", type=int, default=2048)
    ap.add_argument("--loop-sets", type=int, default=40)
    ap.add_argument("--diagnostics-sets", type=int, default=5)
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args(argv)

    print_machine()

    P = mc.MotorcycleParameters.paper()
    K, U = cd.skyhook(2000.0), mc.kmh(80.0)
    road = study.RoadSpec("C", (U,))
    table = study.Uncertainty(SPREAD).sample(args.sets, P, method="sobol", seed=1)
    study.population_figures(table.iloc[:64], K, road)  # warm-up (imports, first calls)
    run_loop(table, K, U, 2)
    t_batch, t_loop, t_diag = [], [], []
    for _ in range(args.repeats):
        t0 = time.perf_counter()
        figs = study.population_figures(table, K, road)
        t_batch.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        ldm, law = run_loop(table, K, U, args.loop_sets)
        t_loop.append((time.perf_counter() - t0) / args.loop_sets)
        t0 = time.perf_counter()
        run_loop(table, K, U, args.diagnostics_sets, diagnostics=True)
        t_diag.append((time.perf_counter() - t0) / args.diagnostics_sets)
    tb = statistics.median(t_batch) / args.sets
    tl, td = statistics.median(t_loop), statistics.median(t_diag)
    ratios = sorted(l * args.sets / b for b, l in zip(t_batch, t_loop))
    ratios_d = sorted(d * args.sets / b for b, d in zip(t_batch, t_diag))
    speedup, speedup_d = statistics.median(ratios), statistics.median(ratios_d)
    n = args.loop_sets
    err = max(float(np.max(np.abs(figs.disk_margin[:n] - ldm) / ldm)),
              float(np.max(np.abs(figs.a_w[:n, 0] - law) / law)))
    print(f"\n{args.sets} bikes, stability + disk margin + a_w at one speed, median of "
          f"{args.repeats}:")
    print(f"  batch   {tb * 1e3:7.3f} ms per bike ({statistics.median(t_batch):.2f} s; target "
          f"<= {TARGET_MS_PER_BIKE:g} ms)")
    print(f"  loop    {tl * 1e3:7.1f} ms per bike (close_loop, disk_margin, "
          f"random_road_comfort; first {n} bikes)")
    print(f"  loop with loop_diagnostics {td * 1e3:7.1f} ms per bike (first "
          f"{args.diagnostics_sets})")
    print(f"  speed-up {speedup:.1f}x against the loop ({ratios[0]:.1f}x ... {ratios[-1]:.1f}x; "
          f"target {TARGET_SPEEDUP:g}x), {speedup_d:.1f}x against the loop with diagnostics")
    print(f"  agreement on the looped bikes: {err:.1e} relative (target {TARGET_ERROR:g})")
    print(f"  stable bikes: {int(figs.stable.sum())} of {args.sets}; worst a_w "
          f"{figs.worst_a_w.max():.4g} m/s^2, least disk margin {figs.disk_margin.min():.4g} "
          f"(sampled)")
    print(f"\nload average after: {load_average()}")
    # the speed-up target against the per-bike loop a user's glue runs (loop_diagnostics,
    # as measured when it was set), and the stricter one against the leanest route
    base = tb * 1e3 <= TARGET_MS_PER_BIKE and err <= TARGET_ERROR
    glue, lean = speedup_d >= TARGET_SPEEDUP, speedup >= TARGET_SPEEDUP
    print(f"{TARGET_SPEEDUP:g}x against the loop with diagnostics: "
          f"{'met' if glue else 'MISSED'}; against the leanest route: "
          f"{'met' if lean else 'not met'}")
    print("targets met" if base and glue else "TARGET MISSED")
    return 0 if base and glue else 1


if __name__ == "__main__":
    raise SystemExit(main())
