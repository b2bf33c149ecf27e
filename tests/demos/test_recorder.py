"""Recorded demonstrations: reproducible, end at the handle, varied, a clean file format."""

import json
import math
import subprocess
import sys

import numpy as np
import pytest

from fathom import scene
from fathom.tphsmm.quaternion import pose_compose, pose_inverse
from fathom.services.demos.recorder import DatasetError, load_dataset, record_dataset, sample_valve_pose, save_dataset
from fathom.tphsmm import quaternion as Q


@pytest.fixture(scope="module")
def data():
    return record_dataset(n=4, seed=3, T=200, dt=0.02)


def test_shapes_and_frames(data):
    assert data["x"].shape == (4, 200, 7)
    assert data["frame_poses"].shape == (4, 2, 7)
    assert list(data["frame_names"]) == ["base", "valve"]
    np.testing.assert_allclose(data["frame_poses"][:, 0], np.tile(scene.BASE_POSE, (4, 1)))
    np.testing.assert_allclose(np.linalg.norm(data["x"][..., 3:], axis=-1), 1.0, atol=1e-9)
    meta = json.loads(str(data["meta"]))
    assert meta["frame_names"] == ["base", "valve"] and meta["T"] == 200 and meta["seed"] == 3


def test_each_demo_ends_at_the_handle(data):
    for m in range(len(data["x"])):
        grasp = scene.grasp_pose(data["frame_poses"][m, 1])
        end = data["x"][m, -1]
        assert np.linalg.norm(end[:3] - grasp[:3]) <= 0.01
        assert math.degrees(Q.angle_between(end[3:], grasp[3:])) <= 5.0
        # and it starts well away from it
        assert np.linalg.norm(data["x"][m, 0, :3] - grasp[:3]) > 0.15


def test_final_approach_comes_straight_in_from_the_front(data):
    for m in range(len(data["x"])):
        V = data["frame_poses"][m, 1]
        local = np.array([pose_compose(pose_inverse(V), p)[:3] for p in data["x"][m]])
        near = local[:, 2] < 0.06  # the last 6 cm along the valve axis
        assert near.any()
        assert (local[near, 2] > -0.002).all()  # never behind the handle
        assert np.abs(local[near, :2]).max() < 0.01  # on the axis


def test_quaternions_are_hemisphere_consistent(data):
    q = data["x"][..., 3:]
    assert (np.sum(q[:, 1:] * q[:, :-1], axis=-1) > 0).all()  # continuous in time
    ref = q[0, 0]
    assert (q[:, 0] @ ref > 0).all()  # one hemisphere across demos


def test_reproducible_for_a_seed(data):
    again = record_dataset(n=4, seed=3, T=200, dt=0.02)
    np.testing.assert_array_equal(again["x"], data["x"])
    np.testing.assert_array_equal(again["frame_poses"], data["frame_poses"])
    other = record_dataset(n=1, seed=4, T=200, dt=0.02)
    assert np.abs(other["x"][0] - data["x"][0]).max() > 0.01


def test_demos_differ_in_path_and_timing(data):
    x, fp = data["x"], data["frame_poses"]
    local = np.array([[pose_compose(pose_inverse(fp[m, 1]), p)[:3] for p in x[m]] for m in range(len(x))])
    # in the valve frame the paths still differ by centimetres somewhere
    for a in range(len(x)):
        for b in range(a + 1, len(x)):
            assert np.linalg.norm(local[a] - local[b], axis=1).max() > 0.02
    # arrival times differ (time to come within 2 cm of the handle)
    arrive = [np.argmax(np.linalg.norm(local[m], axis=1) < 0.02) for m in range(len(x))]
    assert max(arrive) - min(arrive) >= 5  # >= 0.1 s spread
    # valve poses differ
    assert np.ptp(fp[:, 1, :3], axis=0).max() > 0.05


def test_saved_file_loads_without_pickle(tmp_path, data):
    path = save_dataset(tmp_path / "d.npz", data)
    with np.load(path, allow_pickle=False) as z:
        assert set(z.files) == {"x", "frame_poses", "frame_names", "dt", "seed", "meta"}
        np.testing.assert_array_equal(z["x"], data["x"])
    loaded = load_dataset(path)
    assert loaded["frame_names"] == ["base", "valve"] and loaded["dt"] == pytest.approx(0.02)
    assert loaded["meta"]["task"] == "valve_reach"


def test_bad_files_and_arguments(tmp_path):
    with pytest.raises(DatasetError, match="not found"):
        load_dataset(tmp_path / "missing.npz")
    bad = tmp_path / "bad.npz"
    bad.write_bytes(b"not a zip")
    with pytest.raises(DatasetError, match="npz"):
        load_dataset(bad)
    partial = tmp_path / "partial.npz"
    np.savez(partial, x=np.zeros((2, 3, 7)))
    with pytest.raises(DatasetError, match="missing"):
        load_dataset(partial)
    with pytest.raises(ValueError, match="n >= 1"):
        record_dataset(n=0)
    with pytest.raises(ValueError, match="multiple"):
        record_dataset(n=1, dt=0.0125)


def test_valve_poses_are_reachable_variety():
    rng = np.random.default_rng(0)
    poses = np.array([sample_valve_pose(rng) for _ in range(200)])
    np.testing.assert_allclose(np.linalg.norm(poses[:, 3:], axis=1), 1.0)
    assert (poses[:, 3] >= 0).all()
    assert (np.abs(poses[:, :3] - scene.DEFAULT_VALVE_POSE[:3]) <= [0.08, 0.2, 0.15]).all()


def test_cli_records_a_file(tmp_path):
    out = tmp_path / "cli.npz"
    res = subprocess.run(
        [sys.executable, "-m", "fathom", "demos", "record", "--n", "1", "--seed", "5", "--T", "50", "--out", str(out)],
        capture_output=True, text=True, timeout=120,
    )
    assert res.returncode == 0, res.stderr
    assert "demo 1/1" in res.stderr
    assert load_dataset(out)["x"].shape == (1, 50, 7)
    png = tmp_path / "demos.png"
    shown = subprocess.run([sys.executable, "-m", "fathom", "demos", "show", str(out), "--plot", str(png)],
                           capture_output=True, text=True, timeout=120)
    assert shown.returncode == 0, shown.stderr
    assert "1 demos x 50 samples" in shown.stdout
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000
    bad = subprocess.run([sys.executable, "-m", "fathom", "demos", "show", str(tmp_path / "nope.npz")], capture_output=True, text=True, timeout=60)
    assert bad.returncode == 2 and "not found" in bad.stderr


def test_expert_can_grasp_and_turn_the_valve():
    """With --turn the expert closes on the handle and turns it a quarter turn."""
    d = record_dataset(n=1, seed=5, T=320, dt=0.02, turn_deg=90.0)
    info = json.loads(str(d["meta"]))["demos"][0]
    assert info["valve_angle_deg"] >= 89.0
    end = d["x"][0, -1]
    turned = scene.grasp_pose(d["frame_poses"][0, 1], np.radians(info["valve_angle_deg"]))
    assert np.linalg.norm(end[:3] - turned[:3]) < 0.01
    assert np.degrees(Q.angle_between(end[3:], turned[3:])) < 5.0
    assert info["end_pos_error_m"] < 0.01
