#!/usr/bin/python3
"""scripts/dask_batch.py end to end on a LocalCluster of 2 workers: the merged batch.csv equals one
`tiltwing batch` of the same plan row for row, a shard that fails once is retried, and a shard that
always fails is reported without a merged file. With --python DIR (the built package), also
tiltwing.batch(..., client=...) on a LocalCluster of 2 workers: its batch.csv equals, to the byte, the
local tiltwing.batch's and the CLI's on the same plan, and so does a sample range (an array job's).
Exits 77 (ctest's skip) when distributed is missing.

usage: dask_batch_test.py TILTWING_BINARY [--python BUILD_PYTHON_DIR]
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


def read_bytes(path):
    with open(path, "rb") as f:
        return f.read()


def package_client(binary, python_dir, tmp):
    """tiltwing.batch with client= on 2 local workers against the local call and the CLI, byte for byte."""
    sys.path.insert(0, python_dir)
    os.environ["PYTHONPATH"] = python_dir + os.pathsep + os.environ.get("PYTHONPATH", "")  # for the workers
    import numpy as np
    import tiltwing
    from distributed import Client, LocalCluster

    sc = tiltwing.load_scenario(SCENARIO)
    plan = tiltwing.plan(sc)
    plan_csv = os.path.join(tmp, "client_plan.csv")
    plan.write_csv(plan_csv)
    local = tiltwing.batch(sc, plan, samples=5, seed=3, threads=1)
    local.write_csv(os.path.join(tmp, "client_local.csv"))
    cli = subprocess.run([binary, "batch", SCENARIO, "--plan", plan_csv, "--seed", "3", "--samples", "5",
                          "--threads", "1", "--no-figures", "--out", os.path.join(tmp, "client_cli")],
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    check(cli.returncode == 0, f"the CLI reference batch exits 0 (got {cli.returncode})", cli.stderr.decode()[-1000:])
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0") as cluster, \
            Client(cluster) as client:
        t0 = time.time()
        spread = tiltwing.batch(sc, plan, samples=5, seed=3, client=client, shard_size=2)
        print(f"time: tiltwing.batch(client=) of 5 samples in 3 shards {time.time() - t0:.1f} s")
        spread.write_csv(os.path.join(tmp, "client_dask.csv"))
        check(len(spread.shards) == 3, f"5 samples in shards of 2 make 3 shards (got {spread.shards})")
        check(read_bytes(os.path.join(tmp, "client_dask.csv")) == read_bytes(os.path.join(tmp, "client_local.csv")),
              "tiltwing.batch(client=)'s batch.csv is the local tiltwing.batch's, byte for byte")
        # the CLI flew plan.csv (10 digits): the package's plan read back from it, for the same bytes
        from_csv = tiltwing.batch(sc, tiltwing.read_plan(plan_csv), samples=5, seed=3, client=client, shard_size=3)
        from_csv.write_csv(os.path.join(tmp, "client_dask_csvplan.csv"))
        if cli.returncode == 0:
            check(read_bytes(os.path.join(tmp, "client_dask_csvplan.csv")) ==
                  read_bytes(os.path.join(tmp, "client_cli", "batch.csv")),
                  "tiltwing.batch(client=) on the CLI's plan.csv writes the CLI's batch.csv, byte for byte")
        check(spread.controllers == local.controllers, f"the same controllers ({spread.controllers})")
        same = all(np.array_equal(spread.samples[c][k], local.samples[c][k]) if k != "status"
                   else spread.samples[c][k] == local.samples[c][k]
                   for c in local.controllers for k in local.samples[c])
        check(same and set(spread.samples["tvlqr"]) == set(local.samples["tvlqr"]),
              "its samples arrays equal the local Batch's, to the bit")
        # an array job's range: samples 2..4 on the cluster are the local call's rows for them
        part = tiltwing.batch(sc, plan, samples=3, seed=3, first_sample=2, client=client, shard_size=2)
        part_local = tiltwing.batch(sc, plan, samples=3, seed=3, first_sample=2, threads=1)
        part.write_csv(os.path.join(tmp, "part_dask.csv"))
        part_local.write_csv(os.path.join(tmp, "part_local.csv"))
        check(read_bytes(os.path.join(tmp, "part_dask.csv")) == read_bytes(os.path.join(tmp, "part_local.csv")),
              "a sample range (first_sample=2) on the cluster equals the local range, byte for byte")
        whole = read_bytes(os.path.join(tmp, "client_local.csv")).decode().splitlines()
        check(read_bytes(os.path.join(tmp, "part_dask.csv")).decode().splitlines()[1:] == whole[1 + 2 * 2:],
              "the range's rows are the whole batch's rows of samples 2..4")
        # bad input: clear errors before anything is submitted
        for kwargs, error, what in (({"threads": 2}, ValueError, "threads with client="),
                                    ({"shard_size": 0}, ValueError, "shard_size 0"),
                                    ({"samples": 0}, ValueError, "samples 0")):
            try:
                tiltwing.batch(sc, plan, client=client, **{"samples": 2, **kwargs})
                check(False, f"{what} raises {error.__name__}")
            except error as e:
                check(True, f"{what} raises {error.__name__}: {e}")
        try:
            tiltwing.batch(sc, plan, samples=2, shard_size=2)
            check(False, "shard_size without client= raises ValueError")
        except ValueError as e:
            check(True, f"shard_size without client= raises ValueError: {e}")


def main(argv):
    """The three runs and the reference; exit 0 when every check passes."""
    try:
        import distributed  # noqa: F401
    except ImportError:
        print("distributed is not importable (apt-get install python3-distributed): skipped")
        return SKIP
    python_dir = None
    if len(argv) == 4 and argv[2] == "--python":
        python_dir = argv[3]
    elif len(argv) != 2:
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

    if python_dir:
        package_client(tiltwing, python_dir, tmp)

    print(f"{len(failures)} failed" if failures else "all passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
