#!/usr/bin/python3
"""Peak resident memory (and wall time) of `tiltwing plan` on one scenario at N uniform steps, with P1 and
P2 solved by IPOPT (the planner before the structured solver) and by the structured interior point.

Each configuration is a copy of the scenario with mesh.steps, p1.solver and tube.solver set, planned by
the command in a subprocess of its own; the peak RSS is that process's ru_maxrss (os.wait4), so it covers
everything the command loads and allocates. The runs alternate, REPS times each; the table gives the
smallest peak and the median time. It prints figures; it checks nothing.

usage: /usr/bin/python3 bench/plan_memory.py [SCENARIO] [--steps 8000] [--reps 2]
                                             [--tiltwing build/bin/tiltwing]
"""
import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# (label, p1.solver, tube.solver)
CONFIGS = [("IPOPT (P1 and P2)", "ipopt", "ipopt"), ("structured (P1 and P2)", "structured", "structured")]


def variant(text, scenario_dir, steps, p1_solver, tube_solver):
    """The scenario's text with the aircraft path made absolute and the three settings replaced or added."""
    out, section = [], None
    want = {"mesh.steps": str(steps), "p1.solver": p1_solver, "tube.solver": tube_solver}
    seen = {key: False for key in want}
    for line in text.splitlines():
        top = re.match(r"^([A-Za-z_][A-Za-z0-9_]*):(.*)$", line)
        if top:
            section = top.group(1)
            if section == "aircraft":
                path = top.group(2).split("#")[0].strip()
                if not os.path.isabs(path):
                    path = os.path.normpath(os.path.join(scenario_dir, path))
                line = "aircraft: " + path
            out.append(line)
            continue
        sub = re.match(r"^(\s+)([A-Za-z_][A-Za-z0-9_]*):", line)
        key = "%s.%s" % (section, sub.group(2)) if sub else None
        if key in want and len(sub.group(1)) == 2:
            line = "  %s: %s" % (sub.group(2), want[key])
            seen[key] = True
        out.append(line)
    # settings the scenario leaves at their defaults: add them first in their section, or in a new one
    for key, value in want.items():
        if seen[key]:
            continue
        sec, name = key.split(".")
        idx = next((i for i, l in enumerate(out) if re.match(r"^%s:\s*(#.*)?$" % sec, l)), None)
        if idx is None:
            out += ["%s:" % sec, "  %s: %s" % (name, value)]
        else:
            out.insert(idx + 1, "  %s: %s" % (name, value))
    return "\n".join(out) + "\n"


def run(tiltwing, scenario, out_dir):
    """Plans `scenario` in a child process; (peak RSS in MiB, wall seconds, exit code)."""
    t0 = time.monotonic()
    proc = subprocess.Popen([tiltwing, "plan", scenario, "--out", out_dir], stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE)
    err = proc.stderr.read()
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.monotonic() - t0
    proc.stderr.close()
    code = os.waitstatus_to_exitcode(status)
    if code != 0:
        sys.stderr.write(err.decode(errors="replace")[-2000:])
    return usage.ru_maxrss / 1024.0, wall, code  # ru_maxrss is in KiB on Linux


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scenario", nargs="?", default=os.path.join(ROOT, "scenarios", "paper_forward.yaml"))
    ap.add_argument("--steps", type=int, default=8000)
    ap.add_argument("--reps", type=int, default=2)
    ap.add_argument("--tiltwing", default=os.path.join(ROOT, "build", "bin", "tiltwing"))
    a = ap.parse_args()
    if not os.access(a.tiltwing, os.X_OK):
        sys.exit("plan_memory: no tiltwing binary at %s (build first: scripts/build.sh)" % a.tiltwing)
    with open(a.scenario) as f:
        text = f.read()
    scenario_dir = os.path.dirname(os.path.abspath(a.scenario))
    results = {label: [] for label, _, _ in CONFIGS}
    with tempfile.TemporaryDirectory(prefix="plan_memory.") as tmp:
        files = {}
        for label, p1, tube in CONFIGS:
            path = os.path.join(tmp, "%s_%s.yaml" % (p1, tube))
            with open(path, "w") as f:
                f.write(variant(text, scenario_dir, a.steps, p1, tube))
            files[label] = path
        for rep in range(a.reps):
            for label, _, _ in CONFIGS:
                rss, wall, code = run(a.tiltwing, files[label], os.path.join(tmp, "out"))
                if code != 0:
                    sys.exit("plan_memory: %s failed (exit %d)" % (label, code))
                results[label].append((rss, wall))
    print("tiltwing plan %s at mesh.steps = %d, %d run(s) each, alternately" %
          (os.path.basename(a.scenario), a.steps, a.reps))
    print("%-24s %14s %14s" % ("solvers", "peak RSS [MiB]", "wall [s]"))
    for label, _, _ in CONFIGS:
        rs = results[label]
        print("%-24s %14.1f %14.2f" % (label, min(r for r, _ in rs), statistics.median(w for _, w in rs)))
    a_rss = min(r for r, _ in results[CONFIGS[0][0]])
    b_rss = min(r for r, _ in results[CONFIGS[1][0]])
    print("ratio of peak RSS (IPOPT / structured): %.2f" % (a_rss / b_rss))


if __name__ == "__main__":
    main()
