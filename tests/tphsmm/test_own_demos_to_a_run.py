"""From demonstrations recorded elsewhere to a run, the documented path (docs/learning.md):
write the demonstration set, fathom learn (and its fit check), publish into the registry,
give it the alias the services run, run the task with it."""

import argparse

import numpy as np
import pytest

from fathom.orchestration.commands import learn
from fathom.orchestration.runner.sim import run_sim
from fathom.scenario import load_scenario, project_root
from fathom.registry.errors import NotFoundError
from fathom.services.registry.store import Store
from fathom.tphsmm import TPHSMM

pytestmark = pytest.mark.timeout(300)


def test_own_demonstrations_to_a_run(tmp_path, capsys):
    # 1. demonstrations recorded elsewhere, written in the set's format: x (M, T, 7) [p, q wxyz]
    # in the robot's base frame, frame_poses (M, P, 7) each demo's frames as poses, frame_names, dt
    src = np.load(project_root() / "models" / "valve_demos.npz")
    x = np.array(src["x"][:6])
    poses = np.array(src["frame_poses"][:6])
    demos = tmp_path / "mine.npz"
    np.savez(demos, x=x, frame_poses=poses, frame_names=np.array(["base", "valve"]), dt=float(src["dt"]))

    # 2. learn, and read the fit check
    parser = argparse.ArgumentParser()
    learn.add_arguments(parser)
    out = tmp_path / "mine.tphsmm"
    assert learn.run(parser.parse_args([str(demos), "--out", str(out), "--task", "valve"])) == 0
    printed = capsys.readouterr()
    assert "fit check on the training demonstrations" in printed.out and "collapsed" not in printed.out
    assert "warning" not in printed.err
    model = TPHSMM.load(out)
    assert model.n_states_ == 5 and model.diagnostic_ is None  # the check is printed, not stored
    assert model.task == "valve"

    # 3. publish; the services run task@active: a store without that alias says how to add it
    with Store(tmp_path / "registry") as store:
        info = store.publish(out.read_bytes(), by="me", now=1.0, alias="production").info
        with pytest.raises(NotFoundError, match=f"fix: fathom model promote valve {info.version} active"):
            store.resolve("valve", "active")
        store.promote("valve", info.version, "active", by="me", now=2.0)
        _, data = store.read("valve", store.resolve("valve", "active").version)
    running = TPHSMM.from_bytes(data)
    assert running.model_id == model.model_id

    # 4. the task run with it (the in-process simulator, as fathom sim runs it)
    result = run_sim(load_scenario("mixed-geo"), model=running)
    assert result.success, result.reason
    assert result.grasp_pos_error_m < 0.01
