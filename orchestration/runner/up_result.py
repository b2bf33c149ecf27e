"""The result of a run of real processes (``runs/<id>/result.json``), assembled from what
the judge (:mod:`.judge`) watched and what the services wrote into the run folder; the
result's type and its bandwidth figures are :mod:`.result`'s, shared with ``fathom sim``."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from fathom import scene
from fathom.orchestration.runner.result import ScenarioResult, bandwidth_by_mode, summarize_bandwidth
from fathom.scenario import Scenario
from fathom.tphsmm import quaternion as quat
from fathom.wire.messages import ArmLoopTiming


def loop_timing(latest: ArmLoopTiming | None, arm_stats_file: Path | None) -> dict:
    """The arm loop's timing for result.json: the arm's final figures when it wrote them (fathom
    up, after the stop), else the last ones it published (compose: <= 1 s before the end)."""
    fields = ("steps", "late_steps", "skipped", "max_late_ms", "step_us_p99", "step_us_max", "priority")
    out: dict = {}
    if arm_stats_file is not None and arm_stats_file.exists():
        try:
            doc = json.loads(arm_stats_file.read_text())
            out = {k: doc[k] for k in fields if k in doc}
        except (ValueError, OSError):
            out = {}
    if not out and latest is not None:
        out = {k: getattr(latest, k) for k in fields}
    if out:
        ticks = max(1, int(out.get("steps", 0)) + int(out.get("skipped", 0)))
        out["late_fraction"] = int(out.get("late_steps", 0)) / ticks
    return out


def link_coding(run: Path, codec: str) -> dict:
    """The operator stream's coding in a run, from what the operator sent (its true stream) and
    what the engine reconstructed (``operator_stream.json``, ``engine_stream.json``)."""
    from fathom.linkcode.errors import stream_errors
    from fathom.orchestration.runner.result import reconstruction_error

    out: dict = {"codec": codec}
    try:
        sent = json.loads((run / "operator_stream.json").read_text())
        got = json.loads((run / "engine_stream.json").read_text())
    except (OSError, ValueError):
        return out
    out.update(samples=sent["samples"], packets=sent["packets"], keyframes=sent["keyframes"], hedges=sent["hedges"],
               repeats=sent.get("repeats", 0),
               payload_bytes=sent["payload_bytes"], packet_ratio=sent["packets"] / max(1, sent["samples"]),
               received=got["received"], missed=got["missed"], recovered=got.get("recovered", 0),
               waited_s=got.get("waited_s", 0.0), skipped_s=got.get("skipped_s", 0.0), rejected=got["rejected"])
    out["reconstruction"] = reconstruction_error(stream_errors(sent["stream"], got["stream"]))
    return out


def display_coding(run: Path) -> dict:
    """Mixed mode's coded downlink in a run: the arm's packets and the display's error, from
    what the arm coded (``arm_stream.json``) and what the operator showed (``arm_display.json``);
    empty when the downlink was not coded."""
    from fathom.orchestration.runner.result import display_error

    try:
        sent = json.loads((run / "arm_stream.json").read_text())
        shown = json.loads((run / "arm_display.json").read_text())
    except (OSError, ValueError):
        return {}
    return {"codec": "predictive", "samples": sent["samples"], "packets": sent["packets"], "payload_bytes": sent["payload_bytes"],
            "packet_ratio": sent["packets"] / max(1, sent["samples"]), "received": shown["received"], "missed": shown["missed"],
            "display": display_error(sent["stream"], shown["shown"])}


def watched_result(sc: Scenario, watch, reason: str, link_stats: dict, wall: float, origin: float,
                   origin_epoch: float, link_changes=()) -> ScenarioResult:
    """The verdict from what the judge's ``watch`` (:class:`~.judge._Watch`) saw, every time on
    the run clock (seconds since ``origin``, a monotonic instant)."""
    t0 = watch.operator_start
    arm = watch.arm
    angle = float(np.degrees(arm.valve_angle)) if arm is not None else 0.0
    success = reason == "valve turned"
    grasp_err = (None, None)
    if watch.grasp is not None:
        handle = scene.grasp_pose(sc.scene.robot_valve)
        pose = watch.grasp[1]
        grasp_err = (float(np.linalg.norm(pose[:3] - handle[:3])), float(np.degrees(quat.angle_between(pose[3:], handle[3:]))))
    modes = [(t - origin, m, why) for t, m, why in watch.modes]
    autonomous = any(m == "autonomous" for _, m, _ in modes)
    if success and sc.success.require_autonomous and not autonomous:
        success, reason = False, "finished without the autonomous mode the scenario asks for"
    if success and grasp_err[0] is not None and (grasp_err[0] > sc.success.pos_tol_m or grasp_err[1] > sc.success.rot_tol_deg):
        success, reason = False, f"grasped {grasp_err[0]*100:.1f} cm / {grasp_err[1]:.1f} deg off the handle"
    return ScenarioResult(
        scenario=sc.name, runner="up", success=success, reason=reason,
        time_to_complete_s=None if watch.done_at is None or t0 is None else watch.done_at - t0,
        grasp_time_s=None if watch.grasp is None or t0 is None else watch.grasp[0] - t0,
        grasp_pos_error_m=grasp_err[0], grasp_rot_error_deg=grasp_err[1], valve_angle_deg=angle,
        modes=modes, autonomous=autonomous, bandwidth=summarize_bandwidth(link_stats) if link_stats else {},
        # the link's delivery timeline (1 s bins, its monotonic clock: the watcher's too) split
        # where the watcher saw the engine change mode
        bandwidth_by_mode=bandwidth_by_mode(link_stats, [(t, m) for t, m, _ in watch.modes]) if link_stats else {},
        wall_s=wall, sim_s=wall, seed=sc.operator.seed,
        operator_start_s=None if t0 is None else t0 - origin,
        link_states=[(t - origin, state) for t, state in link_changes],
        link_start_s=float(link_stats["t_start"]) - origin if link_stats and "t_start" in link_stats else None,
        time_origin={"timeline": "run_time", "epoch_s": origin_epoch, "monotonic_s": origin},
    )
