"""The multi-node path on this machine: a two-node Ray cluster (Ray's cluster utilities) runs a
sweep through ``--address``; its cases land on both nodes and its rows are a one-worker run's."""

from fathom.orchestration.runner.sweep.execute import run_sweep
from fathom.orchestration.runner.sweep.spec import SweepSpec
from fathom.orchestration.runner.sweep.store import MACHINERY, read_results

SPEC = SweepSpec(name="two-nodes", base="mixed-geo", cases=6, seed=2,
                 parameters={"valve_offset_m": {"uniform": [0.0, 0.3]}, "valve_rotation_deg": {"uniform": [0, 70]},
                             "link_profile": {"grid": ["lab", "leo"]}})


def _rows(run_dir):
    rows = sorted(read_results(run_dir).to_pylist(), key=lambda r: r["case"])
    return [{k: v for k, v in r.items() if k not in MACHINERY} for r in rows], rows


def test_a_sweep_spreads_over_two_nodes_and_gives_the_one_worker_rows(two_node_cluster, tmp_path):
    import ray

    nodes = {n["NodeID"] for n in ray.nodes() if n["Alive"]} if ray.is_initialized() else None
    out = run_sweep(SPEC, tmp_path / "cluster", address=two_node_cluster.address)
    assert out.workers == 2 and len(out.nodes) == 2 and out.errors == 0
    cluster_rows, raw = _rows(tmp_path / "cluster")
    assert {r["node_id"] for r in raw} == set(out.nodes)  # cases ran on both nodes
    assert nodes is None or set(out.nodes) <= nodes
    assert not ray.is_initialized()  # the sweep disconnected; the fixture stops the cluster

    single = run_sweep(SPEC, tmp_path / "single", workers=1)  # local Ray, one worker
    single_rows, raw1 = _rows(tmp_path / "single")
    assert len({r["node_id"] for r in raw1}) == 1
    assert cluster_rows == single_rows
    assert [r["case"] for r in single_rows] == list(range(6))
