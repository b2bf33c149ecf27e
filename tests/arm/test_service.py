"""The arm service on real Zenoh (router on a free loopback port, scouting off)."""

import json
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

from fathom.bus import free_endpoint, open_session, subscribe
from fathom.config import load_settings
from fathom import scene
from fathom.services.arm.core import Target
from fathom.services.arm.service import ArmService
from fathom.services.arm.settings import ArmSettings
from fathom.services.arm.wire_convert import target_to_wire
from fathom.wire import codec, keys
from fathom.wire.auth import Signer
from fathom.wire.messages import ArmState, PerceivedFrames

pytestmark = pytest.mark.zenoh

TEST_KEY = b"fathom-arm-test-key-0123456789ab"
SIGNER = Signer(TEST_KEY)


@pytest.fixture(autouse=True)
def auth_key(monkeypatch):
    """Every arm target must be signed: the arm (and its CLI subprocesses) get this key."""
    monkeypatch.setenv("FATHOM_AUTH_KEY", TEST_KEY.decode())


@pytest.fixture()
def router():
    ep = free_endpoint()
    with open_session(listen=[ep], mode="router"):
        yield ep


def _run_arm(settings):
    stop = threading.Event()
    arm = ArmService(settings)
    result = {}
    th = threading.Thread(target=lambda: result.update(arm.run(stop)), daemon=True)
    th.start()
    return arm, stop, th, result


def test_realtime_arm_reaches_and_grasps_over_zenoh(router):
    settings = load_settings(ArmSettings, None, router=router, state_rate_hz=200, frames_rate_hz=10, stats_interval_s=100)
    V = np.asarray(settings.valve_pose)
    arm, stop, th, result = _run_arm(settings)
    try:
        with open_session(connect=[router]) as client:
            _, states = subscribe(client, keys.ARM_STATE)
            _, frames = subscribe(client, keys.ARM_FRAMES)
            pub = client.declare_publisher(keys.ARM_TARGET)
            goal = Target.make(scene.grasp_pose(V), mode="autonomous")
            t0 = time.monotonic()
            seq = 0
            while time.monotonic() - t0 < 3.0:  # targets at ~100 Hz for 3 s
                seq += 1
                payload = codec.encode(target_to_wire(goal, seq, time.time()))
                pub.put(payload, attachment=SIGNER.sign(keys.ARM_TARGET, payload, time.time()))
                time.sleep(0.01)
            got = [codec.decode(r.payload, ArmState) for r in states.drain()]
            fr = [codec.decode(r.payload, PerceivedFrames) for r in frames.drain()]
            pub.put(b"\x00garbage", attachment=SIGNER.sign(keys.ARM_TARGET, b"\x00garbage", time.time()))  # a bad target is counted, not fatal
            time.sleep(0.1)
    finally:
        stop.set()
        th.join(5)
        arm.close()
    elapsed = got[-1].stamp - got[0].stamp
    assert len(got) / elapsed >= 100.0  # >= 100 Hz of state
    assert 5.0 <= len(fr) / elapsed <= 15.0
    assert fr[-1].names == ["base", "valve"]
    np.testing.assert_allclose(fr[-1].poses[1], V, atol=1e-6)
    last = got[-1]
    grasp = scene.grasp_pose(V)
    assert np.linalg.norm(np.asarray(last.tool_pose[:3]) - grasp[:3]) < 0.01
    assert last.grasped
    seqs = [m.seq for m in got]
    assert seqs == sorted(seqs) and len(set(seqs)) == len(seqs)
    assert result["targets"] >= 200 and result["targets_rejected"] == 1
    assert result["steps"] > 2500


def test_headless_arm_holds_without_targets(router):
    settings = load_settings(ArmSettings, None, router=router, headless=True, time_scale=4.0, duration_s=2.0, state_rate_hz=100)
    arm, stop, th, result = _run_arm(settings)
    with open_session(connect=[router]) as client:
        _, states = subscribe(client, keys.ARM_STATE)
        th.join(10)
        time.sleep(0.1)
        got = [codec.decode(r.payload, ArmState) for r in states.drain()]
    arm.close()
    assert result["steps"] == 2000  # 2 s of virtual time at 1 kHz
    assert len(got) > 50
    p = np.array([m.tool_pose[:3] for m in got])
    assert np.abs(p - p[0]).max() < 1e-3  # holding still
    # stamps follow the virtual clock: 100 Hz -> 10 ms apart
    assert np.median(np.diff([m.stamp for m in got])) == pytest.approx(0.01, abs=1e-6)


def test_cli_runs_and_stops_cleanly(tmp_path):
    router = free_endpoint()
    r = subprocess.Popen([sys.executable, "-m", "fathom", "router", "--listen", router], stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    try:
        time.sleep(1.0)
        stats = tmp_path / "stats.json"
        res = subprocess.run(
            [sys.executable, "-m", "fathom", "arm", "--router", router, "--duration", "1.5", "--stats-file", str(stats)],
            capture_output=True, text=True, timeout=60,
        )
        assert res.returncode == 0, res.stderr
        s = json.loads(stats.read_text())
        assert 1400 <= s["steps"] <= 1501 + s["skipped"]
        assert s["state"] >= 280
        bad = subprocess.run([sys.executable, "-m", "fathom", "arm", "--router", router, "--valve-pose", "1 2 3"],
                             capture_output=True, text=True, timeout=60)
        assert bad.returncode == 2 and "valve_pose" in bad.stderr
    finally:
        r.terminate()
        r.wait(10)


def _egl_renders() -> bool:
    probe = "import mujoco; m = mujoco.MjModel.from_xml_string('<mujoco/>'); mujoco.Renderer(m, 8, 8).render()"
    res = subprocess.run([sys.executable, "-c", probe], env={**__import__("os").environ, "MUJOCO_GL": "egl"}, capture_output=True, timeout=60)
    return res.returncode == 0


def test_camera_publishes_jpeg_frames(tmp_path):
    if not _egl_renders():
        pytest.skip("no offscreen EGL rendering on this machine (needs libegl1 + a Mesa driver)")
    from fathom.wire.messages import CameraFrame

    router = free_endpoint()
    with open_session(listen=[router], mode="router"):
        with open_session(connect=[router]) as client:
            _, frames = subscribe(client, keys.ARM_CAMERA)
            stats = tmp_path / "stats.json"
            res = subprocess.run(
                [sys.executable, "-m", "fathom", "arm", "--router", router, "--duration", "2", "--camera-rate", "25",
                 "--stats-file", str(stats)],
                capture_output=True, text=True, timeout=90, env={**__import__("os").environ, "MUJOCO_GL": "egl"},
            )
            assert res.returncode == 0, res.stderr
            time.sleep(0.2)
            got = [codec.decode(r.payload, CameraFrame) for r in frames.drain()]
    assert len(got) >= 35  # ~25 fps for 2 s
    f = got[-1]
    assert (f.width, f.height) == (320, 240)
    assert f.jpeg[:2] == b"\xff\xd8" and 1000 < len(f.jpeg) < 20000
    from io import BytesIO

    from PIL import Image

    img = Image.open(BytesIO(f.jpeg))
    assert img.size == (320, 240)
    assert np.asarray(img).std() > 5  # not a blank frame
    assert json.loads(stats.read_text())["camera"] == len(got)


def test_cli_without_a_router_fails_in_one_line():
    res = subprocess.run([sys.executable, "-m", "fathom", "arm", "--router", free_endpoint(), "--connect-wait", "0.5"],
                         capture_output=True, text=True, timeout=60)
    assert res.returncode == 1
    assert "cannot open Zenoh" in res.stderr and "Traceback" not in res.stderr


def test_settings_precedence_yaml_env_cli(tmp_path, monkeypatch):
    cfg = tmp_path / "fathom.yaml"
    cfg.write_text("common:\n  seed: 4\narm:\n  state_rate_hz: 150\n  buoyancy: 0.25\n  frame_noise_pos_std: 0.002\n"
                   "  valve_pose: [1.4, 0.1, -0.25, 0.7071, 0.0, -0.7071, 0.0]\n")
    monkeypatch.setenv("FATHOM_ARM_FRAME_NOISE_POS_STD", "0.005")
    s = load_settings(ArmSettings, cfg, state_rate_hz=300)
    assert s.state_rate_hz == 300  # CLI beats YAML
    assert s.frame_noise_pos_std == 0.005  # env beats YAML
    assert s.buoyancy == 0.25 and s.seed == 4
    assert s.valve_pose[:3] == [1.4, 0.1, -0.25]
    with pytest.raises(ValueError, match="state_rate_hz"):
        load_settings(ArmSettings, cfg, state_rate_hz=-1)


def test_headless_arm_codes_its_tool_pose_for_the_display_when_the_scenario_says(router, monkeypatch):
    """mixed-geo's downlink, through the settings path fathom up and compose use:
    the scenario's arm environment gives the arm its full-state rate and the coding plan, and the
    arm then sends signed compact packets of its tool pose on ARM_STATE_DOWN beside the sparse
    full states; a display decodes the held pose from them."""
    from fathom.linkcode import ARM_STREAM_TYPE, ArmDisplay, decode_packet, is_stream_packet
    from fathom.scenario import load_scenario
    from fathom.wire.auth import COMPACT_ENVELOPE_BYTES, Verifier

    sc = load_scenario("mixed-geo")
    env = sc.arm_downlink_env(direct=False)
    assert env["FATHOM_ARM_STATE_DOWN_RATE_HZ"] == "0.2"
    assert sc.arm_downlink_env(direct=True) == {"FATHOM_ARM_STATE_DOWN_RATE_HZ": "5.0"}  # direct: raw, its loop's rate
    # a person at the console: the grasp and the valve (full state) at least every second beside the coded pose
    assert sc.arm_downlink_env(direct=False, person=True)["FATHOM_ARM_STATE_DOWN_RATE_HZ"] == "1.0"
    for k, v in env.items():
        monkeypatch.setenv(k, v)
    settings = load_settings(ArmSettings, None, router=router, headless=True, time_scale=2.0, duration_s=3.0)
    assert settings.state_down_coding == sc.link.downlink and settings.state_down_rate_hz == 0.2
    arm, stop, th, result = _run_arm(settings)
    verifier = Verifier(TEST_KEY)
    with open_session(connect=[router]) as client:
        _, down = subscribe(client, keys.ARM_STATE_DOWN)
        _, states = subscribe(client, keys.ARM_STATE)
        th.join(20)
        time.sleep(0.2)
        items = down.drain()
        held = codec.decode(states.drain()[-1].payload, ArmState).tool_pose
    arm.close()
    packets = [r for r in items if is_stream_packet(r.payload)]
    full = [codec.decode(r.payload, ArmState) for r in items if not is_stream_packet(r.payload)]
    assert all(verifier.verify(keys.ARM_STATE_DOWN, r.payload, r.attachment, time.time()) for r in items)
    assert all(len(r.attachment) == COMPACT_ENVELOPE_BYTES for r in packets)
    # 3 s held still: a keyframe a second, the first one at the start (the subscriber may come
    # after it), and no more than one full state (every 5 s)
    assert 3 <= result["state_down_packets"] <= 4 and result["state_down_packets"] - 1 <= len(packets)
    assert all(decode_packet(r.payload).type_id == ARM_STREAM_TYPE for r in packets)
    assert len(full) <= 1 and result["state_down"] == 1
    display = ArmDisplay()
    for r in items:
        (display.on_packet if is_stream_packet(r.payload) else lambda t, p: display.on_state(t, codec.decode(p, ArmState)))(r.t_recv, r.payload)
    ts, pose = display.tool_pose(items[-1].t_recv)
    assert display.coded and np.linalg.norm(pose[:3] - np.asarray(held[:3])) < 1e-3
