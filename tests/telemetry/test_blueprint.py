"""The viewer layout: every view names entities Rerun can match, and they are what fathom logs."""

from __future__ import annotations

import re

import pytest

from fathom.telemetry.blueprint import OPTIONAL_VIEWS, VIEWS, fathom_blueprint, rule_matches, save_blueprint


def test_rules_use_only_exact_paths_or_a_trailing_double_star():
    """Rerun's view contents accept ``*`` only as a trailing ``/**``: ``/link/*/kbps`` matched nothing."""
    for name, (_, rules) in VIEWS.items():
        for rule in rules:
            assert re.fullmatch(r"[+-] /[a-z0-9_/]+(/\*\*)?", rule), f"{name}: {rule!r}"


def test_rule_matching():
    assert rule_matches("+ /link/uplink/kbps", "link/uplink/kbps")
    assert not rule_matches("+ /link/uplink/kbps", "link/uplink/kbps/x")
    assert rule_matches("+ /arm/q/j0/**", "arm/q/j0/measured") and rule_matches("+ /arm/q/j0/**", "arm/q/j0")
    assert not rule_matches("+ /arm/q/j0/**", "arm/q/j00")


def test_blueprint_saves(tmp_path):
    path = save_blueprint(tmp_path / "recording.rbl")
    assert path.stat().st_size > 1000
    fathom_blueprint()


def views_without_entities(entities, optional=OPTIONAL_VIEWS) -> list[str]:
    """The views none of whose rules matches any of ``entities`` (used on a real run too)."""
    empty = []
    for name, (_, rules) in VIEWS.items():
        if name in optional:
            continue
        if not any(rule_matches(r, e) for r in rules if r.startswith("+") for e in entities):
            empty.append(name)
    return empty


def test_every_view_matches_what_the_entity_functions_log(tmp_path):
    """Each service's entity functions, fed real messages, fill every view of the layout."""
    import numpy as np

    from fathom.scenario import ROOT
    from fathom import scene
    from fathom.services.arm.core import ArmCore
    from fathom.services.arm.wire_convert import state_to_wire
    from fathom.telemetry import Telemetry
    from fathom.telemetry import entities as te
    from fathom.telemetry.readback import summarize
    from fathom.telemetry.robot import RobotView
    from fathom.tphsmm import TPHSMM
    from fathom.wire.messages import EngineStatus, OperatorState

    rid = "11111111-2222-4333-8444-555555555555"
    run = tmp_path / "run"
    tel = Telemetry.open("all", run, rid, start_time=0.0)
    core = ArmCore()
    view = RobotView(tel, core.mj_model, scene.ARM_JOINTS, scene.TOOL_SITE, scene.VALVE_JOINT)
    out = core.step(0.0, None)
    msg = state_to_wire(out, 1, 0.0)
    te.arm_state(tel, msg)
    view.update(msg, np.asarray(out.tool_pose))
    model = TPHSMM.load(ROOT / "models" / "valve.tphsmm")
    names = list(model.metadata["frame_names"])
    poses = [[0.0, 0, 0, 1, 0, 0, 0], list(scene.DEFAULT_VALVE_POSE)] if len(names) == 2 else None
    te.operator_state(tel, OperatorState(seq=1, stamp=0.0, model_id=model.model_id[:16], pose=[1.0, 0, 0, 1, 0, 0, 0], h=[0.5, 0.5]), names)
    te.frames(tel, "operator", names, poses)
    mv = te.ModelView(tel)
    mv.update(model, names, poses)
    status = EngineStatus(seq=1, stamp=0.0, mode="mixed", model_id=model.model_id[:16], h=(0.5, 0.5), link_up=True, link_health="up",
                          phase=0.5, distance_to_goal=0.1)
    te.engine_status(tel, status, None)
    tel.pose("robot/target", out.tool_pose)
    link = te.LinkView(tel)
    for elapsed in (1.0, 2.0):
        body = {"state": "up", "elapsed_s": elapsed, "directions": {d: {
            "totals": {"delivered": {"bytes": 1000 * elapsed}, "dropped": {"loss": {"messages": 1}}}, "queued": 2,
            "keys": {"k": {"latency_ms": {"n": int(10 * elapsed), "mean": 300.0}}}} for d in ("uplink", "downlink")}}
        link.update(body)
    tel.text("engine/mode", "mixed (link up)")
    tel.close()
    from fathom.telemetry import merge_run

    merged = merge_run(run)
    summary = summarize(merged)
    logged = [e for e, s in summary.items() if s.rows > 0]
    assert views_without_entities(logged) == []
    # the arm is drawn: primitives under the moving bodies, the valve on both sides (static, once)
    kinds = lambda prefix: {c.split(":")[0] for e, s in summary.items() if e.startswith(prefix) for c in s.components}  # noqa: E731
    assert {"Capsules3D", "Cylinders3D", "Boxes3D"} <= kinds("robot/scene/"), kinds("robot/scene/")
    assert "Capsules3D" in kinds("robot/scene/valve_handle/") and "Capsules3D" in kinds("operator/frames/valve/model/valve_handle/")
    for body in ("link1", "link6", "valve_handle"):  # and they move: a pose per update
        assert summary[f"robot/scene/{body}"].rows >= 1, body
    assert summary["arm/q/j0/measured"].rows == 1 and summary["arm/q/j0/commanded"].rows == 1
