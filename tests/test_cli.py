"""The motocontrol command line."""

import json
import subprocess
import sys

import pytest

from motocontrol import MotorcycleParameters
from motocontrol.cli import main
from motocontrol.paper import TABLE_1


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
