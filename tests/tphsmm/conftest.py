import pytest

from fathom.synthetic import pose_reach
from fathom.tphsmm import TPHSMM


@pytest.fixture(scope="session")
def pose_data():
    return pose_reach(8, 200, seed=1)


@pytest.fixture(scope="session")
def pose_model(pose_data):
    demos, frames, _ = pose_data
    return TPHSMM(n_states=5, seed=0, task="valve", frame_names=["base", "valve"]).fit(demos[:6], frames[:6])
