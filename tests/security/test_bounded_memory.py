"""Memory that grew for ever: the engine's unlocated samples while it holds (one per arm
sample), the operator core's pose log (covered in tests/operator)."""

import numpy as np

from fathom.scenario import ROOT
from fathom.services.engine.config import EngineConfig
from fathom.services.engine.core import EngineCore
from fathom.tphsmm import TPHSMM
from fathom.wire.messages import ArmState


def test_unlocated_samples_stay_bounded_while_nobody_asks():
    model = TPHSMM.load(ROOT / "models" / "valve.tphsmm")
    core = EngineCore(EngineConfig(), model=model)
    core._locator = object()  # as after a locate: later samples queue until the next ask
    pose = [1.2, 0.0, -0.1, 1.0, 0.0, 0.0, 0.0]
    sizes = []
    for k in range(60_000):  # 20 minutes of arm samples at the model's 50 Hz
        core.on_arm_state(0.0, ArmState(seq=k % 2**32, stamp=k * model.dt, q=[0.0] * 6, dq=[0.0] * 6, tool_pose=pose,
                                        tool_twist=[0.0] * 6, tau=[0.0] * 6, grasped=False, valve_angle=0.0))
        if core._locator is None:
            core._locator = object()
        sizes.append(len(core._unlocated))
    limit = core.config.history_s / model.dt + 1
    assert max(sizes) <= limit
    assert len(core._history) <= limit + 1
    assert np.mean(sizes[-1000:]) < limit
