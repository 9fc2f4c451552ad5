"""Every script in examples/ runs headless and writes the PNG figures it reports.

Scripts are discovered, so a new example is covered without editing this file.
Each must accept ``--out DIR``, write its figures (and any data files) there
and print one line ``wrote <path>`` per file.
"""

import os
import subprocess
import sys
from pathlib import Path

import pytest

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
SCRIPTS = sorted(p for p in EXAMPLES.glob("*.py") if not p.name.startswith("_"))


def test_examples_exist():
    names = {p.name for p in SCRIPTS}
    assert {"frequency_response.py", "nonuniformity_time_responses.py", "control_sky_groundhook.py",
            "control_semi_active.py", "control_lqr_hinf.py", "control_comparison.py"} <= names


@pytest.mark.parametrize("script", SCRIPTS, ids=[p.stem for p in SCRIPTS])
def test_example_runs_headless_and_writes_pngs(script, tmp_path):
    env = dict(os.environ, MPLBACKEND="Agg")
    out = tmp_path / "figures"
    proc = subprocess.run([sys.executable, str(script), "--out", str(out)], check=True,
                          env=env, capture_output=True, text=True, timeout=120)
    reported = [Path(line.split("wrote ", 1)[1].strip())
                for line in proc.stdout.splitlines() if line.startswith("wrote ")]
    pngs = sorted(out.glob("*.png"))
    assert pngs, f"{script.name} wrote no PNG into --out\n{proc.stdout}\n{proc.stderr}"
    written = sorted(p for p in out.iterdir() if p.is_file())
    assert sorted(reported) == written  # reports exactly what it wrote, all inside --out
    for png in pngs:
        with open(png, "rb") as fh:
            assert fh.read(8) == b"\x89PNG\r\n\x1a\n", png
        assert png.stat().st_size > 10_000, png  # a drawn figure, not an empty canvas
