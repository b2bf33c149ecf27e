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


@pytest.mark.slow
@pytest.mark.xdist_group("stack")  # a whole deployment
def test_the_same_path_as_a_user_types_it_ends_in_fathom_up(tmp_path):
    """The commands of docs/learning.md as subprocesses: fathom learn, fathom model publish
    --alias production, fathom up (said before it starts anything: no 'active' alias, and the
    command that fixes it), fathom model promote, fathom up: the valve turns with the user's
    model, fetched by the engine from that store."""
    import json
    import subprocess
    import sys

    def fathom(*args, timeout=300):
        return subprocess.run([sys.executable, "-m", "fathom", *map(str, args)], capture_output=True, text=True,
                              timeout=timeout, cwd=project_root())

    src = np.load(project_root() / "models" / "valve_demos.npz")
    demos = tmp_path / "mine.npz"
    np.savez(demos, x=np.array(src["x"][1:7]), frame_poses=np.array(src["frame_poses"][1:7]),
             frame_names=np.array(["base", "valve"]), dt=float(src["dt"]))
    model_file, store, runs = tmp_path / "mine.tphsmm", tmp_path / "store", tmp_path / "runs"
    learned = fathom("learn", demos, "--out", model_file, "--task", "valve")
    assert learned.returncode == 0, learned.stderr
    model_id = TPHSMM.load(model_file).model_id
    published = fathom("model", "publish", model_file, "--store", store, "--alias", "production", "--json")
    assert published.returncode == 0, published.stderr
    version = json.loads(published.stdout)["version"]

    refused = fathom("up", "mixed-geo", "--registry-store", store, "--runs", runs, timeout=120)
    assert refused.returncode == 2  # said before anything starts: no run folder either
    said = refused.stdout + refused.stderr
    assert "has no alias 'active'" in said and f"fathom model promote valve {version} active" in said, said[-2000:]
    assert not runs.exists() or not any(runs.iterdir())

    promoted = fathom("model", "promote", "valve", version, "active", "--store", store)
    assert promoted.returncode == 0, promoted.stderr
    ran = fathom("up", "mixed-geo", "--registry-store", store, "--runs", runs)
    assert ran.returncode == 0, (ran.stdout + ran.stderr)[-3000:]
    run_dir = max((p for p in runs.iterdir() if (p / "result.json").exists()), key=lambda p: p.stat().st_mtime)
    assert json.loads((run_dir / "result.json").read_text())["success"]
    assert (run_dir / "engine-cache" / f"{model_id}.tphsmm").is_file()  # the engine ran the user's model
