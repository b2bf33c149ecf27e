"""What telemetry costs the processes that log: per call, per sample, and in a 1 kHz loop.

``bench_telemetry()`` returns the figures (µs); ``fathom bench telemetry`` prints them.
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

import numpy as np

from . import entities as te
from .recording import NullTelemetry, Telemetry


def _arm_state(i: int):
    from fathom.wire.messages import ArmState

    return ArmState(seq=i, stamp=0.0, q=[0.0] * 6, dq=[0.0] * 6, tool_pose=[1.2, 0.0, -0.1, 1.0, 0.0, 0.0, 0.0],
                    tool_twist=[0.0] * 6, tau=[0.1 * i % 3.0] * 6, grasped=False, valve_angle=0.0)


def _per_call_us(fn, n: int) -> float:
    t = time.perf_counter()
    for i in range(n):
        fn(i)
    return (time.perf_counter() - t) / n * 1e6


def _loop_steps_us(tel, n_steps: int, work_us: float) -> np.ndarray:
    """A stand-in 1 kHz loop: ~work_us of compute, state at 200 Hz, telemetry's own 50 Hz cap."""
    msgs = [_arm_state(i) for i in range(16)]
    a = np.random.default_rng(0).standard_normal((12, 12))
    reps = max(1, int(work_us / 5))
    out = np.empty(n_steps)
    for k in range(n_steps):
        t0 = time.perf_counter()
        for _ in range(reps):
            a = a @ a.T * 1e-2 + np.eye(12)  # a few µs of numpy, like a controller step
        if k % 5 == 0:
            te.arm_state(tel, msgs[k % 16])
        out[k] = (time.perf_counter() - t0) * 1e6
        # pace at ~1 kHz so the flusher thread runs as it would beside a real loop
        while time.perf_counter() - t0 < 1e-3:
            pass
    return out


def bench_telemetry(n: int = 20_000, loop_steps: int = 5_000, work_us: float = 50.0) -> dict:
    """Per-sample overhead of the buffered path, row-wise rr.log for comparison, the flush per
    sample, the disabled no-op, and a 1 kHz loop's step time with telemetry on vs off."""
    import rerun as rr

    with tempfile.TemporaryDirectory() as tmp:
        run = Path(tmp)
        null = NullTelemetry()
        msg = _arm_state(0)
        res: dict = {}
        res["disabled_arm_state_us"] = _per_call_us(lambda i: te.arm_state(null, msg), n)

        tel = Telemetry.open("bench", run, "bench-recording", start_time=time.time(), flush_s=3600.0)
        res["scalar_append_us"] = _per_call_us(lambda i: tel.scalar("b/s", 0.5, t=i * 1e-3), n)
        pose = [1.2, 0.0, -0.1, 1.0, 0.0, 0.0, 0.0]
        res["pose_append_us"] = _per_call_us(lambda i: tel.pose("b/p", pose, t=i * 1e-3), n)
        t = time.perf_counter()
        tel.flush()
        res["flush_per_sample_us"] = (time.perf_counter() - t) / (2 * n) * 1e6

        tel._next_due.clear()
        arm_n = n // 10

        def arm(i):
            tel._next_due.clear()  # defeat the rate cap: cost of one logged state (9 samples)
            te.arm_state(tel, msg)

        res["arm_state_logged_us"] = _per_call_us(arm, arm_n)
        t = time.perf_counter()
        tel.flush()
        res["arm_state_flush_us"] = (time.perf_counter() - t) / arm_n * 1e6
        res["arm_state_rate_capped_us"] = _per_call_us(lambda i: te.arm_state(tel, msg), n)  # mostly skipped
        tel.flush()
        durations = []  # what the flusher does each second in the arm: 50 states, 9 entities
        for _ in range(10):
            for _ in range(50):
                tel._next_due.clear()
                te.arm_state(tel, msg)
            t = time.perf_counter()
            tel.flush(yield_gil=True)
            durations.append((time.perf_counter() - t) * 1e3)
        res["arm_flush_per_second_ms"] = float(np.median(durations))

        m = 2000

        def row(i):
            tel.rec.set_time("run_time", duration=i * 1e-3)
            tel.rec.log("b/row", rr.Scalars(0.5))

        res["rr_log_scalar_us"] = _per_call_us(row, m)  # what a naive per-row log would cost
        tel.close()
        res["file_bytes_per_sample"] = tel.path.stat().st_size / (2 * n + 9 * (arm_n + 500) + m)

        off = _loop_steps_us(NullTelemetry(), loop_steps, work_us)
        on_tel = Telemetry.open("bench-loop", run, "bench-recording", start_time=time.time())
        on = _loop_steps_us(on_tel, loop_steps, work_us)
        on_tel.close()
        for name, a in (("loop_off", off), ("loop_on", on)):
            res[f"{name}_step_us_p50"] = float(np.percentile(a, 50))
            res[f"{name}_step_us_p99"] = float(np.percentile(a, 99))
            res[f"{name}_step_us_max"] = float(a.max())
        res["loop_steps"] = loop_steps
    return {k: (round(v, 3) if isinstance(v, float) else v) for k, v in res.items()}


if __name__ == "__main__":  # pragma: no cover
    import json

    print(json.dumps(bench_telemetry(), indent=1))
