"""Benchmark: the shipped example study from the command line, end to end.

``motocontrol study`` on ``motocontrol/data/example_study.toml`` (100 000
motorcycles with three parameter spreads and four nonuniformities, among
them an out-of-roundness, at 30 speeds; plus the sensitivity, tolerance and
mounting studies), as a user runs it: a fresh process each round, from the
start of the interpreter to the last file written, ``--repeats`` rounds,
median. Options pass through to the command (``--workers 2``). The target:
under a minute on a 2-core machine.

There is no python-control baseline for a whole study (python-control has
no nonuniformity inputs, batches or studies); the per-sample cost is
printed instead, against ``benchmarks/bench_study_scaling.py``'s.

    python benchmarks/bench_study_cli.py [--repeats 3] [-- --workers 2]
"""

from __future__ import annotations

import argparse
import os
import platform
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from _common import load_average, thread_settings

TARGET_S = 60.0



def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("extra", nargs="*", help="options for motocontrol study (after --)")
    args = ap.parse_args(argv)
    import numpy as np

    import motocontrol as mc
    from motocontrol.study.plan import example_plan_text

    print(f"python {platform.python_version()}, numpy {np.__version__}, motocontrol "
          f"{mc.__version__}, {os.cpu_count()} cores")
    print("threads: " + thread_settings()
          + " (the command's own BLAS; --workers pins one thread per worker)")
    print(f"load average before: {load_average()}")
    times = []
    with tempfile.TemporaryDirectory(prefix="bench-study-") as tmp:
        study_file = Path(tmp) / "example_study.toml"
        study_file.write_text(example_plan_text(), encoding="utf-8")
        for k in range(args.repeats):
            out = Path(tmp) / f"out{k}"
            cmd = [sys.executable, "-m", "motocontrol", "study", str(study_file), "--out",
                   str(out), "--quiet", *args.extra]
            t0 = time.perf_counter()
            subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
            times.append(time.perf_counter() - t0)
            size = sum(p.stat().st_size for p in out.rglob("*") if p.is_file())
            shutil.rmtree(out)
    med = statistics.median(times)
    print(f"\nmotocontrol study example_study.toml {' '.join(args.extra)}: median of "
          f"{args.repeats} {med:.1f} s (fastest {min(times):.1f} s), {size / 1e6:.0f} MB "
          f"written; {1e6 * med / 100_000:.0f} us per sample with every study")
    print(f"target under {TARGET_S:.0f} s: {'met' if med < TARGET_S else 'MISSED'}")
    print(f"load average after: {load_average()}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
