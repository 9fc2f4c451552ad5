"""Benchmark: the worst disk margin and the worst road a_w over parameter boxes, bounded.

For each case, ``study.robust_disk_margin`` (a lower bound proven by mixed-mu
certificates on every frequency, an upper one sampled) and
``study.worst_gain_bound`` (an upper bound on the worst ``a_w``, proven at
each frequency of the grid) at their defaults, with the wall time. Each
bound is then checked empirically on random bikes of the box (and its
corners), each through the batched closed loop (``ModelBatch(...).close_loop``,
equal to the single-bike route): every bike's disk margin must be at least
the lower bound, every bike's ``a_w`` at most the upper one. The largest
sampled ``a_w`` shows how close the bound is.

    python benchmarks/bench_robust_bounds.py [--check 2048]
"""

from __future__ import annotations

import argparse
import itertools
import time

import numpy as np

from _common import print_machine

import motocontrol as mc
from motocontrol import control as cd
from motocontrol import study

PAR = mc.MotorcycleParameters.paper()
U = mc.kmh(80.0)


def _box(**rel):
    return {n: ((1 - r) * getattr(PAR, n), (1 + r) * getattr(PAR, n)) for n, r in rel.items()}


CASES = [("skyhook 2000, c_f +-50 %", cd.skyhook(2000.0), _box(c_f=0.5)),
         ("skyhook 2000, c_r +-30 %, m +-20 %", cd.skyhook(2000.0), _box(c_r=0.3, m=0.2)),
         ("skyhook 2000, c_r, k_r, k_tvr +-20 %", cd.skyhook(2000.0),
          _box(c_r=0.2, k_r=0.2, k_tvr=0.2)),
         ("groundhook 500, c_f, k_f +-30 %", cd.groundhook(500.0), _box(c_f=0.3, k_f=0.3))]


def bikes(box, n, seed=1):
    """The box's corners and n uniform random bikes, as a table of parameter sets."""
    rng = np.random.default_rng(seed)
    names = list(box)
    corners = list(itertools.product(*[box[k] for k in names]))
    points = np.vstack([np.array(corners), rng.uniform([box[k][0] for k in names],
                                                       [box[k][1] for k in names],
                                                       (n, len(names)))])
    return [PAR.replace(**dict(zip(names, p))) for p in points]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", type=int, default=2048, help="random bikes per empirical check")
    args = ap.parse_args()
    print_machine()
    for name, K, box in CASES:
        t = time.perf_counter()
        dm = study.robust_disk_margin(PAR, K, box)
        t_dm = time.perf_counter() - t
        t = time.perf_counter()
        gb = study.worst_gain_bound(PAR, K, box, "a_w", "C", U)
        t_gb = time.perf_counter() - t
        loops = study.ModelBatch(bikes(box, args.check)).close_loop(K)
        assert loops.is_stable().all()
        margins = np.asarray(loops.disk_margins())
        aw = np.asarray(loops.road_comfort("C", [U]))[:, 0]
        print(f"\n{name}")
        print(f"  disk margin: lower {dm.lower:.6g} ({'proven' if dm.guaranteed else 'NOT proven'})"
              f", upper {dm.upper:.6g} (sampled), {t_dm:.2f} s; {margins.size} bikes: least "
              f"{margins.min():.6g}, {'all above the lower bound' if margins.min() >= dm.lower else 'BELOW THE LOWER BOUND'}")
        print(f"  a_w (class C, 80 km/h): bound {gb.value:.6g} m/s^2, nominal {gb.nominal:.6g}, "
              f"{t_gb:.2f} s; {aw.size} bikes: largest {aw.max():.6g} (bound / largest "
              f"{gb.value / aw.max():.4f}), "
              f"{'all below the bound' if aw.max() <= gb.value else 'ABOVE THE BOUND'}")


if __name__ == "__main__":
    main()
