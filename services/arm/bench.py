"""Benchmark of the arm core: ``bench_arm() -> dict`` (wired into ``fathom bench arm``).

- step_us_median / step_us_p99: one 1 kHz step (Pinocchio kinematics + impedance law +
  limits + grasp check + mj_step), timed one by one over a reach-grasp-turn run whose target
  changes every 5 ms (as an engine streaming at 200 Hz would). Target p99 <= 200 us.
- realtime_factor_headless: virtual seconds per wall second of the same run through
  run_headless. Target >= 10.
"""

from __future__ import annotations

import math
import time

import numpy as np

from . import scene
from .core import ArmCore, Target
from .headless import run_headless


def _scenario(core: ArmCore, seconds: float, period_steps: int = 5) -> list[Target]:
    """Targets for reach (1.5 s) then a 90 degree turn, one per period, built up front so
    that building them is not timed."""
    V = core.valve_pose
    n = int(round(seconds / core.dt / period_steps)) + 1
    out = []
    for i in range(n):
        t = i * period_steps * core.dt
        a = 0.0 if t < 1.5 else min(1.0, (t - 1.5) / 2.0) * math.radians(92)
        out.append(Target.make(scene.grasp_pose(V, a), mode="autonomous"))
    return out


def bench_arm(seconds: float = 5.0, seed: int = 0) -> dict:
    del seed  # deterministic scenario; kept for a uniform bench signature
    period = 5
    # per-step timing
    core = ArmCore()
    targets = _scenario(core, seconds, period)
    n = int(round(seconds / core.dt))
    times = np.empty(n)
    step = core.step
    clock = time.perf_counter
    for k in range(n):
        tgt = targets[k // period] if k % period == 0 else None
        t0 = clock()
        out = step(k * core.dt, tgt)
        times[k] = clock() - t0
    us = times * 1e6

    # headless real-time factor on a fresh core, same scenario
    core2 = ArmCore()
    per_step = iter([targets[k // period] if k % period == 0 else None for k in range(n)])
    tr = run_headless(core2, lambda t, o: next(per_step), seconds, record_every=10)

    # the two big pieces in isolation
    q = core.mj_data.qpos[:6].copy()
    t0 = clock()
    for _ in range(2000):
        core.kinematics(q)
    kin_us = (clock() - t0) / 2000 * 1e6
    import mujoco

    t0 = clock()
    for _ in range(2000):
        mujoco.mj_step(core2.mj_model, core2.mj_data)
    mj_us = (clock() - t0) / 2000 * 1e6
    return {
        "step_us_median": float(np.median(us)),
        "step_us_p99": float(np.percentile(us, 99)),
        "step_us_max": float(us.max()),
        "realtime_factor_headless": float(tr.realtime_factor),
        "pinocchio_kinematics_us": kin_us,
        "mj_step_us": mj_us,
        "steps": n,
        "valve_angle_deg_end": math.degrees(out.valve_angle),
        "grasped_end": bool(out.grasped),
        "targets_p99_ok": bool(np.percentile(us, 99) <= 200.0),
        "realtime_ok": bool(tr.realtime_factor >= 10.0),
    }


if __name__ == "__main__":  # pragma: no cover
    import json

    print(json.dumps(bench_arm(), indent=2))
