"""The paper reproduced in one call: files, Table 1, self-contained HTML, determinism, safety.

Reference values: Table 1 of the report must equal the library's own
``modal_table(build_model())`` (the report is a view of it, not a copy), and
the paper's printed values ``motocontrol.paper.TABLE_1``; the numbers the
report states about the Eq 10 coupling are recomputed here from
``frf_array`` (the low-frequency limit) and ``random_road_comfort`` for both
couplings; the corrected Fig 8 claims from ``steady_state`` and
``control.zeros`` with both couplings. ``reproduce_paper`` runs once per test
session (the ``paper_run`` fixture of tests/conftest.py); determinism and the failure paths
write that run's study again with ``write_report``, without computing it again.
"""

import base64
import math
import csv
import html
import re
import xml.etree.ElementTree as ET
from pathlib import Path

import control
import numpy as np
import pytest

import motocontrol as mc
from motocontrol.paper import (FIG2_SPEED_KMH, FIG9_RANKING_CLAIM, TABLE_1, fig11b_study_plot,
                               figs6_8_plot)
from motocontrol.report import (FIGURE_STEMS, document_blocks, paper_command, reproduce_paper, to_html,
                                to_markdown, write, write_report)

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


@pytest.fixture
def run(paper_run, paper_run_progress):
    """The session's default run (tests/conftest.py): (out_dir, PaperReport, progress calls)."""
    return paper_run.out_dir, paper_run, list(paper_run_progress)


def files_on_disk(root: Path) -> list[str]:
    return sorted(p.relative_to(root).as_posix() for p in root.rglob("*") if p.is_file())


def read_csv(path: Path) -> list[dict]:
    with open(path, newline="", encoding="utf-8") as fh:
        return list(csv.DictReader(fh))


# ------------------------------------------------------------------ files
def test_every_listed_file_is_written(run):
    out, result, _ = run
    assert result.out_dir == out
    assert list(result.files) == files_on_disk(out)  # listed == written, nothing else
    for stem in FIGURE_STEMS.values():
        for rel in (f"figures/{stem}.png", f"figures/{stem}.svg", f"data/{stem}.csv"):
            assert rel in result.files
            assert (out / rel).stat().st_size > 0, rel
    for rel in ("report.md", "report.html", "data/table1_modes.csv", "data/claims.csv",
                "data/figs6-8_amplitudes.csv", "data/fig9_boundaries.csv"):
        assert rel in result.files
    # The paper's figures are all there.
    assert {"Fig 2", "Fig 6", "Fig 7", "Fig 8", "Fig 9", "Fig 11b"} <= set(result.figures)


def test_figure_files_are_valid_png_and_svg(run):
    out, result, _ = run
    for stem in result.figures.values():
        assert (out / f"figures/{stem}.png").read_bytes()[:8] == PNG_SIGNATURE
        root = ET.parse(out / f"figures/{stem}.svg").getroot()
        assert root.tag.endswith("svg")


def test_no_temporary_folder_left_next_to_out_dir(run):
    out, _, _ = run
    assert [p.name for p in out.parent.iterdir()] == [out.name]


# ---------------------------------------------------------------- Table 1
def test_table1_csv_equals_modal_table(run):
    out, result, _ = run
    modes = mc.modal_table(mc.build_model())
    rows = read_csv(out / "data/table1_modes.csv")
    assert len(rows) == len(modes) == len(TABLE_1) == 10
    for row, m, pm in zip(rows, modes, TABLE_1):
        assert int(row["mode"]) == m.index == pm.index
        assert float(row["ours_hz"]) == m.frequency_hz  # written at full precision
        assert float(row["paper_hz"]) == pm.frequency_hz
        assert float(row["relative_difference"]) == pytest.approx(
            (m.frequency_hz - pm.frequency_hz) / pm.frequency_hz, rel=1e-12)
        assert row["ours_description"] == m.description
        assert row["description_agrees"] == "true"  # against the corrected description
    # The dataclass rows are the same numbers.
    assert [r.ours_hz for r in result.table1] == [m.frequency_hz for m in modes]
    # Table 1 within 0.5 % of the paper's, as the report says.
    assert max(abs(r.relative_difference) for r in result.table1) < 5e-3


def _md_section(md: str, heading: str) -> str:
    start = md.index(heading)
    nxt = md.find("\n## ", start + 1)
    return md[start:nxt if nxt >= 0 else None]


def test_table1_markdown_equals_modal_table(run):
    out, _, _ = run
    md = (out / "report.md").read_text(encoding="utf-8")
    sec = _md_section(md, "## Table 1")
    rows = [line.split("|")[1:-1] for line in sec.splitlines()
            if re.match(r"\| \d+ \|", line)]
    modes = mc.modal_table(mc.build_model())
    assert len(rows) == 10
    for cells, m, pm in zip(rows, modes, TABLE_1):
        assert int(cells[0]) == m.index
        assert float(cells[1]) == pm.frequency_hz
        assert cells[2].strip() == f"{m.frequency_hz:.4f}"
    # The 7th-mode note is in the report.
    assert "front pair" in sec and "7th" in sec


# ----------------------------------------------------------- self-contained
def test_html_is_self_contained(run):
    out, result, _ = run
    page = (out / "report.html").read_text(encoding="utf-8")
    assert page.startswith("<!DOCTYPE html>")
    assert "<style>" in page  # inline CSS
    low = page.lower()
    assert "http://" not in low and "https://" not in low  # no URL of any kind
    for attr in re.findall(r"""(?:src|href)\s*=\s*["']([^"']*)["']""", page, re.I):
        assert attr.startswith("data:") or "://" not in attr, attr
    assert not re.search(r"""url\(\s*["']?(?!data:)""", page, re.I)
    assert "@import" not in low
    assert not re.search(r"<link[^>]*stylesheet", page, re.I)
    assert not re.search(r"<script[^>]*\bsrc\s*=", page, re.I)
    srcs = re.findall(r'<img[^>]*\bsrc="([^"]*)"', page)
    assert len(srcs) == len(result.figures)  # every figure embedded
    assert all(s.startswith("data:image/png;base64,") for s in srcs)


def test_report_compares_the_papers_claims(run):
    out, result, _ = run
    md = (out / "report.md").read_text(encoding="utf-8")
    # Fig 9: the library's comparisons, one per claim of the paper.
    study = result.study.fig9
    assert [c.claim for c in result.fig9] == [c.claim for c in study.comparisons]
    assert [c.exposure_h for c in result.fig9] == [c.exposure_h for c in study.comparisons]
    figures = {c.figure for c in result.claims}
    assert {"Fig 2", "Fig 6", "Fig 7", "Fig 8", "Fig 9", "Fig 11b"} <= figures
    for c in result.claims:
        assert c.verdict in ("agrees", "partly", "disagrees")
        assert c.explanation.strip()
    # Fig 11b: the paper's 8 m/s^2 is one claim, judged on both readings of "in phase"
    # (see test_fig11b_verdict_weighs_direction_and_magnitude).
    f11 = [c for c in result.claims if c.figure == "Fig 11b" and "8 m/s^2" in c.claim]
    assert len(f11) == 1
    assert "almost 8 m/s^2" in md
    # Fig 8 trend statements are checked (80 vs 120 km/h).
    assert any("very near" in c.claim for c in result.claims if c.figure == "Fig 8")
    assert "What we did differently" in md and "coupling" in md and "tire damping" in md
    claims_csv = read_csv(out / "data/claims.csv")
    assert len(claims_csv) == len(result.claims)


# ---------------------------------------------------------------- progress
def test_progress_steps_increase_and_end_at_total(run):
    _, _, calls = run
    assert calls, "progress was never called"
    steps = [c[0] for c in calls]
    totals = {c[1] for c in calls}
    assert len(totals) == 1
    total = totals.pop()
    assert steps[0] == 0 and steps[-1] == total
    assert all(b > a for a, b in zip(steps, steps[1:]))
    assert all(isinstance(c[2], str) and c[2] for c in calls)


# ------------------------------------------------------------- determinism
def test_same_study_written_twice_is_byte_identical(run, tmp_path):
    # The study is deterministic numbers; the files are rendered from it. The second
    # write also goes into an existing empty folder (the fixture's did not exist).
    out, result, _ = run
    (tmp_path / "again").mkdir()
    again = write_report(result.study, tmp_path / "again")
    assert again.files == result.files
    for rel in result.files:  # md, html, csv, and the figures too
        assert (tmp_path / "again" / rel).read_bytes() == (out / rel).read_bytes(), rel


# --------------------------------------------------------- bad input, safety
def test_non_empty_out_dir_is_refused_and_untouched(tmp_path):
    out = tmp_path / "full"
    out.mkdir()
    (out / "keep.txt").write_text("mine")
    calls = []
    with pytest.raises(ValueError, match=re.escape(str(out))):
        reproduce_paper(out, progress=lambda *a: calls.append(a))
    assert files_on_disk(out) == ["keep.txt"]
    assert (out / "keep.txt").read_text() == "mine"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["full"]
    assert calls == []


def test_out_dir_that_is_a_file_is_refused(tmp_path):
    f = tmp_path / "afile"
    f.write_text("x")
    with pytest.raises(ValueError, match="afile"):
        reproduce_paper(f)
    assert f.read_text() == "x"


def test_bad_arguments_write_nothing(tmp_path):
    out = tmp_path / "sub" / "out"
    with pytest.raises(ValueError, match="coupling"):
        reproduce_paper(out, coupling="relative")
    with pytest.raises(TypeError, match="params"):
        reproduce_paper(out, params={"m": 1.0})
    with pytest.raises(TypeError, match="progress"):
        reproduce_paper(out, progress=3)
    assert list(tmp_path.iterdir()) == []


def test_failure_midway_leaves_nothing(run, tmp_path, monkeypatch):
    def boom(*args, **kwargs):
        raise RuntimeError("stage failed")

    study = run[1].study
    monkeypatch.setattr(write, "paper_figure", boom)  # after the temporary folder exists
    out = tmp_path / "new" / "deeper" / "out"
    with pytest.raises(RuntimeError, match="stage failed"):
        write_report(study, out)
    assert list(tmp_path.iterdir()) == []  # neither out nor the parents it made

    empty = tmp_path / "empty"
    empty.mkdir()
    with pytest.raises(RuntimeError):
        write_report(study, empty)
    assert empty.is_dir() and list(empty.iterdir()) == []  # still there, still empty
    assert [p.name for p in tmp_path.iterdir()] == ["empty"]


# ------------------------------------------------------ the coupling, in numbers
def _coupling_numbers(params=None):
    """DC saddle rise per metre of road, and class C a_w at 80 km/h, per coupling."""
    import numpy as np

    out = {}
    for coupling in ("paper", "absolute"):
        m = mc.build_model(params, coupling=coupling)
        H, _, _ = mc.frf_array(m, np.array([2 * np.pi * 1e-4]), ["z_saddle"], ["zg_r", "zg_f"])
        aw = mc.random_road_comfort(m, "C", mc.kmh(FIG2_SPEED_KMH), h2=False).a_w
        out[coupling] = (abs(H[0, 0, 0] + H[0, 1, 0]), aw)
    return out


def test_report_explains_the_doubled_low_frequency_level(run):
    out, _, _ = run
    md = (out / "report.md").read_text(encoding="utf-8")
    num = _coupling_numbers()
    assert num["paper"][0] == pytest.approx(2.0, rel=1e-3)  # Eq 10 as printed: 2 m per m
    assert num["absolute"][0] == pytest.approx(1.0, rel=1e-3)
    for heading in ("## Fig 2", "## What we did differently"):
        sec = _md_section(md, heading)
        assert f"raises the saddle by {num['paper'][0]:.2f} m at DC" in sec, heading
        assert f"{num['absolute'][0]:.2f} omega^2" in sec
        assert f"a_w is {num['paper'][1]:.2f} m/s^2 (\"paper\") against " \
               f"{num['absolute'][1]:.2f} m/s^2 (\"absolute\")" in sec
    # the ~32 Hz dip and the comfort-map notch are explained as an antiresonance
    assert "antiresonance" in _md_section(md, "## Fig 2")
    assert "not a glitch" in _md_section(md, "## Addition: comfort map")


def test_comparison_table_explanations_are_one_line(run):
    out, result, _ = run
    md = (out / "report.md").read_text(encoding="utf-8")
    for c in result.claims:
        assert "\n" not in c.explanation and len(c.explanation) <= 120, c.explanation
        if c.detail:  # the longer reasoning is printed below the table
            assert c.detail in md
    for r in result.table1:
        assert len(r.explanation) <= 120, r.explanation


def test_fig8_verdicts_follow_the_numbers(run):
    _, result, _ = run
    fig8 = [c for c in result.claims if c.figure == "Fig 8" and c.relative_difference is not None
            and ("very near" in c.claim or "keeps increasing" in c.claim)]
    assert len(fig8) == 2
    near, rising = fig8
    # Same steady-state amplitudes (80 vs 120 km/h), so the same relative difference ...
    assert near.relative_difference == pytest.approx(rising.relative_difference)
    # ... and verdicts that follow its sign and size, not the start-up peaks.
    assert (rising.verdict == "agrees") == (rising.relative_difference > 0)
    assert (near.verdict == "agrees") == (abs(near.relative_difference) <= 0.3)
    if rising.relative_difference < 0:
        assert rising.verdict == near.verdict == "disagrees"


def test_time_figure_ringing_is_stated_in_numbers(run):
    out, _, _ = run
    rows = read_csv(out / "data/figs6-8_amplitudes.csv")
    conv = _md_section((out / "report.md").read_text(encoding="utf-8"),
                       "## What we did differently")
    col = "record_minus_steady_after_0.2s_max_m_s2"
    for fig in ("Fig 6", "Fig 7", "Fig 8"):
        ring = max(float(r[col]) for r in rows if r["figure"] == fig)
        assert f"{ring:.2g}" in conv, fig
    assert "for about 1 s" not in conv  # the old, unquantified claim


def test_html_links_svg_and_csv_files(run):
    out, result, _ = run
    page = (out / "report.html").read_text(encoding="utf-8")
    for stem in result.figures.values():
        assert f'href="figures/{stem}.svg"' in page and f'href="data/{stem}.csv"' in page
    assert '<a href="data/claims.csv"><code>data/claims.csv</code></a>' in page
    hrefs = re.findall(r'<a href="([^"]+)"', page)
    assert hrefs and all(h in result.files for h in hrefs), hrefs  # relative, all exist
    md = (out / "report.md").read_text(encoding="utf-8")
    assert "[`data/table1_modes.csv`](data/table1_modes.csv)" in md


def test_csv_columns_carry_units(run):
    out, result, _ = run
    heads = {rel: next(csv.reader(open(out / rel, newline="", encoding="utf-8")))
             for rel in result.files if rel.endswith(".csv")}
    assert {"band_rms_m_s2", "band_rms_record_m_s2", "a_w_m_s2"} <= set(
        heads["data/fig9_iso2631_rms.csv"])
    assert "a_w_m_s2" in heads["data/comfort_map.csv"]
    assert {"amplitude_m_s2", "rms_m_s2"} <= set(heads["data/fig11b_front_spectra.csv"])
    assert "with_filtering_abs_m_s2_per_m" in heads["data/fig2_saddle_frf.csv"]
    assert "steady_amplitude_m_s2" in heads["data/figs6-8_amplitudes.csv"]
    assert all(h.endswith("_m_s2") for h in heads["data/fig9_boundaries.csv"][1:])
    assert all(h.startswith("z_ddot_m_s2_") for h in heads["data/fig7_eccentricity_time.csv"][1:])
    bare = {"a_w", "amplitude", "band_rms", "rms", "with_filtering_abs", "steady_amplitude"}
    for rel, head in heads.items():
        assert not bare & set(head), (rel, bare & set(head))


def test_paper_command_is_the_one_command_string():
    assert paper_command() == "motocontrol paper"
    assert paper_command("FILE", "absolute") == "motocontrol paper --params FILE --coupling absolute"
    assert (paper_command(Path("my bike.toml"), out="res dir") ==
            "motocontrol paper --params 'my bike.toml' --out 'res dir'")
    with pytest.raises(ValueError, match="coupling"):
        paper_command(coupling="relative")
    with pytest.raises(TypeError, match="params_path"):
        paper_command(3)


def test_report_quotes_the_command_it_is_given(run, tmp_path):
    out, result, _ = run
    md = (out / "report.md").read_text(encoding="utf-8")
    assert result.command == paper_command()
    assert "Regenerate it with `motocontrol paper`" in md
    sec = _md_section(md, "## Fig 2")
    assert 'this run uses `"paper"`' in sec
    with pytest.raises(TypeError, match="command"):
        write_report(result.study, tmp_path / "x", command=3)
    assert list(tmp_path.iterdir()) == []
    # the prose quotes the command it is given (the writer passes it through)
    text = to_markdown(document_blocks(result.study, result.files, "motocontrol paper --out x"))
    assert "Regenerate it with `motocontrol paper --out x`" in text


def test_fig9_section_uses_the_studys_own_data(run):
    """Ranking, diagnostics and the transient statement come from fig9_study, not the report."""
    out, result, _ = run
    md = (out / "report.md").read_text(encoding="utf-8")
    sec = _md_section(md, "## Fig 9")
    assert "shows that start-up transients do not change the verdicts" not in md
    study = result.study.fig9  # the report's own study (records of 4 s at 0.5 ms)
    rows = [r for r in study.rows if r.band_rms_transient is not None]
    diff = max(abs(r.band_rms_transient - r.band_rms) / r.band_rms for r in rows)
    changed = sum(r.exposure_transient.verdict != r.exposure.verdict for r in rows)
    assert (f"at most {100 * diff:.2g} % in band RMS and changes {changed} of the {len(rows)} "
            f"verdicts") in sec
    assert f"{rows[0].record_used_s:.3g} s" in sec  # the trimmed record length
    # the ranking claim is the study's ranking
    rk = study.ranking
    (claim,) = [c for c in result.claims if c.claim == rk.claim.text]
    assert claim.verdict == "disagrees"  # see test_ranking_partly_rule_is_applied_strictly
    for lab, ex in zip(rk.top, rk.exposure_text):
        assert f"{lab} ({ex})" in claim.ours_value
    assert rk.explanation in claim.detail
    assert "1. " + rk.order[0] in sec
    # every diagnostic of every claim is tabulated and in the CSV
    diag = read_csv(out / "data/fig9_diagnostics.csv")
    assert len(diag) == sum(len(c.diagnostics) for c in study.comparisons)
    for row, (c, d) in zip(diag, [(c, d) for c in study.comparisons for d in c.diagnostics]):
        assert row["what"] == d.what and float(row["band_rms_m_s2"]) == pytest.approx(d.band_rms)
        assert row["inside_range"] == ("true" if d.inside_range else "false")
    # each per-claim detail is the study's own explanation
    for c in study.comparisons:
        (mine,) = [x for x in result.claims if x.claim.startswith(f"[{c.claim.label} at "
                                                                  f"{c.claim.speed_kmh:g} km/h]")]
        assert c.explanation.strip() in mine.detail
    ranking = read_csv(out / "data/fig9_ranking.csv")
    assert [r["case"] for r in ranking] == list(rk.order)


# ------------------------------------------------- verdicts follow stated rules
def _claim(result, figure, fragment):
    (c,) = [c for c in result.claims if c.figure == figure and fragment in c.claim]
    return c


def test_fig11b_verdict_weighs_direction_and_magnitude(run):
    """The paper: adding 180 g makes the wheel amplitude *reach almost 8 m/s^2* (a rise).

    Reference: mc.steady_state of the three Fig 11b cases at FIG11_SPEED_KMH. The
    rule: a reading agrees if the amplitude rises (against the 2 mm alone) into
    [0.9 x 8, 8] m/s^2, is partly right if it rises elsewhere, disagrees if it
    does not rise; the claim's verdict is the better reading's.
    """
    _, result, _ = run
    model = mc.build_model()
    amp = {k: float(abs(mc.steady_state(model, ex, mc.kmh(mc.paper.FIG11_SPEED_KMH),
                                        outputs=["z_wf_ddot"])["z_wf_ddot"]).max())
           for k, ex in ((c.label, c.excitations) for c in mc.paper.fig11_cases())}
    alone = amp.pop("2 mm")

    def verdict(a):
        return ("agrees" if a > alone and 7.2 <= a <= 8.0 else
                "partly" if a > alone else "disagrees")

    rank = ["agrees", "partly", "disagrees"]
    best = min(amp, key=lambda k: (rank.index(verdict(amp[k])), abs(amp[k] / 8 - 1)))
    c = _claim(result, "Fig 11b", "almost 8")
    assert c.verdict == verdict(amp[best])
    assert c.relative_difference == pytest.approx(amp[best] / 8.0 - 1, rel=1e-12)
    # with the paper's data: the 2 mm alone is already at 8.00; "same position" falls
    # (disagrees), "forces in phase" rises past 8 (partly)
    assert f"{alone:.2f}" == "8.00"
    assert verdict(amp["2 mm + 180 g, same position"]) == "disagrees"
    assert best == "2 mm + 180 g, forces in phase" and c.verdict == "partly"
    assert f"2 mm alone already gives {alone:.2f} m/s^2" in c.explanation
    assert len(c.explanation) <= 120
    for k, a in amp.items():
        assert f"{a:.2f}" in c.ours_value and f"{a:.2f} m/s^2" in c.detail


def test_fig2_verdict_follows_the_comb_offsets(run):
    """Rule: every (k + 1/2) U/p of Eq 19 in the band has a dip within U/(4 p).

    Reference: the dips recomputed from mc.frf_array (local minima of
    |H_f + H_r exp(-j w p/U)| on the report's grid) and the comb from p and U.
    """
    import numpy as np

    _, result, _ = run
    model = mc.build_model()
    U = mc.kmh(FIG2_SPEED_KMH)
    tau = model.params.p / U
    f = np.logspace(np.log10(0.5), np.log10(100.0), 600)
    w = 2 * np.pi * f
    H, _, _ = mc.frf_array(model, w, ["z_saddle_ddot"], ["zg_r", "zg_f"])
    mag = np.abs(H[0, 1] + H[0, 0] * np.exp(-1j * w * tau))
    dips = f[np.flatnonzero((mag[1:-1] < mag[:-2]) & (mag[1:-1] < mag[2:])) + 1]
    comb = [(k + 0.5) / tau for k in range(20) if (k + 0.5) / tau <= 100.0]
    off = [min(abs(dips - x)) * tau for x in comb]
    hit = sum(o <= 0.25 for o in off)
    c = _claim(result, "Fig 2", "modulated")
    assert c.verdict == ("agrees" if hit == len(comb) else
                         "partly" if 2 * hit >= len(comb) else "disagrees")
    assert f"{hit} of the {len(comb)} minima" in c.explanation
    assert f"{100 * max(off):.1f} %" in c.explanation and "Rule:" in c.detail


def test_fig6_speed_squared_claim_shows_both_ratios(run):
    """Reference: steady-state amplitudes (mc.steady_state) of 100 g at the three speeds."""
    out, result, _ = run
    model = mc.build_model()
    v = mc.paper.PAPER_SPEEDS_KMH
    a = [float(abs(mc.steady_state(model, mc.MassImbalance(0.1, "front"), mc.kmh(x),
                                   outputs=["z_ddot"])["z_ddot"]).max()) for x in v]
    want = (a[1] / a[0] / (v[1] / v[0]) ** 2 - 1, a[2] / a[1] / (v[2] / v[1]) ** 2 - 1)
    c = _claim(result, "Fig 6", "angular velocity squared")
    assert c.relative_difference == pytest.approx(want, rel=1e-9)
    md = (out / "report.md").read_text(encoding="utf-8")
    assert f"{100 * want[0]:+.2f} % / {100 * want[1]:+.2f} %" in md
    row = next(r for r in read_csv(out / "data/claims.csv") if r["claim"] == c.claim)
    assert [float(x) for x in row["relative_difference"].split()] == pytest.approx(want)
    low = _claim(result, "Fig 6", "very low")
    assert low.paper_value == f"very low at {v[0]:g} km/h"


def test_transient_text_is_computed_from_the_modes_and_the_records(run, no_show_and_close):
    """Decay: 1/(zeta omega_n) of the bounce mode (modal_table); the residual against the
    steady amplitude from the records (figs6-8_amplitudes.csv)."""
    import math

    out, result, _ = run
    md = (out / "report.md").read_text(encoding="utf-8")
    bounce = next(m for m in mc.modal_table(mc.build_model())
                  if m.description == "Motorcycle bounce")
    tau = 1 / (bounce.damping_ratio * 2 * math.pi * bounce.frequency_hz)
    assert tau == pytest.approx(0.53, abs=0.01)  # zeta 0.16 at 1.87 Hz
    assert f"time constant 1/(zeta omega_n) = {tau:.2f} s" in md
    assert "in about 0.2 s" not in md  # the old hand-typed claim
    rows = read_csv(out / "data/figs6-8_amplitudes.csv")
    col = "record_minus_steady_after_0.2s_max_m_s2"
    for fig in ("Fig 6", "Fig 7", "Fig 8"):
        ratio = max(float(r[col]) / float(r["steady_peak_m_s2"]) for r in rows
                    if r["figure"] == fig)
        assert f"at most {100 * ratio:.1f} % of the steady amplitude" in md
    # Fig 8 at 120 km/h: the residual is of the size of the steady amplitude itself, so the
    # figure must not call it invisible; Figs 6 and 7 stay under 5 %
    r8 = [r for r in rows if r["figure"] == "Fig 8" and r["speed_kmh"] == "120.0"]
    assert max(float(r[col]) / float(r["steady_peak_m_s2"]) for r in r8) > 0.5
    notes = {fig: figs6_8_plot(result.study, fig).figure.get_suptitle()
             for fig in ("Fig 6", "Fig 7", "Fig 8")}
    assert "too small to see" not in notes["Fig 8"] and "% of the steady amplitude" in notes["Fig 8"]
    assert "too small to see" in notes["Fig 6"] and "too small to see" in notes["Fig 7"]
    assert all(f"{tau:.2f} s" in n for n in notes.values())


def test_ranking_finding_is_in_the_report(run):
    out, result, _ = run
    md = (out / "report.md").read_text(encoding="utf-8")
    study = result.study.fig9
    head = md[:md.index("## Summary")]
    assert study.ranking_finding in head
    assert study.ranking_finding in _md_section(md, "## Fig 9")
    assert "ring forces applied to the wheel disc Z_W" in study.ranking_reproduced_by
    rk = _claim(result, "Fig 9", "semimajor axis")
    assert "the paper's a_f 1.01 R_f ranks 4 of 6" in rk.explanation
    assert "hypothesis" in head and "2 of the 4 exposure claims in range" in head
    alt = read_csv(out / "data/fig9_ranking_alternatives.csv")
    whats = list(dict.fromkeys(r["evaluated_as"] for r in alt))
    assert whats == [study.ranking.what] + [a.what for a in study.ranking_alternatives]
    for a in study.ranking_alternatives:
        rows = [r for r in alt if r["evaluated_as"] == a.what]
        assert [r["case"] for r in rows] == list(a.order)
        assert {r["reproduces_paper_ranking"] for r in rows} == {"true" if a.agrees else "false"}
    # the Fig 9 section links every Fig 9 file
    sec = _md_section(md, "## Fig 9")
    for rel in ("data/fig9_ranking.csv", "data/fig9_ranking_alternatives.csv",
                "data/fig9_diagnostics.csv", "data/fig9_boundaries.csv"):
        assert f"[`{rel}`]({rel})" in sec


def test_fig9_claims_use_the_studys_comparison(run):
    """Range, relative difference and one-line summary come from Fig9Comparison."""
    out, result, _ = run
    study = result.study.fig9
    for c in study.comparisons:
        (mine,) = [x for x in result.claims if x.claim.startswith(
            f"[{c.claim.label} at {c.claim.speed_kmh:g} km/h]")]
        assert mine.relative_difference == c.relative_difference
        assert mine.explanation == c.summary
        assert mine.verdict == ("agrees" if c.agrees else "disagrees")
        low, high = c.band_rms_range
        assert f"{low:.3f}" in mine.paper_value
    # identical-by-construction alternatives are marked in the diagnostics table
    sec = _md_section((out / "report.md").read_text(encoding="utf-8"), "## Fig 9")
    assert "evaluation point z_saddle_ddot (same as ours here: x_saddle = 0 m)" in sec
    assert ("overall RMS of all lines (unweighted) (same as ours here: every line lies in "
            "the band)") in sec


def test_one_case_labelling_across_the_data(run):
    out, _, _ = run
    labels = [c.label for c in mc.paper.nonuniformity_cases()]
    for rel in ("data/comfort_map.csv", "data/fig9_iso2631_rms.csv"):
        assert list(dict.fromkeys(r["case"] for r in read_csv(out / rel))) == labels, rel
    assert [r["case"] for r in read_csv(out / "data/figs6-8_amplitudes.csv")][::3] == labels


def test_fig11_title_comes_from_the_case_data(no_show_and_close):
    from motocontrol.excitation import Eccentricity, MassImbalance

    model = mc.build_model()
    cases = (mc.paper.Fig11Case("3 mm", (Eccentricity(0.003, "front"),), None, ""),
             mc.paper.Fig11Case("3 mm + 150 g", (Eccentricity(0.003, "front"),
                                                 MassImbalance(0.150, "front")), "added", ""))
    U = mc.kmh(mc.paper.FIG11_SPEED_KMH)
    spectra = tuple(mc.steady_state(model, c.excitations, U,
                                    outputs=["z_susp_f_ddot", "z_wf_ddot"]) for c in cases)
    cp = fig11b_study_plot(spectra, cases)
    assert isinstance(cp, control.ControlPlot) and cp.axes.shape == (2, 1)
    title = cp.figure.get_suptitle()
    assert f"at {mc.paper.FIG11_SPEED_KMH:g} km/h" in title
    assert "3 mm eccentricity" in title and "150 g imbalance" in title
    assert "2 mm" not in title and "180 g" not in title


def test_out_dir_under_a_file_is_refused(tmp_path):
    f = tmp_path / "base.toml"
    f.write_text("x")
    with pytest.raises(ValueError, match="base.toml is a file, not a folder"):
        reproduce_paper(f / "sub")
    assert f.read_text() == "x" and sorted(p.name for p in tmp_path.iterdir()) == ["base.toml"]


# ------------------------------------------------------ rendering (markdown-it)
def test_every_image_decodes_and_every_relative_link_resolves(run):
    out, result, _ = run
    page = (out / "report.html").read_text(encoding="utf-8")
    srcs = re.findall(r'<img[^>]*\bsrc="([^"]*)"', page)
    assert len(srcs) == len(FIGURE_STEMS)
    for src in srcs:
        head, data = src.split(",", 1)
        assert head == "data:image/png;base64"
        png = base64.b64decode(data, validate=True)
        assert png[:8] == PNG_SIGNATURE
    embedded = {base64.b64decode(s.split(",", 1)[1]) for s in srcs}
    assert embedded == {(out / f"figures/{stem}.png").read_bytes()
                        for stem in FIGURE_STEMS.values()}
    hrefs = [html.unescape(h) for h in re.findall(r'<a href="([^"]+)"', page)]
    assert hrefs
    for h in hrefs:
        assert "://" not in h and not h.startswith("/"), h
        assert (out / h).is_file(), h
    md = (out / "report.md").read_text(encoding="utf-8")
    for link in re.findall(r"\]\(([^)]+)\)", md):
        assert (out / link).is_file(), link


def test_html_is_the_markdown_rendered(run):
    """The page is markdown-it's rendering of report.md: same headings, tables, verdicts."""
    out, result, _ = run
    md = (out / "report.md").read_text(encoding="utf-8")
    page = (out / "report.html").read_text(encoding="utf-8")
    headings = re.findall(r"^(#+) (.*)$", md, re.M)
    got = re.findall(r"<h(\d)>(.*?)</h\d>", page)
    assert [(len(h), html.escape(t, quote=False)) for h, t in headings] == \
        [(int(k), t) for k, t in got]
    assert page.count("<table>") == md.count("\n|---")
    n = sum(1 for c in result.claims if c.verdict == "disagrees")
    assert page.count('<td class="disagrees">disagrees</td>') >= n
    # the renderer on its own: a table, a figure, a file link
    blocks = [("h", 1, "T"), ("table", ["a", "verdict"], [["x | y", "agrees"]]),
              ("fig", "s", "cap"), ("p", "see `data/claims.csv`")]
    text = to_markdown(blocks)
    assert "x \\| y" in text and "[`data/claims.csv`](data/claims.csv)" in text
    page = to_html(text, {"s": PNG_SIGNATURE}, "t")
    assert '<td class="agrees">agrees</td>' in page and "<td>x | y</td>" in page
    assert 'src="data:image/png;base64,' + base64.b64encode(PNG_SIGNATURE).decode() in page
    assert '<a href="figures/s.svg">SVG</a>' in page


# --------------------------------------------------------- corrected claims
def _ratio(coupling, case=5):
    """Steady-state amplitude of z_ddot, 120 over 80 km/h (a_f 1.01 R_f is case 5)."""
    m = mc.build_model(coupling=coupling)
    ex = mc.paper.nonuniformity_cases()[case].excitations
    amp = []
    for v in (80.0, 120.0):
        ss = mc.steady_state(m, ex, mc.kmh(v), outputs=["z_ddot"])
        a = np.abs(ss["z_ddot"])
        a[ss.omega == 0] = 0
        amp.append(a.max())
    return amp[1] / amp[0]


def _zeros_hz(coupling):
    """Undamped zeros of z_ddot from the front tire-ring force F_tf in 25-40 Hz."""
    m = mc.build_model(coupling=coupling)
    sys_ = m.state_space(["z_ddot"])[0, list(mc.INPUTS).index("F_tf")]
    z = np.asarray(control.zeros(sys_), dtype=complex)
    f = np.abs(z[(z.imag > 0) & (np.abs(z.real) < 1e-6 * np.abs(z))]) / (2 * np.pi)
    return sorted(float(x) for x in f if 25 <= x <= 40)


def test_fig8_claims_evaluate_the_other_coupling(run):
    """The five-fold drop at 120 km/h comes from the ~32 Hz antiresonance of "paper".

    Reference: mc.steady_state of a_f 1.01 R_f at 80 and 120 km/h with both
    couplings, and control.zeros of z_ddot from F_tf. With coupling="paper" the
    120 km/h line (30.2 Hz) sits next to a zero at 32.2 Hz and the ratio is 0.20;
    "absolute" has no such zero and gives 0.91 (the paper's "very near", within the
    stated 30 %), although its line is above its wheel-hop modes too. The verdicts
    follow our own coupling (as for Fig 9's claims), the explanation names the
    alternative.
    """
    _, result, _ = run
    paper, absolute = _ratio("paper"), _ratio("absolute")
    assert f"{paper:.2f}" == "0.20" and f"{absolute:.2f}" == "0.91"
    (zero,) = _zeros_hz("paper")
    assert f"{zero:.1f}" == "32.2" and _zeros_hz("absolute") == []
    near = _claim(result, "Fig 8", "very near")
    assert near.verdict == "disagrees" and near.relative_difference == pytest.approx(paper - 1)
    assert f"at the {zero:.1f} Hz antiresonance" in near.explanation
    assert f'in range with coupling="absolute" ({absolute:.2f})' in near.explanation
    assert "it lies above the wheel-hop modes" not in near.explanation
    assert f"ratio {absolute:.2f}" in near.detail and "Rule: *agrees* if" in near.detail
    assert "within 30 %" in near.detail
    rise = _claim(result, "Fig 8", "keeps increasing")
    assert rise.verdict == "disagrees"  # "absolute" falls by 9 % too: no alternative rises
    assert f"falls {100 * (1 - absolute):.0f} %" in rise.explanation
    for c in (near, rise):
        assert len(c.explanation) <= 120


def test_ranking_partly_rule_is_applied_strictly(run):
    """Partly needs the other named case right behind the most severe ones; a_f 1.01 R_f
    ranks 4th of 6 in the model (Fig 9 severity at 80 km/h), so the verdict is disagrees."""
    _, result, _ = run
    rk = result.study.fig9.ranking
    n = len(FIG9_RANKING_CLAIM.cases)
    ranks = {k: rk.cases.index(k) + 1 for k in FIG9_RANKING_CLAIM.cases}
    assert ranks == {3: 1, 5: 4}  # z_e 2 mm first, a_f 1.01 R_f fourth
    partly = rk.hits > 0 and all(r <= n + 1 for r in ranks.values())
    c = _claim(result, "Fig 9", "semimajor axis")
    assert not partly and c.verdict == "disagrees"
    assert "Rule: *agrees* if the cases the paper names are the most severe ones" in c.detail


def test_report_states_every_threshold_as_a_rule(run):
    out, result, _ = run
    summary = _md_section((out / "report.md").read_text(encoding="utf-8"), "## Summary")
    assert "**The rules behind the verdicts**" in summary
    assert "'very low' at 50 km/h: *agrees* if the 50 km/h amplitude is under 20 %" in summary
    assert "'very near' at 80 and 120 km/h: *agrees* if the 120 km/h steady-state " \
           "amplitude is within 30 %" in summary
    assert "Verdicts and explanations revised in this version" in summary
    low = _claim(result, "Fig 6", "very low")
    assert "Rule: *agrees* if the 50 km/h amplitude (200 g) is under 20 %" in low.detail


# ---------------------------------------------------------------- the rider
def _road_a_w(model, points, road_class, U, n=20_001):
    """a_w by hand at each of ``points``: the model's FRF (mc.frf) from both road inputs, the
    Eq 19 delay, Wk and the ISO 8608 spectrum on a uniform grid over the road band
    (0.011-2.83 cycles/m times U), the trapezoidal rule; independent of the package's
    refined grids. One FRF evaluation for all the points of a model."""
    import motocontrol.standards as st

    f = np.linspace(0.011 * U, 2.83 * U, n)
    w = 2 * np.pi * f
    H = np.asarray(mc.frf(model, w, outputs=list(points), inputs=["zg_r", "zg_f"]).complex)
    delay = np.exp(-1j * w * model.params.p / U)
    wk = st.weighting_response("Wk", w)
    psd = st.road_temporal_psd(f, road_class, U)
    return [float(np.sqrt(np.trapezoid(np.abs((h[1] + h[0] * delay) * wk) ** 2 * psd, f)))
            for h in H]


def test_rider_section_is_the_single_routes(run):
    # References: a_w integrated by hand on a uniform grid (_road_a_w; 1e-4, its grid
    # against the resonances: 2e-6 measured) for the class B rows, and class C = 2 x class B
    # (ISO 8608: Gd(n0) four times as large, a_w in proportion to its root); the handlebar axes by nonuniformity_comfort
    # with weighting="Wh" (the single-case route) and the ISO 5349-1 / Directive
    # 2002/44/EC closed forms A(8) = a_hv sqrt(1 h / 8 h), T = 8 h (a / a_hv)^2.
    out, result, _ = run
    rows = read_csv(out / "data/rider_comfort.csv")
    assert [(r["road_class"], float(r["speed_kmh"])) for r in rows] == [
        (c, v) for c in ("B", "C") for v in (50.0, 80.0, 120.0)]
    rigid = mc.build_model()
    seated = mc.build_model(rider="biodynamic")
    for r, c in zip(rows[:3], rows[3:]):
        U = mc.kmh(float(r["speed_kmh"]))
        refs = (_road_a_w(rigid, ["z_saddle_ddot"], "B", U)
                + _road_a_w(seated, ["z_seat_ddot", "z_head_ddot"], "B", U))
        for ref, col in zip(refs, ("a_w_saddle_rigid_m_s2", "a_w_seat_pan_m_s2",
                                   "a_w_head_m_s2")):
            assert float(r[col]) == pytest.approx(ref, rel=1e-4), (r, col)
            assert float(c[col]) == pytest.approx(2 * float(r[col]), rel=1e-12), (c, col)
    hands = read_csv(out / "data/rider_handlebar.csv")
    assert [(h["case"], float(h["speed_kmh"])) for h in hands] == [
        (c.label, v) for c in result.study.cases for v in (50.0, 80.0, 120.0)]
    for h in hands:
        case = next(c for c in result.study.cases if c.label == h["case"])
        U = mc.kmh(float(h["speed_kmh"]))
        z, x = (mc.nonuniformity_comfort(rigid, list(case.excitations), U, point=p,
                                         weighting="Wh").a_w
                for p in ("z_handlebar_ddot", "x_handlebar_ddot"))
        a_hv = math.hypot(z, x)
        assert float(h["a_hz_m_s2"]) == pytest.approx(z, rel=1e-12)
        assert float(h["a_hx_m_s2"]) == pytest.approx(x, rel=1e-12)
        assert float(h["a_hv_m_s2"]) == pytest.approx(a_hv, rel=1e-12)
        assert float(h["a8_1h_m_s2"]) == pytest.approx(a_hv * math.sqrt(1 / 8), rel=1e-12)
        assert float(h["hours_to_action_h"]) == pytest.approx(8 * (2.5 / a_hv) ** 2, rel=1e-12)
        assert float(h["hours_to_limit_h"]) == pytest.approx(8 * (5.0 / a_hv) ** 2, rel=1e-12)
    md = (out / "report.md").read_text(encoding="utf-8")
    # the paper's conclusion (its future-work sentence), typed here from the paper's text
    assert ("In terms of comfort analysis, including the effect of the saddle structure as a "
            "vibration absorber and the RMS acceleration analysis on the handlebar can make "
            "the model more applicable for engineering analysis.") in md
    assert "## Addition: the rider on the saddle, and the handlebar" in md


def test_a_bike_too_light_to_seat_the_rider_still_gets_its_report(run):
    # m below m_rider: the biodynamic rider cannot be seated; the section says why, the
    # handlebar (no rider needed) is still there, and no rider comfort file is listed
    import dataclasses

    from motocontrol.paper import nonuniformity_cases, rider_study

    light = mc.build_model(mc.MotorcycleParameters.paper().replace(m=60.0))
    rs = rider_study(light, nonuniformity_cases(light.params), (80.0,))
    assert rs.rows == () and rs.seated_mass_kg is None and "m_rider" in rs.note
    assert rs.handlebar.a_hv.shape == (6, 1)
    _, result, _ = run
    study = dataclasses.replace(result.study, rider=rs)
    md = to_markdown(document_blocks(study, ["report.md"], "motocontrol paper"))
    assert "The rider's part is not computed here: the biodynamic rider cannot be seated" in md
    assert "**The handlebar**" in md and "rider_comfort.csv" not in md
