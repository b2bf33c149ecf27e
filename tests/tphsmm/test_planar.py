import numpy as np
import pytest

from fathom.planar import example, tasks
from fathom.tphsmm import TPHSMM


@pytest.mark.parametrize("n_frames", [2, 3])
def test_planar_example_succeeds_in_a_changed_robot_space(n_frames, tmp_path):
    result = example.run(n_frames, seed=0)
    verdict = result.success()
    assert verdict["plan_reaches_target"] and verdict["mapped_reaches_target"]
    assert verdict["mapped_final_error_m"] < 0.02
    if n_frames == 3:
        assert verdict["plan_between_lines"] and verdict["mapped_between_lines"]
    png = example.figure(result, tmp_path / "fig.png")
    assert png.stat().st_size > 10_000


@pytest.mark.parametrize("n_frames", [2, 3])
def test_planar_success_rate_over_random_robot_scenes(n_frames):
    n_demos, K = example.SETUPS[n_frames]
    demos, frames, _ = tasks.make_task(n_frames, n_demos, seed=0)
    model = TPHSMM(n_states=K, seed=0).fit(demos, frames)
    rng = np.random.default_rng(11)
    ok = 0
    for _ in range(20):
        scene = tasks.random_scene(n_frames, rng)
        x = model.reproduce(scene.frames, scene.poses[0, :2], 300).x
        good = tasks.reached(x, scene.poses[1])
        if n_frames == 3:
            good &= tasks.passes_between_lines(x, scene.poses[2])
        ok += good
    assert ok >= 19  # measured 20/20 for both tasks
