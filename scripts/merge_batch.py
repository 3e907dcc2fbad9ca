#!/usr/bin/env python3
"""Merge the batch.csv files of a campaign split into sample ranges (docs/evaluation.md).

Each array job runs `tiltwing batch SCENARIO --seed S --first-sample K --samples N --out DIR_K`;
sample i's seed depends on S and i only, so the rows of the jobs are exactly the rows one machine
would have written. This concatenates the files (one header), checks that the sample ranges are
disjoint (and, with --seed S, that every row's seed is sample i's seed of batch seed S, i.e. that no
job ran with another seed), and prints per controller: the failure rate, the tube
containment (literal, and within +-BAND deg where the plan is at V_ref >= the batch's floor; the
band is judged from max_tube_excursion_deg and max_ground_tube_excursion_deg), and mean / p95 / max
of the key metrics over the finished flights (the statistics of summary.json's batch object), and
the share of samples failing each check (from failed_checks).

usage: merge_batch.py OUT.csv DIR_0/batch.csv DIR_1/batch.csv ... [--band 5] [--seed S]
"""
import csv
import math
import sys

KEY = ["max_alt_dev_m", "rms_path_dev_m", "max_speed_err_mps", "max_ground_speed_err_mps", "max_loaded_alpha_e_deg",
       "max_tube_excursion_deg", "max_ground_tube_excursion_deg", "saturation_fraction", "energy_J",
       "final_ground_speed_err_mps"]


MASK = (1 << 64) - 1


def splitmix64(x):
    """eval/batch_sampler.cpp's splitmix64: increment, then the output mix."""
    z = (x + 0x9E3779B97F4A7C15) & MASK
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK
    return z ^ (z >> 31)


def sample_seed(batch_seed, index):
    return splitmix64((splitmix64(batch_seed) + index) & MASK)


def quantile(values, q):
    """Linear between order statistics, as summary.json's p95."""
    v = sorted(values)
    if not v:
        return float("nan")
    h = q * (len(v) - 1)
    lo = int(math.floor(h))
    hi = min(lo + 1, len(v) - 1)
    return v[lo] + (h - lo) * (v[hi] - v[lo])


def main(argv):
    band, seed = 5.0, None
    for opt in ("--band", "--seed"):
        if opt in argv:
            i = argv.index(opt)
            if opt == "--band":
                band = float(argv[i + 1])
            else:
                seed = int(argv[i + 1])
            del argv[i:i + 2]
    if len(argv) < 3:
        sys.stderr.write(__doc__)
        return 2
    out, inputs = argv[1], argv[2:]
    header, rows, seen = None, [], set()
    for path in inputs:
        with open(path, newline="") as f:
            lines = f.read().splitlines()
        if not lines:
            sys.stderr.write(f"{path}: empty\n")
            return 2
        if header is None:
            header = lines[0]
        elif lines[0] != header:
            sys.stderr.write(f"{path}: header differs from {inputs[0]}'s (another tiltwing version?)\n")
            return 2
        for r in csv.DictReader(lines):
            key = (int(r["sample"]), r["controller"])
            if key in seen:
                sys.stderr.write(f"{path}: sample {key[0]} ({key[1]}) is in two files: overlapping ranges\n")
                return 2
            seen.add(key)
            if seed is not None and int(r["seed"]) != sample_seed(seed, key[0]):
                sys.stderr.write(f"{path}: sample {key[0]} was not drawn with batch seed {seed}\n")
                return 2
            rows.append((lines[0], r))
    rows.sort(key=lambda x: int(x[1]["sample"]))
    names = header.split(",")
    with open(out, "w", newline="") as f:
        f.write(header + "\n")
        w = csv.DictWriter(f, fieldnames=names, lineterminator="\n")
        for _, r in rows:
            w.writerow(r)
    controllers = []
    for _, r in rows:
        if r["controller"] not in controllers:
            controllers.append(r["controller"])
    samples = sorted({int(r["sample"]) for _, r in rows})
    print(f"{out}: {len(samples)} samples ({samples[0]}..{samples[-1]}), {len(controllers)} controllers")
    for c in controllers:
        rs = [r for _, r in rows if r["controller"] == c]
        ok = [r for r in rs if r["status"] == "ok"]
        n = len(rs)
        failed = sum(int(r["failed"]) for r in rs)
        literal = sum(float(r["tube_exit_fraction"]) == 0 for r in ok)
        air = sum(float(r["max_tube_excursion_deg"]) <= band for r in ok)
        ground = sum(float(r["max_ground_tube_excursion_deg"]) <= band for r in ok)
        print(f"  {c}: failure rate {failed / n:.1%} ({failed}/{n}), tube containment: literal {literal / n:.1%}, "
              f"within +-{band:g} deg {air / n:.1%} (air-relative), {ground / n:.1%} (over the ground)")
        # the failures split by check (failed_checks: the texts, ';'-separated; an unfinished flight fails all)
        checks = []
        for r in rs:
            for t in filter(None, r["failed_checks"].split(";")):
                if t not in checks:
                    checks.append(t)
        if n > len(ok):
            print(f"    did not finish: {(n - len(ok)) / n:.1%}")
        for t in checks:
            k = sum(t in r["failed_checks"].split(";") for r in rs)
            print(f"    fails {t}: {k / n:.1%} ({k}/{n})")
        for k in KEY:
            if k not in names:
                continue
            v = [float(r[k]) for r in ok if math.isfinite(float(r[k]))]
            if v:
                print(f"    {k}: mean {sum(v) / len(v):.4g}, p95 {quantile(v, 0.95):.4g}, max {max(v):.4g}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
