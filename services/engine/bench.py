"""``fathom bench engine``: the engine core's step costs (medians), in mixed and autonomous mode.

replan_ms continues the running forward variable; locate_catch_up_ms_per_s is what bringing it
up to date on one second of arm samples (the model's 50 Hz) costs, locate_restart_ms the
refilter of the whole history it does every history_s."""

from __future__ import annotations

import time

import numpy as np


def bench_engine(repeats: int = 400, progress=None) -> dict:
    from fathom.scenario import load_scenario
    from fathom.scene import BASE_POSE, HOME_TOOL_POSE
    from fathom.services.engine.config import EngineConfig
    from fathom.services.engine.core import EngineCore
    from fathom.services.operator.api import TaskScript
    from fathom.tphsmm import TPHSMM, Frame
    from fathom.wire.messages import ArmState, OperatorCommand, OperatorFrames, OperatorState, PerceivedFrames

    say = progress or (lambda m: None)
    sc = load_scenario("mixed-geo")
    model = TPHSMM.load(sc.path(sc.model))
    names = model.metadata["frame_names"]
    op_poses = [tuple(BASE_POSE), tuple(sc.scene.operator_valve)]
    rb_poses = [tuple(BASE_POSE), tuple(sc.scene.robot_valve)]
    script = TaskScript(sc.scene.operator_valve)
    mapper = model.mapper([Frame.from_pose(np.asarray(p)) for p in op_poses])

    def arm(t):
        return ArmState(seq=int(t * 1000) + 1, stamp=t, q=(0.0,) * 6, dq=(0.0,) * 6, tool_pose=tuple(HOME_TOOL_POSE),
                        tool_twist=(0.0,) * 6, tau=(0.0,) * 6, grasped=False, valve_angle=0.0)

    eng = EngineCore(EngineConfig(status_hz=0.001, prediction_period_s=1e9), model)
    eng.on_operator_frames(0.0, OperatorFrames(seq=1, stamp=0.0, names=names, poses=op_poses))
    eng.on_perceived_frames(0.0, PerceivedFrames(seq=1, stamp=0.0, names=names, poses=rb_poses))
    eng.on_arm_state(0.0, arm(0.0))
    say("mixed step (map onto the robot's frames)")
    steps, maps = [], []
    for i in range(repeats):
        t = 0.01 * (i + 1)
        x = script.pose(min(t, 3.0))
        h = mapper.importance(x)
        eng.on_operator_state(t, OperatorState(seq=i + 1, stamp=t, model_id=model.short_id, pose=tuple(x), h=tuple(h)))
        m = eng._get_mapper()
        t0 = time.perf_counter()
        m.map(x, h)
        maps.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        eng.step(t)
        steps.append(time.perf_counter() - t0)
    say("autonomous replan inside the engine loop")
    eng2 = EngineCore(EngineConfig(status_hz=0.001, prediction_period_s=1e9), model)
    eng2.on_perceived_frames(0.0, PerceivedFrames(seq=1, stamp=0.0, names=names, poses=rb_poses))
    for i in range(200):
        eng2.on_arm_state(0.02 * i, arm(0.02 * i))
    eng2.on_command(4.0, OperatorCommand(seq=1, stamp=4.0, command="request_autonomous"))
    eng2.step(4.0)
    replans = []
    for i in range(max(20, repeats // 20)):
        t0 = time.perf_counter()
        eng2._replan(4.0 + i)
        replans.append(time.perf_counter() - t0)
    say("catching the running forward variable up on 1 s of arm samples, and its restart on the history")
    catchups, restarts = [], []
    t = 4.0
    planner = eng2._get_planner()
    for i in range(max(10, repeats // 40)):
        for _ in range(50):
            t += 0.02
            eng2.on_arm_state(t, arm(t))
        t0 = time.perf_counter()
        eng2._located(planner)  # one batch pass over the 50 samples since the last replan
        catchups.append(time.perf_counter() - t0)
        eng2._locator = None
        t0 = time.perf_counter()
        eng2._located(planner)
        restarts.append(time.perf_counter() - t0)
    return {
        "map_us": round(float(np.median(maps)) * 1e6, 2),
        "mixed_step_us": round(float(np.median(steps)) * 1e6, 2),
        "replan_ms": round(float(np.median(replans)) * 1e3, 3),
        "replan_ms_p90": round(float(np.percentile(replans, 90)) * 1e3, 3),
        "observed_history_steps": len(eng2._history),
        "locate_catch_up_ms_per_s": round(float(np.median(catchups)) * 1e3, 3),
        "locate_restart_ms": round(float(np.median(restarts)) * 1e3, 3),
    }
