"""The failure record of a ``fathom up`` / compose result, from what the judge saw (the engine's
status, the arm's state, the link's states) and the engine's own account (``engine_reach.json``
in the run folder): :func:`fathom.failure.classify` decides."""

from __future__ import annotations

import json
from pathlib import Path

from fathom.failure import RunTrace, classify, reach_summary


def judge_failure(result, watch, sc, origin: float, run_dir: Path, crashed: str | None = None) -> None:
    """Set ``result.failure``, ``result.reach`` and ``result.reasons`` (run time: seconds since
    ``origin``, a monotonic instant shared by the engine's and the judge's processes)."""
    doc = {}
    try:
        doc = json.loads((Path(run_dir) / "engine_reach.json").read_text())
    except (OSError, ValueError):
        pass  # compose: the engine's folder is its container's; what the judge heard is used
    with watch.lock:
        heard_reasons = [(t - origin, m, r, txt) for t, m, r, txt in watch.reasons]
        heard_reach = [(t - origin, v, mm, mr, txt) for t, v, mm, mr, txt in watch.reach]
        arm = [(a[0] - origin, *a[1:]) for a in watch.arm_trace]
        heard = None if watch.unreachable_heard is None else watch.unreachable_heard - origin
    located = doc.get("located_at")
    located = None if located is None else float(located) - origin
    checks = [(c[0] - origin, *c[1:]) for c in doc.get("checks", [])]
    reasons = [(r[0] - origin, *r[1:]) for r in doc.get("reasons", [])] or heard_reasons
    reach = [(c[0], c[1], c[2], c[3], c[5]) for c in checks] or [r for r in heard_reach if r[1] != "unknown"]
    requirement = result.reason if result.reason.startswith("finished without") else None
    grasp_off = result.reason if result.reason.startswith("grasped ") else None
    trace = RunTrace(success=result.success, ended=result.reason, end_s=(arm[-1][0] if arm else 0.0), turn_deg=float(sc.success.turn_deg),
                     reasons=reasons, reach=reach, arm=arm, link=list(result.link_states), located_s=located,
                     crashed=crashed, requirement=requirement, grasp_off=grasp_off)
    result.failure = classify(trace)
    result.reasons = [list(r) for r in reasons]
    if checks:
        result.reach = reach_summary(checks, located, heard)
    else:  # the judge's ears only
        result.reach = {"checks": len(reach), "verdict": reach[-1][1] if reach else "unknown", "unreachable_heard_s": heard}
