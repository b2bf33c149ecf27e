"""The console's core: the person's input bounded (clamped, refused), the stream exactly the
scripted operator's (schema, rate, h_t), and what happens when the page vanishes."""

import numpy as np
import pytest

from fathom.scenario import load_scenario
from fathom import scene
from fathom.services.console.core import ConsoleCore, explain_mode
from fathom.services.console.workspace import PoseRefused, Workspace, validate_pose
from fathom.services.engine.core import EngineCore
from fathom.services.operator.core import OperatorCore
from fathom.tphsmm import TPHSMM
from fathom.wire.codec import decode, encode
from fathom.wire.messages import ArmState, EngineStatus, OperatorState, PerceivedFrames

SC = load_scenario("mixed-geo")
MODEL = TPHSMM.load(SC.path(SC.model))


def _core(**kw):
    return ConsoleCore(MODEL, SC.scene.operator_valve, rate_hz=SC.operator.rate_hz, **kw)


def test_states_at_the_scenario_rate_with_h_as_the_scripted_operator_computes_it():
    c = _core()
    script = OperatorCore(SC.operator, MODEL, SC.scene.operator_valve)
    grasp = scene.grasp_pose(SC.scene.operator_valve)
    states, t = [], 0.0
    for k in range(1000):  # 2 s of a 500 Hz loop; the page moves the tool towards the handle
        t = 0.002 * k
        if k % 8 == 0:
            s = min(1.0, t / 1.5)
            pose = (1 - s) * c.pose + s * grasp
            pose[3:] /= np.linalg.norm(pose[3:])
            assert c.on_pose(t, pose.tolist(), input_stamp=1000.0 * t).accepted
        out = c.step(t)
        if out.state is not None:
            states.append(out.state)
    assert 99 <= len(states) <= 101  # 50 Hz over 2 s
    dt = np.diff([s.stamp for s in states])
    assert abs(float(np.mean(dt)) - 0.02) < 5e-4
    script.on_engine_status(0.0, EngineStatus(seq=1, stamp=0.0, mode="mixed", model_id=MODEL.short_id, h=(), link_up=True,
                                              link_health="up", phase=0.0, distance_to_goal=0.0))
    scripted = next(o.state for o in (script.step(script.t_start + 0.02 * k) for k in range(10)) if o.state is not None)
    for st in states:
        # same schema and message size on the wire as the script's states; h_t from the same model call
        assert isinstance(st, OperatorState) and st.model_id == MODEL.short_id and not st.direct
        wire = decode(encode(st), OperatorState)
        np.testing.assert_allclose(wire.pose, st.pose, atol=1e-6)
        assert len(encode(st)) == len(encode(scripted))
        np.testing.assert_allclose(st.h, script.mapper.importance(np.asarray(st.pose)), atol=1e-12)
    assert states[-1].h[1] > 0.99  # at the handle the valve frame matters (as for the script)
    assert c.published_input_stamp is not None


def test_frames_every_two_seconds_and_commands_as_the_script_sends_them():
    c = _core()
    c.on_page(0.0)
    assert c.step(0.0).frames.names == MODEL.metadata["frame_names"]
    assert c.step(1.0).frames is None and c.step(2.0).frames is not None
    c.on_button(2.1, "autonomous")
    out = c.step(2.1)
    assert out.command.command == "request_autonomous"
    c.on_button(2.2, "abort")
    assert c.step(2.2).command.command == "abort"
    c.on_engine_status(2.2, EngineStatus(seq=1, stamp=2.2, mode="hold", model_id=MODEL.short_id, h=(), link_up=True,
                                         link_health="up", phase=0.3, distance_to_goal=0.1))
    c.on_button(2.25, "mixed")  # back in control after the abort
    assert c.step(2.25).command.command == "confirm"
    c.on_button(2.3, "direct")
    c.on_page(2.4)
    st = c.step(2.4).state
    assert st.direct and st.h == ()  # direct: the robot's pose unmapped, as the baseline sends
    with pytest.raises(ValueError, match="unknown control"):
        c.on_button(2.5, "launch")


@pytest.mark.parametrize("bad", [
    [float("nan"), 0, 0, 1, 0, 0, 0], [1.2, 0, float("inf"), 1, 0, 0, 0], [1.2, 0, 0, 0, 0, 0, 0],
    [1, 2, 3], "pose", None, [1.2, 0, 0, True, 0, 0, 0], [1.2, 0, 0, "1", 0, 0, 0],
])
def test_a_bad_pose_is_refused_with_a_reason_and_the_last_pose_is_kept(bad):
    c = _core()
    before = c.pose.copy()
    v = c.on_pose(0.0, bad)
    assert not v.accepted and v.reason and c.refused == 1
    np.testing.assert_array_equal(c.pose, before)
    st = c.step(0.0).state  # the stream goes on with the last valid pose
    np.testing.assert_allclose(st.pose, before)
    with pytest.raises(PoseRefused):
        validate_pose(bad)


def test_a_pose_outside_the_workspace_is_clamped_onto_it():
    ws = Workspace()
    c = _core(workspace=ws)
    for p in ([5.0, 0.0, -0.2], [1.2, -3.0, 0.0], [0.0, 0.0, 9.0], [1.74, 0.59, 0.34]):
        v = c.on_pose(0.0, p + [0.0, 0.7071067811865476, 0.0, 0.7071067811865476])
        assert v.accepted and v.clamped and "clamped" in v.reason
        assert ws.contains(c.pose) and np.all(np.isfinite(c.pose))
    v = c.on_pose(0.0, scene.grasp_pose(SC.scene.operator_valve).tolist())
    assert v.accepted and not v.clamped  # the handle is inside


def test_the_page_vanishing_stops_the_stream_and_the_engine_leaves_mixed_without_a_crash():
    c = _core(page_timeout_s=0.5)
    engine = EngineCore(model=MODEL)
    robot_valve = np.asarray(SC.scene.robot_valve)
    engine.on_perceived_frames(0.0, PerceivedFrames(seq=1, stamp=0.0, names=["base", "valve"],
                                                    poses=[scene.BASE_POSE.tolist(), robot_valve.tolist()]))
    arm = ArmState(seq=1, stamp=0.0, q=scene.HOME_Q.tolist(), dq=[0.0] * 6, tool_pose=c.pose.tolist(), tool_twist=[0.0] * 6,
                   tau=[0.0] * 6, grasped=False, valve_angle=0.0)
    modes, events = [], []
    for k in range(400):  # 4 s at 100 Hz; the page goes silent at 1 s
        t = 0.01 * k
        if t < 1.0:
            c.on_page(t)
        out = c.step(t)
        events += out.events
        if out.frames is not None:
            engine.on_operator_frames(t, out.frames)
        if out.state is not None:
            assert t < 1.0 + 0.5 + 1e-9, "no state once the page is gone"
            engine.on_operator_state(t, out.state)
        engine.on_arm_state(t, arm)
        modes.append(engine.step(t).status and engine.mode)
        modes[-1] = engine.mode
    assert "mixed" in modes[:100]
    assert any("stream stopped" in e for e in events)
    assert modes[-1] != "mixed"  # a stale stream: the engine's own link-loss rule took over
    status = engine.status(4.0)
    assert "link lost" in explain_mode(status, None, 0.1) or status.mode == "hold"


def test_explain_mode_says_why():
    st = EngineStatus(seq=1, stamp=0.0, mode="hold", model_id=MODEL.short_id, h=(), link_up=True, link_health="up",
                      phase=1.0, distance_to_goal=0.0)
    assert explain_mode(st, None, 0.2) == "task done"
    assert "aborted" in explain_mode(st.model_copy(update={"phase": 0.2}), "abort", 0.2)
    assert "old" in explain_mode(st, None, 10.0)
    assert "no engine status" in explain_mode(None, None, None)


def test_the_console_codes_a_persons_path_exactly_as_the_scripted_operators_encoder_does():
    """The recorded person's path through the console's core on the scenario's codec: the
    packets are byte for byte those of the operator's encoder on the same states, far fewer
    than the states, and the engine's decoder rebuilds the path within the tolerances."""
    from fathom.linkcode import StreamDecoder
    from fathom.linkcode.errors import stream_errors
    from fathom.services.console.human_path import PATHS_DIR, load_path
    from fathom.services.operator.api import coded_state, state_encoder

    config = SC.link.codec_config()
    c = _core(codec=config)
    reference = state_encoder(config, MODEL, c.mapper)
    t_in, poses = load_path(PATHS_DIR / "person-valve-seed7.json")
    decoder = StreamDecoder(weights=c.mapper.importance)
    truth, shown, packets, states, j = [], [], 0, 0, 0
    for k in range(int(t_in[-1] / 0.002)):
        now = 0.002 * k
        while j < len(t_in) and t_in[j] <= now:
            c.on_pose(now, poses[j].tolist(), input_stamp=1000.0 * now)
            j += 1
        c.on_page(now)
        out = c.step(now)
        if out.state is None:
            continue
        states += 1
        assert out.packet == coded_state(reference, out.state)
        truth.append([out.state.stamp, *out.state.pose])
        if out.packet is not None:
            packets += 1
            decoder.receive(now + 0.3, out.packet)
        est = decoder.estimate(now + 0.3)
        if est is not None:
            shown.append([est[0], *est[1], *est[2]])
    assert states > 700 and packets < 0.1 * states, (packets, states)
    err = np.asarray(stream_errors(truth, shown), dtype=float)
    assert np.sqrt(np.mean(err[:, 0] ** 2)) < 0.002 and err[:, 0].max() < 0.010 and np.sqrt(np.mean(err[:, 1] ** 2)) < 1.0


def test_the_engines_own_reason_and_unreachable_pose_reach_the_page_and_absent_fields_are_fine():
    from types import SimpleNamespace

    from fathom.scene import BASE_POSE
    from fathom.services.console.service import base_to_world, engine_reason

    plain = EngineStatus(seq=1, stamp=0.0, mode="mixed", model_id="", h=[0.5, 0.5], link_health="up", link_up=True,
                         phase=0.2, distance_to_goal=0.1)
    assert engine_reason(plain) == {}  # an engine without the reason fields: the console infers the why
    key = [0.3, 0.1, -0.2, 1.0, 0.0, 0.0, 0.0]
    told = SimpleNamespace(reason="unreachable", reason_text="the grasp is 42 mm beyond the arm's reach", reach="unreachable",
                           reach_miss_m=0.042, reach_miss_rad=0.0, reach_pose=key)
    out = engine_reason(told)
    assert out["reason_text"].startswith("the grasp is 42 mm") and out["reach"] == "unreachable"
    world = np.asarray(out["reach_pose_world"])
    base = np.asarray(BASE_POSE, dtype=float)
    assert np.allclose(base_to_world([0, 0, 0, 1, 0, 0, 0]), base)  # the base frame's origin is the base pose
    assert np.isclose(np.linalg.norm(world[:3] - base[:3]), np.linalg.norm(key[:3]))  # a rigid move
    assert engine_reason(SimpleNamespace(reach_pose=[np.nan] * 7)) == {}  # a broken pose is not drawn
