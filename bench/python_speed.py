#!/usr/bin/python3
"""What the Python package costs over the C++ it wraps, measured side by side in one run (docs/python.md).

1. tiltwing.simulate with a Python PD callable at the control rate against the same flight under the
   built-in TVLQR (same scenario, same plan, same wind), REPS times each, interleaved; medians and ratio.
   The TVLQR's time includes its design (a Riccati sweep over the plan); the open-loop flight (no design,
   no feedback) is timed too, so that the callable's own cost per call shows.
2. tiltwing.plan(scenario) against the command `tiltwing plan SCENARIO --out DIR` (a subprocess, so its
   start-up and file writing are counted, as a user of the CLI pays them), PLAN_REPS times each; ratio.

It prints figures; it checks nothing (a shared machine makes absolute times noise: compare the ratios).

usage: /usr/bin/python3 bench/python_speed.py [SCENARIO] [--reps 7] [--plan-reps 3]
                                              [--tiltwing build/bin/tiltwing] [--build build]
"""
import argparse
import datetime
import os
import statistics
import subprocess
import sys
import tempfile
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("scenario", nargs="?", default=os.path.join(REPO, "scenarios", "forward_ci.yaml"))
    p.add_argument("--reps", type=int, default=7, help="simulations per controller (default 7)")
    p.add_argument("--plan-reps", type=int, default=3, help="plans each way (default 3)")
    p.add_argument("--build", default=os.path.join(REPO, "build"),
                   help="the build folder: its python/ is imported, its bin/tiltwing is the CLI")
    p.add_argument("--tiltwing", default=None, help="the CLI binary (default BUILD/bin/tiltwing)")
    a = p.parse_args(argv)
    if a.reps < 1 or a.plan_reps < 1:
        p.error("--reps and --plan-reps must be at least 1")
    a.tiltwing = a.tiltwing or os.path.join(a.build, "bin", "tiltwing")
    if not os.path.isfile(a.scenario):
        p.error(f"scenario {a.scenario}: no such file")
    if not os.access(a.tiltwing, os.X_OK):
        p.error(f"{a.tiltwing}: not an executable (build it, or pass --tiltwing)")
    return a


def pd_controller(t, state, ref):
    """The plan's inputs fed forward, PD on the altitude and tiltwing-angle errors (a typical user law)."""
    pd_controller.calls += 1
    thrust = ref["T"] + 300 * (ref["alt"] - state["alt"]) + 600 * (ref["vz"] - state["vz"])
    torque = ref["M"] + 500 * (ref["iw"] - state["iw"]) + 300 * (ref["iw_rate"] - state["iw_rate"])
    return thrust, torque


pd_controller.calls = 0


def timed(fn):
    t0 = time.perf_counter()
    out = fn()
    return time.perf_counter() - t0, out


def load():
    return "load average %.2f %.2f %.2f" % os.getloadavg()


def main(argv):
    a = parse_args(argv[1:])
    sys.path.insert(0, os.path.join(a.build, "python"))
    import tiltwing

    print(f"python_speed: {datetime.datetime.now(datetime.timezone.utc):%Y-%m-%d %H:%M} UTC, "
          f"{os.cpu_count()} cores, {load()}")
    print(f"  package {os.path.dirname(tiltwing.__file__)}, CLI {a.tiltwing}")
    sc = tiltwing.load_scenario(a.scenario)
    print(f"  scenario {a.scenario}: controller rate {sc.control_rate_hz:g} Hz, wind {sc.wind}")

    # ---- planning: the package against the CLI, alternating ----
    py_plan, cli_plan = [], []
    plan = None
    with tempfile.TemporaryDirectory(prefix="python_speed_") as tmp:
        for i in range(a.plan_reps):
            dt, plan = timed(lambda: tiltwing.plan(sc))
            py_plan.append(dt)
            cmd = [a.tiltwing, "plan", a.scenario, "--out", os.path.join(tmp, f"plan_{i}")]
            dt, r = timed(lambda: subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE))
            if r.returncode != 0:
                sys.stderr.write(f"python_speed: {' '.join(cmd)} exited {r.returncode}:\n{r.stderr.decode()[-2000:]}\n")
                return 1
            cli_plan.append(dt)

    # ---- simulation: a Python callable against the built-in TVLQR on the same plan and wind ----
    py_sim, lqr_sim, ol_sim = [], [], []
    calls = 0
    for _ in range(a.reps):
        pd_controller.calls = 0
        dt, mine = timed(lambda: tiltwing.simulate(sc, plan, controller=pd_controller))
        py_sim.append(dt)
        calls = pd_controller.calls
        dt, lqr = timed(lambda: tiltwing.simulate(sc, plan, controller="tvlqr"))
        lqr_sim.append(dt)
        dt, _ = timed(lambda: tiltwing.simulate(sc, plan, controller="open_loop"))
        ol_sim.append(dt)
    # the callable alone, outside the simulator: what the law itself costs per call
    state = tiltwing.Simulator(sc, plan)
    st, info = state.reset()
    ref = info["reference"]
    n = 20000
    t0 = time.perf_counter()
    for _ in range(n):
        pd_controller(0.0, st, ref)
    law_us = (time.perf_counter() - t0) / n * 1e6

    m_py, m_lqr, m_ol = statistics.median(py_sim), statistics.median(lqr_sim), statistics.median(ol_sim)
    m_pp, m_cp = statistics.median(py_plan), statistics.median(cli_plan)
    print(f"simulate, {a.reps} runs each ({len(mine.log.t)} log rows, {calls} controller calls per run):")
    print(f"  python PD callable  median {m_py * 1e3:8.1f} ms  (min {min(py_sim) * 1e3:.1f}, max {max(py_sim) * 1e3:.1f})"
          f"  status {mine.status}")
    print(f"  built-in tvlqr      median {m_lqr * 1e3:8.1f} ms  (min {min(lqr_sim) * 1e3:.1f}, max {max(lqr_sim) * 1e3:.1f})"
          f"  status {lqr.status}")
    print(f"  built-in open_loop  median {m_ol * 1e3:8.1f} ms  (min {min(ol_sim) * 1e3:.1f}, max {max(ol_sim) * 1e3:.1f})")
    print(f"  ratio python/tvlqr  {m_py / m_lqr:.2f}  (target <= 2); python/open_loop {m_py / m_ol:.2f}, "
          f"{(m_py - m_ol) / max(calls, 1) * 1e6:.1f} us per call over open_loop, of which the law itself "
          f"{law_us:.1f} us")
    print(f"  from the minima (less disturbed by other load): python/tvlqr {min(py_sim) / min(lqr_sim):.2f}, "
          f"{(min(py_sim) - min(ol_sim)) / max(calls, 1) * 1e6:.1f} us per call over open_loop")
    print(f"plan, {a.plan_reps} runs each:")
    print(f"  tiltwing.plan       median {m_pp:8.2f} s   (min {min(py_plan):.2f}, max {max(py_plan):.2f})")
    print(f"  tiltwing plan (CLI) median {m_cp:8.2f} s   (min {min(cli_plan):.2f}, max {max(cli_plan):.2f})")
    print(f"  ratio python/CLI    {m_pp / m_cp:.3f}  (target <= 1.05)")
    print(f"  {load()} at the end")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
