"""Monte Carlo batches spread over a Dask cluster (docs/python.md, docs/evaluation.md).

A batch is cut into shards of consecutive samples. Sample i's seed depends on the batch seed and i only,
so shard K..K+M-1 flown anywhere gives the rows a single batch writes for those samples, and the shards
concatenated in order are that batch. This module holds the part shared by ``tiltwing.batch(...,
client=...)`` (each shard a ``tiltwing.batch`` call inside a worker) and ``scripts/dask_batch.py`` (each
shard a ``tiltwing batch`` process): the split, the submission under keys unique to the run, one retry of a
failed shard, progress on stderr, and cancelling on Ctrl-C.

Only the standard library is imported at module level: Dask is needed once a client is used.
"""

import os
import subprocess
import sys
import tempfile
import time
import uuid

# tiltwing batch's exit codes that still leave a complete batch.csv: 0 done, 1 a failure-rate gate
CLI_COMPLETE = (0, 1)
STDERR_TAIL = 2000
DEFAULT_SHARD_SIZE = 50


class ShardError(RuntimeError):
    """A shard of a batch on a Dask cluster failed twice; ``failures`` lists (first sample, code, detail)."""

    def __init__(self, message, failures):
        super().__init__(message)
        self.failures = failures


def split(samples, first_sample=0, shard_size=DEFAULT_SHARD_SIZE):
    """The shards of samples first_sample .. first_sample+samples-1: a list of (first, count)."""
    if samples < 1:
        raise ValueError(f"samples must be at least 1, got {samples}")
    if first_sample < 0:
        raise ValueError(f"first_sample must not be negative, got {first_sample}")
    if shard_size < 1:
        raise ValueError(f"shard_size must be at least 1, got {shard_size}")
    end = first_sample + samples
    return [(k, min(shard_size, end - k)) for k in range(first_sample, end, shard_size)]


def fly_shards(client, shards, task, done_ok, label="dask_batch", log=sys.stderr):
    """Runs ``task(first, count)`` for every shard on the cluster, each retried once when it fails.

    ``task`` must be picklable; it returns a value that ``done_ok(value)`` judges (True: the shard is
    complete), or raises. Progress goes to ``log``. Returns ({first: value} of the complete shards, the
    failures as (first, value or exception text) in sample order). Ctrl-C cancels the shards and re-raises.
    """
    from distributed import as_completed

    size = dict(shards)
    # keys unique to this run: a shared scheduler would hand another run's result for a repeated key
    run_id = uuid.uuid4().hex[:8]
    futures = [client.submit(task, k, n, pure=False, key=f"shard_{k}-{run_id}") for k, n in shards]
    first_of = {f.key: k for f, (k, _) in zip(futures, shards)}
    tries = {k: 1 for k, _ in shards}
    results, failed = {}, []
    done, flown, t0 = 0, 0, time.time()
    total = sum(size.values())
    queue = as_completed(futures)
    try:
        for fut in queue:
            first = first_of[fut.key]
            try:
                value = fut.result()
                ok = done_ok(value)
            except Exception as e:  # the task raised, or its worker died (KilledWorker)
                value, ok = f"{type(e).__name__}: {e}", False
            if not ok:
                if tries[first] == 1:
                    tries[first] = 2
                    log.write(f"{label}: shard {first} failed ({describe(value)}); retrying once\n")
                    retry = client.submit(task, first, size[first], pure=False, key=f"shard_{first}-{run_id}-retry")
                    first_of[retry.key] = first
                    futures.append(retry)
                    queue.add(retry)
                    continue
                failed.append((first, value))
            else:
                results[first] = value
                flown += size[first]
            done += 1
            dt = time.time() - t0
            eta = dt / max(flown, 1) * (total - flown)
            log.write(f"{label}: {done}/{len(shards)} shards, {flown}/{total} samples, "
                      f"{dt:.0f} s elapsed, ETA {eta:.0f} s\n")
    except KeyboardInterrupt:
        # drops the pending shards; running CLI shards stop with a local cluster's workers (die_with_parent)
        log.write(f"{label}: interrupted, cancelling the shards\n")
        client.cancel(futures)
        raise
    return results, sorted(failed, key=lambda f: f[0])


def describe(value):
    """A failed shard's value in one line: a CLI shard's exit code, else the exception text."""
    if isinstance(value, tuple) and len(value) == 3:
        return f"exit {value[1]}"
    return str(value).splitlines()[0][:200] if str(value) else "failed"


# ---- shards as `tiltwing batch` processes (scripts/dask_batch.py) ----

def die_with_parent():
    """In the child, before exec: SIGTERM tiltwing if its worker goes away (a cluster closed on Ctrl-C)."""
    import ctypes
    import signal
    try:
        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG, Linux only
    except (OSError, AttributeError):
        pass


class CliShard:
    """A picklable task running ``tiltwing batch`` for one shard: ``command(first, count)`` is its command
    line; a call returns (first, exit code, stderr tail)."""

    def __init__(self, command):
        self.command = command

    def __call__(self, first, count):
        cmd = self.command(first, count)
        # the progress bar on stderr is mostly carriage returns: keep only the tail for error reports
        try:
            r = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, preexec_fn=die_with_parent)
        except OSError as e:  # e.g. no binary at that path on this worker
            return first, 127, f"{cmd[0]}: {e}"
        return first, r.returncode, r.stderr.decode(errors="replace")[-STDERR_TAIL:]


def cli_shard_done(value):
    return value[1] in CLI_COMPLETE


# ---- shards as tiltwing.batch calls inside the workers (tiltwing.batch(..., client=...)) ----

class PackageShard:
    """A picklable task flying one shard with tiltwing.batch on a worker, one thread, as the CLI's shards.

    The scenario travels as its file's path (the workers must read the same files: the scenario, its
    includes and the aircraft model), the plan pickled (every column to the bit). A call returns
    (first, batch.csv text, Batch.samples, controllers).
    """

    def __init__(self, scenario_file, plan, seed, controllers):
        self.scenario_file = scenario_file
        self.plan = plan
        self.seed = seed
        self.controllers = controllers

    def __call__(self, first, count):
        import tiltwing

        sc = tiltwing.load_scenario(self.scenario_file)
        b = tiltwing._tiltwing.batch(sc, self.plan, samples=count, seed=self.seed, controllers=self.controllers,
                                     threads=1, first_sample=first)
        fd, path = tempfile.mkstemp(prefix="tiltwing_shard_", suffix=".csv")
        os.close(fd)
        try:
            b.write_csv(path)
            with open(path, encoding="utf-8") as f:
                text = f.read()
        finally:
            os.remove(path)
        return first, text, b.samples, b.controllers


class ClusterBatch:
    """A batch flown on a Dask cluster: the rows of batch.csv and the per-sample arrays of ``Batch.samples``.

    ``controllers``, ``samples`` and ``write_csv(path)`` are those of the ``Batch`` the same call without
    ``client`` returns (the same values, the same file to the byte). The batch-wide statistics
    (``Batch.summary``, ``Batch.comparison``) are computed by the C++ over every sample in one process and
    are not rebuilt here: run ``scripts/merge_batch.py`` on the written batch.csv for them.
    """

    def __init__(self, csv_text, samples, controllers, seed, shards):
        self.csv = csv_text
        self.samples = samples
        self.controllers = controllers
        self.seed = seed
        self.shards = shards

    def write_csv(self, path):
        """Writes batch.csv (atomically: a temporary name in the same folder, then renamed)."""
        folder = os.path.dirname(os.path.abspath(path))
        fd, tmp = tempfile.mkstemp(prefix=".batch_", suffix=".csv.tmp", dir=folder)
        try:
            with os.fdopen(fd, "w", encoding="utf-8", newline="") as f:
                f.write(self.csv)
            os.replace(tmp, path)
        except BaseException:
            if os.path.exists(tmp):
                os.remove(tmp)
            raise

    @property
    def summary(self):
        raise AttributeError("a batch flown with client= has no summary: write_csv() and run scripts/merge_batch.py "
                             "on it for the statistics, or fly it without client=")

    @property
    def comparison(self):
        raise AttributeError("a batch flown with client= has no comparison table: write_csv() and run "
                             "scripts/merge_batch.py on it, or fly it without client=")

    def __repr__(self):
        n = len(next(iter(self.samples.values()))["failed"]) if self.samples else 0
        return f"<tiltwing.ClusterBatch {n} samples x {len(self.controllers)} controllers, {len(self.shards)} shards>"


def merge(parts):
    """The shards' (first, csv text, samples, controllers) in sample order, as one ClusterBatch's parts."""
    import numpy as np

    parts = sorted(parts, key=lambda p: p[0])
    header = None
    lines = []
    for first, text, _, _ in parts:
        head, _, body = text.partition("\n")
        if header is None:
            header = head
        elif head != header:
            raise RuntimeError(f"shard {first} wrote another batch.csv header than shard {parts[0][0]}")
        lines.append(body)
    controllers = parts[0][3]
    samples = {}
    for name in controllers:
        merged = {}
        for key in parts[0][2][name]:
            values = [p[2][name][key] for p in parts]
            if key == "status":
                merged[key] = [s for v in values for s in v]
            else:
                merged[key] = np.concatenate(values)
        samples[name] = merged
    return header + "\n" + "".join(lines), samples, controllers


def batch_on_cluster(client, scenario, plan, samples, seed, controllers, first_sample, shard_size, log=sys.stderr):
    """tiltwing.batch(..., client=client): the shards on the cluster, merged here; a ClusterBatch."""
    path = os.path.abspath(scenario.file)
    if not os.path.isfile(path):
        raise ValueError(f"client= needs a scenario read from a file the workers can read (tiltwing.load_scenario); "
                         f"{scenario.file!r} is not a file")
    shards = split(samples, first_sample, shard_size)
    task = PackageShard(path, plan, seed, controllers)
    results, failed = fly_shards(client, shards, task, lambda v: True, label="tiltwing.batch", log=log)
    if failed:
        detail = "; ".join(f"shard {k} (samples {k}..): {describe(v)}" for k, v in failed)
        raise ShardError(f"{len(failed)} of {len(shards)} shards failed twice: {detail}", failed)
    csv_text, merged, names = merge(list(results.values()))
    return ClusterBatch(csv_text, merged, names, seed, shards)
