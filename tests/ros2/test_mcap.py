"""run.mcap: written by the recorder from real Zenoh traffic, read back by readers fathom did not
write (mcap's reader with mcap-ros2-support's decoder, rosbags' CDR), and by Rerun."""

import subprocess
import threading
import time

import numpy as np
import pytest

from fathom.bus import free_endpoint, open_session
from fathom.config import load_settings
from fathom.linkcode import CodecConfig, StreamEncoder
from fathom.ros2.run_topics import TYPE_OF
from fathom.services.ros2.record import Recorder
from fathom.services.ros2.settings import Ros2Settings
from fathom.wire import codec, keys
from fathom.wire.auth import Signer
from fathom.wire.messages import ArmState, EngineStatus, LinkStats, PerceivedFrames

KEY = b"fathom-mcap-test-key-0123456789ab"
BASE = [0.0, 0.0, 0.1, 1.0, 0.0, 0.0, 0.0]
VALVE = [1.5, 0.0, -0.2, 0.7071067811865476, 0.0, -0.7071067811865476, 0.0]


def _link_body(t, up_bytes, down_bytes, drops):
    def d(b, n):
        return {"totals": {"delivered": {"bytes": b}, "dropped": {"loss": {"messages": n}}},
                "keys": {"k": {"latency_ms": {"n": 5, "p50": 300.0}}}}
    return {"elapsed_s": t, "state": "up", "directions": {"uplink": d(up_bytes, drops), "downlink": d(down_bytes, 0)}}


@pytest.mark.zenoh
def test_recorder_writes_every_topic_with_schemas(tmp_path, monkeypatch, read_mcap):
    monkeypatch.setenv("FATHOM_AUTH_KEY", KEY.decode())
    on, off = free_endpoint(), free_endpoint()
    signer = Signer(KEY)
    out = tmp_path / "run.mcap"
    with open_session(listen=[on], mode="router"), open_session(listen=[off], mode="router"), \
            open_session(connect=[on]) as onshore, open_session(connect=[off]) as offshore:
        rec = Recorder(load_settings(Ros2Settings, None, router=off), on, off, out)
        stop = threading.Event()
        th = threading.Thread(target=lambda: [rec.step(0.05) for _ in iter(stop.is_set, True)], daemon=True)
        th.start()
        time.sleep(0.3)
        t0 = time.time()

        def put(session, key, msg, stamp):
            p = codec.encode(msg) if not isinstance(msg, bytes) else msg
            session.put(key, p, attachment=signer.sign(key, p, stamp))

        put(offshore, keys.ARM_FRAMES, PerceivedFrames(seq=1, stamp=t0, names=["base", "valve"], poses=[BASE, VALVE]), t0)
        q = np.linspace(0.1, 0.6, 6)
        for i in range(200):  # 1 s of 200 Hz arm states
            st = ArmState(seq=i, stamp=t0 + i * 0.005, q=q + i * 1e-3, dq=q, tool_pose=[0.9, 0.1, -0.1, 1, 0, 0, 0],
                          tool_twist=[0.0] * 6, tau=q, grasped=False, valve_angle=0.0)
            put(offshore, keys.ARM_STATE, st, t0)
            if i % 50 == 0:
                put(offshore, keys.ENGINE_STATUS, EngineStatus(seq=i, stamp=t0 + i * 0.005, mode="mixed" if i < 100 else "autonomous",
                                                               model_id="", h=[0.5, 0.5], link_up=True, link_health="ok",
                                                               phase=0.0, distance_to_goal=0.1), t0)
            time.sleep(0.001)
        for k in range(3):  # link stats at 1 Hz: 10 kB then 20 kB uplink per second
            put(offshore, keys.LINK_STATS, LinkStats(stamp=t0 + k, body=_link_body(float(k), 10_000.0 * k, 2_000.0 * k, k)), t0)
        enc = StreamEncoder(CodecConfig(codec="predictive"))
        sent = 0
        for i in range(50):  # a coded operator stream: each packet's samples are recorded once
            pkt = enc.offer(t0 + i * 0.02, i, [0.5 + 0.01 * i, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0], (0.3, 0.7))
            if pkt is not None:
                put(onshore, keys.OPERATOR_STATE, pkt, t0)
                sent += 1
        offshore.put(keys.ARM_STATE, codec.encode(st))  # unsigned: refused
        time.sleep(1.0)
        stop.set()
        th.join(2)
        stats = rec.close()
    assert stats["refused"] == 1
    got = read_mcap(out)
    assert set(got) >= {"/joint_states", "/tf", "/tf_static", "/fathom/tool_pose", "/fathom/mode", "/fathom/mode_reason",
                        "/fathom/operator/pose", "/fathom/operator/h", "/fathom/link"}
    js = got["/joint_states"]
    assert len(js) == 200
    assert all(s == "sensor_msgs/msg/JointState" for _, s, _, _ in js)
    t = np.array([x[0] for x in js])
    assert np.median(np.diff(t)) == pytest.approx(0.005, abs=1e-6)  # log times are the states' own stamps: 200 Hz
    np.testing.assert_allclose(js[-1][2].position, q + 199e-3)
    np.testing.assert_allclose(list(js[-1][3].position), q + 199e-3)  # mcap-ros2-support agrees with rosbags
    assert [m.data for _, _, m, _ in got["/fathom/mode"]] == ["mixed", "autonomous"]
    link = got["/fathom/link"]
    assert len(link) == 3
    up = {kv.key: kv.value for kv in link[2][2].status[0].values}
    assert link[2][2].status[0].name == "uplink"
    assert float(up["kbit_s"]) == pytest.approx(80.0) and up["drops"] == "1" and float(up["delay_ms"]) == 300.0
    ops = got["/fathom/operator/pose"]
    assert len(ops) == len(got["/fathom/operator/h"]) >= sent
    assert list(got["/fathom/operator/h"][-1][2].data) == pytest.approx([0.3, 0.7], abs=0.01)
    times = [x[0] for x in ops]
    assert times == sorted(times)
    # Rerun reads the file: its own MCAP importer (rerun mcap convert) sees every channel
    rrd = tmp_path / "run.rrd"
    r = subprocess.run(["rerun", "mcap", "convert", str(out), "-o", str(rrd)], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr[-500:]
    from fathom.telemetry.readback import summarize

    entities = summarize(rrd)
    assert any("joint_states" in e for e in entities), list(entities)[:20]
