"""Simulator: reset()/step() one control period at a time, the same flight as simulate()."""

import numpy as np
import pytest

import tiltwing
from test_simulate import GAINS, python_pd


def test_reset_and_step_convention(scenario, planned):
    sim = tiltwing.Simulator(scenario, planned)
    with pytest.raises(RuntimeError, match="reset"):
        sim.step(0.0, 0.0)
    state, info = sim.reset(seed=3)
    assert state["t"] == pytest.approx(planned.t[0])
    assert state["alt"] == pytest.approx(planned.alt[0])
    assert set(state) >= {"t", "x", "alt", "vx", "vz", "V", "gamma", "theta", "iw", "theta_rate", "iw_rate"}
    assert set(info["reference"]) >= {"x", "alt", "V", "iw", "T", "M"}
    assert sim.control_period == pytest.approx(1 / scenario.control_rate_hz)
    t0 = sim.time
    ref = info["reference"]
    state, reward, terminated, truncated, info = sim.step(ref["T"], ref["M"])
    assert sim.time == pytest.approx(t0 + sim.control_period)
    assert reward <= 0 and not terminated and not truncated and not sim.done
    assert sim.result is None


def test_stepped_flight_equals_simulate(scenario, planned):
    control = python_pd(GAINS)
    whole = tiltwing.simulate(scenario, planned, controller=control)
    sim = tiltwing.Simulator(scenario, planned)
    state, info = sim.reset()
    steps = 0
    while True:
        state, reward, terminated, truncated, info = sim.step(*control(state["t"], state, info["reference"]))
        steps += 1
        if terminated or truncated:
            break
    assert truncated and not terminated and info["status"] == "ok"
    assert steps == pytest.approx((planned.t[-1] - planned.t[0]) * scenario.control_rate_hz, abs=2)
    stepped = sim.result
    assert stepped.ok and len(stepped.log) == len(whole.log)
    # to the bit, but for the last row's inputs: the final tick's command is the previous one, held
    for name in tiltwing.SimLog.columns:
        np.testing.assert_array_equal(getattr(stepped.log, name)[:-1], getattr(whole.log, name)[:-1], err_msg=name)
    for name in ("t", "x", "alt", "theta", "iw", "x_ref", "alt_ref", "v_ref", "iw_ref"):
        assert getattr(stepped.log, name)[-1] == getattr(whole.log, name)[-1], name
    assert stepped.log.thrust[-1] == stepped.log.thrust[-2]
    with pytest.raises(RuntimeError, match="ended"):
        sim.step(0.0, 0.0)
    # a new episode starts from the plan's first state again, and a flight may be left unfinished
    state, _ = sim.reset()
    assert state["t"] == pytest.approx(planned.t[0]) and sim.result is None
    sim.step(0.0, 0.0)
    del sim


def test_no_thrust_falls(scenario, planned):
    sim = tiltwing.Simulator(scenario, planned)
    state, _ = sim.reset()
    alt0 = state["alt"]
    for _ in range(50):
        state, reward, terminated, truncated, _ = sim.step(0.0, 0.0)
    # half a second of free fall from hover: about g t^2 / 2 = 1.2 m
    assert alt0 - state["alt"] == pytest.approx(9.81 * 0.5**2 / 2, rel=0.2)
    assert reward < -1
