"""load_scenario: the settings as an object, and errors as ScenarioError with the CLI's message."""

import os
import subprocess

import pytest

import tiltwing
from conftest import FORWARD_CI, scenario_text


def test_settings_are_read(scenario):
    assert scenario.name == "forward_ci"
    assert scenario.file == str(FORWARD_CI)
    assert scenario.boundary["V0_mps"] == 0.5
    assert scenario.boundary["Vf_mps"] == 40
    assert scenario.boundary["iw0_deg"] == pytest.approx(75)
    assert scenario.controller == "tvlqr"
    assert scenario.aircraft.endswith("models/vahana.xml")
    assert scenario.wind == "calm" and not scenario.has_batch


def bad_file(tmp_path):
    # a number spelt as a word, on a line whose number the test knows
    text = scenario_text(("  Vf_mps: 40\n", "  Vf_mps: fast\n"))
    line = text.splitlines().index("  Vf_mps: fast") + 1
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    return path, line


def test_bad_value_names_file_line_and_key(tmp_path):
    path, line = bad_file(tmp_path)
    with pytest.raises(tiltwing.ScenarioError) as e:
        tiltwing.load_scenario(str(path))
    assert isinstance(e.value, ValueError)
    assert f"{path}:{line}" in str(e.value)
    assert "boundary.Vf_mps" in str(e.value)


def test_message_is_the_clis(tmp_path):
    path, _ = bad_file(tmp_path)
    with pytest.raises(tiltwing.ScenarioError) as e:
        tiltwing.load_scenario(str(path))
    cli = subprocess.run([os.environ["TILTWING_BINARY"], "plan", str(path), "--out", str(tmp_path / "out")],
                         capture_output=True, text=True)
    assert cli.returncode == 2
    assert str(e.value) in cli.stderr


def test_unknown_key_from_text():
    text = scenario_text(("  gamma0_deg: 0\n", "  gamma0_deg: 0\n  V_final: 3\n"))
    line = text.splitlines().index("  V_final: 3") + 1
    with pytest.raises(tiltwing.ScenarioError, match=f"inline.yaml:{line}.*unknown key 'boundary.V_final'"):
        tiltwing.parse_scenario(text, "inline.yaml")


def test_missing_file():
    with pytest.raises(tiltwing.ScenarioError, match="no_such.yaml"):
        tiltwing.load_scenario("no_such.yaml")
