"""Why a run failed: one class from a fixed list, with its evidence (numbers) and its moment.

Decided from what happened in the run, the same for ``fathom sim``, ``fathom up`` and compose:
the engine's own reasons and reach checks (``EngineStatus``), samples of the arm's state (the
tool's distance to the handle, the grasp, the valve's angle, the joints' distance to their
limits), the link's states and how the runner ended. Never from the scenario's parameters.

=====================  ==================================================================
class                  what happened (evidence)
=====================  ==================================================================
``none``               the run succeeded
``crashed``            a service or the case itself died (the runner's words)
``bad_scene``          the engine could not use the perceived frames (its words)
``arm_silent``         the arm's state stopped and the engine held the arm until the end
                       (its words with the seconds; the last arm state the runner saw)
``unreachable``        the engine found a key pose out of the arm's reach and held
                       (miss_m, miss_rad, when it said so)
``never_located``      the engine never had the robot's task frames
``link_lost_no_model`` the link went and the engine had no model to finish with
``operator_silent``    the operator's stream stopped and the engine was left waiting
``joint_limit``        the arm ended pressed against a joint limit short of the goal
                       (joint, margin_rad)
``grasp_missed``       the tool came within ``near_m`` of the handle and never grasped it
``grasp_slipped``      the arm grasped the handle and lost it before the turn was done
``grasp_inaccurate``   the valve turned, but the grasp was outside the success tolerance
``turn_stalled``       grasped, and the valve stopped turning short of the angle
``approach_stalled``   the tool stopped short of the handle, joints off their limits
``time_limit_progressing``  the time limit came while the tool or the valve still moved on
``requirement_unmet``  the task was done, but not the way the scenario asks (its words)
``unknown``            none of the above fits
=====================  ==================================================================
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field

CLASSES = ("none", "crashed", "arm_silent", "bad_scene", "unreachable", "never_located", "link_lost_no_model", "operator_silent",
           "joint_limit", "grasp_missed", "grasp_slipped", "grasp_inaccurate", "turn_stalled", "approach_stalled",
           "time_limit_progressing", "requirement_unmet", "unknown")

#: the tool within this of the handle counts as a try at the grasp (m)
NEAR_M = 0.03
#: a joint within this of its limit is at it (rad)
AT_LIMIT_RAD = 0.03
#: what counts as still progressing over the last ``PROGRESS_WINDOW_S``
PROGRESS_WINDOW_S = 5.0
PROGRESS_M = 0.01
PROGRESS_DEG = 2.0


@dataclass
class RunTrace:
    """What a runner saw, as plain data (times on the run clock, seconds).

    ``reasons``: (t, mode, reason word, text) at each change of the engine's reason;
    ``reach``: (t, verdict, miss_m, miss_rad, text) at each change of its reach verdict;
    ``arm``: (t, tool-to-handle distance m, grasped, valve angle deg, least joint margin rad,
    the joint with that margin) samples; ``link``: (t, state word) at each change."""

    success: bool
    ended: str  # the runner's own words: "valve turned", "time limit 40 s", "service exited: arm", ...
    end_s: float
    turn_deg: float
    reasons: list = field(default_factory=list)
    reach: list = field(default_factory=list)
    arm: list = field(default_factory=list)
    link: list = field(default_factory=list)
    located_s: float | None = None  # when the engine first had the robot's frames (None: never, or unknown)
    crashed: str | None = None  # a traceback's last line, a service that kept failing
    grasp_off: str | None = None  # the runner's words where the grasp was outside the tolerance
    requirement: str | None = None  # the runner's words where a scenario requirement was missed


def _failure(cls: str, at: float | None, text: str, **evidence) -> dict:
    ev = {k: (round(v, 4) if isinstance(v, float) and math.isfinite(v) else v) for k, v in evidence.items()}
    return {"class": cls, "at_s": None if at is None else round(float(at), 3), "text": text, "evidence": ev}


def classify(tr: RunTrace) -> dict:
    """``{"class", "at_s", "text", "evidence"}`` for a run (class ``none`` for a success)."""
    if tr.success:
        return _failure("none", None, "succeeded")
    if tr.crashed:
        return _failure("crashed", tr.end_s, tr.crashed)
    if tr.requirement:
        return _failure("requirement_unmet", tr.end_s, tr.requirement)
    if tr.grasp_off:
        return _failure("grasp_inaccurate", tr.end_s, tr.grasp_off)
    last_reason = tr.reasons[-1] if tr.reasons else None
    grasped = [a for a in tr.arm if a[2]]
    if last_reason is not None and last_reason[2] == "arm_silent":
        # the arm's state stopped and never came back: the engine held it until the end
        k = len(tr.reasons) - 1
        while k > 0 and tr.reasons[k - 1][2] == "arm_silent":
            k -= 1  # the text says the seconds: one entry per status heard
        ev = {"last_arm_state_s": float(tr.arm[-1][0])} if tr.arm else {}
        return _failure("arm_silent", tr.reasons[k][0], last_reason[3], **ev)
    # the engine's own verdicts first: it held because of the scene
    if last_reason is not None and last_reason[2] == "unreachable" and not grasped:
        first = next((r for r in tr.reach if r[1] == "unreachable"), None)
        t = first[0] if first else last_reason[0]
        ev = {"miss_m": float(first[2]), "miss_rad": float(first[3])} if first else {}
        if tr.located_s is not None:
            ev["said_after_located_s"] = float(t - tr.located_s)
        return _failure("unreachable", t, last_reason[3], **ev)
    if last_reason is not None and last_reason[2] == "bad_scene":
        return _failure("bad_scene", last_reason[0], last_reason[3])
    codes = {r[2] for r in tr.reasons}
    if tr.located_s is None and not tr.reach and not (codes & {"operator_in_control", "link_lost", "operator_silent", "requested", "direct"}) \
            and not grasped:
        return _failure("never_located", tr.end_s, "the engine never had the robot's task frames",
                        last_reason=last_reason[2] if last_reason else "none")
    if last_reason is not None and last_reason[2] in ("no_model", "model_mismatch"):
        lost = any(s not in ("up",) for _, s in tr.link)
        if lost or any(r[2] in ("link_lost", "operator_silent") for r in tr.reasons):
            return _failure("link_lost_no_model", last_reason[0], f"the link went and the engine had no model: {last_reason[3]}")
    if last_reason is not None and last_reason[2] in ("waiting_operator",) and not grasped:
        return _failure("operator_silent", last_reason[0], "the operator's stream stopped and the engine waited for it")
    if not tr.arm:
        return _failure("unknown", tr.end_s, f"no arm state was seen; the run ended: {tr.ended}")
    end = tr.arm[-1]
    window = [a for a in tr.arm if a[0] >= end[0] - PROGRESS_WINDOW_S]
    if grasped:
        t_grasp = grasped[0][0]
        released = next((a for a in tr.arm if a[0] > t_grasp and not a[2]), None)
        best = max(a[3] for a in tr.arm)
        if released is not None and end[3] < tr.turn_deg:
            return _failure("grasp_slipped", released[0], f"grasped at {t_grasp:.1f} s, lost the handle at {released[0]:.1f} s "
                            f"with the valve at {released[3]:.1f} deg", grasped_at_s=float(t_grasp), valve_deg=float(released[3]),
                            valve_deg_max=float(best))
        if window and window[-1][3] - window[0][3] >= PROGRESS_DEG:
            return _failure("time_limit_progressing", tr.end_s, f"the valve still turning at the end: {window[0][3]:.1f} -> "
                            f"{window[-1][3]:.1f} deg in the last {window[-1][0] - window[0][0]:.1f} s", valve_deg=float(end[3]))
        stall = _stall_start(tr.arm, 3, PROGRESS_DEG)
        if end[4] <= AT_LIMIT_RAD:
            return _failure("joint_limit", stall, f"the turn stopped at {end[3]:.1f} deg with joint j{end[5] + 1} "
                            f"{math.degrees(end[4]):.1f} deg from its limit", joint=int(end[5]) + 1, margin_rad=float(end[4]),
                            valve_deg=float(end[3]))
        return _failure("turn_stalled", stall, f"grasped, the valve stopped at {end[3]:.1f} deg of {tr.turn_deg:g}",
                        valve_deg=float(end[3]), grasped_at_s=float(t_grasp))
    closest = min(tr.arm, key=lambda a: a[1])
    if window and window[0][1] - window[-1][1] >= PROGRESS_M and end[1] > NEAR_M:
        return _failure("time_limit_progressing", tr.end_s, f"the tool still closing on the handle at the end: {100 * window[0][1]:.1f} -> "
                        f"{100 * window[-1][1]:.1f} cm in the last {window[-1][0] - window[0][0]:.1f} s", distance_m=float(end[1]))
    if end[4] <= AT_LIMIT_RAD:
        return _failure("joint_limit", _stall_start(tr.arm, 1, PROGRESS_M), f"the tool stopped {100 * end[1]:.1f} cm from the handle with "
                        f"joint j{end[5] + 1} {math.degrees(end[4]):.1f} deg from its limit", joint=int(end[5]) + 1,
                        margin_rad=float(end[4]), distance_m=float(end[1]))
    if closest[1] <= NEAR_M:
        return _failure("grasp_missed", closest[0], f"the tool came {100 * closest[1]:.1f} cm from the handle and never grasped it",
                        closest_m=float(closest[1]), end_distance_m=float(end[1]))
    if last_reason is not None and last_reason[2] in ("link_lost", "operator_silent") and last_reason[1] == "autonomous":
        pass  # the autonomy was driving: a stall, below
    return _failure("approach_stalled", _stall_start(tr.arm, 1, PROGRESS_M), f"the tool stopped {100 * end[1]:.1f} cm from the handle "
                    f"(closest {100 * closest[1]:.1f} cm), joints {math.degrees(end[4]):.0f} deg or more off their limits",
                    distance_m=float(end[1]), closest_m=float(closest[1]), margin_rad=float(end[4]),
                    engine=last_reason[2] if last_reason else "none")


def _stall_start(arm: list, col: int, tol: float) -> float:
    """When the column last moved by more than ``tol`` from its final value (the stall's start)."""
    end = arm[-1][col]
    for a in reversed(arm):
        if abs(a[col] - end) > tol:
            return float(a[0])
    return float(arm[0][0])


def joint_margin(q, lower, upper) -> tuple[float, int]:
    """(least distance of any joint to its limit in rad, that joint's index)."""
    best, k = math.inf, -1
    for i, (v, lo, hi) in enumerate(zip(q, lower, upper)):
        m = min(v - lo, hi - v)
        if m < best:
            best, k = m, i
    return float(best), k


def trace_dict(tr: RunTrace) -> dict:
    return asdict(tr)


def reach_summary(checks: list, located_s: float | None, heard_unreachable_s: float | None = None) -> dict:
    """The engine's reach checks for a result: ``checks`` holds (t, verdict, miss_m, miss_rad,
    elapsed_ms, text) per check; when the valve was located, when the engine said unreachable
    and (``heard_unreachable_s``) when the operator's side heard it, and the check's cost."""
    if not checks:
        return {"checks": 0, "verdict": "unknown", "located_s": located_s}
    ms = sorted(float(c[4]) for c in checks)
    last = checks[-1]
    out = {"checks": len(checks), "verdict": last[1], "text": last[5], "located_s": located_s,
           "first_check_s": float(checks[0][0]), "check_ms_median": ms[len(ms) // 2], "check_ms_max": ms[-1]}
    bad = next((c for c in checks if c[1] == "unreachable"), None)
    if bad is not None:
        out.update(unreachable_said_s=float(bad[0]), miss_m=float(bad[2]), miss_rad=float(bad[3]))
        if located_s is not None:
            out["said_after_located_s"] = float(bad[0]) - located_s
        if heard_unreachable_s is not None:
            out["unreachable_heard_s"] = heard_unreachable_s
            if located_s is not None:
                out["heard_after_located_s"] = heard_unreachable_s - located_s
    return out


__all__ = ["CLASSES", "RunTrace", "classify", "reach_summary", "joint_margin", "NEAR_M", "AT_LIMIT_RAD"]
