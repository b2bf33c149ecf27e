"""Autonomous completion end to end with real processes and real Zenoh on loopback.

Two routers, the link (lab profile), the registry seeded with the example model (onshore), the
engine and the arm (offshore). The engine fetches the model from the registry across the link,
the operator asks for autonomy, and the valve - at a pose no demonstration had - is reached
(grasp within 1 cm and 5 degrees) and turned 90 degrees.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import pytest

from fathom.bus import free_port, open_session
from fathom.launch import Deployment, ServiceSpec
from fathom import scene
from fathom.tphsmm import quaternion as quat
from fathom.wire import keys
from fathom.wire.auth import Signer, Verifier
from fathom.wire.codec import decode, encode
from fathom.wire.messages import ArmState, EngineStatus, OperatorCommand

ROOT = Path(__file__).resolve().parents[2]
KEY = "integration-test-key-0123456789abcdef"

pytestmark = [pytest.mark.zenoh, pytest.mark.slow, pytest.mark.timeout(180)]


def _valve_pose() -> np.ndarray:
    d = np.load(ROOT / "models" / "valve_demos.npz", allow_pickle=False)
    valve = np.array(d["frame_poses"][-1][1], dtype=float)  # a held-out demo's valve ...
    valve[:3] += [0.03, -0.06, 0.05]  # ... moved where no demonstration went
    return valve


def test_autonomous_valve_reach_and_turn_through_the_link(tmp_path):
    on_port, off_port = free_port(), free_port()
    on, off = f"tcp/127.0.0.1:{on_port}", f"tcp/127.0.0.1:{off_port}"
    valve = _valve_pose()
    env = {"FATHOM_AUTH_KEY": KEY, "MUJOCO_GL": "egl"}
    with Deployment(tmp_path, env) as dep:
        dep.start(ServiceSpec("router-onshore", ["router", "--listen", on], ready_port=on_port))
        dep.start(ServiceSpec("router-offshore", ["router", "--listen", off], ready_port=off_port))
        dep.start(ServiceSpec("registry", ["registry", "--router", on, "--store", str(tmp_path / "store"),
                                           "--seed-from", str(ROOT / "models" / "valve.tphsmm")],
                              ready_line="fathom registry ready"))
        dep.start(ServiceSpec("link", ["link", "--onshore", on, "--offshore", off, "--profile",
                                       str(ROOT / "netem" / "lab.yaml"), "--run-dir", str(tmp_path)], settle_s=1.0))
        dep.start(ServiceSpec("arm", ["arm", "--router", off, "--valve-pose", " ".join(map(str, valve)),
                                      "--camera-rate", "0"], settle_s=0.5))
        dep.start(ServiceSpec("engine", ["engine", "--router", off, "--cache-dir", str(tmp_path / "cache")],
                              ready_line="fathom engine ready"))

        statuses: list[EngineStatus] = []
        arm_states: list[ArmState] = []
        verifier = Verifier(KEY.encode())

        def on_status(sample):
            att = sample.attachment
            payload = sample.payload.to_bytes()
            if verifier.verify(str(sample.key_expr), payload, None if att is None else att.to_bytes(), time.time()):
                statuses.append(decode(payload, EngineStatus))

        with open_session(on) as onshore, open_session(off) as offshore:
            onshore.declare_subscriber(keys.ENGINE_STATUS, on_status)
            offshore.declare_subscriber(keys.ARM_STATE, lambda s: arm_states.append(decode(s.payload.to_bytes(), ArmState)))
            deadline = time.monotonic() + 40
            while time.monotonic() < deadline and not (statuses and statuses[-1].model_id):
                time.sleep(0.1)
            assert statuses, "no engine status came down the link"
            assert statuses[-1].model_id, "the engine did not get the model from the registry across the link"
            assert arm_states, "the arm publishes no state"

            signer = Signer(KEY.encode())
            cmd = encode(OperatorCommand(seq=1, stamp=time.time(), command="request_autonomous"))
            onshore.put(keys.OPERATOR_COMMAND, cmd, attachment=signer.sign(keys.OPERATOR_COMMAND, cmd, time.time()))

            deadline = time.monotonic() + 60
            while time.monotonic() < deadline:
                if arm_states and np.degrees(arm_states[-1].valve_angle) >= 89.0:
                    break
                time.sleep(0.1)
            states = list(arm_states)
        assert all(r.alive for r in dep.running), "a service died during the run"

    grasped = [s for s in states if s.grasped]
    assert grasped, "the arm never grasped the handle"
    handle = scene.grasp_pose(valve)
    first = np.asarray(grasped[0].tool_pose)
    assert np.linalg.norm(first[:3] - handle[:3]) < 0.01
    assert np.degrees(quat.angle_between(first[3:], handle[3:])) < 5.0
    assert np.degrees(states[-1].valve_angle) >= 89.0
    modes = {s.mode for s in statuses}
    assert "autonomous" in modes
