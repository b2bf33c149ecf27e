"""Conversions between the arm core's numpy types and the wire messages (fathom.wire)."""

from __future__ import annotations

import numpy as np

from fathom.wire.messages import ArmState, ArmTarget, PerceivedFrames

from .core import ArmOutputs, Target


def target_from_wire(msg: ArmTarget) -> Target:
    """ArmTarget -> core Target (all-zero stiffness/damping: the arm's configured compliance)."""
    return Target.make(
        msg.pose,
        twist=msg.twist,
        stiffness=np.asarray(msg.stiffness, dtype=float).reshape(6, 6),
        damping=np.asarray(msg.damping, dtype=float).reshape(6, 6),
        mode=msg.mode,
    )


def target_to_wire(target: Target, seq: int, stamp: float) -> ArmTarget:
    """core Target -> ArmTarget (for senders: the engine, tests, tools)."""
    K = np.zeros((6, 6)) if target.stiffness is None else target.stiffness
    D = np.zeros((6, 6)) if target.damping is None else target.damping
    return ArmTarget(
        seq=seq, stamp=stamp, pose=target.pose.tolist(), twist=target.twist.tolist(),
        stiffness=K.ravel().tolist(), damping=D.ravel().tolist(), mode=target.mode,
    )


def state_to_wire(out: ArmOutputs, seq: int, stamp: float) -> ArmState:
    return ArmState(
        seq=seq, stamp=stamp, q=out.q.tolist(), dq=out.dq.tolist(), tool_pose=out.tool_pose.tolist(),
        tool_twist=out.tool_twist.tolist(), tau=out.tau.tolist(), grasped=out.grasped, valve_angle=out.valve_angle,
    )


def frames_to_wire(names: list[str], poses: np.ndarray, seq: int, stamp: float) -> PerceivedFrames:
    return PerceivedFrames(seq=seq, stamp=stamp, names=list(names), poses=[p.tolist() for p in poses])
