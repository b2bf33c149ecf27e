"""The ROS 2 arm backend and the MuJoCo arm as a ROS 2 node, on real Zenoh: the engine's target
reaches the valve through ROS 2; bad ROS 2 input is refused and counted; silence holds."""

import logging
import threading
import time

import numpy as np
import pytest

from fathom.bus import free_endpoint, open_session, subscribe
from fathom.config import load_settings
from fathom.ros2 import attachment, convert, inbound, types
from fathom import scene
from fathom.services.arm.settings import ArmSettings
from fathom.services.ros2.arm_node import ArmNode
from fathom.services.ros2.backend import Ros2Backend
from fathom.services.ros2.settings import Ros2Settings
from fathom.wire import codec, keys
from fathom.wire.auth import Signer
from fathom.wire.messages import ArmState, ArmTarget

KEY = b"fathom-ros2-backend-key-0123456789"
JOINTS = ["j1", "j2", "j3", "j4", "j5", "j6"]
LOWER, UPPER = -np.ones(6), np.ones(6)


def _js(names, pos, vel=None, eff=None):
    return types.serialize(convert.joint_state(1.0, names, pos, vel if vel is not None else np.zeros(len(pos)),
                                               eff if eff is not None else np.zeros(len(pos))), convert.JOINT_STATE)


@pytest.mark.parametrize("payload,cause", [
    (b"\x00\x01\x00\x00\xff\xff\xff\x7f", "malformed_cdr"),
    (_js(JOINTS[:5], np.zeros(5)), "joint_names"),
    (_js(JOINTS, np.zeros(6), vel=np.zeros(4)), "joint_count"),
    (_js(JOINTS, [0, 0, float("nan"), 0, 0, 0]), "not_finite"),
    (_js(JOINTS, [0, 0, 0, 2.5, 0, 0]), "out_of_limits"),
    (b"\x00" * 5000, "oversize"),
])
def test_bad_joint_states_are_refused_and_counted(payload, cause):
    r = inbound.JointStateReader(JOINTS, LOWER, UPPER, max_bytes=4096)
    with pytest.raises(inbound.Refused) as exc:
        r.read(payload)
    assert exc.value.cause == cause and r.counts[cause] == 1 and r.counts["accepted"] == 0
    assert str(exc.value)  # one line saying what was wrong
    assert "\n" not in str(exc.value)


def test_a_joint_state_in_another_order_with_extra_joints_is_read_by_name():
    r = inbound.JointStateReader(JOINTS, LOWER, UPPER)
    names = ["grasp", *reversed(JOINTS), "valve_hinge"]
    out = r.read(_js(names, [1.0, 0.6, 0.5, 0.4, 0.3, 0.2, 0.1, 0.7]), attachment.pack(1, 2, bytes(16)))
    np.testing.assert_allclose(out.position, [0.1, 0.2, 0.3, 0.4, 0.5, 0.6])
    assert out.extra == {"grasp": 1.0, "valve_hinge": 0.7}


@pytest.mark.parametrize("kind,payload,cause", [
    ("forward", types.serialize(convert.float_array([0.0] * 5), convert.FLOAT64_MULTI_ARRAY), "joint_count"),
    ("forward", types.serialize(convert.float_array([0, 0, 0, 0, 0, float("inf")]), convert.FLOAT64_MULTI_ARRAY), "not_finite"),
    ("trajectory", types.serialize(convert.joint_trajectory(0, JOINTS, [0, 0, 0, 0, 0, 3.0], 0.01), convert.JOINT_TRAJECTORY), "out_of_limits"),
    ("trajectory", types.serialize(convert.joint_trajectory(0, ["a"] * 6, [0] * 6, 0.01), convert.JOINT_TRAJECTORY), "joint_names"),
    ("trajectory", b"\x00\x01\x00\x00garbage", "malformed_cdr"),
])
def test_bad_commands_are_refused_and_counted(kind, payload, cause):
    r = inbound.CommandReader(kind, JOINTS, LOWER, UPPER)
    with pytest.raises(inbound.Refused) as exc:
        r.read(payload)
    assert exc.value.cause == cause and r.counts[cause] == 1


@pytest.mark.zenoh
@pytest.mark.parametrize("command", ["trajectory", "forward"])
def test_the_backend_drives_the_ros2_arm_to_the_handle_and_refuses_bad_input(command, monkeypatch, caplog):
    monkeypatch.setenv("FATHOM_AUTH_KEY", KEY.decode())
    caplog.set_level(logging.INFO)
    ep = free_endpoint()
    arm_settings = load_settings(ArmSettings, None, router=ep)
    settings = load_settings(Ros2Settings, None, router=ep, command=command, state_timeout_s=0.3)
    signer = Signer(KEY)
    stop = threading.Event()
    with open_session(listen=[ep], mode="router"), open_session(connect=[ep]) as engine:
        node = ArmNode(arm_settings, settings)
        backend = Ros2Backend(arm_settings, settings)
        threads = [threading.Thread(target=node.run, args=(stop,), daemon=True),
                   threading.Thread(target=lambda: [backend.step(0.002) for _ in iter(stop.is_set, True)], daemon=True)]
        for t in threads:
            t.start()
        try:
            _, states = subscribe(engine, keys.ARM_STATE)
            goal = scene.grasp_pose(np.asarray(arm_settings.valve_pose))
            deadline = time.time() + 20.0
            last = None
            seq = 0
            while time.time() < deadline:  # the engine's side: signed targets at 50 Hz, read the arm's state
                seq += 1
                msg = ArmTarget(seq=seq, stamp=time.time(), pose=goal, stiffness=[0.0] * 36, damping=[0.0] * 36, mode="mixed")
                p = codec.encode(msg)
                engine.put(keys.ARM_TARGET, p, attachment=signer.sign(keys.ARM_TARGET, p, time.time()))
                for r in states.drain():
                    last = codec.decode(r.payload, ArmState)
                if last is not None and last.grasped:
                    break
                time.sleep(0.02)
            assert last is not None and last.grasped, "the ROS 2 arm never grasped the handle"
            assert np.linalg.norm(np.asarray(last.tool_pose[:3]) - goal[:3]) < 0.02
            # garbage on both ROS 2 topics (from a session the test owns: no access control here)
            js_key, cmd_key = backend.js.key, node.sub.key
            for bad in (b"\x00\x01\x00\x00junk", _js(JOINTS, [0, 0, float("nan"), 0, 0, 0]), _js(JOINTS[:3], [0, 0, 0])):
                engine.put(js_key, bad)
                engine.put(cmd_key, bad)
            time.sleep(0.5)
            assert sum(v for k, v in backend.reader.counts.items() if k != "accepted") >= 3
            assert sum(v for k, v in node.reader.counts.items() if k != "accepted") >= 3
            assert threads[0].is_alive() and threads[1].is_alive()
            # the ROS 2 arm goes silent: the backend holds (no commands, no state) and says so
            stop_node = node
            stop.set()
            threads[0].join(2)
            stop.clear()
            threads[1] = threading.Thread(target=lambda: [backend.step(0.002) for _ in iter(stop.is_set, True)], daemon=True)
            threads[1].start()
            n_cmd = backend.commands
            time.sleep(1.0)
            states.drain()
            time.sleep(0.5)
            assert states.drain() == []
            assert backend.commands - n_cmd <= 40  # ~0.3 s of commands at 100 Hz before the timeout, then none
            assert any("no valid /joint_states" in r.getMessage() and "holding" in r.getMessage() for r in caplog.records)
        finally:
            stop.set()
            for t in threads:
                t.join(2)
            backend.close()
            stop_node.close()
