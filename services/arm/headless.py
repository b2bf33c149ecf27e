"""Headless, faster-than-real-time driving of an ArmCore with a target function.

Used by the tests, the demonstration recorder and the benchmark; the in-process simulator can
drive the core the same way. Time is virtual: step k happens at t0 + k * dt.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Callable

import numpy as np

from .core import ArmCore, ArmOutputs, Target

#: target_fn(t, last_outputs) -> a new Target, or None to keep the last one (it then ages)
TargetFn = Callable[[float, ArmOutputs | None], Target | None]


@dataclass(frozen=True)
class Trace:
    t: np.ndarray  # (N,)
    q: np.ndarray  # (N, 6)
    tool_pose: np.ndarray  # (N, 7)
    tool_twist: np.ndarray  # (N, 6)
    tau: np.ndarray  # (N, 6)
    grasped: np.ndarray  # (N,) bool
    valve_angle: np.ndarray  # (N,)
    holding: np.ndarray  # (N,) bool
    handle_pos_error: np.ndarray  # (N,)
    handle_rot_error: np.ndarray  # (N,)
    wall_s: float
    sim_s: float

    @property
    def realtime_factor(self) -> float:
        return self.sim_s / self.wall_s if self.wall_s > 0 else float("inf")

    @property
    def last(self) -> dict:
        return {k: getattr(self, k)[-1] for k in ("t", "tool_pose", "grasped", "valve_angle", "handle_pos_error", "handle_rot_error")}


def run_headless(
    core: ArmCore,
    target_fn: TargetFn,
    duration: float,
    t0: float = 0.0,
    record_every: int = 1,
    grasp_fn: Callable[[float, ArmOutputs | None], bool | None] | None = None,
    stop_fn: Callable[[ArmOutputs], bool] | None = None,
) -> Trace:
    """Step ``core`` for ``duration`` seconds of virtual time as fast as the CPU allows,
    recording every ``record_every``-th step; ``stop_fn(outputs)`` True ends early."""
    if duration <= 0 or record_every < 1:
        raise ValueError(f"run_headless: duration must be > 0 and record_every >= 1, got {duration}, {record_every}")
    n = int(round(duration / core.dt))
    rec: dict[str, list] = {k: [] for k in Trace.__dataclass_fields__ if k not in ("wall_s", "sim_s")}
    out: ArmOutputs | None = None
    start_sim = core.sim_time
    wall0 = time.perf_counter()
    for k in range(n):
        t = t0 + k * core.dt
        target = target_fn(t, out)
        grasp = grasp_fn(t, out) if grasp_fn else None
        out = core.step(t, target, grasp)
        if k % record_every == 0 or k == n - 1:
            rec["t"].append(t)
            for name in ("q", "tool_pose", "tool_twist", "tau", "grasped", "valve_angle", "holding", "handle_pos_error", "handle_rot_error"):
                rec[name].append(getattr(out, name))
        if stop_fn is not None and stop_fn(out):
            break
    wall = time.perf_counter() - wall0
    arrays = {k: np.asarray(v) for k, v in rec.items()}
    return Trace(**arrays, wall_s=wall, sim_s=core.sim_time - start_sim)
