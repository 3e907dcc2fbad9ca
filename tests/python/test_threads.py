"""The long C++ work releases the GIL; Ctrl-C (SIGINT) stops it cleanly and raises KeyboardInterrupt,
and the next call works."""

import os
import signal
import threading
import time

import pytest

import tiltwing
from conftest import scenario_text

REFINE_STRUCTURED = "  solver: structured       # the block-tridiagonal interior point (docs/planner.md); ipopt finds the same optimum\n"


def slow_scenario():
    # forward_ci refined by IPOPT: a plan of about 3 s, long enough to interrupt and to watch the GIL
    # (the structured refinement plans it in under 1 s)
    return tiltwing.parse_scenario(scenario_text((REFINE_STRUCTURED, "  solver: ipopt\n")), "slow_forward_ci.yaml")


def test_interrupt_in_a_python_controller(scenario, planned):
    calls = []

    def control(t, s, r):
        calls.append(t)
        time.sleep(0.001)  # the flight's 2000-odd ticks then take seconds: time enough to see it stop early
        if len(calls) == 100:
            os.kill(os.getpid(), signal.SIGINT)
        return r["T"], r["M"]

    with pytest.raises(KeyboardInterrupt):
        tiltwing.simulate(scenario, planned, controller=control)
    assert 100 <= len(calls) < 1000  # stopped soon after, not at the end of the flight
    assert tiltwing.simulate(scenario, planned, controller="open_loop").ok


def test_interrupt_planning():
    scenario = slow_scenario()
    timer = threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT))
    start = time.monotonic()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            tiltwing.plan(scenario)
    finally:
        timer.cancel()
    assert time.monotonic() - start < 3


def test_the_gil_is_released_while_planning():
    # the main thread keeps running Python while another thread plans: its longest pause stays short
    scenario = slow_scenario()
    worker = threading.Thread(target=tiltwing.plan, args=(scenario,))
    start = time.monotonic()
    worker.start()
    last, longest = time.monotonic(), 0.0
    while worker.is_alive():
        sum(range(1000))
        now = time.monotonic()
        longest, last = max(longest, now - last), now
    worker.join()
    assert time.monotonic() - start > 1  # planning took long enough to tell
    assert longest < 0.5
