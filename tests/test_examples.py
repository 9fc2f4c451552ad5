"""Every script in examples/ runs headless and writes the PNG figures it reports.

Scripts are discovered, so a new example is covered without editing this file.
Each must accept ``--out DIR``, write its figures (and any data files) there
and print one line ``wrote <path>`` per file. The scripts run once per test
session (the ``examples_output`` fixture, two at a time); the docs gallery
embeds the same output.
"""

from pathlib import Path

import pytest

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
SCRIPTS = sorted(p for p in EXAMPLES.glob("*.py") if not p.name.startswith("_"))


def test_examples_exist(examples_output):
    names = {p.name for p in SCRIPTS}
    assert {"frequency_response.py", "nonuniformity_time_responses.py", "control_sky_groundhook.py",
            "control_semi_active.py", "control_lqr_hinf.py", "control_comparison.py"} <= names
    assert set(examples_output) == {p.stem for p in SCRIPTS}  # the session ran every one


@pytest.mark.parametrize("script", SCRIPTS, ids=[p.stem for p in SCRIPTS])
def test_example_runs_headless_and_writes_pngs(script, examples_output):
    run = examples_output[script.stem]
    assert run.script == script
    assert run.returncode == 0, (
        f"{script.name} --out {run.out}: exit status {run.returncode}\n{run.stdout}\n{run.stderr}")
    out = run.out
    reported = [Path(line.split("wrote ", 1)[1].strip())
                for line in run.stdout.splitlines() if line.startswith("wrote ")]
    pngs = sorted(out.glob("*.png"))
    assert pngs, f"{script.name} wrote no PNG into --out\n{run.stdout}\n{run.stderr}"
    written = sorted(p for p in out.iterdir() if p.is_file())
    assert sorted(reported) == written  # reports exactly what it wrote, all inside --out
    for png in pngs:
        with open(png, "rb") as fh:
            assert fh.read(8) == b"\x89PNG\r\n\x1a\n", png
        assert png.stat().st_size > 10_000, png  # a drawn figure, not an empty canvas
