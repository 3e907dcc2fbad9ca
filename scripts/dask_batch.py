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
import functools
import json
import os
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(REPO, "scripts"))
import merge_batch  # noqa: E402  (scripts/ is not a package)


def _load_cluster():
    """python/tiltwing/cluster.py, the shard logic shared with tiltwing.batch(..., client=...), from this
    checkout's sources: it needs only the standard library, so the script runs without the built package."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("tiltwing_cluster", os.path.join(REPO, "python", "tiltwing",
                                                                                   "cluster.py"))
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module


cluster = _load_cluster()
try:
    # the shard task by value: the workers need the tiltwing binary only, not this module
    import cloudpickle
    cloudpickle.register_pickle_by_value(cluster)
except (ImportError, AttributeError):
    pass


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


def plan(a):
    """Plans once, so that every shard flies the same plan; returns False (with a message) on failure."""
    r = subprocess.run([a.tiltwing, "plan", a.scenario, "--out", os.path.join(a.out, "plan")],
                       stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    if r.returncode != 0:
        sys.stderr.write(f"dask_batch: tiltwing plan {a.scenario} exited {r.returncode}:\n"
                         f"{r.stderr.decode(errors='replace')[-cluster.STDERR_TAIL:]}\n")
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
    """Flies every shard as a tiltwing batch process (tiltwing.cluster: one retry, progress); returns the
    shards and the failures as (first, exit code, stderr tail)."""
    shards = cluster.split(a.samples, 0, a.shard_size)
    task = cluster.CliShard(functools.partial(shard_command, a))
    _, failed = cluster.fly_shards(client, shards, task, cluster.cli_shard_done)
    return shards, [v if isinstance(v, tuple) else (k, -1, v) for k, v in failed]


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

    local = None
    try:
        if a.scheduler:
            client = Client(a.scheduler)
        else:
            # one thread per worker: each shard is one single-threaded tiltwing process; the HTTP
            # server on any free port, as several clusters may share the machine
            local = LocalCluster(n_workers=a.local_workers or os.cpu_count(), threads_per_worker=1, processes=True,
                                   dashboard_address=":0")
            client = Client(local)
        try:
            shards, failed = fly(client, a)
        finally:
            client.close()
    except KeyboardInterrupt:
        return 130
    finally:
        if local is not None:
            local.close()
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
