"""The motocontrol command line."""

import csv
import json
import os
import subprocess
import sys
import types
from pathlib import Path

import control
import numpy as np
import pytest

import motocontrol as mc
from motocontrol import MotorcycleParameters
from motocontrol.cli import main
from motocontrol.cli import comfort as comfort_cmd
from motocontrol.cli import errors as cli_errors
from motocontrol.cli import modes as modes_cmd
from motocontrol.cli import parser as cli_parser
from motocontrol.cli import paper as paper_cmd
from motocontrol.paper import PAPER_SPEEDS_KMH, TABLE_1, nonuniformity_cases


def test_modes_text(capsys):
    assert main(["modes"]) == 0
    out = capsys.readouterr().out
    assert "Motorcycle bounce" in out and "1.87" in out


def test_modes_json_and_coupling(capsys):
    assert main(["modes", "--json", "--coupling", "absolute"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["coupling"] == "absolute"
    assert len(doc["modes"]) == len(TABLE_1)


def test_modes_params_file(tmp_path, capsys):
    path = tmp_path / "bike.toml"
    MotorcycleParameters.paper().replace(k_r=30000.0).to_toml(path)
    assert main(["modes", "--params", str(path), "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["modes"][0]["frequency_hz"] > 1.87  # stiffer rear spring, higher bounce


@pytest.mark.parametrize("text,match", [
    ("[parameters]\nk_r = 1.0\n", "missing parameter"),
    ("not toml = = 3", "not valid TOML"),
])
def test_bad_params_file_exits_2(tmp_path, capsys, text, match):
    path = tmp_path / "bad.toml"
    path.write_text(text)
    assert main(["modes", "--params", str(path)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("motocontrol: error:") and match in err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err


def test_missing_file_and_bad_choice(tmp_path, capsys):
    assert main(["modes", "--params", str(tmp_path / "none.toml")]) == 2
    assert "does not exist" in capsys.readouterr().err
    with pytest.raises(SystemExit) as exc:
        main(["modes", "--coupling", "relative"])
    assert exc.value.code == 2


def test_module_entry_point():
    res = subprocess.run([sys.executable, "-m", "motocontrol", "modes", "--json"],
                         capture_output=True, text=True, check=True)
    assert json.loads(res.stdout)["modes"][9]["description"] == "Vertical displacement of front tire"


# ---------------------------------------------------------------------------
# Reference values are the library's own functions (mc.frf, mc.wheelbase_frf,
# mc.simulate, mc.steady_state, mc.nonuniformity_comfort,
# mc.random_road_comfort): the CLI must print and write exactly what the
# library computes.


def _read_csv(path):
    with open(path, newline="") as fh:
        rows = list(csv.reader(fh))
    return rows[0], rows[1:]


def _one_error_line(err, *fragments):
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith("motocontrol: error:"), err
    assert "Traceback" not in err
    for frag in fragments:
        assert frag in lines[0], (frag, lines[0])


def _no_leftovers(folder: Path):
    """No temporary staging folder is left behind."""
    assert not [p for p in folder.iterdir() if "motocontrol-tmp" in p.name or ".tmp" in p.name]


# ------------------------------------------------------------------ params
def test_params_show_text(capsys):
    assert main(["params", "--show"]) == 0
    out = capsys.readouterr().out
    assert "k_r" in out and "N/m" in out and "suspension stiffness" in out


def test_params_show_json_records(capsys):
    assert main(["params", "--show", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    par = MotorcycleParameters.paper()
    recs = doc["parameters"]
    assert [r["name"] for r in recs] == list(mc.PARAMETER_INFO)
    for r in recs:
        info = mc.PARAMETER_INFO[r["name"]]
        assert r["value"] == getattr(par, r["name"])
        assert (r["unit"], r["description"]) == (info.unit, info.description)


def test_params_template_round_trip_and_no_overwrite(tmp_path, capsys):
    path = tmp_path / "bike.toml"
    assert main(["params", "--template", str(path)]) == 0
    assert str(path) in capsys.readouterr().out
    assert MotorcycleParameters.from_toml(path) == MotorcycleParameters.paper()
    text = path.read_text()
    assert "[source]" in text and "# [N/m]" in text
    # a template from --params copies that set
    mine = tmp_path / "mine.toml"
    MotorcycleParameters.paper().replace(c_r=900.0).to_toml(mine)
    copy = tmp_path / "copy.toml"
    assert main(["params", "--template", str(copy), "--params", str(mine)]) == 0
    assert MotorcycleParameters.from_toml(copy).c_r == 900.0
    capsys.readouterr()
    # never overwrites
    assert main(["params", "--template", str(path)]) == 2
    _one_error_line(capsys.readouterr().err, "exists")
    assert path.read_text() == text


# --------------------------------------------------------------------- frf
def test_frf_json_equals_library_frf(capsys):
    argv = ["frf", "--json", "--output", "z_ddot", "--output", "mu_ddot", "--input", "zg_r",
            "--input", "zg_f", "--fmin", "1", "--fmax", "50", "--points", "40"]
    assert main(argv) == 0
    doc = json.loads(capsys.readouterr().out)
    f = np.array(doc["frequency_hz"])
    assert np.allclose(f, np.logspace(0, np.log10(50), 40), rtol=1e-14)
    H = mc.frf(mc.build_model(), 2 * np.pi * f, ["z_ddot", "mu_ddot"], ["zg_r", "zg_f"])
    data = np.asarray(H.frdata)
    assert doc["delay"] == "none" and len(doc["channels"]) == 4
    for c in doc["channels"]:
        h = data[H.output_labels.index(c["output"]), H.input_labels.index(c["input"])]
        assert np.allclose(c["magnitude"], np.abs(h), rtol=1e-12, atol=0)
        assert np.allclose(c["phase_deg"], np.degrees(np.angle(h)), rtol=0, atol=1e-9)
    assert doc["channels"][0]["unit"] == "(m/s^2)/m"


def test_frf_exact_delay_equals_wheelbase_frf(capsys):
    assert main(["frf", "--json", "--speed", "80", "--points", "60", "--coupling",
                 "absolute"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["delay"] == "exact" and doc["channels"][0]["input"] == "zg"
    w = 2 * np.pi * np.array(doc["frequency_hz"])
    ref = mc.wheelbase_frf(mc.build_model(coupling="absolute"), mc.kmh(80.0), w,
                           ["z_saddle_ddot"])
    assert np.allclose(doc["channels"][0]["magnitude"], np.abs(np.asarray(ref.frdata)[0, 0]),
                       rtol=1e-12, atol=0)


def test_frf_pade_delay_within_its_reported_error(capsys):
    # |H_pade - H_exact| = |H_r| |P - exp(-j w p/U)| <= |H_r| * max_delay_error
    assert main(["frf", "--json", "--speed", "60", "--delay", "pade", "--output", "z_ddot",
                 "--fmax", "40", "--points", "80"]) == 0
    doc = json.loads(capsys.readouterr().out)
    pade = doc["pade"]
    assert pade["order"] == 6 and pade["max_delay_error"] <= 1e-2
    model = mc.build_model()
    w = 2 * np.pi * np.array(doc["frequency_hz"])
    exact = np.asarray(mc.wheelbase_frf(model, mc.kmh(60.0), w, ["z_ddot"]).frdata)[0, 0]
    Hr = np.asarray(mc.frf(model, w, ["z_ddot"], ["zg_r"]).frdata)[0, 0]
    mag = np.array(doc["channels"][0]["magnitude"])
    assert np.all(np.abs(mag - np.abs(exact)) <= np.abs(Hr) * pade["max_delay_error"] + 1e-9)
    # and it is the library's Pade system, evaluated by python-control
    sys_ = mc.wheelbase_system(model, mc.kmh(60.0), 6, ["z_ddot"], sections=pade["sections"])
    ref = control.frequency_response(sys_[:, 0], w, squeeze=False)
    assert np.allclose(mag, np.abs(np.asarray(ref.frdata)[0, 0]), rtol=1e-8)


def test_frf_out_writes_csv_and_bode(tmp_path, capsys):
    out = tmp_path / "frf"
    out.mkdir()  # an existing empty folder is fine too
    assert main(["frf", "--speed", "80", "--points", "30", "--out", str(out)]) == 0
    assert "frf.csv" in capsys.readouterr().out
    assert sorted(p.name for p in out.iterdir()) == ["bode.png", "frf.csv"]
    assert (out / "bode.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    head, rows = _read_csv(out / "frf.csv")
    # every column name carries its unit
    assert head == ["frequency_hz", "z_saddle_ddot/zg_magnitude_m_s2_per_m",
                    "z_saddle_ddot/zg_phase_deg"]
    assert len(rows) == 30
    f = np.array([float(r[0]) for r in rows])
    ref = mc.wheelbase_frf(mc.build_model(), mc.kmh(80.0), 2 * np.pi * f, ["z_saddle_ddot"])
    assert np.allclose([float(r[1]) for r in rows], np.abs(np.asarray(ref.frdata)[0, 0]),
                       rtol=1e-12)
    _no_leftovers(tmp_path)


# ---------------------------------------------------------------- simulate
def test_simulate_options_out_and_summary(tmp_path, capsys):
    out = tmp_path / "sim"
    argv = ["simulate", "--eccentricity", "0.002", "--imbalance", "0.18:front:3.14159",
            "--speed", "80", "--duration", "1", "--dt", "1e-3", "--output", "z_ddot",
            "--output", "z_wf_ddot", "--out", str(out), "--json"]
    assert main(argv) == 0
    cap = capsys.readouterr()
    doc = json.loads(cap.out)
    assert "simulate.csv" in cap.err  # status lines go to stderr with --json
    assert sorted(p.name for p in out.iterdir()) == ["simulate.csv", "simulate.png"]
    head, rows = _read_csv(out / "simulate.csv")
    assert head == ["time_s", "z_ddot_m_s2", "z_wf_ddot_m_s2"]  # names with units
    data = np.array(rows, dtype=float).T
    t = data[0]
    assert len(t) == 1001 and t[-1] == pytest.approx(1.0)
    model = mc.build_model()
    ex = [mc.Eccentricity(0.002, "front"), mc.MassImbalance(0.18, "front", 3.14159)]
    ref = mc.simulate(model, ex, mc.kmh(80.0), t, outputs=["z_ddot", "z_wf_ddot"])
    assert np.allclose(data[1:], ref.outputs, rtol=1e-12, atol=1e-12)
    steady = mc.steady_state(model, ex, mc.kmh(80.0), outputs=["z_ddot", "z_wf_ddot"])
    late = t >= 0.5
    for k, row in enumerate(doc["outputs"]):
        assert row["steady_state_rms"] == pytest.approx(steady.rms[k], rel=1e-12)
        assert row["rms_last_half"] == pytest.approx(np.sqrt(np.mean(data[1 + k, late] ** 2)),
                                                     rel=1e-12)
    # sprung mass: the start-up transient has decayed, late RMS near the steady state
    assert doc["outputs"][0]["relative_difference"] == pytest.approx(0.0, abs=0.02)
    assert doc["excitations"] == ["front eccentricity 2 mm",
                                  "front mass imbalance 180 g at theta 3.14159 rad"]
    _no_leftovers(tmp_path)


def test_simulate_text_summary(capsys):
    assert main(["simulate", "--out-of-roundness", "1.01R:R", "--speed", "50",
                 "--duration", "0.5"]) == 0
    out = capsys.readouterr().out
    assert "RMS last half" in out and "steady-state RMS" in out
    R = MotorcycleParameters.paper().R_f
    assert f"a {1.01 * R * 1e3:.5g} mm" in out


STUDY = """
description = "Fig 11b: 2 mm eccentricity and 180 g imbalance, forces in phase"
speed_kmh = 80.0
duration = 0.6
dt = 1e-3
outputs = ["z_ddot", "z_susp_f_ddot"]

[[excitation]]
type = "eccentricity"
amplitude = 0.002

[[excitation]]
type = "imbalance"
mass = 0.18
wheel = "front"
angle = 3.141592653589793

[[excitation]]
type = "out-of-roundness"
a = "1.005R"
b = "R"
wheel = "rear"
"""


def test_simulate_study_file_and_overrides(tmp_path, capsys):
    study = tmp_path / "study.toml"
    study.write_text(STUDY)
    assert main(["simulate", "--study", str(study), "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["speed_kmh"] == 80.0 and doc["duration_s"] == 0.6 and doc["dt_s"] == 1e-3
    assert doc["description"].startswith("Fig 11b")
    assert [o["output"] for o in doc["outputs"]] == ["z_ddot", "z_susp_f_ddot"]
    par = MotorcycleParameters.paper()
    ex = [mc.Eccentricity(0.002, "front"), mc.MassImbalance(0.18, "front", np.pi),
          mc.OutOfRoundness(1.005 * par.R_r, par.R_r, "rear")]
    steady = mc.steady_state(mc.build_model(), ex, mc.kmh(80.0), outputs=["z_ddot"])
    assert doc["outputs"][0]["steady_state_rms"] == pytest.approx(steady.rms_of("z_ddot"),
                                                                  rel=1e-12)
    # command-line options override the file
    assert main(["simulate", "--study", str(study), "--speed", "50", "--output", "z_ddot",
                 "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["speed_kmh"] == 50.0 and [o["output"] for o in doc["outputs"]] == ["z_ddot"]


def test_simulate_road(capsys):
    assert main(["simulate", "--road", "C", "--seed", "3", "--speed", "60", "--duration", "0.5",
                 "--output", "z_saddle_ddot", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    row = doc["outputs"][0]
    assert row["steady_state_rms"] is None and row["rms_last_half"] > 0
    assert doc["excitations"] == ["ISO 8608 class C road (seed 3)"]


# ----------------------------------------------------------------- comfort
def test_comfort_default_is_the_papers_cases(capsys):
    assert main(["comfort", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    cases = nonuniformity_cases()
    assert len(doc["rows"]) == len(cases) * len(PAPER_SPEEDS_KMH)
    assert [r["case"] for r in doc["rows"][::3]] == [c.label for c in cases]
    model = mc.build_model()
    for r in doc["rows"]:
        case = next(c for c in cases if c.label == r["case"])
        ref = mc.nonuniformity_comfort(model, case.excitations, mc.kmh(r["speed_kmh"]))
        assert r["a_w_m_s2"] == pytest.approx(ref.a_w, rel=1e-12)
        assert r["exposure_h"] == pytest.approx(ref.exposure.exposure_h, rel=1e-12)
        assert r["band_hz"] == ref.exposure.limiting_band_hz
        assert r["verdict"] == ref.exposure.verdict
        assert r["reaction"] == str(ref.reaction)


def test_comfort_text_table(capsys):
    assert main(["comfort", "--speed", "80", "--eccentricity", "0.002", "--imbalance",
                 "0.18"]) == 0
    out = capsys.readouterr().out
    assert "allowed exposure" in out and "comfort reaction" in out
    assert "front eccentricity 2 mm + front mass imbalance 180 g" in out


def test_comfort_separate_point_and_road(capsys):
    argv = ["comfort", "--speed", "60", "--speed", "100", "--eccentricity", "0.001:rear",
            "--eccentricity", "0.001", "--separate", "--point", "z_saddle_ddot", "--road", "C",
            "--json"]
    assert main(argv) == 0
    doc = json.loads(capsys.readouterr().out)
    assert [r["case"] for r in doc["rows"]] == ["rear eccentricity 1 mm"] * 2 + \
        ["front eccentricity 1 mm"] * 2
    model = mc.build_model()
    ref = mc.nonuniformity_comfort(model, mc.Eccentricity(0.001, "rear"), mc.kmh(100.0),
                                   point="z_saddle_ddot")
    assert doc["rows"][1]["a_w_m_s2"] == pytest.approx(ref.a_w, rel=1e-12)
    # the random road by both routes: exact delay and H2 with a Pade delay
    road = mc.random_road_comfort(model, "C", mc.kmh(60.0), "z_saddle_ddot")
    r0 = doc["road"][0]
    assert r0["a_w_m_s2"] == pytest.approx(road.a_w, rel=1e-12)
    assert r0["a_w_all_frequencies_m_s2"] == pytest.approx(road.a_w_unlimited, rel=1e-12)
    assert r0["a_w_h2_pade_m_s2"] == pytest.approx(road.a_w_h2, rel=1e-12)
    assert r0["h2_relative_difference"] == pytest.approx(road.h2_difference, rel=1e-9)
    assert (r0["pade_order"], r0["pade_sections"]) == (road.pade_order, road.pade_sections)
    assert r0["reaction"] == str(road.reaction)


def test_comfort_position_point(capsys):
    assert main(["comfort", "--speed", "80", "--point", "0.3", "--eccentricity", "0.002",
                 "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    ref = mc.nonuniformity_comfort(mc.build_model(), mc.Eccentricity(0.002, "front"),
                                   mc.kmh(80.0), point=0.3)
    assert doc["point"] == 0.3 and doc["rows"][0]["a_w_m_s2"] == pytest.approx(ref.a_w,
                                                                              rel=1e-12)


def test_comfort_speed_range_writes_map(tmp_path, capsys):
    # four speeds: rows[:4] are the first case's, in order, whatever the layout bug (a
    # speed-major table would start 30, 30, ...); each speed costs a random-road H2 row
    out = tmp_path / "map"
    assert main(["comfort", "--speeds", "30:150:4", "--road", "B", "--point", "z_saddle_ddot",
                 "--out", str(out)]) == 0
    capsys.readouterr()
    assert sorted(p.name for p in out.iterdir()) == ["comfort.csv", "comfort_map.png",
                                                     "road.csv"]
    head, rows = _read_csv(out / "comfort.csv")
    assert head[:3] == ["case", "speed_kmh", "frequency_hz"]
    assert {"band_rms_m_s2", "rms_m_s2", "a_w_m_s2", "exposure_h", "band_hz"} <= set(head)
    assert len(rows) == 6 * 4
    assert [float(r[1]) for r in rows[:4]] == pytest.approx(np.linspace(30, 150, 4))
    road_head, road = _read_csv(out / "road.csv")
    assert len(road) == 4
    assert {"a_w_m_s2", "a_w_h2_pade_m_s2", "a_w_all_frequencies_m_s2"} <= set(road_head)
    _no_leftovers(tmp_path)


# ------------------------------------------------------------------- paper
def _fake_report_module(monkeypatch, fake):
    import motocontrol.report as report

    monkeypatch.setattr(report, "reproduce_paper", fake)


def test_paper_wiring(tmp_path, monkeypatch, capsys):
    calls, commands = [], []

    def fake(out_dir, params=None, coupling="paper", *, progress=None, command=None,
             out_name="out_dir"):
        calls.append((Path(out_dir), params, coupling))
        commands.append(command)
        progress(0, 2, "Table 1")
        progress(1, 2, "figures")
        Path(out_dir).mkdir()
        (Path(out_dir) / "report.html").write_text("<html></html>")
        (Path(out_dir) / "report.md").write_text("# report")
        progress(2, 2, "done")
        return types.SimpleNamespace(out_dir=Path(out_dir), files=("report.html", "report.md"))

    _fake_report_module(monkeypatch, fake)
    monkeypatch.chdir(tmp_path)
    assert main(["paper"]) == 0
    cap = capsys.readouterr()
    assert calls == [(Path("motocontrol-paper"), None, "paper")]
    assert "report.html" in cap.out and (tmp_path / "motocontrol-paper" / "report.html").is_file()
    # stderr is not a terminal here: plain progress lines
    assert "[1/2] figures" in cap.err and "\r" not in cap.err
    bike = tmp_path / "bike.toml"
    MotorcycleParameters.paper().replace(c_f=600.0).to_toml(bike)
    assert main(["paper", "--out", "b", "--params", str(bike), "--coupling", "absolute"]) == 0
    assert calls[1][0] == Path("b") and calls[1][1].c_f == 600.0 and calls[1][2] == "absolute"
    # the report quotes the command that regenerates it, with the options used
    assert commands == ["motocontrol paper",
                        f"motocontrol paper --params {bike} --coupling absolute"]


def test_paper_library_error_is_one_line(tmp_path, monkeypatch, capsys):
    def fake(out_dir, params=None, coupling="paper", *, progress=None, command=None,
             out_name="out_dir"):
        progress(0, 3, "Table 1")
        raise ValueError("parameter 'k_r' (rear suspension stiffness) [N/m] must be positive")

    _fake_report_module(monkeypatch, fake)
    out = tmp_path / "paper"
    assert main(["paper", "--out", str(out)]) == 2
    _one_error_line(capsys.readouterr().err.split("\n", 1)[1], "k_r")
    assert not out.exists()


def test_progress_bar_on_a_terminal():
    class Tty:
        def __init__(self):
            self.text = ""

        def isatty(self):
            return True

        def write(self, s):
            self.text += s

        def flush(self):
            pass

    stream = Tty()
    bar = paper_cmd.Progress(stream)
    bar(0, 4, "Table 1")
    bar(2, 4, "Fig 9")
    bar(4, 4, "done")
    bar.close()
    assert stream.text.count("\r") == 3 and stream.text.endswith("\n")
    assert "2/4 Fig 9" in stream.text and "[" + "#" * 24 + "]" in stream.text


# ----------------------------------------------------------- bad input
def _study(tmp_path, text):
    path = tmp_path / "study.toml"
    path.write_text(text)
    return str(path)


BAD_OUT = [
    # (argv, fragment of the one-line message)
    (["frf", "--output", "nope"], "nope"),
    (["frf", "--input", "nope"], "nope"),
    (["frf", "--fmin", "0"], "--fmin"),
    (["frf", "--fmin", "10", "--fmax", "5"], "--fmax"),
    (["frf", "--points", "1"], "--points"),
    (["frf", "--speed", "nan"], "--speed"),
    (["frf", "--delay", "pade"], "--speed"),
    (["frf", "--speed", "80", "--delay", "none"], "--speed"),
    (["frf", "--speed", "80", "--input", "zg_r"], "--input"),
    (["frf", "--pade-order", "4"], "--pade-order"),
    (["frf", "--speed", "80", "--delay", "pade", "--pade-order", "0"], "--pade-order"),
    (["frf", "--params", "missing.toml"], "does not exist"),
    (["simulate", "--speed", "80"], "no excitation"),
    (["simulate", "--eccentricity", "0.002"], "--speed"),
    (["simulate", "--eccentricity", "0.002", "--speed", "0"], "--speed"),
    (["simulate", "--eccentricity", "0.002", "--speed", "80", "--duration", "-1"], "--duration"),
    (["simulate", "--eccentricity", "0.002", "--speed", "80", "--dt", "0.05"], "too coarse"),
    (["simulate", "--eccentricity", "0.002", "--speed", "80", "--dt", "1e-9"], "at most"),
    (["simulate", "--eccentricity", "0.002", "--speed", "80", "--output", "nope"], "nope"),
    (["simulate", "--imbalance", "0.2:left", "--speed", "80"], "wheel"),
    (["simulate", "--imbalance", "heavy", "--speed", "80"], "not a number"),
    (["simulate", "--imbalance", "-0.1", "--speed", "80"], "imbalance mass"),
    (["simulate", "--eccentricity", "0.002:front:1:2", "--speed", "80"], "AMPL_M"),
    (["simulate", "--out-of-roundness", "0.35", "--speed", "80"], "A_M:B_M"),
    (["simulate", "--out-of-roundness", "0.30:0.35", "--speed", "80"], "smaller"),
    (["simulate", "--out-of-roundness", "1.01Q:R", "--speed", "80"], "multiple of the wheel"),
    (["simulate", "--road", "Z", "--speed", "80"], "road_class"),
    (["simulate", "--study", "missing.toml"], "does not exist"),
    (["simulate", "--study", "STUDY:speed_kmh = = 1"], "not valid TOML"),
    (["simulate", "--study", "STUDY:speed = 80"], "unknown key"),
    (["simulate", "--study", "STUDY:[[excitation]]\ntype = 'wobble'"], "unknown type"),
    (["simulate", "--study", "STUDY:[[excitation]]\ntype = 'imbalance'"], "missing key"),
    (["simulate", "--study", "STUDY:[[excitation]]\ntype = 'imbalance'\nmass = 'a lot'"],
     "'mass' (imbalance mass [kg]) must be a number"),
    (["simulate", "--study", "STUDY:[[excitation]]\ntype = 'imbalance'\nmass = 0.1\nside = 1"],
     "unknown key"),
    (["simulate", "--study", "STUDY:speed_kmh = 80\n[[excitation]]\ntype = 'imbalance'\n"
      "mass = 0.1", "--imbalance", "0.1"], "not both"),
    (["simulate", "--study", "STUDY:speed_kmh = -80\n[[excitation]]\ntype = 'imbalance'\n"
      "mass = 0.1"], "speed_kmh"),
    (["comfort", "--speeds", "100:50:3"], "--speeds"),
    (["comfort", "--speeds", "50:100"], "FROM:TO:N"),
    (["comfort", "--speed", "-50"], "--speed"),
    (["comfort", "--point", "nope"], "nope"),
    (["comfort", "--point", "z"], "not an acceleration"),
    (["comfort", "--point", "z_wf_ddot"], "not a sprung-mass acceleration"),
    (["comfort", "--point", "5"], "outside the wheelbase"),
    (["comfort", "--road", "Z"], "--road Z: road_class"),
    (["comfort", "--road", "C", "--point", "0.1"], "--road"),
    (["comfort", "--separate"], "--separate"),
    (["comfort", "--road", "C", "--speed", "80", "--road", "Q"], "road_class"),
    (["comfort", "--study", "STUDY:[[excitation]]\ntype = 'road'\nclass = 'C'"], "periodic"),
    (["comfort", "--eccentricity", "0.002:middle"], "wheel"),
]


@pytest.mark.parametrize("argv,fragment", BAD_OUT,
                         ids=[" ".join(a)[:60] for a, _ in BAD_OUT])
@pytest.mark.parametrize("existing", [False, True], ids=["absent", "empty"])
def test_bad_input_exits_2_and_writes_nothing(tmp_path, monkeypatch, capsys, argv, fragment,
                                              existing):
    monkeypatch.chdir(tmp_path)
    argv = [_study(tmp_path, a[6:]) if a.startswith("STUDY:") else a for a in argv]
    out = tmp_path / "out"
    if existing:
        out.mkdir()
    assert main(argv + ["--out", str(out)]) == 2
    _one_error_line(capsys.readouterr().err, fragment)
    assert (not out.exists()) if not existing else (list(out.iterdir()) == [])
    _no_leftovers(tmp_path)


@pytest.mark.parametrize("command", [
    ["frf"], ["simulate", "--eccentricity", "0.002", "--speed", "80"], ["comfort"], ["paper"]])
def test_out_not_empty_or_a_file(tmp_path, capsys, command):
    full = tmp_path / "full"
    full.mkdir()
    (full / "keep.txt").write_text("mine")
    assert main(command + ["--out", str(full)]) == 2
    _one_error_line(capsys.readouterr().err, "not empty")
    assert [p.name for p in full.iterdir()] == ["keep.txt"]
    afile = tmp_path / "afile"
    afile.write_text("x")
    assert main(command + ["--out", str(afile)]) == 2
    _one_error_line(capsys.readouterr().err, "not a folder")
    assert afile.read_text() == "x"


def test_params_bad_input(tmp_path, capsys):
    assert main(["params", "--template", str(tmp_path / "no" / "dir" / "b.toml")]) == 2
    _one_error_line(capsys.readouterr().err, "does not exist")
    assert main(["params", "--template", str(tmp_path / "b.toml"), "--json"]) == 2
    _one_error_line(capsys.readouterr().err, "--json")
    assert not (tmp_path / "b.toml").exists()
    assert main(["params", "--show", "--params", str(tmp_path / "none.toml")]) == 2
    _one_error_line(capsys.readouterr().err, "does not exist")


@pytest.mark.parametrize("argv", [
    ["frf", "--points", "many"],
    ["frf", "--delay", "sometimes"],
    ["params"],                                   # --show or --template required
    ["comfort", "--speed", "80", "--speeds", "1:2:3"],
    ["simulate", "--bogus"],
    [],
])
def test_usage_errors_exit_2_in_one_line(capsys, argv):
    with pytest.raises(SystemExit) as exc:
        main(argv)
    assert exc.value.code == 2
    err = capsys.readouterr().err
    _one_error_line(err)
    assert "--help" in err


@pytest.mark.parametrize("command", ["modes", "params", "frf", "simulate", "comfort", "paper"])
def test_help_shows_examples(capsys, command):
    with pytest.raises(SystemExit) as exc:
        main([command, "--help"])
    assert exc.value.code == 0
    out = capsys.readouterr().out
    assert "examples:" in out and f"\n  motocontrol {command}" in out


def test_top_level_help_lists_commands(capsys):
    with pytest.raises(SystemExit):
        main(["--help"])
    out = capsys.readouterr().out
    for command in ("modes", "params", "frf", "simulate", "comfort", "paper"):
        assert command in out


def test_console_script_bad_input_subprocess(tmp_path):
    script = Path(sys.executable).with_name("motocontrol")
    cmd = [str(script)] if script.exists() else [sys.executable, "-m", "motocontrol"]
    out = tmp_path / "out"
    res = subprocess.run(cmd + ["simulate", "--imbalance", "0.2:left", "--speed", "80",
                                "--out", str(out)], capture_output=True, text=True,
                         env={**os.environ, "MPLBACKEND": "Agg"})
    assert res.returncode == 2 and res.stdout == ""
    _one_error_line(res.stderr, "wheel must be 'front' or 'rear'")
    assert not out.exists()


# ------------------------------------------------------- new-user review
def test_rerun_into_the_same_folder_says_what_to_do(tmp_path, monkeypatch, capsys):
    """The README's first command run twice: refused (never overwritten), and told how."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "motocontrol-paper").mkdir()
    (tmp_path / "motocontrol-paper" / "report.html").write_text("first run")
    assert main(["paper"]) == 2
    _one_error_line(capsys.readouterr().err, "motocontrol-paper", "not empty",
                    "delete it", "--out DIR")
    assert (tmp_path / "motocontrol-paper" / "report.html").read_text() == "first run"


def test_params_that_is_a_folder_is_one_clear_line(tmp_path, capsys):
    assert main(["modes", "--params", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    _one_error_line(err, "--params", "is a folder", "parameter file")
    assert "Errno" not in err


def test_error_messages_round_float_noise(tmp_path, capsys):
    # x_saddle beyond the wheelbase: the limit p - b is 0.87255 m, not 0.8725499999999999
    path = tmp_path / "bike.toml"
    MotorcycleParameters.paper().to_toml(path)
    path.write_text(path.read_text().replace("x_saddle = 0.0", "x_saddle = 5.0"))
    assert main(["modes", "--params", str(path)]) == 2
    err = capsys.readouterr().err
    _one_error_line(err, "x_saddle", "[m]", "0.87255 m")
    assert "99999" not in err
    assert cli_errors.tidy_numbers("p - b = 0.8725499999999999 m, got 5.0, k 1e-07") == \
        "p - b = 0.87255 m, got 5.0, k 1e-07"


def test_params_show_names_its_source_and_fits_100_columns(capsys):
    assert main(["params", "--show", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["source"] and "Pirelli" in doc["source"]
    assert doc["file"].endswith("pirelli_paper.toml")
    assert main(["params", "--show"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert max(len(line) for line in lines) <= 100
    rule = next(line for line in lines if set(line) == {"-"})
    assert len(rule) == max(len(line) for line in lines[1:])  # as wide as the table
    for name in mc.PARAMETER_INFO:  # every parameter still listed
        assert any(line.split()[:1] == [name] for line in lines), name


def test_ctrl_c_exits_130_in_one_line(monkeypatch, capsys):
    def interrupted(args):
        raise KeyboardInterrupt

    monkeypatch.setattr(modes_cmd, "run", interrupted)
    assert main(["modes"]) == 130
    _one_line = capsys.readouterr().err.strip().splitlines()
    assert _one_line == ["motocontrol: interrupted"]

    def interrupted_parse(*args, **kwargs):  # also while the parser is being built
        raise KeyboardInterrupt

    monkeypatch.setattr(cli_parser, "build_parser", interrupted_parse)
    assert main(["modes"]) == 130
    assert "Traceback" not in capsys.readouterr().err


def test_comfort_speeds_are_a_count_and_print_sensibly(capsys):
    assert main(["comfort", "--speeds", "20:160:50"]) == 0
    out = capsys.readouterr().out
    assert "50 speeds from 20.0 to 160.0 km/h, every 2.857 km/h" in out
    assert "22.9" in out and "22.8571" not in out and "102.857" not in out
    assert main(["comfort", "--speeds", "20:160:15"]) == 0
    rows = [line.split() for line in capsys.readouterr().out.splitlines()
            if line.startswith("m_imb 100 g")]
    assert [r[3] for r in rows] == [f"{v}" for v in range(20, 161, 10)]
    assert comfort_cmd.speed_texts([20, 22.5, 25]) == ["20.0", "22.5", "25.0"]
    with pytest.raises(SystemExit):
        main(["comfort", "--help"])
    help_text = " ".join(capsys.readouterr().out.split())
    assert "FROM:TO:N" in help_text and "N is a count, not a step" in help_text


def test_comfort_road_text_shows_both_routes(capsys):
    assert main(["comfort", "--speed", "80", "--road", "C", "--eccentricity", "0.002"]) == 0
    out = capsys.readouterr().out
    road = mc.random_road_comfort(mc.build_model(), "C", mc.kmh(80.0), "z_ddot")
    assert "H2 / Pade" in out and "exact" in out
    line = next(ln for ln in out.splitlines() if ln.strip().startswith("80 ") and "x" in ln)
    assert f"{road.a_w:.4f}" in line and f"{road.a_w_h2:.4f}" in line
    assert f"{road.pade_order} x {road.pade_sections}" in line


# ------------------------------------------------- review: clear, short errors
def test_point_error_lists_only_the_valid_points(capsys):
    model = mc.build_model()
    assert main(["comfort", "--point", "bogus"]) == 2
    err = capsys.readouterr().err
    _one_error_line(err, "--point bogus", "z_ddot, z_saddle_ddot, z_susp_r_ddot, z_susp_f_ddot")
    # the wheelbase limits [-b, p - b] in metres, from the parameter set
    p, b = model.params.p, model.params.b
    assert f"{-b:.4g} m (rear axle)" in err and f"{p - b:.4g} m (front axle)" in err
    assert "phi_wr" not in err and "F_tire_r" not in err  # not every output of the model


@pytest.mark.parametrize("argv, fragment, helps", [
    (["--bogus"], "unknown option --bogus", "'motocontrol --help'"),
    (["paper", "--bogus"], "unknown option --bogus", "'motocontrol paper --help'"),
    (["comfort", "--speed", "80", "--nope", "1"], "unknown option --nope",
     "'motocontrol comfort --help'"),
    (["modes", "extra"], "unexpected argument extra", "'motocontrol modes --help'"),
    ([], "no COMMAND given", "'motocontrol --help'"),
])
def test_unknown_options_are_named_with_the_right_help(capsys, argv, fragment, helps):
    with pytest.raises(SystemExit) as exc:
        main(argv)
    assert exc.value.code == 2
    _one_error_line(capsys.readouterr().err, fragment, helps)


@pytest.mark.parametrize("command", [
    ["frf"], ["simulate", "--eccentricity", "0.002", "--speed", "80"], ["comfort"], ["paper"]])
def test_out_under_a_file_is_one_clear_line(tmp_path, capsys, command):
    base = tmp_path / "base.toml"
    base.write_text("x")
    assert main(command + ["--out", str(base / "sub")]) == 2
    err = capsys.readouterr().err
    _one_error_line(err, f"--out {base / 'sub'}", f"{base} is a file, not a folder")
    assert "File exists" not in err and "Not a directory" not in err
    assert base.read_text() == "x" and [p.name for p in tmp_path.iterdir()] == ["base.toml"]


def test_paper_with_an_excitation_outside_the_bands():
    # R_f = 0.06 m: the out-of-roundness of the 80 km/h claim is at 2 U/(2 pi R_f) = 118 Hz,
    # outside the 1-80 Hz of ISO 2631:1978. It used to crash (ZeroDivisionError, exit 1).
    # Every stage of `motocontrol paper` but the file writing (which the paper_run
    # fixture and test_paper_wiring cover): the study, each figure, the report text.
    import io

    import matplotlib.pyplot as plt

    from motocontrol.paper import PAPER_FIGURES, paper_figure, paper_study
    from motocontrol.report import document_blocks, to_markdown

    study = paper_study(MotorcycleParameters.paper().replace(R_f=0.06))
    assert "Fig 9" in PAPER_FIGURES
    for name in PAPER_FIGURES:  # each figure made from the study
        fig = paper_figure(study, name).figure
        if name == "Fig 9":  # the one whose points the band limits decide: laid out and
            # drawn as saving does (savefig draws on an Agg canvas; the figure's own is
            # matplotlib's base canvas, whose draw() does nothing), at a low resolution
            fig.savefig(io.BytesIO(), format="png", dpi=30)
        plt.close(fig)
    md = to_markdown(document_blocks(study, ["report.md"], "motocontrol paper --params FILE"))
    assert "outside the 1-80 Hz range of ISO 2631:1978" in md
    assert "[a_f 1.01 R_f at 80 km/h]" in md


# ------------------------------------------------------ start-up and Ctrl-C
HEAVY = ("numpy", "control", "scipy", "matplotlib")


@pytest.mark.parametrize("argv", [["--help"]] + [[c, "--help"] for c in (
    "modes", "params", "frf", "simulate", "comfort", "paper")], ids=" ".join)
def test_help_imports_nothing_heavy(argv):
    code = ("import sys\nfrom motocontrol.cli import main\n"
            f"try:\n    main({argv!r})\nexcept SystemExit:\n    pass\n"
            f"print(sorted(m for m in {HEAVY!r} if m in sys.modules), file=sys.stderr)")
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True)
    assert "usage: motocontrol" in res.stdout
    assert res.stderr.strip().splitlines()[-1] == "[]"


def _interrupt_after(module, argv):
    """Run the command, send SIGINT as soon as ``module`` has been imported."""
    import signal

    env = {**os.environ, "PYTHONPROFILEIMPORTTIME": "1", "MPLBACKEND": "Agg"}
    proc = subprocess.Popen([sys.executable, "-m", "motocontrol", *argv], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    seen = []
    for line in proc.stderr:
        seen.append(line)
        if line.startswith("import time:") and line.split("|")[-1].strip() == module:
            proc.send_signal(signal.SIGINT)
            break
    else:
        proc.wait(60)
        pytest.fail(f"{module} was never imported:\n{''.join(seen)}")
    out, err = proc.communicate(timeout=60)
    lines = [ln for ln in (''.join(seen) + err).splitlines()
             if not ln.startswith("import time:")]
    return proc.returncode, lines


@pytest.mark.parametrize("module", ["motocontrol.cli", "motocontrol.cli.parser", "numpy"])
def test_ctrl_c_at_start_up_is_one_line_in_a_real_process(tmp_path, module):
    # motocontrol.cli: before the command modules load; motocontrol.cli.parser: before
    # the command runs; numpy: while the command imports python-control
    rc, lines = _interrupt_after(module, ["modes"])
    assert rc == 130 and lines == ["motocontrol: interrupted"], lines


def test_ctrl_c_with_out_leaves_nothing(tmp_path):
    out = tmp_path / "out"
    rc, lines = _interrupt_after("numpy", ["frf", "--out", str(out)])
    assert rc == 130 and lines == [f"motocontrol: interrupted; nothing was written to --out "
                                   f"{out}"], lines
    assert list(tmp_path.iterdir()) == []


def test_choices_come_from_the_library_and_suggest(capsys):
    from motocontrol.model import COUPLINGS
    from motocontrol.standards import ISO2631_1978_KINDS, WEIGHTING_NAMES

    parser = cli_parser.build_parser()
    helps = {(name, a.dest): " ".join(a.help.split()) for name, p in parser.commands.items()
             for a in p._actions}
    for value in COUPLINGS:
        assert f"'{value}'" in helps["modes", "coupling"]
    for value in ISO2631_1978_KINDS:
        assert value in helps["comfort", "boundary"]
    for value in WEIGHTING_NAMES:
        assert value in helps["comfort", "weighting"]
    with pytest.raises(SystemExit) as exc:
        main(["modes", "--coupling", "absolut"])
    assert exc.value.code == 2
    _one_error_line(capsys.readouterr().err, "unknown coupling 'absolut'",
                    "did you mean 'absolute'", "'motocontrol modes --help'")
    with pytest.raises(SystemExit):
        main(["comfort", "--weighting", "wk"])
    _one_error_line(capsys.readouterr().err, "did you mean 'Wk'")


@pytest.mark.parametrize("argv, fragment", [
    (["frf", "--output", "z_sadle_ddot"], "did you mean 'z_saddle_ddot'"),
    (["frf", "--input", "zg_F"], "did you mean 'zg_f'"),
    (["simulate", "--eccentricity", "0.002", "--speed", "80", "--output", "z_dot_dot"],
     "did you mean"),
    (["comfort", "--point", "z_sadle_ddot"], "did you mean 'z_saddle_ddot'"),
])
def test_unknown_names_suggest_close_ones(capsys, argv, fragment):
    assert main(argv) == 2
    err = capsys.readouterr().err
    _one_error_line(err, fragment)
    assert "phi_wr" not in err  # not the whole list of outputs


def test_long_work_shows_progress(monkeypatch, capsys, tmp_path):
    # the regression: 10 000 speeds ran 78 s in silence; the bound is lowered here
    # so that a short run counts as long
    from motocontrol.cli import comfort as cli_comfort

    monkeypatch.setattr(cli_comfort, "_PROGRESS_CASE_SPEEDS", 10)
    assert main(["comfort", "--speeds", "40:120:9"]) == 0
    err = capsys.readouterr().err.splitlines()
    assert err[0] == "motocontrol comfort: [0/6] case 'm_imb 100 g' at 9 speeds"
    assert err[-1] == "motocontrol comfort: [6/6] comfort map done"
    # a study file: one line as each study starts
    path = tmp_path / "s.toml"
    path.write_text("[speeds]\nkmh = [60.0, 90.0]\n[tolerance]\n[mounting]\nwheel = \"front\"\n"
                    "imbalance_kg = 0.05\nrunout_m = 0.0005\nn_angles = 16\n", encoding="utf-8")
    assert main(["study", str(path), "--out", str(tmp_path / "o")]) == 0
    err = capsys.readouterr().err.splitlines()
    assert err == ["motocontrol study: [0/2] tolerance (study 1 of 2)",
                   "motocontrol study: [1/2] mounting (study 2 of 2)",
                   "motocontrol study: [2/2] studies done"], err


# ------------------------------------------------------- comfort at the rider
def test_comfort_handlebar_is_hand_arm_vibration(capsys):
    # Reference: mc.ride.handlebar_vibration (Wh, both grip axes, Directive 2002/44/EC)
    assert main(["comfort", "--point", "handlebar", "--speed", "100", "--imbalance", "0.2",
                 "--hours", "2", "--road", "C", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert (doc["point"], doc["weighting"], doc["rider"], doc["axes"]) == (
        "handlebar", "Wh", "rigid", ["x", "z"])
    ref = mc.ride.handlebar_vibration(mc.build_model(), mc.MassImbalance(0.2, "front"),
                                      [mc.kmh(100)], hours=2.0)
    row = doc["rows"][0]
    assert row["a_hv_m_s2"] == pytest.approx(ref.a_hv[0, 0], rel=1e-12)
    assert row["hours_to_action_h"] == pytest.approx(ref.hours_to_action[0][0], rel=1e-12)
    # the road's Wh value covers the ISO 8608 band only: 0.011-2.83 cycles/m at U
    road = doc["road"][0]
    assert road["band_hi_hz"] == pytest.approx(2.83 * mc.kmh(100), rel=1e-12)
    r = mc.road_response(mc.build_model(), "C", mc.kmh(100), ["z_handlebar_ddot"],
                         weighting="Wh")
    assert road["a_hz_m_s2"] == pytest.approx(r["z_handlebar_ddot"], rel=1e-12)
    assert main(["comfort", "--point", "handlebar", "--speed", "100", "--imbalance",
                 "0.2"]) == 0
    out = capsys.readouterr().out
    assert "ISO 5349-1" in out and "no lateral axis" in out and "comfort reaction" not in out


def test_comfort_head_implies_the_biodynamic_rider(capsys):
    assert main(["comfort", "--point", "head", "--speed", "80", "--eccentricity", "0.002",
                 "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["rider"] == "biodynamic" and doc["point"] == "z_head_ddot"
    ref = mc.nonuniformity_comfort(mc.build_model(rider="biodynamic"),
                                   mc.Eccentricity(0.002, "front"), mc.kmh(80),
                                   point="z_head_ddot")
    assert doc["rows"][0]["a_w_m_s2"] == pytest.approx(ref.a_w, rel=1e-12)


@pytest.mark.parametrize("argv, match", [
    (["--point", "head", "--rider", "rigid"], "--rider biodynamic"),
    (["--point", "seat", "--rider", "none"], "no seat pan"),
    (["--point", "handlebar", "--weighting", "Wk"], "Wh (ISO 5349-1)"),
    (["--point", "handlebar", "--hours", "-1"], "--hours -1: the daily riding time [h]"),
    (["--point", "handlebar", "--hours", "25"], "between 0 and 24"),
    (["--point", "seat", "--hours", "5"], "give it with --point handlebar"),
    (["--point", "hed"], "head"),
])
def test_comfort_rider_points_refused(argv, match, capsys):
    assert main(["comfort", "--speed", "80", *argv]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and match in err


def test_comfort_at_the_head_says_the_verdicts_are_a_comparison(capsys):
    assert main(["comfort", "--speed", "80", "--point", "head", "--eccentricity", "0.002"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0] == "the model: --rider biodynamic (implied by --point head)"
    assert "applied for comparison only: ISO 2631 defines them at the seat surface" in out[1]
