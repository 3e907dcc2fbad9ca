#!/usr/bin/python3
"""Fly a tiltwing Monte Carlo batch on a Dask cluster, one task per shard of samples (docs/evaluation.md).

Plans once, here, then each task runs `tiltwing batch SCENARIO --plan DIR/plan/plan.csv --seed S
--first-sample K --samples M --threads 1 --out DIR/shard_K` on a worker. Sample i's seed depends on S
and i only, so the merged DIR/batch.csv is the file one `tiltwing batch --samples N` would write.
Workers must see the same paths as this script: a shared file system, or the same checkout (and DIR)
on every machine.

usage: dask_batch.py SCENARIO --samples N [--seed S] [--shard-size M] [--controllers a,b]
                     [--scheduler ADDRESS | --local-workers W] [--tiltwing PATH] [--band B] --out DIR
"""
import argparse
import json
import os
import subprocess
import sys
import time
import uuid

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(REPO, "scripts"))
import merge_batch  # noqa: E402  (scripts/ is not a package)

# tiltwing batch's exit codes that still leave a complete batch.csv: 0 done, 1 a failure-rate gate
COMPLETE = (0, 1)
STDERR_TAIL = 2000


def parse_args(argv):
    """The command line; paths are made absolute because workers run elsewhere."""
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("scenario")
    p.add_argument("--samples", type=int, required=True)
    p.add_argument("--seed", type=int, default=None, help="default: the scenario's batch.seed")
    p.add_argument("--shard-size", type=int, default=50, help="samples per task (default 50)")
    p.add_argument("--controllers", default=None, help="comma-separated, passed to tiltwing batch")
    where = p.add_mutually_exclusive_group()
    where.add_argument("--scheduler", default=None, help="address of a running dask scheduler")
    where.add_argument("--local-workers", type=int, default=None,
                       help="start a LocalCluster of W one-thread workers (default: every core)")
    p.add_argument("--tiltwing", default=os.path.join(REPO, "build", "bin", "tiltwing"))
    p.add_argument("--band", type=float, default=5.0, help="containment band of the summary [deg]")
    p.add_argument("--out", required=True)
    a = p.parse_args(argv)
    if a.samples < 1:
        p.error("--samples must be at least 1")
    if a.shard_size < 1:
        p.error("--shard-size must be at least 1")
    if a.local_workers is not None and a.local_workers < 1:
        p.error("--local-workers must be at least 1")
    for name in ("scenario", "tiltwing", "out"):
        setattr(a, name, os.path.abspath(getattr(a, name)))
    if not os.path.isfile(a.scenario):
        p.error(f"scenario {a.scenario}: no such file")
    if not os.access(a.tiltwing, os.X_OK):
        p.error(f"--tiltwing {a.tiltwing}: not an executable (build it, or pass the binary's path)")
    return a


def shard_command(a, first, count):
    """The tiltwing batch command line of the shard starting at sample `first`."""
    cmd = [a.tiltwing, "batch", a.scenario, "--plan", os.path.join(a.out, "plan", "plan.csv"),
           "--first-sample", str(first), "--samples", str(count), "--threads", "1", "--no-figures",
           "--out", os.path.join(a.out, f"shard_{first}")]
    if a.seed is not None:
        cmd += ["--seed", str(a.seed)]
    if a.controllers:
        cmd += ["--controllers", a.controllers]
    return cmd


def die_with_parent():
    """In the child, before exec: SIGTERM tiltwing if its worker goes away (a cluster closed on Ctrl-C)."""
    import ctypes
    import signal
    try:
        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG, Linux only
    except (OSError, AttributeError):
        pass


def run_shard(first, cmd):
    """Runs one shard on a worker; returns (first, exit code, stderr tail). Runs wherever Dask puts it."""
    # the progress bar on stderr is mostly carriage returns: keep only the tail for error reports
    try:
        r = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, preexec_fn=die_with_parent)
    except OSError as e:  # e.g. no binary at that path on this worker
        return first, 127, f"{cmd[0]}: {e}"
    return first, r.returncode, r.stderr.decode(errors="replace")[-STDERR_TAIL:]


def plan(a):
    """Plans once, so that every shard flies the same plan; returns False (with a message) on failure."""
    r = subprocess.run([a.tiltwing, "plan", a.scenario, "--out", os.path.join(a.out, "plan")],
                       stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    if r.returncode != 0:
        sys.stderr.write(f"dask_batch: tiltwing plan {a.scenario} exited {r.returncode}:\n"
                         f"{r.stderr.decode(errors='replace')[-STDERR_TAIL:]}\n")
        return False
    return True


def batch_seed(a, first):
    """The batch seed the shards used: --seed, else the one shard `first` recorded in its summary.json."""
    if a.seed is not None:
        return a.seed
    path = os.path.join(a.out, f"shard_{first}", "summary.json")
    with open(path) as f:
        return int(json.load(f)["batch"]["seed"])


def fly(client, a):
    """Submits every shard, retries a failed one once, reports progress; returns the failures."""
    from distributed import as_completed

    shards = [(k, min(a.shard_size, a.samples - k)) for k in range(0, a.samples, a.shard_size)]
    size = dict(shards)
    # keys unique to this run: a shared scheduler would hand another run's result for a repeated key
    run_id = uuid.uuid4().hex[:8]
    futures = [client.submit(run_shard, k, shard_command(a, k, n), pure=False, key=f"shard_{k}-{run_id}")
               for k, n in shards]
    first_of = {f.key: k for f, (k, _) in zip(futures, shards)}
    tries = {k: 1 for k, _ in shards}
    failed, done, flown, t0 = [], 0, 0, time.time()
    queue = as_completed(futures)
    try:
        for fut in queue:
            try:
                first, code, err = fut.result()
            except Exception as e:  # the task itself failed, e.g. its worker died (KilledWorker)
                first, code, err = first_of[fut.key], -1, repr(e)
            if code not in COMPLETE:
                if tries[first] == 1:
                    tries[first] = 2
                    sys.stderr.write(f"dask_batch: shard {first} exited {code}; retrying once\n")
                    retry = client.submit(run_shard, first, shard_command(a, first, size[first]), pure=False,
                                          key=f"shard_{first}-{run_id}-retry")
                    first_of[retry.key] = first
                    futures.append(retry)
                    queue.add(retry)
                    continue
                failed.append((first, code, err))
            done += 1
            flown += size[first] if code in COMPLETE else 0
            dt = time.time() - t0
            eta = dt / max(flown, 1) * (a.samples - flown)
            sys.stderr.write(f"dask_batch: {done}/{len(shards)} shards, {flown}/{a.samples} samples, "
                             f"{dt:.0f} s elapsed, ETA {eta:.0f} s\n")
    except KeyboardInterrupt:
        # drops the pending shards; running ones stop with a local cluster's workers (die_with_parent)
        sys.stderr.write("dask_batch: interrupted, cancelling the shards\n")
        client.cancel(futures)
        raise
    return shards, failed


def main(argv):
    """Plans, flies the shards, merges; exit 0 done, 2 bad input, 3 planning failed, 4 a shard failed
    twice, 130 interrupted."""
    a = parse_args(argv[1:])
    os.makedirs(a.out, exist_ok=True)
    merged = os.path.join(a.out, "batch.csv")
    if os.path.exists(merged):
        os.remove(merged)  # a stale merge must not pass for this run's
    if not plan(a):
        return 3
    from distributed import Client, LocalCluster

    cluster = None
    try:
        if a.scheduler:
            client = Client(a.scheduler)
        else:
            # one thread per worker: each shard is one single-threaded tiltwing process; the HTTP
            # server on any free port, as several clusters may share the machine
            cluster = LocalCluster(n_workers=a.local_workers or os.cpu_count(), threads_per_worker=1, processes=True,
                                   dashboard_address=":0")
            client = Client(cluster)
        try:
            shards, failed = fly(client, a)
        finally:
            client.close()
    except KeyboardInterrupt:
        return 130
    finally:
        if cluster is not None:
            cluster.close()
    if failed:
        for first, code, err in sorted(failed):
            sys.stderr.write(f"dask_batch: shard {first} (samples {first}..) failed twice, exit {code}; "
                             f"stderr of {os.path.join(a.out, f'shard_{first}')}:\n{err.strip()}\n")
        sys.stderr.write(f"dask_batch: {len(failed)} of {len(shards)} shards failed; {merged} not written\n")
        return 4
    inputs = [os.path.join(a.out, f"shard_{k}", "batch.csv") for k, _ in shards]
    seed = batch_seed(a, shards[0][0])
    return merge_batch.main(["merge_batch.py", merged, *inputs, "--band", str(a.band), "--seed", str(seed)])


if __name__ == "__main__":
    sys.exit(main(sys.argv))
