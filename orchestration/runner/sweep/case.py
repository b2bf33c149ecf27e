"""One case of a sweep, run in whatever process holds it: a Parquet row, never an exception.

A case that raises is a row with ``status = "error"`` and its traceback; the sweep goes on.
"""

from __future__ import annotations

import json
import os
import time
import traceback

from fathom.environment import library_default
from fathom.orchestration.runner.sweep.spec import SweepSpec
from fathom.orchestration.runner.sweep.store import RESULT_FIELDS, param_column


class CaseRunner:
    """Runs cases of one spec; keeps the base scenario and loaded models between cases."""

    def __init__(self, spec: SweepSpec, node_id: str = ""):
        library_default("MUJOCO_GL", "egl")
        self.spec = spec
        self.node_id = node_id
        self._base = None
        self._models: dict[str, object] = {}

    def _model(self, sc):
        from fathom.tphsmm import TPHSMM

        path = str(sc.path(sc.model))
        if path not in self._models:
            self._models[path] = TPHSMM.load(path)
        return self._models[path]

    def warm(self) -> None:
        """Pay the imports, the base scenario, its model and one unrecorded run of the base
        scenario (lazy imports, compiled-code caches, the scene's first build: ~0.3-0.5 s that
        the first case would otherwise carry) before the first case is timed."""
        from fathom.orchestration.runner.sim import run_sim

        self._base = self.spec.base_scenario()
        run_sim(self._base, seed=0, model=self._model(self._base))

    def run(self, index: int, record_dir: str | None = None) -> dict:
        from fathom.orchestration.runner.sim import run_sim

        row = {"case": index, "node_id": self.node_id, "worker_pid": os.getpid(), "status": "error"}
        t0 = time.perf_counter()
        try:
            if self._base is None:
                self._base = self.spec.base_scenario()
            case = self.spec.case(index, self._base)
            row.update(case_seed=case.case_seed, run_seed=case.run_seed, robot_valve=case.robot_valve,
                       **{param_column(k): v for k, v in case.params.items()})
            observer = None
            if record_dir is not None:
                from fathom.orchestration.runner.sweep.replay import SimRecorder

                observer = SimRecorder(record_dir, case.scenario.name)
            try:
                r = run_sim(case.scenario, seed=case.run_seed, model=self._model(case.scenario), observer=observer)
            finally:
                if observer is not None:
                    observer.close()
            row.update(status="ok", success=r.success, reason=r.reason, time_to_complete_s=r.time_to_complete_s,
                       grasp_time_s=r.grasp_time_s, grasp_pos_error_m=r.grasp_pos_error_m,
                       grasp_rot_error_deg=r.grasp_rot_error_deg, valve_angle_deg=r.valve_angle_deg,
                       autonomous=r.autonomous, sim_s=r.sim_s,
                       uplink_kbit_s=r.bandwidth.get("uplink", {}).get("kbit_s_mean"),
                       downlink_kbit_s=r.bandwidth.get("downlink", {}).get("kbit_s_mean"),
                       modes=json.dumps([list(m) for m in r.modes]), wall_s=r.wall_s)
        except Exception as exc:
            row.update(reason=f"{type(exc).__name__}: {exc}"[:500], error=traceback.format_exc(), wall_s=time.perf_counter() - t0)
        return row


def error_row(index: int, message: str, node_id: str = "") -> dict:
    """A case whose worker process died under it (the driver records it, the sweep goes on)."""
    return {"case": index, "status": "error", "reason": message[:500], "error": message, "node_id": node_id}


RESULT_COLUMNS = [name for name, _ in RESULT_FIELDS]
