from pathlib import Path

import numpy as np
import pytest

from fathom.tphsmm import TPHSMM, Frame

DEMOS = Path(__file__).resolve().parents[2] / "models" / "valve_demos.npz"


@pytest.fixture(scope="session")
def valve_data():
    d = np.load(DEMOS, allow_pickle=False)
    demos = [d["x"][m] for m in range(d["x"].shape[0])]
    frames = [[Frame.from_pose(p) for p in d["frame_poses"][m]] for m in range(len(demos))]
    return demos, frames, d["frame_poses"], float(d["dt"])


@pytest.fixture(scope="session")
def valve_model(valve_data):
    demos, frames, _, dt = valve_data
    return TPHSMM(n_states=5, seed=0, dt=dt, task="valve", frame_names=["base", "valve"]).fit(demos[:6], frames[:6])
