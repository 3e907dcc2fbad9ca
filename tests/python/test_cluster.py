"""What batch(client=...) relies on without a cluster: Plan pickling, the shard split, the up-front checks.
The cluster itself is exercised by tests/dask (ctest dask_batch)."""

import pickle

import numpy as np
import pytest

import tiltwing
from tiltwing import cluster
from conftest import scenario_text
from test_render_batch import BATCH_SECTION


def test_a_plan_pickles_to_the_bit(planned):
    back = pickle.loads(pickle.dumps(planned))
    assert len(back) == len(planned) and back.source == planned.source
    for name in tiltwing.Plan.columns:
        assert np.array_equal(getattr(back, name), getattr(planned, name)), name
    assert back.summary == planned.summary


def test_a_read_plan_pickles_with_no_summary(planned, tmp_path):
    planned.write_csv(str(tmp_path / "plan.csv"))
    read = tiltwing.read_plan(str(tmp_path / "plan.csv"))
    back = pickle.loads(pickle.dumps(read))
    assert back.summary is None and np.array_equal(back.t, read.t)


def test_a_foreign_pickled_state_is_refused(planned):
    state = planned.__getstate__()
    with pytest.raises(ValueError, match="pickled state"):
        tiltwing.Plan.__new__(tiltwing.Plan).__setstate__((99,) + tuple(state[1:]))
    ragged = list(state)
    ragged[3] = [list(c) for c in state[3]]
    ragged[3][2] = ragged[3][2][:-1]
    with pytest.raises(ValueError, match="ragged"):
        tiltwing.Plan.__new__(tiltwing.Plan).__setstate__(tuple(ragged))


def test_the_shards_cover_the_range_once():
    assert cluster.split(5, 0, 2) == [(0, 2), (2, 2), (4, 1)]
    assert cluster.split(3, 7, 50) == [(7, 3)]
    for args, what in (((0, 0, 2), "samples"), ((3, -1, 2), "first_sample"), ((3, 0, 0), "shard_size")):
        with pytest.raises(ValueError, match=what):
            cluster.split(*args)


class UnusedClient:
    """Stands for a dask Client in the checks made before anything is submitted."""

    def submit(self, *args, **kwargs):
        raise AssertionError("nothing should reach the cluster")


def test_client_needs_a_batch_section_and_a_scenario_file(scenario, planned):
    with pytest.raises(tiltwing.ScenarioError, match="batch:"):
        tiltwing.batch(scenario, planned, client=UnusedClient())
    inline = tiltwing.parse_scenario(scenario_text() + BATCH_SECTION, "inline_batch.yaml")
    assert inline.has_batch and inline.batch_samples == 3 and inline.batch_seed == 7
    with pytest.raises(ValueError, match="read from a file"):
        tiltwing.batch(inline, planned, client=UnusedClient())
    with pytest.raises(ValueError, match="threads"):
        tiltwing.batch(inline, planned, threads=2, client=UnusedClient())
    with pytest.raises(ValueError, match="shard_size"):
        tiltwing.batch(inline, planned, shard_size=10)
    assert scenario.batch_samples is None and scenario.batch_seed is None
