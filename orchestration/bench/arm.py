"""Benchmark of the arm core: ``bench_arm() -> dict`` (wired into ``fathom bench arm``).

- step_us_median / step_us_p99: one 1 kHz step (Pinocchio kinematics + impedance law +
  limits + grasp check + mj_step), timed one by one over a reach-grasp-turn run whose target
  changes every 5 ms (as an engine streaming at 200 Hz would). Target p99 <= 200 us.
- realtime_factor_headless: virtual seconds per wall second of the same run through
  run_headless. Target >= 10.
- loaded_*: the real 1 kHz loop under load, as a deployment runs it: ``fathom arm`` as its own
  process on a Zenoh router, its camera on (25 frames/s, rendered and encoded in the camera's
  process), its recording on, an engine stand-in streaming targets at 200 Hz, and one busy
  process per CPU core at normal priority standing in for the other services (and whatever
  else shares the machine). Figures from the arm's own loop statistics: the fraction of steps
  late (ended after the next tick, skipped ticks included), the most a step was late, the p99
  step. Targets: <= 0.1 % late, none late by more than 2 ms.
"""

from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np

from fathom import scene
from fathom.services.arm.core import ArmCore, Target
from fathom.services.arm.headless import run_headless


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


def _burn(stop_at: float) -> None:  # pragma: no cover - runs in a child process
    x = 0
    while time.monotonic() < stop_at:
        x += 1


def loop_floor(seconds: float = 5.0, rt_priority: int = 10, nice: int = -10) -> dict:
    """A bare 1 kHz sleeping loop (no work, no other thread) at the loop's priority: how late the
    machine itself wakes a thread up, the reference for the loaded figures."""
    import threading

    from fathom.services.arm.loop import LoopStats, RealtimeSchedule
    from fathom.services.arm.service import _raise_priority

    out: dict = {}

    def run() -> None:
        priority, restore = _raise_priority(rt_priority, nice)
        st = LoopStats()
        sched = RealtimeSchedule(0.001, 20, st)
        for _ in range(int(seconds * 1000)):
            sched.wait()
            sched.done(time.monotonic())
        if restore is not None:
            restore()
        s = st.summary()
        out.update(floor_late_percent=100.0 * s["late_fraction"], floor_max_late_ms=s["max_late_ms"],
                   floor_priority=priority)

    t = threading.Thread(target=run)  # its own thread: the priority goes with it
    t.start()
    t.join()
    return out


def bench_arm_loaded(seconds: float = 15.0, camera_hz: float = 25.0, burners: int | None = None) -> dict:
    """The arm's loop timing over ``seconds`` with the camera, recording, targets and CPU load."""
    import json
    import multiprocessing
    import os
    import subprocess
    import sys
    import tempfile
    import uuid

    from fathom.bus import free_port, open_session
    from fathom.environment import child_env, library_default
    from fathom.launch import _port_open
    from fathom.wire import codec, keys
    from fathom.wire.auth import Signer, load_key, write_key_file
    from fathom.services.arm.wire_convert import target_to_wire

    n_burn = (os.cpu_count() or 2) if burners is None else burners
    with tempfile.TemporaryDirectory(prefix="fathom-bench-arm-") as tmp:
        run = Path(tmp)
        key_file = write_key_file(run / "link.key")
        port = free_port()
        router = f"tcp/127.0.0.1:{port}"
        library_default("MUJOCO_GL", "egl")
        env = child_env({"FATHOM_AUTH_KEY_FILE": str(key_file), "FATHOM_RUN_DIR": str(run),
                         "FATHOM_RECORDING_ID": str(uuid.uuid4()), "FATHOM_RUN_START": repr(time.time())})
        procs = [subprocess.Popen([sys.executable, "-m", "fathom", "router", "--listen", router], env=env,
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
        try:
            deadline = time.monotonic() + 30.0
            while not _port_open(port):
                if time.monotonic() > deadline:
                    raise RuntimeError("the bench's Zenoh router did not open its port within 30 s")
                time.sleep(0.1)
            stats_file = run / "arm_stats.json"
            arm = subprocess.Popen([sys.executable, "-m", "fathom", "arm", "--router", router, "--duration", str(seconds),
                                    "--camera-rate", str(camera_hz), "--stats-file", str(stats_file)],
                                   env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
            procs.append(arm)
            core = ArmCore()
            targets = _scenario(core, seconds + 5.0, period_steps=5)
            ctx = multiprocessing.get_context("spawn")
            burn = [ctx.Process(target=_burn, args=(time.monotonic() + seconds + 30.0,), daemon=True) for _ in range(n_burn)]
            for b in burn:
                b.start()
            try:
                with open_session(connect=[router]) as session:
                    pub = session.declare_publisher(keys.ARM_TARGET)
                    signer = Signer(load_key(key_file))
                    i, t_next = 0, time.monotonic()
                    while arm.poll() is None:
                        now = time.time()  # signed as the engine signs its targets: the arm refuses unsigned ones
                        payload = codec.encode(target_to_wire(targets[min(i, len(targets) - 1)], i, now))
                        pub.put(payload, attachment=signer.sign(keys.ARM_TARGET, payload, now))
                        i += 1
                        t_next += 0.005
                        time.sleep(max(0.0, t_next - time.monotonic()))
                    pub.undeclare()
            finally:
                for b in burn:
                    b.terminate()
            _, err = arm.communicate(timeout=30.0)
            if arm.returncode != 0 or not stats_file.exists():
                raise RuntimeError(f"fathom arm failed under load (exit {arm.returncode}): {err[-800:]}")
            st = json.loads(stats_file.read_text())
        finally:
            for p in procs:
                if p.poll() is None:
                    p.terminate()
                    p.wait(10.0)
    return {
        "loaded_seconds": seconds,
        "loaded_burners": n_burn,
        "loaded_camera_frames": st["camera"],
        "loaded_steps": st["steps"],
        "loaded_late_steps": st["late_steps"],
        "loaded_late_percent": 100.0 * st["late_fraction"],
        "loaded_max_late_ms": st["max_late_ms"],
        "loaded_step_us_p99": st["step_us_p99"],
        "loaded_step_us_max": st["step_us_max"],
        "loaded_priority": st["priority"],
        "loaded_targets_accepted": st.get("targets", 0),
        "loaded_targets_unauthenticated": st.get("targets_unauthenticated", 0),
        "loaded_ok": bool(st["late_fraction"] <= 1e-3 and st["max_late_ms"] <= 2.0),
    }


def bench_arm(seconds: float = 5.0, seed: int = 0, loaded: bool = True, floor_s: float = 5.0, loaded_s: float = 15.0,
              burners: int | None = None) -> dict:
    """``seconds`` of the per-step and headless figures; ``loaded``: also the bare loop's floor
    (``floor_s``) and the loop under the camera, recording, targets and ``burners`` CPU-bound
    processes (default one per core) for ``loaded_s``."""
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
        **(loop_floor(floor_s) if loaded else {}),
        **(bench_arm_loaded(loaded_s, burners=burners) if loaded else {}),
    }


if __name__ == "__main__":  # pragma: no cover
    import json

    print(json.dumps(bench_arm(), indent=2))
