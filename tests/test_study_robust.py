"""The robust study of a design-study file: [controller], [robust], its files and its errors.

References: the shipped example is parsed as shipped and runs end to end
through ``motocontrol study`` made small (two speeds, three uncertain
parameters, fewer samples and tuning bikes; the full example takes about
half a minute); its worst cases are compared with ``study.worst_case`` called
directly on the same arguments (not through the file, the command or the
writer), and each witness is re-evaluated through the single-bike route
(``control.close_loop`` and ``random_road_comfort``, ``disk_margin``); the
tuning's reported objectives with the single-bike route on the validation
bike they name. The HTML report is read in headless Chromium.
"""

import contextlib
import dataclasses
import io
import json
import re
from pathlib import Path
from urllib.parse import unquote, urlsplit
from urllib.request import url2pathname

import numpy as np
import pandas as pd
import pytest

import motocontrol as mc
from motocontrol import control as cd
from motocontrol import study
from motocontrol.cli import main
from motocontrol.study import plan as study_plan
from test_report_browser import browser, page_problems, page_state  # noqa: F401 - a fixture

P = mc.MotorcycleParameters.paper()
SHIPPED_UNC = study.Uncertainty({n: (-0.2, 0.2) for n in ("c_r", "c_f", "k_r", "k_f", "m")})
#: The shipped example made small for the suite, line by line; every other line as shipped.
SMALLER = (
    ("\nkmh = [50.0, 80.0, 120.0]", "\nkmh = [80.0, 120.0]"),
    ("speeds_kmh = [50.0, 80.0, 120.0]", "speeds_kmh = [80.0, 120.0]"),
    ("c_f = [-0.2, 0.2]           # front damping\n", ""),
    ("k_f = [-0.2, 0.2]           # front spring\n", ""),
    ("samples = 64 ", "samples = 16 "),
    ("training = 16", "training = 8"),
    ("validation = 64", "validation = 16"),
    ("grid = 5 ", "grid = 3 "),
    ("maxiter = 8 ", "maxiter = 4 "),
)
SPEEDS = mc.kmh(np.array([80.0, 120.0]))
UNC = study.Uncertainty({n: (-0.2, 0.2) for n in ("c_r", "k_r", "m")})
SKY = cd.skyhook(2000.0)
EXAMPLE = Path(study_plan.__file__).parent.parent / "data" / "example_robust.toml"
FILES = sorted(
    [f"data/robust_{t}.{x}" for t in ("worst_case", "population", "tuning", "tuned_validation",
                                      "stability")
     for x in ("csv", "parquet")]
    + [f"figures/robust_{s}.{x}" for s in ("population", "tuned_validation")
       for x in ("png", "svg")]
    + ["metadata.json", "report.html", "report.md"])


@pytest.fixture(scope="module")
def example_run(tmp_path_factory):
    text = EXAMPLE.read_text(encoding="utf-8")
    for old, new in SMALLER:
        assert text.count(old) == 1, old
        text = text.replace(old, new)
    folder = tmp_path_factory.mktemp("robust")
    (folder / "robust.toml").write_text(text, encoding="utf-8")
    out = folder / "res"
    stdout = io.StringIO()
    with contextlib.redirect_stdout(stdout):
        assert main(["study", str(folder / "robust.toml"), "--out", str(out), "--quiet"]) == 0
    return out, stdout.getvalue()


def _single_aw(params, K):
    """The largest a_w over the speeds, through the single-bike route."""
    loop = cd.close_loop(mc.build_model(params), K)
    return max(mc.random_road_comfort(loop, "C", u, h2=False).a_w for u in SPEEDS)


def test_the_example_is_shipped_and_says_what_it_runs():
    assert study_plan.example_plan_text("robust") == EXAMPLE.read_text(encoding="utf-8")
    plan = study_plan.parse_plan(study_plan.example_plan_text("robust"))
    assert list(plan.studies) == ["robust"] and plan.seed == 2026
    assert str(plan.controller) == "skyhook, c = 2000 N s/m"
    assert plan.uncertainty.box(P) == SHIPPED_UNC.box(P)
    assert np.array_equal(plan.studies["robust"]["speeds"], mc.kmh(np.array([50.0, 80.0, 120.0])))
    assert plan.studies["robust"]["samples"] == 64


def test_the_worst_cases_are_the_search_called_directly(example_run):
    out, stdout = example_run
    on_disk = sorted(str(p.relative_to(out)) for p in out.rglob("*") if p.is_file())
    assert on_disk == FILES
    table = pd.read_parquet(out / "data/robust_worst_case.parquet")
    pd.testing.assert_frame_equal(table, pd.read_csv(out / "data/robust_worst_case.csv"),
                                  check_exact=True, check_dtype=False)
    assert table["metric"].tolist() == ["a_w", "disk_margin"]
    assert not table["unstable"].any() and not table["guaranteed"].any()
    for row in table.itertuples():
        ref = study.worst_case(P, SKY, UNC, metric=row.metric, road_class="C", speeds=SPEEDS,
                               samples=16, seed=2026)
        assert row.value == ref.value and row.nominal == ref.nominal
        assert row.method == ref.method and "sampled" in row.method
        witness = dataclasses.replace(P, **{n: getattr(row, f"witness_{n}") for n in UNC.names})
        assert witness == ref.witness
        if row.metric == "a_w":
            assert _single_aw(witness, SKY) == pytest.approx(row.value, rel=1e-9, abs=0)
        else:
            loop = cd.close_loop(mc.build_model(witness), SKY)
            dm = cd.disk_margin(cd.loop_transfer(loop))[0]
            assert dm == pytest.approx(row.value, rel=1e-9, abs=0)
            # the searched bikes' figures: the disk-margin search's (it has every figure)
            pd.testing.assert_frame_equal(pd.read_parquet(out / "data/robust_population.parquet"),
                                          ref.samples.to_pandas(), check_exact=True)
    lines = [line for line in stdout.splitlines() if line.startswith("robust: ")]
    assert len(lines) == 4 and "sampled" in lines[0] and "tuned to c = " in lines[3]
    assert f"worst a_w = {table['value'][0]:.4g} m/s^2" in lines[0]
    # the box's stability margin: study.robust_stability called directly with the file's box
    ref = study.robust_stability(P, SKY, UNC.box(P), samples=16, seed=2026)
    bounds = pd.read_csv(out / "data/robust_stability.csv").set_index("bound")
    assert bounds.loc["lower", "beta"] == pytest.approx(ref.lower, rel=1e-12)
    assert bool(bounds.loc["lower", "proven"]) == ref.guaranteed
    assert "robust stability: every bike within" in lines[2]


def test_the_tuning_tables_are_the_single_bike_figures(example_run):
    out, _ = example_run
    tuning = pd.read_csv(out / "data/robust_tuning.csv")
    assert tuning[["population", "controller"]].values.tolist() == [
        ["training", "tuned"], ["validation", "tuned"], ["validation", "baseline"]]
    assert tuning["bikes"].tolist() == [9, 16, 16] and (tuning["stable"] == tuning["bikes"]).all()
    per_bike = pd.read_parquet(out / "data/robust_tuned_validation.parquet")
    assert len(per_bike) == 16
    tuned = cd.skyhook(float(tuning["gain_0"][0]))
    for prefix, K, value in (("", tuned, tuning["objective_a_w_m_s2"][1]),
                             ("baseline_", SKY, tuning["objective_a_w_m_s2"][2])):
        aw = per_bike[[f"{prefix}a_w_{v:g}kmh_m_s2" for v in (80, 120)]].to_numpy(float)
        i = int(np.argmax(aw.max(axis=1)))
        assert aw[i].max() == value  # the objective is "worst"
        bike = dataclasses.replace(P, **{n: float(per_bike[n][i]) for n in UNC.names})
        assert _single_aw(bike, K) == pytest.approx(value, rel=1e-9, abs=0)
    assert tuning["least_disk_margin"][0] >= 0.6  # the floor, on the training bikes
    assert per_bike["disk_margin"].min() == tuning["least_disk_margin"][1]


def test_the_metadata_and_the_report_say_what_ran(example_run):
    out, _ = example_run
    meta = json.loads((out / "metadata.json").read_text(encoding="utf-8"))
    assert meta["controller"] == {"law": "skyhook", "c": 2000.0}
    assert [u["name"] for u in meta["uncertainty"]] == list(UNC.names)
    assert meta["uncertainty"][0]["box_low"] == 600.0 and meta["engine"] == "in-process"
    assert meta["studies"]["robust"]["tune"]["family"] == "skyhook"
    assert meta["files"] == FILES
    md = (out / "report.md").read_text(encoding="utf-8")
    assert "Worst cases are sampled (the worst bike found)" in md
    assert "Nothing bounds how much worse a real bike can be: no bound was asked for" in md
    assert "## Robust study" in md and "the robust study ran in-process" in md


def test_the_robust_report_reads_in_a_browser(example_run, browser):  # noqa: F811
    out, _ = example_run
    page = out / "report.html"
    state = page_state(browser, page)
    assert state["readyState"] == "complete"
    assert len(state["images"]) == 2 and page_problems(state, page) == []
    local = {Path(url2pathname(unquote(urlsplit(link["url"]).path))).resolve()
             for link in state["links"] if link["url"].startswith("file:")}
    for rel in FILES:
        assert (out / rel).resolve() in local, rel


# ------------------------------------------------------------ the tables read
SMALL = """
seed = 5
[speeds]
kmh = [80.0]
[uncertainty]
c_r = [-0.3, 0.3]
[controller]
law = "skyhook"
c = 2000.0
[robust]
samples = 2
worst_case = ["spectral_abscissa"]
"""
# D of skyhook(2000) on the hook laws' inputs
STATE_SPACE = """
law = "state_space"
A = []
B = []
C = []
D = [[-2000.0, 0.0, 0.0, 0.0], [0.0, 0.0, -2000.0, 0.0]]
inputs = ["z_susp_r_dot", "defl_r_dot", "z_susp_f_dot", "defl_f_dot"]
outputs = ["u_r", "u_f"]
"""


def _with_controller(table: str) -> str:
    return SMALL.replace('law = "skyhook"\nc = 2000.0\n', table.strip() + "\n")


def test_a_robust_only_plan_runs_on_the_engine_and_equals_the_search(monkeypatch):
    entered = []

    class Recording(study_plan.Engine):
        def __enter__(self):
            entered.append(self.description)
            return super().__enter__()

    monkeypatch.setattr(study_plan, "Engine", Recording)
    results = study_plan.run_plan(study_plan.parse_plan(SMALL))
    assert entered == ["in-process"] and results.engine == "in-process"
    wc = results.robust.worst_cases["spectral_abscissa"]
    ref = study.worst_case(P, SKY, study.Uncertainty({"c_r": (-0.3, 0.3)}),
                           metric="spectral_abscissa", speeds=[mc.kmh(80.0)], samples=2, seed=5)
    assert wc.value == ref.value and results.robust.tuned is None
    assert results.robust.population is wc.samples


def test_bound_true_bounds_the_metrics_that_have_a_bound(tmp_path):
    # [robust] bound = true: worst_case(..., bound=True) for the disk margin (the metric
    # with a bound here), none for the spectral abscissa; the reference is the bound
    # function worst_case calls, with the file's samples and seed
    text = _edit('worst_case = ["spectral_abscissa"]',
                 'worst_case = ["disk_margin", "spectral_abscissa"]\nbound = true')
    results = study_plan.run_plan(study_plan.parse_plan(text))
    dm, sa = (results.robust.worst_cases[m] for m in ("disk_margin", "spectral_abscissa"))
    ref = study.robust_disk_margin(P, SKY, study.Uncertainty({"c_r": (-0.3, 0.3)}), samples=2,
                                   seed=5)
    assert dm.bound == ref.lower and dm.bound_guaranteed and ref.guaranteed
    assert dm.bound <= dm.value and dm.bound_label == ref.lower_label
    assert sa.bound is None and sa.bound_label == ""
    lines = results.robust.lines()
    assert f">= {dm.bound:.4g} over the whole box (proven)" in lines[0]
    assert "over the whole box" not in lines[1]
    with pytest.raises(TypeError, match=r"\[robust\]: bound must be true or false"):
        study_plan.parse_plan(text.replace("bound = true", 'bound = "yes"'))


def test_a_state_space_controller_inline_or_from_a_file(tmp_path):
    inline = study_plan.parse_plan(_with_controller(STATE_SPACE))
    K = inline.controller.system
    assert np.array_equal(K.D, SKY.D) and K.nstates == 0
    assert list(K.input_labels) == list(SKY.input_labels)
    assert str(inline.controller).startswith("state space: 0 states")
    (tmp_path / "K.toml").write_text(STATE_SPACE.replace('law = "state_space"\n', ""),
                                     encoding="utf-8")
    study_file = tmp_path / "s.toml"
    study_file.write_text(_with_controller('law = "state_space"\nfile = "K.toml"'),
                          encoding="utf-8")
    from_file = study_plan.read_plan(study_file)
    assert np.array_equal(from_file.controller.system.D, SKY.D)
    assert from_file.controller.settings["file"] == str(tmp_path / "K.toml")
    # a dynamic one: a first-order filtered skyhook on the rear, 20 rad/s
    dynamic = study_plan.parse_plan(_with_controller(
        'law = "state_space"\nA = [[-20.0]]\nB = [[20.0]]\nC = [[-2000.0]]\nD = [[0.0]]\n'
        'inputs = ["z_susp_r_dot"]\noutputs = ["u_r"]'))
    assert dynamic.controller.system.nstates == 1


def _edit(old, new, text=SMALL):
    assert old in text
    return text.replace(old, new, 1)


SS = _with_controller(STATE_SPACE)
BAD = [
    (_edit('[controller]\nlaw = "skyhook"\nc = 2000.0\n', ""), "needs a [controller] table"),
    (_edit("[uncertainty]\nc_r = [-0.3, 0.3]\n", ""), "needs an [uncertainty] table"),
    (_edit('law = "skyhook"', 'law = "pid"'), "[controller]: law must be one of"),
    (_edit("c = 2000.0", "c = 2000.0\nalpha = 0.5"), "'alpha' is not a key of law = 'skyhook'"),
    (_edit("c = 2000.0", "c = -5.0"), "[controller]: c [N s/m]"),
    (_edit("c = 2000.0", "c = [1.0, 2.0, 3.0]"), "c [N s/m] must be a number or [rear, front]"),
    (_edit("c = 2000.0", "c = nan"), "c [N s/m] must be finite"),
    (_edit('law = "skyhook"', 'law = "hybrid"'), "missing key 'alpha'"),
    (_edit('law = "skyhook"\nc = 2000.0', 'law = "hybrid"\nc = 2000.0\nalpha = 1.5'),
     "alpha [-] must be a number in [0, 1]"),
    (_edit("B = []", "B = [[1.0]]", SS), "[controller]: B must be empty ([]) here"),
    (_edit("D = [[-2000.0, 0.0, 0.0, 0.0], ", "D = [", SS), "D must be 2 x 4"),
    (_edit("0.0, 0.0, -2000.0, 0.0]]", "0.0, inf, -2000.0, 0.0]]", SS),
     "D[1][1] [SI] must be finite"),
    (_edit('"z_susp_r_dot", "defl_r_dot"', '"z_seat_dot", "defl_r_dot"', SS), "z_seat_dot"),
    (_edit('"u_r", "u_f"', '"u_r", "u_r"', SS), "outputs names a signal twice"),
    (_edit("A = []\n", "", SS), "missing key(s) A"),
    (_edit("A = []", 'file = "missing.toml"', SS), "give file or the matrices"),
    (_with_controller('law = "state_space"\nfile = "missing.toml"'), "does not exist"),
    (_edit("samples = 2", "samples = 48"), "[robust]: samples must be a power of two"),
    (_edit('["spectral_abscissa"]', '["comfort"]'), "worst_case: unknown metric"),
    (_edit('["spectral_abscissa"]', '[]'), "worst_case must be a non-empty list"),
    (_edit("samples = 2", "samples = 2\nspeeds_kmh = [-5.0]"),
     "[robust]: speeds_kmh [km/h] must be positive"),
    (_edit("samples = 2", 'samples = 2\nroad_class = "Z"'), "[robust]: road_class"),
    (_edit("samples = 2", "samples = 2\nsample = 3"), "[robust]: unknown key(s) 'sample'"),
    (_edit("seed = 5", "seed = 5\npoint = 0.3"), "give point as an output name"),
    (_edit("seed = 5", 'seed = 5\npoint = "z_saddle"'), "is not a sprung-mass acceleration"),
    (SMALL + '[robust.tune]\nfamily = "sky"\nbounds = [[100.0, 500.0]]\n',
     "[robust.tune]: family must be one of"),
    (SMALL + '[robust.tune]\nfamily = "skyhook"\nbounds = [[-100.0, 500.0]]\n',
     "[robust.tune]: bounds: c [N s/m]"),
    (SMALL + '[robust.tune]\nfamily = "skyhook"\nbounds = [[600.0, 500.0]]\n', "low < high"),
    (SMALL + '[robust.tune]\nfamily = "hybrid"\nbounds = [[100.0, 500.0]]\n',
     "bounds of 'hybrid' must be"),
    (SMALL + '[robust.tune]\nfamily = "hybrid"\nbounds = [[100.0, 500.0], [0.0, 2.0]]\n',
     "alpha [-] must be a number in [0, 1]"),
    (SMALL + '[robust.tune]\nfamily = "skyhook"\nbounds = [[100.0, 500.0]]\nobjective = 1.5\n',
     "objective must be \"worst\" or a quantile"),
    (SMALL + '[robust.tune]\nfamily = "skyhook"\nbounds = [[1.0, 5.0]]\nmin_disk_margin = 3.0\n',
     "min_disk_margin [-] must lie in (0, 2]"),
    (SMALL + '[robust.tune]\nfamily = "skyhook"\nbounds = [[1.0, 5.0]]\ntraining = 10\n',
     "training must be a power of two"),
    (SMALL + '[robust.tune]\nbounds = [[1.0, 5.0]]\n', "[robust.tune]: missing key 'family'"),
]


@pytest.mark.parametrize("text,fragment", BAD, ids=[f for _, f in BAD])
def test_bad_robust_tables_are_refused_before_any_study_runs(text, fragment, monkeypatch,
                                                             tmp_path):
    def forbidden(*args, **kwargs):
        raise AssertionError("a study ran before the file was refused")

    for name in ("worst_case", "tune_controller"):
        monkeypatch.setattr(study_plan, name, forbidden)
    with pytest.raises((ValueError, TypeError, OSError), match=re.escape(fragment)) as info:
        study_plan.parse_plan(text, source="bad.toml", base_dir=tmp_path)
    assert str(info.value).startswith("study file 'bad.toml'") and "\n" not in str(info.value)


def test_a_bad_robust_table_is_one_line_on_the_command_line(tmp_path, capsys):
    path = tmp_path / "bad.toml"
    path.write_text(_edit("c = 2000.0", "c = -5.0"), encoding="utf-8")
    assert main(["study", str(path), "--out", str(tmp_path / "out"), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("motocontrol: error: study file") and "[controller]: c" in err
    assert len(err.strip().splitlines()) == 1 and list(tmp_path.iterdir()) == [path]


# u_r = +0.7 c_r defl_r_dot (525 N s/m): below 0.7 of the nominal rear damping the loop is
# unstable, inside the box c_r -50 %
UNSTABLE = """
seed = 3
[speeds]
kmh = [80.0]
[uncertainty]
c_r = [-0.5, 0.5]
[controller]
law = "state_space"
A = []
B = []
C = []
D = [[525.0]]
inputs = ["defl_r_dot"]
outputs = ["u_r"]
[robust]
samples = 8
worst_case = ["a_w"]
"""


def test_an_unstable_bike_in_the_box_is_reported_without_a_value(tmp_path):
    from motocontrol.report.study import write_study

    results = study_plan.run_plan(study_plan.parse_plan(UNSTABLE))
    wc = results.robust.worst_cases["a_w"]
    assert wc.unstable and wc.value is None and "UNSTABLE" in results.robust.lines()[0]
    report = write_study(results, tmp_path / "out")
    row = pd.read_parquet(report.out_dir / "data/robust_worst_case.parquet").iloc[0]
    assert row["unstable"] and pd.isna(row["value"]) and row["witness_c_r"] < 0.7 * P.c_r
    md = (report.out_dir / "report.md").read_text(encoding="utf-8")
    assert "**The box holds a bike this controller destabilizes**" in md
    assert "| a_w | UNSTABLE bike found |" in md
    assert "figures/robust_population.png" in report.files  # the stable bikes drawn


def test_a_robust_study_of_bikes_with_tread_damping_goes_bike_by_bike(tmp_path):
    # tread damping (the velocity form): the study file runs, its worst case is
    # study.worst_case called directly, and the report says why no population figure
    from motocontrol.report.study import write_study

    damped = P.replace(c_tvr=100.0, c_tvf=100.0)
    damped.to_toml(tmp_path / "damped.toml")
    text = SMALL.replace("seed = 5\n", 'seed = 5\nparameters = "damped.toml"\n').replace(
        '["spectral_abscissa"]', '["a_w"]')
    results = study_plan.run_plan(study_plan.parse_plan(text, base_dir=tmp_path))
    wc = results.robust.worst_cases["a_w"]
    ref = study.worst_case(damped, SKY, study.Uncertainty({"c_r": (-0.3, 0.3)}), metric="a_w",
                           speeds=[mc.kmh(80.0)], samples=2, seed=5)
    assert wc.value == ref.value and not wc.unstable
    report = write_study(results, tmp_path / "out")
    md = (report.out_dir / "report.md").read_text(encoding="utf-8")
    assert "closed one at a time (a discrete controller or tread damping" in md
    assert "figures/robust_population.png" not in report.files
