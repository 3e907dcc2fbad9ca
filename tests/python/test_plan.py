"""plan(): NumPy columns without copies, in SI units, consistent with each other and with plan.csv."""

import csv
import math

import numpy as np
import pytest

import tiltwing


def test_columns_have_one_shape(planned):
    n = len(planned)
    assert n > 100
    for name in tiltwing.Plan.columns:
        col = getattr(planned, name)
        assert isinstance(col, np.ndarray), name
        assert col.dtype == np.float64 and col.shape == (n,), name


def test_columns_are_read_only_views_of_the_plan(planned):
    t = planned.t
    assert t.base is planned  # the Plan owns the memory: no copy
    assert not t.flags.writeable
    with pytest.raises(ValueError):
        t[0] = 1


def test_units_and_consistency(planned, scenario):
    t, s, v = planned.t, planned.s, planned.v
    assert np.all(np.diff(t) > 0)
    assert np.all(np.diff(s) > 0)
    # V in m/s: the mean speed over each step is ds/dt, within the planner's few per cent
    ds_dt = np.diff(s) / np.diff(t)
    v_mid = 0.5 * (v[1:] + v[:-1])
    dt = np.diff(t)
    assert np.sum(np.abs(ds_dt - v_mid) / np.maximum(ds_dt, v_mid) * dt) / (t[-1] - t[0]) < 0.03
    assert v[0] == pytest.approx(scenario.boundary["V0_mps"], abs=0.01)
    assert v[-1] == pytest.approx(scenario.boundary["Vf_mps"], abs=0.05)
    # angles in radians; altitude up: a level path stays within the refinement's 5 m band
    assert planned.iw[0] == pytest.approx(math.radians(scenario.boundary["iw0_deg"]), abs=1e-3)
    assert np.max(np.abs(planned.alt - planned.alt[0])) <= 5.0 + 1e-6
    assert np.all(planned.thrust >= 0)


def test_summary_is_the_planner_section(planned):
    summary = planned.summary
    for key in ("status", "objective", "p1_objective", "residuals", "stages", "duration_s"):
        assert key in summary, key
    assert summary["status"] in ("solved", "inaccurate")
    assert summary["stages"]["refinement"]["objective"] == summary["objective"]
    assert summary["duration_s"] == pytest.approx(planned.t[-1] - planned.t[0], rel=1e-6)
    assert set(summary["residuals"]) >= {"accel_rms_g", "normal_rms_g", "torque_rms"}


def test_csv_round_trip(planned, tmp_path):
    path = tmp_path / "plan.csv"
    planned.write_csv(str(path))
    with open(path) as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == len(planned)
    # plan.csv writes degrees: an independent read of the file, column by column
    iw_deg = np.array([float(r["iw_deg"]) for r in rows])
    np.testing.assert_allclose(np.radians(iw_deg), planned.iw, atol=1e-6)
    np.testing.assert_allclose([float(r["V_mps"]) for r in rows], planned.v, rtol=1e-6)
    again = tiltwing.read_plan(str(path))
    np.testing.assert_allclose(again.t, planned.t, rtol=1e-9)
    assert again.summary is None


def test_bad_plan_file(tmp_path):
    path = tmp_path / "plan.csv"
    path.write_text("s_m,t_s\n0,0\n")
    with pytest.raises(tiltwing.PlanFileError, match="plan.csv"):
        tiltwing.read_plan(str(path))
