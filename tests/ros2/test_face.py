"""The ROS 2 face: its messages decoded by rosbags, and on real Zenoh its keys, attachments and
liveliness tokens as rmw_zenoh has them."""

import threading
import time

import numpy as np
import pytest
from mcap.records import Schema
from mcap_ros2.decoder import DecoderFactory
from rosbags.typesys import Stores, get_typestore

from fathom.bus import free_endpoint, open_session, subscribe
from fathom.ros2 import attachment, face, names, types
from fathom.ros2.convert import FrameIds
from fathom.services.ros2.face import Face
from fathom.services.ros2.settings import Ros2Settings
from fathom.config import load_settings
from fathom.wire import codec, keys
from fathom.wire.auth import Signer
from fathom.wire.messages import ArmState, EngineStatus, PerceivedFrames

KEY = b"fathom-ros2-test-key-0123456789ab"
ROSBAGS = get_typestore(Stores.ROS2_HUMBLE)  # another distribution's store than fathom's: the wire format is the same
JOINTS = ["j1", "j2", "j3", "j4", "j5", "j6"]
BASE = [0.0, 0.0, 0.1, 1.0, 0.0, 0.0, 0.0]
VALVE = [1.5, 0.0, -0.2, 0.7071067811865476, 0.0, -0.7071067811865476, 0.0]


def _state(seq, stamp, q0=0.1):
    q = np.linspace(q0, q0 + 0.5, 6)
    return ArmState(seq=seq, stamp=stamp, q=q, dq=q / 10, tool_pose=[0.9, 0.1, -0.1, 0.5, 0.5, 0.5, 0.5],
                    tool_twist=[0.0] * 6, tau=q * 2, grasped=False, valve_angle=0.0)


def _status(mode="mixed", **extra):
    return EngineStatus(seq=1, stamp=10.0, mode=mode, model_id="", h=[0.5, 0.5], link_up=True, link_health="ok",
                        phase=0.2, distance_to_goal=0.3, **extra)


def test_core_messages_decode_with_rosbags_into_the_expected_fields():
    core = face.FaceCore(JOINTS)
    out = dict(core.on_frames(PerceivedFrames(seq=1, stamp=1.0, names=["base", "valve"], poses=[BASE, VALVE])))
    out.update(core.on_arm_state(_state(1, 12.25)))
    out.update(core.on_status(_status()))
    decoded = {t: ROSBAGS.deserialize_cdr(types.serialize(m, face.TYPE_OF[t]), face.TYPE_OF[t]) for t, m in out.items()}
    js = decoded["joint_states"]
    assert list(js.name) == JOINTS
    np.testing.assert_allclose(js.position, np.linspace(0.1, 0.6, 6))
    np.testing.assert_allclose(js.velocity, np.linspace(0.01, 0.06, 6))
    np.testing.assert_allclose(js.effort, np.linspace(0.2, 1.2, 6))
    assert (js.header.stamp.sec, js.header.stamp.nanosec) == (12, 250_000_000)
    tf = decoded["tf"].transforms
    assert [(t.header.frame_id, t.child_frame_id) for t in tf] == [("rov", "tool"), ("rov", "valve_handle_perceived")]
    r = tf[1].transform.rotation  # ROS orders x, y, z, w; fathom w, x, y, z
    assert (r.x, r.y, r.z, r.w) == pytest.approx((0.0, -0.7071067811865476, 0.0, 0.7071067811865476))
    assert tf[1].transform.translation.x == 1.5
    st = decoded["tf_static"].transforms
    assert [(t.header.frame_id, t.child_frame_id, t.transform.translation.z) for t in st] == [("rov", "base", 0.1)]
    ps = decoded["fathom/tool_pose"]
    assert ps.header.frame_id == "rov" and (ps.pose.position.x, ps.pose.orientation.w) == (0.9, 0.5)
    assert decoded["fathom/mode"].data == "mixed"
    assert decoded["fathom/mode_reason"].data == "mixed"  # no reason fields on this status: the mode


def test_the_reason_text_is_used_where_the_status_has_one():
    class WithReason:
        mode, reason, reason_text = "hold", "link_lost", "link down for 2.1 s: holding"

    core = face.FaceCore(JOINTS)
    out = dict(core.on_status(WithReason()))
    assert out["fathom/mode_reason"].data == "link down for 2.1 s: holding"
    assert core.on_status(WithReason()) == []  # unchanged: nothing again


def test_the_rate_setting_decimates_on_the_states_own_stamps():
    core = face.FaceCore(JOINTS, rate_hz=100.0)
    sent = sum(bool(core.on_arm_state(_state(i, 1.0 + i * 0.001))) for i in range(1000))  # 1 s of 1 kHz states
    assert sent == 100


def test_a_state_with_the_wrong_joint_count_is_refused():
    core = face.FaceCore(JOINTS[:5])
    with pytest.raises(ValueError, match="6 joints, the face is set for 5"):
        core.on_arm_state(_state(1, 1.0))


def test_mcap_ros2_decodes_the_face_messages_from_their_schema():
    # mcap-ros2-support's decoder builds its parser from the schema text alone (not rosbags)
    core = face.FaceCore(JOINTS)
    (_, js), *_ = core.on_arm_state(_state(1, 3.0))
    info = types.type_info("sensor_msgs/msg/JointState")

    decode = DecoderFactory().decoder_for("cdr", Schema(id=1, name=info.name, encoding="ros2msg", data=info.msgdef.encode()))
    m = decode(types.serialize(js, info.name))
    assert list(m.name) == JOINTS and list(m.position) == pytest.approx(np.linspace(0.1, 0.6, 6))


@pytest.mark.zenoh
def test_face_on_zenoh_follows_rmw_zenoh(monkeypatch):
    monkeypatch.setenv("FATHOM_AUTH_KEY", KEY.decode())
    ep = free_endpoint()
    signer = Signer(KEY)
    with open_session(listen=[ep], mode="router"), open_session(connect=[ep]) as client:
        settings = load_settings(Ros2Settings, None, router=ep, domain_id=7, namespace="/rov1")
        f = Face(settings)
        stop = threading.Event()
        th = threading.Thread(target=lambda: [f.step(0.05) for _ in iter(lambda: stop.is_set(), True)], daemon=True)
        try:
            _, inbox = subscribe(client, "7/**", max_bytes=65536)
            zid = str(f.session.info.zid())
            js_hash = types.type_info("sensor_msgs/msg/JointState").hash
            js_token = f"@ros2_lv/7/{zid}/0/10/MP/%/%rov1/fathom_face/%rov1%joint_states/sensor_msgs::msg::dds_::JointState_/{js_hash}/::,10:,:,:,,"
            # the tokens reach the router asynchronously: ask until the face's are all there
            deadline = time.time() + 10
            while True:
                tokens = {str(r.ok.key_expr) for r in client.liveliness().get("@ros2_lv/7/**", timeout=2.0) if r.ok}
                if len(tokens) >= 1 + len(face.TOPICS) or time.time() > deadline:
                    break
                time.sleep(0.1)
            assert f"@ros2_lv/7/{zid}/0/0/NN/%/%rov1/fathom_face" in tokens
            assert js_token in tokens
            assert len(tokens) == 1 + len(face.TOPICS)
            th.start()
            time.sleep(0.3)
            now = time.time()
            for k, m in [(keys.ARM_FRAMES, PerceivedFrames(seq=1, stamp=now, names=["base", "valve"], poses=[BASE, VALVE])),
                         *[(keys.ARM_STATE, _state(i + 1, now + i * 0.01)) for i in range(5)],
                         (keys.ENGINE_STATUS, _status("autonomous"))]:
                p = codec.encode(m)
                client.put(k, p, attachment=signer.sign(k, p, now))
            # unsigned: refused, never published
            client.put(keys.ARM_STATE, codec.encode(_state(99, now, q0=9.0)))
            deadline = time.time() + 5
            got = []
            while time.time() < deadline and sum(r.key.startswith("7/rov1/joint_states/") for r in got) < 5:
                r = inbox.get(0.1)
                if r is not None:
                    got.append(r)
            time.sleep(0.3)
            got += inbox.drain()
        finally:
            stop.set()
            if th.ident is not None:
                th.join(2)
            f.close()
    js_key = f"7/rov1/joint_states/sensor_msgs::msg::dds_::JointState_/{js_hash}"
    js = [r for r in got if r.key == js_key]
    assert len(js) == 5
    atts = [attachment.unpack(r.attachment) for r in js]
    assert [a.sequence for a in atts] == [1, 2, 3, 4, 5]
    assert all(a.gid == attachment.gid_of(js_token) for a in atts)
    assert all(abs(a.source_timestamp_ns / 1e9 - time.time()) < 10 for a in atts)
    first = ROSBAGS.deserialize_cdr(js[0].payload, "sensor_msgs/msg/JointState")
    np.testing.assert_allclose(first.position, np.linspace(0.1, 0.6, 6))
    mode = [r for r in got if r.key.startswith("7/rov1/fathom/mode/std_msgs::msg::dds_::String_/RIHS01_")]
    mode = ROSBAGS.deserialize_cdr(mode[0].payload, "std_msgs/msg/String")
    assert mode.data == "autonomous"
    tf_static = [r for r in got if r.key.startswith("7/rov1/tf_static/tf2_msgs::msg::dds_::TFMessage_/RIHS01_")]
    assert tf_static and ROSBAGS.deserialize_cdr(tf_static[0].payload, "tf2_msgs/msg/TFMessage").transforms[0].child_frame_id == "base"
    assert f.verifier.counts["accepted"] == 7 and f.dropped == 1


def _warm_ahead(lead_s):
    from fathom.bus.subscribe import Inbox, Received
    from fathom.services.ros2.face import WarmAhead
    from fathom.wire.auth import Verifier

    signer, shadow = Signer(KEY), Verifier(KEY)

    def received(seq, t_recv):
        p = codec.encode(_state(seq, time.time()))
        return Received(keys.ARM_STATE, p, signer.sign(keys.ARM_STATE, p, time.time()), t_recv)

    warm = WarmAhead(lead_s, shadow, face.FaceCore(JOINTS, FrameIds(), 0.0),
                     {t: n for t, n, _ in face.TOPICS})
    return warm, shadow, Inbox(), received


def test_warm_ahead_runs_the_work_once_just_before_the_next_state_is_due():
    warm, shadow, inbox, received = _warm_ahead(0.004)
    t0 = time.monotonic()
    warm.seen([received(1, t0 - 0.010)])
    warm.seen([received(2, t0)])  # one state every 10 ms: the next is due at t0 + 10 ms
    threading.Timer(0.010, lambda: inbox.put(received(3, time.monotonic()))).start()
    item = warm.wait(inbox, timeout=1.0)
    took = time.monotonic() - t0
    assert item is not None and codec.decode(item.payload, ArmState).seq == 3
    assert warm.runs == 1 and shadow.counts["accepted"] == 1  # its own verifier: the face's counts are untouched
    assert 0.009 <= took < 0.5
    assert warm.wait(inbox, timeout=0.05) is None and warm.runs == 1  # once per period, not again until a state


def test_warm_ahead_stays_out_of_the_way_off_at_1_khz_and_after_a_pause():
    for lead, gaps in ((0.0, (0.010,)), (0.004, (0.001,)), (0.004, (0.010, 0.5))):
        warm, shadow, inbox, received = _warm_ahead(lead)
        t = time.monotonic() - sum(gaps) + 0.001  # the last state just now: the next due a period on
        warm.seen([received(0, t)])
        for i, gap in enumerate(gaps, 1):
            t += gap
            warm.seen([received(i, t)])
        assert warm.wait(inbox, timeout=0.03) is None
        assert warm.runs == 0 and shadow.counts["accepted"] == 0, (lead, gaps)
