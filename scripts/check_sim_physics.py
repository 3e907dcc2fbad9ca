#!/usr/bin/env python3
"""Physical check of a sim.csv: the logged motion against the equations of motion (1)-(3).

Takes finite differences of the logged trajectory and compares them with the paper's equations of
motion (1)-(3) applied to the logged states and inputs (Table I values; lift and drag (9)-(12)).
Prints the RMS residuals and exits 1 if the world-frame acceleration residual exceeds --tol (in g).
Works with any wind: (1)-(2) are checked as the force balance m a = T e_T + L n - D v_hat + m g,
with V, gamma and alpha relative to the air as logged. Rows within 0.5 deg of the tilt stops (0 and
100 deg) are left out of the (3) check, since the stop's constraint force acts there.

usage: check_sim_physics.py DIR/sim.csv [--tol 0.03]
"""
import csv
import math
import sys

M, G, S, A, N, JW, RHO = 752.2, 9.81, 8.93, 2.83, 4, 1100.0, 1.225
B0, B1, A0, A1, A2 = 0.43, 0.11, 0.02, 0.004, 7.6e-5
M_BAR = 50.0


def wake(v, alpha, thrust):
    """(9)-(12): lift and drag [N]."""
    ve2 = v * v + 2 * max(thrust, 0.0) / (RHO * A * N)
    ae = math.degrees(math.asin(max(-1.0, min(1.0, v / math.sqrt(ve2) * math.sin(alpha)))))
    q = 0.5 * RHO * S * ve2
    return q * (B1 * ae + B0), q * (A2 * ae * ae + A1 * ae + A0)


def accel(row, thrust):
    """World-frame acceleration (x, z up) from the logged air-relative state and a thrust."""
    v, g = row["V_mps"], math.radians(row["gamma_deg"])
    alpha = math.radians(row["iw_deg"] + row["theta_deg"] - row["gamma_deg"])
    lift, drag = wake(v, alpha, thrust)
    axis = alpha + g
    ax = (thrust * math.cos(axis) - lift * math.sin(g) - drag * math.cos(g)) / M
    az = (thrust * math.sin(axis) + lift * math.cos(g) - drag * math.sin(g)) / M - G
    return ax, az


def main(argv):
    if len(argv) < 2 or argv[1].startswith("-"):
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    tol = float(argv[argv.index("--tol") + 1]) if "--tol" in argv else 0.03
    with open(argv[1], newline="") as f:
        rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    if len(rows) < 3:
        print("check_sim_physics: need at least 3 rows", file=sys.stderr)
        return 2
    s_a = s_i = 0.0
    n = n_i = 0
    for k in range(1, len(rows) - 1):
        p, c, nx = rows[k - 1], rows[k], rows[k + 1]
        h = nx["t_s"] - c["t_s"]
        # inputs are held over each log interval: T_{k-1} before row k, T_k after it
        a0, a1 = accel(c, p["T_N"]), accel(c, c["T_N"])
        fx = (nx["x_m"] - 2 * c["x_m"] + p["x_m"]) / (h * h)
        fz = (nx["alt_m"] - 2 * c["alt_m"] + p["alt_m"]) / (h * h)
        s_a += (fx - 0.5 * (a0[0] + a1[0])) ** 2 + (fz - 0.5 * (a0[1] + a1[1])) ** 2
        n += 1
        if all(0.5 < r["iw_deg"] < 99.5 for r in (p, c, nx)):
            iwdd = math.radians(nx["iw_deg"] - 2 * c["iw_deg"] + p["iw_deg"]) / (h * h)
            s_i += (iwdd - 0.5 * (p["M_Nm"] + c["M_Nm"]) / JW) ** 2
            n_i += 1
    rms_a = math.sqrt(s_a / n) / G
    rms_i = math.sqrt(s_i / n_i) / (M_BAR / JW) if n_i else 0.0
    print("%s: %d rows; (1)-(2) world-frame acceleration RMS residual %.3e g; (3) i_w'' RMS residual "
          "%.3e of M_bar/J_w (%d rows on a tilt stop left out)" % (argv[1], n, rms_a, rms_i, n - n_i))
    ok = rms_a <= tol and rms_i <= tol
    print("physical check %s (tolerance %g)" % ("passed" if ok else "FAILED", tol))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
