#!/usr/bin/python3
"""scripts/dask_batch.py end to end on a LocalCluster of 2 workers: the merged batch.csv equals one
`tiltwing batch` of the same plan row for row, a shard that fails once is retried, and a shard that
always fails is reported without a merged file. Exits 77 (ctest's skip) when distributed is missing.

usage: dask_batch_test.py TILTWING_BINARY
"""
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
SCRIPT = os.path.join(REPO, "scripts", "dask_batch.py")
SCENARIO = os.path.join(HERE, "short.yaml")
SKIP = 77

failures = []


def check(ok, what, detail=""):
    """Records a failed expectation (printing `detail` with it) and carries on, so one run reports all."""
    print(("ok   " if ok else "FAIL ") + what + ("" if ok or not detail else "\n" + detail))
    if not ok:
        failures.append(what)


def dask_batch(tiltwing, out, *options):
    """Runs scripts/dask_batch.py on 2 local workers; returns (exit code, stderr, seconds)."""
    t0 = time.time()
    r = subprocess.run(["/usr/bin/python3", SCRIPT, SCENARIO, "--seed", "3", "--local-workers", "2",
                        "--tiltwing", tiltwing, "--out", out, *options],
                       stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    return r.returncode, r.stderr, time.time() - t0


def wrapper(path, real, body):
    """Writes a --tiltwing stand-in that plans with the real binary and runs `body` for a batch."""
    with open(path, "w") as f:
        f.write(f'#!/bin/sh\nif [ "$1" = plan ]; then exec "{real}" "$@"; fi\n{body}\n')
    os.chmod(path, 0o755)
    return path


def main(argv):
    """The three runs and the reference; exit 0 when every check passes."""
    try:
        import distributed  # noqa: F401
    except ImportError:
        print("distributed is not importable (apt-get install python3-distributed): skipped")
        return SKIP
    if len(argv) != 2:
        sys.stderr.write(__doc__)
        return 2
    tiltwing = os.path.abspath(argv[1])
    base = os.environ.get("TEST_TMPDIR") or tempfile.gettempdir()
    os.makedirs(base, exist_ok=True)
    tmp = tempfile.mkdtemp(prefix="dask_batch_", dir=base)

    # 6 samples in shards of 2, against one single-process batch of the same plan
    code, err, t_dask = dask_batch(tiltwing, os.path.join(tmp, "dask"), "--samples", "6", "--shard-size", "2")
    check(code == 0, f"dask_batch.py exits 0 (got {code})", err[-1000:])
    t0 = time.time()
    r = subprocess.run([tiltwing, "batch", SCENARIO, "--plan", os.path.join(tmp, "dask", "plan", "plan.csv"),
                        "--seed", "3", "--samples", "6", "--threads", "1", "--no-figures",
                        "--out", os.path.join(tmp, "single")], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    t_single = time.time() - t0
    check(r.returncode == 0, f"the reference tiltwing batch exits 0 (got {r.returncode})", r.stderr.decode()[-1000:])
    print(f"time: dask_batch.py on 2 local workers {t_dask:.1f} s, single-process batch {t_single:.1f} s")
    if code == 0 and r.returncode == 0:
        with open(os.path.join(tmp, "dask", "batch.csv")) as f:
            merged = f.read().splitlines()
        with open(os.path.join(tmp, "single", "batch.csv")) as f:
            single = f.read().splitlines()
        check(len(single) == 1 + 6 * 2, f"the reference has 12 rows (got {len(single) - 1})")
        check(len(merged) == len(single), f"as many rows merged as in the reference ({len(merged)} vs {len(single)})")
        for i, (m, s) in enumerate(zip(merged, single)):
            if m != s:
                check(False, f"row {i} of the merged batch.csv equals the reference's:\n  {m}\n  {s}")
                break
        else:
            check(True, "the merged batch.csv equals the reference row for row")
        check("3/3 shards" in err, "progress reports the 3 shards")

    # every shard fails on its first try (exit 3), then flies: retried once, and the merge is complete
    flaky = wrapper(os.path.join(tmp, "flaky.sh"), tiltwing,
                    f'for a in "$@"; do case "$prev" in --first-sample) k=$a;; esac; prev=$a; done\n'
                    f'if mkdir "{tmp}/tried_$k" 2>/dev/null; then echo "flaky: first try of shard $k" >&2; exit 3; fi\n'
                    f'exec "{tiltwing}" "$@"')
    code, err, _ = dask_batch(flaky, os.path.join(tmp, "flaky"), "--samples", "2", "--shard-size", "1",
                              "--controllers", "tvlqr")
    check(code == 0, f"a shard failing once is retried and the batch finishes (exit {code})", err[-1000:])
    check(err.count("retrying once") == 2, "each of the 2 shards is retried once")
    check(os.path.isfile(os.path.join(tmp, "flaky", "batch.csv")), "the retried batch is merged")

    # a shard that always fails (exit 5): tried twice, reported with its stderr, no merged file
    calls = os.path.join(tmp, "calls")
    broken = wrapper(os.path.join(tmp, "broken.sh"), tiltwing,
                     f'echo call >> "{calls}"; echo "broken: cannot write the outputs" >&2; exit 5')
    code, err, _ = dask_batch(broken, os.path.join(tmp, "broken"), "--samples", "1")
    check(code == 4, f"a shard failing twice makes dask_batch.py exit 4 (got {code})", err[-1000:])
    check("broken: cannot write the outputs" in err, "the report shows the shard's stderr tail")
    with open(calls) as f:
        check(len(f.read().splitlines()) == 2, "the failed shard ran exactly twice")
    check(not os.path.exists(os.path.join(tmp, "broken", "batch.csv")), "no merged batch.csv after a failure")

    print(f"{len(failures)} failed" if failures else "all passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
