"""One case of a sweep alone, with a Rerun recording on the simulated clock.

``fathom sim SPEC --case N`` builds case N exactly as the sweep did (same scenario, same seed)
and runs it in this process; :class:`SimRecorder` logs the run into
``<run_dir>/rerun/sim.rrd`` (merged into ``recording.rrd`` for ``fathom view``), with the
entity names of ``fathom up``'s recordings and ``run_time`` = simulated seconds.
"""

from __future__ import annotations

import uuid
from pathlib import Path

import numpy as np

from fathom.telemetry import Telemetry, entities, merge_run

LINK_CODES = entities.LINK_STATE_CODES


class SimRecorder:
    """``run_sim``'s observer: poses, mode, valve, torques and link state at each engine tick."""

    def __init__(self, run_dir: str | Path, name: str, every: int = 1):
        self.run_dir = Path(run_dir)
        self.tel = Telemetry("sim", self.run_dir / "rerun" / "sim.rrd", recording_id=f"{name}-{uuid.uuid4().hex[:8]}",
                             start_time=0.0, flush_s=3600.0)
        self._mode = None
        self._n_op = 0
        self.every = every
        self._i = 0

    def __call__(self, now, out, engine, link, operator) -> None:
        self._i += 1
        if self._i % self.every:
            return
        tel = self.tel
        tel.pose("robot/tool", out.tool_pose, t=now)
        target = getattr(engine, "_last_target_pose", None)
        if target is not None:
            tel.pose("robot/target", target, t=now)
        if len(operator.pose_log) > self._n_op:
            self._n_op = len(operator.pose_log)
            t_op, pose, h = operator.pose_log[-1]
            tel.pose("operator/pose", pose, t=t_op)
        tel.scalars("arm/tau", [f"j{k}" for k in range(len(out.tau))], np.asarray(out.tau, dtype=float), t=now)
        tel.scalar("arm/valve_angle", out.valve_angle, t=now)
        tel.scalar("arm/grasped", 1.0 if out.grasped else 0.0, t=now)
        tel.scalar("robot/handle_pos_error", out.handle_pos_error, t=now)
        tel.scalar("link/state", LINK_CODES.get(link.state(now), -1), t=now)
        tel.scalar("engine/mode_code", entities.mode_code(engine.mode), t=now)
        if engine.mode != self._mode:
            self._mode = engine.mode
            tel.text("engine/mode", f"{engine.mode} ({engine.reason})", level="WARN" if engine.mode == "autonomous" else "INFO", t=now)

    def close(self) -> Path | None:
        self.tel.close()
        return merge_run(self.run_dir)


def replay_case(spec, index: int, run_dir: str | Path, progress=None):
    """Case ``index`` of ``spec`` alone, recorded into ``run_dir``; returns (case, result, recording)."""
    from fathom.orchestration.runner.sim import run_sim

    case = spec.case(index)
    rec = SimRecorder(run_dir, case.scenario.name)
    try:
        result = run_sim(case.scenario, seed=case.run_seed, progress=progress, observer=rec)
    finally:
        recording = rec.close()
    return case, result, recording
