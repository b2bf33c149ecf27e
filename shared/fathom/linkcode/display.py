"""What the onshore side shows of the arm from the downlink (pure, clock-injected).

Two things arrive on ``ARM_STATE_DOWN``: the full :class:`ArmState` (joints, tool, grasp,
valve) at a low rate, and in mixed mode, when the scenario's ``link.downlink`` codes it, the
tool pose as a coded stream (``ARM_STREAM_TYPE`` packets on the downlink): the arm offers
its pose and measured twist to the shared predictor and sends knots only where the display
would be off by more than its tolerances. The display shows the coded pose while that stream is
alive, else the last full state's.
"""

from __future__ import annotations

import numpy as np

from fathom.linkcode.packet import ARM_STREAM_TYPE
from fathom.linkcode.stream import StreamDecoder
from fathom.wire.messages import ArmState

# the coded stream is taken for dead after this long without a packet (the arm sends one at
# least every keyframe_s, at most 5 s): the display falls back to the full state's pose
CODED_STALE_S = 6.0


class ArmDisplay:
    def __init__(self):
        self.state: ArmState | None = None  # the newest full state
        self.state_at: float | None = None  # when it arrived (receiver clock)
        self.decoder = StreamDecoder(type_id=ARM_STREAM_TYPE)

    def on_state(self, now: float, msg: ArmState) -> None:
        if self.state is None or msg.stamp >= self.state.stamp:
            self.state, self.state_at = msg, now

    def on_packet(self, now: float, payload) -> bool:
        """A coded packet arrived at ``now``; False (and counted) if malformed."""
        return self.decoder.receive(now, payload)

    @property
    def coded(self) -> bool:
        return self.decoder.predictor is not None

    def tool_pose(self, now: float) -> tuple[float, np.ndarray] | None:
        """(the time it shows, on the arm's clock; tool pose [x y z qw qx qy qz]) at ``now``,
        or None before anything arrived."""
        d = self.decoder
        if d.last_arrival is not None and now - d.last_arrival <= CODED_STALE_S:
            est = d.estimate(now)
            if est is not None:
                ts, p, q, _ = est
                return ts, np.array([*p, *q], dtype=float)
        if self.state is None:
            return None
        return self.state.stamp, np.asarray(self.state.tool_pose, dtype=float)
