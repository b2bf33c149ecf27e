"""``fathom bench chaos``: kill -9 each service at a seeded random moment of a real task.

Each trial is one ``fathom up`` run of ``scenario`` (real processes, loopback) in which one
service gets SIGKILL at a moment drawn uniformly within the operator's nominal task time.
Supervision restarts it; the trial passes when the task still succeeds. Also reported: the
restart as result.json records it (the supervisor's ``restarts``, and for the services whose
signed stream the judge watches, arm, engine and link, the judge's own ``restarts_seen`` from
the new process's sender id, as compose's judge sees it), and the tool's fastest speed while the arm held in
between (from the kill until one second after the restart, the arm states the judge saw).
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np

SERVICES = ("engine", "arm", "link", "router-onshore", "router-offshore", "registry")


def run_trials(services=SERVICES, n: int = 20, seed: int = 0, scenario: str = "mixed-geo",
               runs_dir: Path | None = None, progress=None) -> list[dict]:
    from fathom.orchestration.runner.up import run_up
    from fathom.scenario import load_scenario
    from fathom.services.operator.script import TaskScript

    say = progress or (lambda m: None)
    sc = load_scenario(scenario)
    nominal = TaskScript(sc.scene.operator_valve, seed=sc.operator.seed, speed=sc.operator.speed,
                         hesitations=sc.operator.hesitations).duration_s
    rng = np.random.default_rng(seed)
    trials = []
    with tempfile.TemporaryDirectory(prefix="fathom-chaos-") as tmp:
        base = Path(runs_dir) if runs_dir is not None else Path(tmp)
        for k in range(n):
            for service in services:
                t_kill = float(rng.uniform(0.3, 0.9 * nominal))
                say(f"trial {k + 1}/{n}: kill -9 {service} at t={t_kill:.2f} s")
                result, run = run_up(sc, runs_dir=base / "runs", registry_dir=base / f"registry-{k}-{service}",
                                     progress=lambda *_: None, kill_plan=[(t_kill, service)])
                restarts = [r for r in result.restarts if r["service"] == service]
                seen = [r for r in result.restarts_seen if r["service"] == service]
                trials.append({"service": service, "t_kill": t_kill, "success": result.success, "reason": result.reason,
                               "restarted": bool(restarts), "restart_seen": bool(seen), "time_to_complete_s": result.time_to_complete_s,
                               "hold_speed_max_m_s": result.hold_speed_max_m_s, "run": str(run)})
    return trials


def bench_chaos(n: int | None = None, progress=None, services=SERVICES, seed: int = 0) -> dict:
    """``n`` kills (default 20) of each of ``services``; per service: tasks completed, restarts
    recorded, the fastest tool speed while the arm held, and each failure's reason."""
    from fathom.orchestration.runner.judge import RESTARTS_HEARD

    n = 20 if n is None else n
    trials = run_trials(services=services, n=n, seed=seed, progress=progress)
    out: dict = {}
    for service in services:
        mine = [t for t in trials if t["service"] == service]
        ok = [t for t in mine if t["success"]]
        speeds = [t["hold_speed_max_m_s"] for t in mine if t["hold_speed_max_m_s"] is not None]
        out[f"{service}_completed"] = f"{len(ok)}/{len(mine)}"
        out[f"{service}_restart_recorded"] = f"{sum(t['restarted'] for t in mine)}/{len(mine)}"
        if service in RESTARTS_HEARD:  # the judge hears this service's restarts on the wire
            out[f"{service}_restart_seen"] = f"{sum(t['restart_seen'] for t in mine)}/{len(mine)}"
        out[f"{service}_hold_speed_max_cm_s"] = round(100 * max(speeds), 2) if speeds else None
        out[f"{service}_failures"] = [f"t={t['t_kill']:.1f}: {t['reason']}" for t in mine if not t["success"]]
    return out
