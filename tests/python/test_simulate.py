"""simulate(): built-in controllers by name, Python callables, and a Python PD controller against the
same law compiled in C (examples/c_controller/pd_controller.c, loaded as a plugin)."""

import math
import os

import numpy as np
import pytest

import tiltwing
from conftest import scenario_text

GAINS = {"kp_alt": 320.0, "kd_alt": 640.0, "kp_iw": 480.0, "kd_iw": 310.0}  # not the plugin's defaults


def python_pd(gains):
    """The plugin's law, written again: plan feed-forward plus PD on altitude and tiltwing angle."""

    def control(t, s, r):
        thrust = r["T"] + gains["kp_alt"] * (r["alt"] - s["alt"]) + gains["kd_alt"] * (r["vz"] - s["vz"])
        torque = r["M"] + gains["kp_iw"] * (r["iw"] - s["iw"]) + gains["kd_iw"] * (r["iw_rate"] - s["iw_rate"])
        return thrust, torque

    return control


@pytest.fixture(scope="module")
def plugin_scenario(tmp_path_factory):
    settings = ", ".join(f"{k}: {v}" for k, v in GAINS.items())
    text = scenario_text(("\ncontroller:\n  type: tvlqr\n",
                          f"\ncontroller:\n  type: plugin\n  library: {os.environ['TILTWING_PD_PLUGIN']}\n"
                          f"  settings: {{{settings}}}\n"))
    path = tmp_path_factory.mktemp("plugin") / "forward_ci_plugin.yaml"
    path.write_text(text)
    return tiltwing.load_scenario(str(path))


@pytest.fixture(scope="module")
def plugin_flight(plugin_scenario, planned):
    return tiltwing.simulate(plugin_scenario, planned)


def test_python_pd_flies_the_c_plugins_trajectory(plugin_scenario, planned, plugin_flight):
    py = tiltwing.simulate(plugin_scenario, planned, controller=python_pd(GAINS))
    assert plugin_flight.ok and py.ok, (plugin_flight.message, py.message)
    assert plugin_flight.metrics["controller"] == "plugin"
    assert py.metrics["controller"] == "python"
    assert len(py.log) == len(plugin_flight.log) > 1000
    for name in tiltwing.SimLog.columns:
        a, b = getattr(py.log, name), getattr(plugin_flight.log, name)
        np.testing.assert_allclose(a, b, rtol=0, atol=1e-9 * max(1.0, np.max(np.abs(b))), err_msg=name)
    assert py.metrics["max_alt_dev_m"] == pytest.approx(plugin_flight.metrics["max_alt_dev_m"], abs=1e-9)


def test_the_comparison_is_sensitive_to_the_law(plugin_scenario, planned, plugin_flight):
    # other gains give another trajectory, and no feedback a far worse one: the match above is not vacuous
    other = dict(GAINS, kp_alt=2 * GAINS["kp_alt"])
    py = tiltwing.simulate(plugin_scenario, planned, controller=python_pd(other))
    assert np.max(np.abs(py.log.alt - plugin_flight.log.alt)) > 1e-4
    open_loop = tiltwing.simulate(plugin_scenario, planned, controller="open_loop")
    assert plugin_flight.metrics["max_alt_dev_m"] < 0.1 * open_loop.metrics["max_alt_dev_m"]


def test_feed_forward_in_python_is_the_open_loop(scenario, planned):
    # the reference handed to a callable is the one the C++ open_loop controller replays
    py = tiltwing.simulate(scenario, planned, controller=lambda t, s, r: (r["T"], r["M"]))
    cpp = tiltwing.simulate(scenario, planned, controller="open_loop")
    for name in tiltwing.SimLog.columns:
        np.testing.assert_array_equal(getattr(py.log, name), getattr(cpp.log, name), err_msg=name)


def test_log_columns_and_units(scenario, planned):
    r = tiltwing.simulate(scenario, planned, controller="tvlqr")
    assert r.ok and r.status == "ok" and r.message == ""
    log = r.log
    n = len(log)
    for name in tiltwing.SimLog.columns:
        col = getattr(log, name)
        assert col.shape == (n,) and not col.flags.writeable, name
    assert log.t.base is log
    # the log's fixed rate, from the start of the plan to its end
    np.testing.assert_allclose(np.diff(log.t), 1 / scenario.log_hz, rtol=1e-9)
    assert log.t[0] == pytest.approx(planned.t[0])
    assert log.t[-1] >= planned.t[-1] - 1e-9
    # V in m/s and gamma in rad relative to the air: calm here, so V (cos, sin) gamma is dx/dt, dalt/dt
    mid = slice(n // 4, 3 * n // 4)
    np.testing.assert_allclose(np.gradient(log.x, log.t)[mid], (log.v * np.cos(log.gamma))[mid], atol=0.05)
    np.testing.assert_allclose(np.gradient(log.alt, log.t)[mid], (log.v * np.sin(log.gamma))[mid], atol=0.05)
    assert r.metrics["max_alt_dev_m"] < 5
    assert r.metrics["controller"] == "tvlqr"


def test_controller_errors(scenario, planned):
    with pytest.raises(ValueError, match="unknown controller 'pid'.*open_loop"):
        tiltwing.simulate(scenario, planned, controller="pid")
    with pytest.raises(ValueError, match="needs a library"):
        tiltwing.simulate(scenario, planned, controller="plugin")
    with pytest.raises(TypeError, match="controller must be"):
        tiltwing.simulate(scenario, planned, controller=42)
    with pytest.raises(ValueError, match=r"non-finite T \(nan\) at t = 0.000 s"):
        tiltwing.simulate(scenario, planned, controller=lambda t, s, r: (math.nan, 0.0))
    with pytest.raises(TypeError, match=r"must return \(T, M\)"):
        tiltwing.simulate(scenario, planned, controller=lambda t, s, r: 1.0)

    def failing(t, s, r):
        if t > 1:
            raise ZeroDivisionError("from the controller")
        return r["T"], r["M"]

    with pytest.raises(ZeroDivisionError, match="from the controller"):
        tiltwing.simulate(scenario, planned, controller=failing)


def test_plan_of_another_scenario_is_refused(planned):
    other = tiltwing.parse_scenario(scenario_text(("  Vf_mps: 40\n", "  Vf_mps: 35\n")), "other.yaml")
    with pytest.raises(tiltwing.PlanFileError, match="does not match scenario other.yaml.*Vf_mps"):
        tiltwing.simulate(other, planned)
