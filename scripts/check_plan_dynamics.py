#!/usr/bin/python3
"""Dynamic consistency of a plan.csv, from the file alone: residuals of the equations of motion.

A plan whose inputs cannot fly its states cannot be tracked by any controller. This script is written
apart from the C++ planner (its own Table I values and its own wake law (9)-(12)) and checks, over the
plan's steps, with the plan's conventions (thrust linear between points, torque held over each step):
  (1) dV/dt = (T cos a - D - m g sin gamma)/m            trapezoidal rule, in g
  (2) V dgamma/dt = (T sin a + L - m g cos gamma)/m      trapezoidal rule, in g
  (3) J_w d2 i_w/dt2 = M                                 change of the i_w slope across a point, in M_bar
  (4) dx/dt = V cos gamma, dalt/dt = V sin gamma         trapezoidal rule, in m/s
and, as a second opinion on (1)-(2), central differences at the interior points. RMS values are
weighted by time. Exits 1 if an RMS residual exceeds its tolerance, 2 on bad input.

usage: check_plan_dynamics.py DIR/plan.csv [--tol-g 0.005] [--tol-m 0.01] [--json]
"""
import csv
import json
import math
import sys

M, G, S, A, N, JW, RHO = 752.2, 9.81, 8.93, 2.83, 4, 1100.0, 1.225
B0, B1, A0, A1, A2 = 0.43, 0.11, 0.02, 0.004, 7.6e-5
M_BAR = 50.0


def rates(v, gamma, iw, thrust):
    """dV/dt [m/s^2] and dgamma/dt [rad/s] of (1)-(2), with the lift and drag of (9)-(12)."""
    alpha = iw - gamma
    ve2 = v * v + 2.0 * thrust / (RHO * A * N)
    ae = math.degrees(math.asin(v * math.sin(alpha) / math.sqrt(ve2)))  # the slopes are per degree
    q = 0.5 * RHO * S * ve2
    lift, drag = q * (B1 * ae + B0), q * (A2 * ae * ae + A1 * ae + A0)
    vdot = (thrust * math.cos(alpha) - drag - M * G * math.sin(gamma)) / M
    gdot = (thrust * math.sin(alpha) + lift - M * G * math.cos(gamma)) / (M * v)
    return vdot, gdot


def rms(pairs):
    w = sum(p[0] for p in pairs)
    return math.sqrt(sum(p[0] * p[1] ** 2 for p in pairs) / w) if w > 0 else 0.0


def residuals(rows):
    t = [r["t_s"] for r in rows]
    v = [r["V_mps"] for r in rows]
    gam = [math.radians(r["gamma_deg"]) for r in rows]
    iw = [math.radians(r["iw_deg"]) for r in rows]
    thr = [r["T_N"] for r in rows]
    tq = [r["M_Nm"] for r in rows]
    x = [r["x_m"] for r in rows]
    alt = [r["alt_m"] for r in rows]
    f = [rates(v[k], gam[k], iw[k], thr[k]) for k in range(len(rows))]
    e1, e2, e3, e4, c1, c2 = [], [], [], [], [], []
    for k in range(len(rows) - 1):
        h = t[k + 1] - t[k]
        if h <= 0:
            raise ValueError("t_s does not increase at row %d" % (k + 2))
        e1.append((h, ((v[k + 1] - v[k]) / h - 0.5 * (f[k][0] + f[k + 1][0])) / G))
        vm = 0.5 * (v[k] + v[k + 1])
        e2.append((h, vm * ((gam[k + 1] - gam[k]) / h - 0.5 * (f[k][1] + f[k + 1][1])) / G))
        ex = (x[k + 1] - x[k]) / h - 0.5 * (v[k] * math.cos(gam[k]) + v[k + 1] * math.cos(gam[k + 1]))
        ez = (alt[k + 1] - alt[k]) / h - 0.5 * (v[k] * math.sin(gam[k]) + v[k + 1] * math.sin(gam[k + 1]))
        e4.append((h, math.hypot(ex, ez)))
        if k + 2 < len(rows):
            h1 = t[k + 2] - t[k + 1]
            s0, s1 = (iw[k + 1] - iw[k]) / h, (iw[k + 2] - iw[k + 1]) / h1
            lhs = JW * (s1 - s0) / (0.5 * (h + h1))
            rhs = (tq[k] * h + tq[k + 1] * h1) / (h + h1)
            e3.append((0.5 * (h + h1), (lhs - rhs) / M_BAR))
            # second opinion: the derivative at point k+1 from its neighbours, against the rates there
            dv = ((v[k + 2] - v[k + 1]) / h1 * h + (v[k + 1] - v[k]) / h * h1) / (h + h1)
            dg = ((gam[k + 2] - gam[k + 1]) / h1 * h + (gam[k + 1] - gam[k]) / h * h1) / (h + h1)
            c1.append((0.5 * (h + h1), (dv - f[k + 1][0]) / G))
            c2.append((0.5 * (h + h1), v[k + 1] * (dg - f[k + 1][1]) / G))
    return {
        "accel_rms_g": rms(e1), "accel_max_g": max(abs(e) for _, e in e1),
        "normal_rms_g": rms(e2), "normal_max_g": max(abs(e) for _, e in e2),
        "torque_rms": rms(e3), "torque_max": max(abs(e) for _, e in e3),
        "kinematics_rms_mps": rms(e4),
        "accel_central_rms_g": rms(c1), "normal_central_rms_g": rms(c2),
    }


def main(argv):
    if len(argv) < 2 or argv[1].startswith("-"):
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    tol_g = float(argv[argv.index("--tol-g") + 1]) if "--tol-g" in argv else 0.005
    tol_m = float(argv[argv.index("--tol-m") + 1]) if "--tol-m" in argv else 0.01
    try:
        with open(argv[1], newline="", encoding="utf-8-sig") as fh:
            rows = [{k: float(val) for k, val in r.items()} for r in csv.DictReader(fh)]
        if len(rows) < 3:
            raise ValueError("need at least 3 rows")
        r = residuals(rows)
    except (OSError, ValueError, KeyError) as e:
        print("check_plan_dynamics: %s: %s" % (argv[1], e), file=sys.stderr)
        return 2
    if "--json" in argv:
        print(json.dumps(r))
    else:
        print("(1) %.3g g RMS (max %.3g; central differences %.3g)" % (r["accel_rms_g"], r["accel_max_g"],
                                                                       r["accel_central_rms_g"]))
        print("(2) %.3g g RMS (max %.3g; central differences %.3g)" % (r["normal_rms_g"], r["normal_max_g"],
                                                                       r["normal_central_rms_g"]))
        print("(3) %.3g M_bar RMS (max %.3g)" % (r["torque_rms"], r["torque_max"]))
        print("(4) %.3g m/s RMS" % r["kinematics_rms_mps"])
    bad = r["accel_rms_g"] > tol_g or r["normal_rms_g"] > tol_g or r["torque_rms"] > tol_m
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
