"""render(), figures() and batch(): the CLI's video, figure and Monte Carlo stages from Python."""

import csv
import os
import re
import subprocess

import numpy as np
import pytest

import tiltwing
from conftest import scenario_text

BATCH_SECTION = """
batch:
  samples: 3
  seed: 7
  controllers: [open_loop, tvlqr]
  gust:
    amplitude_mps: {uniform: [1, 5]}
    start_m: {uniform: [0, 150]}
    direction_deg: {choice: [-90, 90]}
  perturb:
    mass: {uniform_pct: 10}
"""


def test_render_writes_a_short_video(scenario, planned, tmp_path):
    flight = tiltwing.simulate(scenario, planned, controller="open_loop")
    path = tmp_path / "clip.mp4"
    report = tiltwing.render(scenario, planned, flight, str(path), width=320, height=240, fps=10, speed=4,
                             max_duration_s=1)
    assert path.stat().st_size > 1000
    assert report["path"] == str(path)
    # a second of video at 10 frames per second, both ends included
    assert report["frames"] in (10, 11) and report["duration_s"] == pytest.approx(1, abs=0.11)
    assert report["width"] == 320 and report["playback_speed"] == 4
    with pytest.raises(tiltwing.ScenarioError, match="render.width"):
        tiltwing.render(scenario, planned, flight, str(tmp_path / "bad.mp4"), width=7)


def test_figures_are_written(scenario, planned, tmp_path):
    flight = tiltwing.simulate(scenario, planned, controller="open_loop")
    written = tiltwing.figures(scenario, planned, flight, str(tmp_path / "figures"))
    names = sorted(os.path.basename(p) for p in written)
    assert "sim_vs_plan.png" in names and "fig3_time_histories.png" in names
    for p in written:
        with open(p, "rb") as f:
            assert f.read(8) == b"\x89PNG\r\n\x1a\n", p


def test_batch_matches_the_clis_batch(planned, tmp_path):
    scenario_file = tmp_path / "forward_ci_batch.yaml"
    scenario_file.write_text(scenario_text() + BATCH_SECTION)
    sc = tiltwing.load_scenario(str(scenario_file))
    plan_csv = tmp_path / "plan.csv"
    planned.write_csv(str(plan_csv))
    plan = tiltwing.read_plan(str(plan_csv))  # the plan the CLI reads, to the bit

    b = tiltwing.batch(sc, plan, threads=2)
    assert b.controllers == ["open_loop", "tvlqr"]
    runs = b.samples
    for name in b.controllers:
        assert runs[name]["max_alt_dev_m"].shape == (3,)
        assert runs[name]["failed"].dtype == np.bool_
    assert np.mean(runs["tvlqr"]["max_alt_dev_m"]) < np.mean(runs["open_loop"]["max_alt_dev_m"])
    assert b.summary["samples"] == 3 and b.comparison.startswith("| | open_loop | tvlqr |")

    out = tmp_path / "cli"
    cli = subprocess.run([os.environ["TILTWING_BINARY"], "batch", str(scenario_file), "--plan", str(plan_csv),
                          "--out", str(out), "--threads", "2", "--no-figures"], capture_output=True, text=True)
    assert cli.returncode == 0, cli.stderr
    with open(out / "batch.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 6
    for row in rows:
        i = int(row["sample"])
        mine = runs[row["controller"]]
        assert mine["status"][i] == row["status"]
        assert mine["max_alt_dev_m"][i] == pytest.approx(float(row["max_alt_dev_m"]), rel=1e-6)
        assert mine["energy_J"][i] == pytest.approx(float(row["energy_J"]), rel=1e-6)

    # the report page: the same failure table as the CLI's report.html of the same batch
    b.write_report(str(tmp_path / "report.html"))
    def failure_rows(path):
        with open(path, encoding="utf-8") as f:
            page = f.read()
        assert page.startswith("<!DOCTYPE html>") and "</html>" in page
        return re.findall(r"<tr class=\"rate\"><th>failure rate</th>.*?</tr>", page)
    mine_rows = failure_rows(tmp_path / "report.html")
    assert mine_rows and mine_rows == failure_rows(out / "report.html")


def test_batch_needs_a_batch_section(scenario, planned):
    with pytest.raises(tiltwing.ScenarioError, match="needs a 'batch:' section"):
        tiltwing.batch(scenario, planned)
    with pytest.raises(ValueError, match="unknown controller 'lqg'"):
        tiltwing.batch(tiltwing.parse_scenario(scenario_text() + BATCH_SECTION, "b.yaml"), planned,
                       controllers=["lqg"])
