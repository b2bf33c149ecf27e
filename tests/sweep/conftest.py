"""Sweep tests: small specs on fast scenarios, and Ray kept small (1-2 CPUs, the smallest object
store, no dashboard), shut down by the fixtures whatever the test did."""

import os
from pathlib import Path

import pytest

pytest.importorskip("ray", reason="fathom sweep needs the sweep extra: pip install -e '.[sweep]'")

os.environ.setdefault("MUJOCO_GL", "egl")
os.environ.setdefault("RAY_DEDUP_LOGS", "0")
# no usage reporting, no attempt to reach anything
os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")

OBJECT_STORE = 80 * 1024 * 1024


@pytest.fixture
def write_spec(tmp_path):
    """write_spec(name, text) -> the path of a spec file in the test's folder."""
    def write(name: str, text: str) -> Path:
        p = tmp_path / f"{name}.yaml"
        p.write_text(text)
        return p

    return write


@pytest.fixture(scope="module")
def local_ray():
    """One in-process local Ray (2 CPUs, as `fathom sweep --workers 2` starts it) for the
    tests of a module: a start costs seconds, so they share it (each sweep makes its own
    worker actors, and they die with it); shut down when the module is done, so no Ray runs
    beside the tests that follow."""
    import ray

    from fathom.orchestration.runner.sweep.execute import ray_init

    if not ray.is_initialized():
        ray_init(None, 2)
    yield
    if ray.is_initialized():
        ray.shutdown()


@pytest.fixture
def fresh_ray():
    """No Ray connected before or after the test (a test that starts one leaves none behind)."""
    import ray

    if ray.is_initialized():
        ray.shutdown()
    yield
    if ray.is_initialized():
        ray.shutdown()


@pytest.fixture
def two_node_cluster(fresh_ray):
    """A Ray cluster of two nodes on this machine, one CPU each (Ray's own cluster utilities:
    a head node and a second node, each with its own raylet), shut down even on failure."""
    from ray.cluster_utils import Cluster

    import ray

    cluster = Cluster()
    try:
        for attempt in range(3):  # a raylet may miss Ray's 30 s registration window on a loaded machine
            try:
                if cluster.head_node is None:
                    cluster.add_node(num_cpus=1, object_store_memory=OBJECT_STORE, include_dashboard=False)
                cluster.add_node(num_cpus=1, object_store_memory=OBJECT_STORE)
                break
            except Exception as exc:
                if "timed out during startup" not in str(exc) or attempt == 2:
                    raise
                cluster.shutdown()
                cluster = Cluster()
        cluster.wait_for_nodes()
        yield cluster
    finally:
        if ray.is_initialized():
            ray.shutdown()
        cluster.shutdown()
