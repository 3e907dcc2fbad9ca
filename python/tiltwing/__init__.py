"""tiltwing: plan, simulate and evaluate tiltwing VTOL transitions from Python.

The work is done by the C++ core (the same code as the ``tiltwing`` command); see docs/python.md.
"""

from . import _tiltwing
from ._tiltwing import (
    Batch,
    ModelError,
    OutputError,
    Plan,
    PlanFileError,
    PlanningError,
    PluginError,
    RenderError,
    Scenario,
    ScenarioError,
    SimLog,
    SimResult,
    SimulationError,
    Simulator,
    figures,
    load_scenario,
    parse_scenario,
    plan,
    read_plan,
    render,
    simulate,
)

from .cluster import ClusterBatch, ShardError


def batch(scenario, plan, samples=None, seed=None, controllers=None, threads=0, first_sample=0, *, client=None,
          shard_size=None):
    """Flies Monte Carlo samples of the scenario's batch section under built-in controllers.

    Without ``client``: on a pool of ``threads`` C++ threads here (0: all cores); returns a Batch. With a
    ``dask.distributed.Client``: in shards of ``shard_size`` samples (default 50), one task each on the
    cluster (one thread per task), merged here in sample order; returns a ClusterBatch whose samples and
    batch.csv equal the Batch of the same call without ``client``. The workers must import tiltwing and
    read the scenario's files at the same paths. Samples ``first_sample`` .. ``first_sample+samples-1``.
    """
    if client is None:
        if shard_size is not None:
            raise ValueError("shard_size is for client=: a local batch is not split into shards")
        return _tiltwing.batch(scenario, plan, samples=samples, seed=seed, controllers=controllers, threads=threads,
                               first_sample=first_sample)
    from . import cluster

    if not scenario.has_batch:
        raise ScenarioError(f"{scenario.file}: tiltwing batch needs a 'batch:' section with the distributions to "
                            "sample (docs/evaluation.md)")
    if threads != 0:
        raise ValueError("threads is for a local batch: with client=, every shard flies on one thread of a worker")
    n = scenario.batch_samples if samples is None else samples
    return cluster.batch_on_cluster(client, scenario, plan, n, seed, controllers, first_sample,
                                    cluster.DEFAULT_SHARD_SIZE if shard_size is None else shard_size)


__all__ = [
    "Batch",
    "ClusterBatch",
    "ModelError",
    "OutputError",
    "Plan",
    "PlanFileError",
    "PlanningError",
    "PluginError",
    "RenderError",
    "Scenario",
    "ScenarioError",
    "SimLog",
    "SimResult",
    "ShardError",
    "SimulationError",
    "Simulator",
    "batch",
    "figures",
    "load_scenario",
    "parse_scenario",
    "plan",
    "read_plan",
    "render",
    "simulate",
]
