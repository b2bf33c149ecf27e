"""``fathom bench engine``: the engine core's step costs (medians), in mixed and autonomous mode.

replan_ms continues the running forward variable, replanning the task's first plan (the longest)
again and again; replan_ms_in_task is the median over one task's replans, the arm on each plan
between them (max: its first); locate_catch_up_ms_per_s is what bringing it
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

    def arm(t, tool_pose=HOME_TOOL_POSE):
        return ArmState(seq=int(t * 1000) + 1, stamp=t, q=(0.0,) * 6, dq=(0.0,) * 6, tool_pose=tuple(tool_pose),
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
    say("the replans of one autonomous task, the arm on each plan (its catch-up timed apart below)")
    in_task = _replans_along_the_task(model, names, rb_poses, arm)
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
    say("the reach check of the key poses, once per located frame change (valves near, far and out of reach)")
    reach = _bench_reach(model, max(20, repeats // 10))
    return {
        **reach,
        "map_us": round(float(np.median(maps)) * 1e6, 2),
        "mixed_step_us": round(float(np.median(steps)) * 1e6, 2),
        "replan_ms": round(float(np.median(replans)) * 1e3, 3),
        "replan_ms_p90": round(float(np.percentile(replans, 90)) * 1e3, 3),
        "replan_ms_in_task": round(float(np.median(in_task)) * 1e3, 3),
        "replan_ms_in_task_max": round(float(np.max(in_task)) * 1e3, 3),
        "replans_in_task": len(in_task),
        "observed_history_steps": len(eng2._history),
        "locate_catch_up_ms_per_s": round(float(np.median(catchups)) * 1e3, 3),
        "locate_restart_ms": round(float(np.median(restarts)) * 1e3, 3),
    }


def _replans_along_the_task(model, names, rb_poses, arm, period_s: float = 0.5, n: int = 14) -> list[float]:
    """The autonomous replans of one task from its start (``replan_ms`` replans the first one
    over and over): between two, the arm samples of one period follow the last plan, and the
    running forward variable is brought up to date on them before the replan is timed."""
    from fathom.services.engine.config import EngineConfig
    from fathom.services.engine.core import EngineCore
    from fathom.wire.messages import OperatorCommand, PerceivedFrames

    eng = EngineCore(EngineConfig(status_hz=0.001, prediction_period_s=1e9), model)
    eng.on_perceived_frames(0.0, PerceivedFrames(seq=1, stamp=0.0, names=names, poses=rb_poses))
    t, dt = 0.0, model.dt
    for _ in range(int(round(1.0 / dt))):
        eng.on_arm_state(t, arm(t))
        t += dt
    eng.on_command(t, OperatorCommand(seq=1, stamp=t, command="request_autonomous"))
    eng.step(t)
    planner = eng._get_planner()
    times = []
    for _ in range(n):
        x = eng._auto.plan.x
        for j in range(1, int(round(period_s / dt)) + 1):
            t += dt
            eng.on_arm_state(t, arm(t, x[min(j, len(x) - 1)]))
        eng._located(planner)
        t0 = time.perf_counter()
        eng._replan(t)
        times.append(time.perf_counter() - t0)
    return times


def _bench_reach(model, repeats: int) -> dict:
    """What the engine pays when the robot's valve is located or moves: the model's state means
    in the robot's frames (Eqs. 4-5) and the reach check of the key poses (fathom.reach), over
    valves moved 0-40 cm and turned 0-90 degrees from the stock one (the valve-discrepancy
    sweep's range, fixed seed). Per verdict and overall: median, 90th percentile, max."""
    from fathom.reach import ReachChecker
    from fathom.scene import BASE_POSE, DEFAULT_VALVE_POSE, HOME_Q
    from fathom.services.engine.core import _reach_config
    from fathom.services.engine.config import EngineConfig
    from fathom.tphsmm import Frame
    from fathom.tphsmm import quaternion as quat

    checker = ReachChecker(config=_reach_config(EngineConfig()))
    rng = np.random.default_rng(0)
    times: dict[str, list[float]] = {}
    best: list[float] = []
    for i in range(repeats):
        d = rng.normal(size=3)
        d *= (0.4 * i / max(1, repeats - 1)) / np.linalg.norm(d)
        v = DEFAULT_VALVE_POSE.copy()
        v[:3] += d
        v[3:] = quat.mul(quat.from_axis_angle(rng.normal(size=3), np.radians(rng.uniform(0, 90))), v[3:])
        runs = []
        for _ in range(3):  # the best of three: what the check costs, less what the machine's load adds
            t0 = time.perf_counter()
            mu = model.gaussians_in([Frame.from_pose(BASE_POSE), Frame.from_pose(v)])[0]
            report = checker.check(mu, v, HOME_Q)
            runs.append(time.perf_counter() - t0)
        times.setdefault(report.verdict, []).append(runs[0])
        best.append(min(runs))
    every = [t for ts in times.values() for t in ts]
    out = {"reach_check_ms": round(float(np.median(every)) * 1e3, 3),
           "reach_check_ms_best_of_3": round(float(np.median(best)) * 1e3, 3),
           "reach_check_ms_best_of_3_max": round(float(np.max(best)) * 1e3, 3),
           "reach_check_ms_p90": round(float(np.percentile(every, 90)) * 1e3, 3),
           "reach_check_ms_max": round(float(np.max(every)) * 1e3, 3),
           "reach_checks": len(every)}
    for verdict, ts in sorted(times.items()):
        out[f"reach_check_ms_{verdict}"] = round(float(np.median(ts)) * 1e3, 3)
        out[f"reach_checks_{verdict}"] = len(ts)
    return out
