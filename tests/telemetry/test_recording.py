"""The telemetry wrapper writes .rrd files that RrdReader reads back with the logged values."""

from __future__ import annotations

import uuid

import numpy as np
import pytest

from fathom.telemetry import NullTelemetry, Telemetry, entities, merge_run
from fathom.telemetry.readback import column, scalars, summarize, texts, translations
from fathom.tphsmm import TPHSMM, Frame
from fathom.scenario import ROOT
from fathom.wire.messages import ArmState, EnginePrediction, EngineStatus, OperatorState

RID = "c0ffee00-0000-4000-8000-000000000001"


@pytest.fixture(autouse=True)
def _clean_env(monkeypatch):
    for name in ("FATHOM_RECORDING_ID", "FATHOM_RUN_START", "FATHOM_TELEMETRY", "FATHOM_TELEMETRY_PART_S"):
        monkeypatch.delenv(name, raising=False)


def _op_state(h=(0.25, 0.75), x=0.5):
    return OperatorState(seq=1, stamp=0.0, model_id="0" * 16, pose=(x, 0.1, -0.2, 1.0, 0.0, 0.0, 0.0), h=h)


def test_scalars_poses_and_text_come_back(tmp_path):
    tel = Telemetry.open("operator", tmp_path, RID, start_time=1000.0)
    assert tel.enabled and tel.path == tmp_path / "rerun" / "operator.rrd"
    tel.scalars("operator/h", ["base", "valve"], (0.25, 0.75), t=1.5)
    tel.scalar("operator/h/base", 0.4, t=2.0)
    tel.pose("operator/pose", [0.5, 0.1, -0.2, np.cos(0.25), 0.0, 0.0, np.sin(0.25)], t=1.5)
    tel.text("engine/mode", "autonomous (link outage)", level="WARN", t=3.0)
    tel.close()

    f = tmp_path / "rerun" / "operator.rrd"
    t, base = scalars(f, "operator/h/base")
    np.testing.assert_allclose(t, [1.5, 2.0], atol=1e-9)
    np.testing.assert_allclose(base, [0.25, 0.4])
    _, valve = scalars(f, "operator/h/valve")
    np.testing.assert_allclose(valve, [0.75])
    _, pos = translations(f, "operator/pose")
    np.testing.assert_allclose(pos, [[0.5, 0.1, -0.2]], atol=1e-6)
    _, q = column(f, "operator/pose", "Transform3D:quaternion")
    # Rerun stores x, y, z, w; ours is w first
    np.testing.assert_allclose(q[0][0], [0.0, 0.0, np.sin(0.25), np.cos(0.25)], atol=1e-6)
    tt, text = texts(f, "engine/mode")
    assert text == ["autonomous (link outage)"] and tt[0] == pytest.approx(3.0)
    summary = summarize(f)
    assert {"operator/h/base", "operator/h/valve", "operator/pose", "engine/mode"} <= set(summary)
    assert summary["operator/h/base"].rows == 2


def test_entities_from_messages(tmp_path):
    tel = Telemetry.open("engine", tmp_path, RID)
    entities.operator_state(tel, _op_state(), ["base", "valve"])
    entities.operator_state(tel, _op_state(x=0.9), ["base", "valve"])  # within 1/50 s: rate-limited away
    status = EngineStatus(seq=1, stamp=0.0, mode="autonomous", model_id="0" * 16, h=[0.25, 0.75], link_up=False,
                          link_health="outage", phase=0.4, distance_to_goal=0.12)
    last = entities.engine_status(tel, status, last_mode="mixed")
    assert last == "autonomous"
    entities.engine_status(tel, status, last_mode=last)  # no second text for the same mode
    entities.engine_prediction(tel, EnginePrediction(seq=1, stamp=0.0, dt=0.1, poses=[
        [1.0, 0.0, 0.0, 1, 0, 0, 0], [1.1, 0.0, 0.1, 1, 0, 0, 0], [1.2, 0.05, 0.2, 1, 0, 0, 0]]))
    tau = [0.5, -1.0, 2.0, 0.0, 0.1, -0.2]
    entities.arm_state(tel, ArmState(seq=1, stamp=0.0, q=[0.0] * 6, dq=[0.0] * 6, tool_pose=[1.2, 0.0, -0.1, 1, 0, 0, 0],
                                     tool_twist=[0.0] * 6, tau=tau, grasped=True, valve_angle=0.3))
    view = entities.LinkView(tel)
    body = {"state": "up", "elapsed_s": 1.0, "directions": {"uplink": {
        "totals": {"delivered": {"bytes": 1000}, "dropped": {}}, "queued": 2,
        "keys": {"fathom/operator/state": {"latency_ms": {"n": 10, "mean": 300.0}}}}}}
    view.update(body)
    body = {"state": "cut", "elapsed_s": 2.0, "directions": {"uplink": {
        "totals": {"delivered": {"bytes": 3500}, "dropped": {"outage": {"messages": 4}}}, "queued": 0,
        "keys": {"fathom/operator/state": {"latency_ms": {"n": 20, "mean": 310.0}}}}}}
    view.update(body)
    tel.close()

    f = tel.path
    _, pos = translations(f, "operator/pose")
    np.testing.assert_allclose(pos, [[0.5, 0.1, -0.2]], atol=1e-6)
    np.testing.assert_allclose(scalars(f, "operator/h/valve")[1], [0.75])
    assert texts(f, "engine/mode")[1] == ["autonomous (link outage)"]
    np.testing.assert_allclose(scalars(f, "engine/mode_code")[1], [2, 2])
    np.testing.assert_allclose(scalars(f, "engine/phase")[1], [0.4, 0.4])
    _, strips = column(f, "engine/prediction", "LineStrips3D:strips")
    np.testing.assert_allclose(strips[0][0], [[1.0, 0.0, 0.0], [1.1, 0.0, 0.1], [1.2, 0.05, 0.2]], atol=1e-6)
    for i, v in enumerate(tau):
        np.testing.assert_allclose(scalars(f, f"arm/tau/j{i}")[1], [v])
    np.testing.assert_allclose(scalars(f, "arm/valve_angle")[1], [0.3])
    np.testing.assert_allclose(scalars(f, "link/state")[1], [0, 2])
    np.testing.assert_allclose(scalars(f, "link/uplink/kbps")[1], [8e-3 * 2500])  # 2500 B in 1 s
    # first stats: 10 messages at 300 ms; the next 10 then average (20*310 - 10*300)/10 = 320 ms
    np.testing.assert_allclose(scalars(f, "link/uplink/latency_s")[1], [0.300, 0.320])
    np.testing.assert_allclose(scalars(f, "link/uplink/dropped")[1], [0, 4])


def test_model_ellipsoids_match_the_covariances(tmp_path):
    model = TPHSMM.load(ROOT / "models" / "valve.tphsmm")
    names = model.metadata["frame_names"]
    poses = [[0.0, 0.0, 0.0, 1, 0, 0, 0], [1.47, 0.06, -0.23, 0.6941152, 0.0123407, -0.7069991, -0.1349223]]
    tel = Telemetry.open("engine", tmp_path, RID)
    view = entities.ModelView(tel)
    view.update(model, names, poses)
    view.update(model, names, poses)  # same model, within 1 s: nothing new
    tel.close()
    f = tel.path
    s = summarize(f)
    K = model.means_.shape[0]
    for j, name in enumerate(names):
        for k in range(K):
            ent = f"model/{name}/state{k}"
            assert s[ent].rows == 1, ent
            _, half = column(f, ent, "Ellipsoids3D:half_sizes")
            _, centers = column(f, ent, "Ellipsoids3D:centers")
            sigma = model.covariances_[k, j, :3, :3]
            np.testing.assert_allclose(sorted(np.square(half[0][0])), sorted(np.linalg.eigvalsh(sigma)), rtol=1e-4, atol=1e-9)
            np.testing.assert_allclose(centers[0][0], model.means_[k, j, :3], atol=1e-5)
        _, placed = translations(f, f"model/{name}")
        np.testing.assert_allclose(placed[0], poses[j][:3], atol=1e-6)
    mu, _ = model.gaussians_in([Frame.from_pose(np.asarray(p)) for p in poses])
    _, c = column(f, f"model/product/state{K - 1}", "Ellipsoids3D:centers")
    np.testing.assert_allclose(c[0][0], mu[K - 1, :3], atol=1e-5)
    assert texts(f, "model/info")[1][0].startswith(f"model {model.model_id[:16]}")


def test_disabled_telemetry_writes_nothing(tmp_path, monkeypatch):
    from fathom.config import ServiceSettings, load_settings

    assert isinstance(Telemetry.open("arm", tmp_path, None), NullTelemetry)  # no recording id
    assert not Telemetry.open("arm", None, RID).enabled  # no run folder
    assert not Telemetry.open("arm", tmp_path, RID, enabled=False).enabled
    # the switch is a common setting: env FATHOM_TELEMETRY, as fathom up's children get it
    monkeypatch.setenv("FATHOM_TELEMETRY", "off")
    settings = load_settings(ServiceSettings, None, run_dir=tmp_path, recording_id=RID)
    assert settings.telemetry is False
    tel = Telemetry.for_service("arm", settings)
    assert not tel.enabled
    entities.operator_state(tel, _op_state(), ["base", "valve"])
    tel.scalar("x", 1.0)
    tel.close()
    assert not (tmp_path / "rerun").exists()
    assert list(tmp_path.iterdir()) == []


def test_settings_recording_id_part_length_and_shared_start(tmp_path, monkeypatch):
    from fathom.config import ServiceSettings, load_settings

    monkeypatch.setenv("FATHOM_RECORDING_ID", RID)
    monkeypatch.setenv("FATHOM_TELEMETRY_PART_S", "5")
    settings = load_settings(ServiceSettings, None, run_dir=tmp_path)
    a = Telemetry.for_service("a", settings)
    b = Telemetry.for_service("b", settings)  # second process of the run: same start instant from the file
    assert a.enabled and a.recording_id == RID and a.part_s == 5.0
    assert a.start_time == b.start_time
    a.close(), b.close()
    monkeypatch.setenv("FATHOM_RUN_START", "")  # compose passes an unset variable on empty: unset
    assert load_settings(ServiceSettings, None, run_dir=tmp_path).run_start is None
    monkeypatch.setenv("FATHOM_RUN_START", "1700000000.5")
    c = Telemetry.for_service("c", load_settings(ServiceSettings, None, run_dir=tmp_path))
    assert c.start_time == 1700000000.5
    c.close()


def test_bad_input_is_refused_clearly(tmp_path, monkeypatch):
    from fathom.config import ServiceSettings, load_settings

    with pytest.raises(ValueError, match="service name"):
        Telemetry.open("a/b", tmp_path, RID)
    tel = Telemetry.open("a", tmp_path, RID)
    try:
        with pytest.raises(ValueError, match="7 finite numbers"):
            tel.pose("robot/tool", [1.0, 2.0, 3.0])
        tel.scalar("x", 1.0)
        with pytest.raises(ValueError, match="holds scalar samples"):
            tel.pose("x", [0, 0, 0, 1, 0, 0, 0])
        with pytest.raises(ValueError, match="side"):
            entities.frames(tel, "world", ["a"], [[0, 0, 0, 1, 0, 0, 0]])
    finally:
        tel.close()
    monkeypatch.setenv("FATHOM_RUN_START", "yesterday")
    with pytest.raises(ValueError, match="run_start"):
        load_settings(ServiceSettings, None, run_dir=tmp_path, recording_id=RID)


def test_merge_joins_the_parts_on_one_timeline(tmp_path):
    rid = str(uuid.uuid4())
    a = Telemetry.open("operator", tmp_path, rid, start_time=0.0)
    b = Telemetry.open("arm", tmp_path, rid, start_time=0.0)
    a.scalar("operator/h/base", 0.25, t=1.0)
    b.pose("robot/tool", [1.0, 0.5, -0.1, 1, 0, 0, 0], t=1.2)
    a.close(), b.close()
    out = merge_run(tmp_path)
    assert out == tmp_path / "recording.rrd"
    assert (tmp_path / "recording.rbl").is_file()  # the viewer layout beside it
    from rerun.chunk import RrdReader

    recs = RrdReader(out).recordings()
    assert [r.recording_id for r in recs] == [rid] and recs[0].application_id == "fathom"
    np.testing.assert_allclose(scalars(out, "operator/h/base")[1], [0.25])
    np.testing.assert_allclose(translations(out, "robot/tool")[1], [[1.0, 0.5, -0.1]], atol=1e-6)
    assert merge_run(tmp_path / "empty") is None


def test_a_long_recording_is_cut_into_parts_and_merges_whole(tmp_path):
    """Each part is closed (its footer written, its chunk metadata freed) and the next opened;
    the merge puts the parts back together: every sample, static styles from the first part."""
    rid = str(uuid.uuid4())
    tel = Telemetry(  # no flusher-driven cut here: next_part() by hand, between flushes
        "arm", tmp_path / "rerun" / "arm.rrd", rid, start_time=0.0, flush_s=3600.0, part_s=0.0)
    entities.style(tel, "arm/valve_angle", "valve angle (rad)", [200, 30, 30])
    for part in range(3):
        for k in range(10):
            tel.scalar("arm/valve_angle", part + 0.1 * k, t=part * 1.0 + 0.1 * k)
        tel.flush()
        if part < 2:
            tel.next_part()
    tel.close()
    assert [p.name for p in tel.parts] == ["arm.rrd", "arm-2.rrd", "arm-3.rrd"]
    out = merge_run(tmp_path)
    t, v = scalars(out, "arm/valve_angle")
    assert len(v) == 30
    np.testing.assert_allclose(np.sort(v), np.sort([p + 0.1 * k for p in range(3) for k in range(10)]))


def test_merge_refuses_mixed_recordings(tmp_path):
    from fathom.telemetry import RecordingError

    for name, rid in (("a", str(uuid.uuid4())), ("b", str(uuid.uuid4()))):
        tel = Telemetry.open(name, tmp_path, rid)
        tel.scalar("x", 1.0, t=0.0)
        tel.close()
    with pytest.raises(RecordingError, match="different recordings"):
        merge_run(tmp_path)
    (tmp_path / "rerun" / "c.rrd").write_bytes(b"not a recording")
    with pytest.raises(RecordingError, match="c.rrd"):
        merge_run(tmp_path)


def test_a_killed_writer_still_merges(tmp_path):
    """A service SIGKILLed mid-run leaves a file without footer: what it flushed is kept."""
    import os
    import signal
    import subprocess
    import sys
    import time
    import warnings

    code = (
        "from fathom.telemetry import Telemetry\n"
        "import time, sys\n"
        f"tel = Telemetry.open('victim', {str(tmp_path)!r}, {RID!r}, start_time=0.0, flush_s=0.1)\n"
        "print('open', flush=True)\n"
        "i = 0\n"
        "while True:\n"
        "    tel.scalar('x', float(i), t=i * 0.01); i += 1\n"
        "    time.sleep(0.002)\n"
    )
    p = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True)
    try:
        assert p.stdout.readline().strip() == "open"
        time.sleep(1.5)
    finally:
        os.kill(p.pid, signal.SIGKILL)
        p.wait()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # "no footer": expected for a killed writer
        out = merge_run(tmp_path)
        _, v = scalars(out, "x")
    assert len(v) > 50
    np.testing.assert_allclose(v, np.arange(len(v)))  # in order, nothing invented, nothing skipped


def test_camera_frames_and_the_operator_side_prediction(tmp_path):
    import io

    from PIL import Image

    from fathom.wire.messages import CameraFrame

    buf = io.BytesIO()
    Image.new("RGB", (32, 24), (200, 30, 30)).save(buf, format="JPEG")
    jpeg = buf.getvalue()
    tel = Telemetry.open("operator", tmp_path, RID)
    frame = CameraFrame(seq=1, stamp=0.0, width=32, height=24, jpeg=jpeg)
    entities.camera_frame(tel, frame)
    entities.camera_frame(tel, frame)  # 25 fps in, <= 5 Hz logged
    entities.engine_prediction(tel, EnginePrediction(seq=1, stamp=0.0, dt=0.1, poses=[[1, 0, 0, 1, 0, 0, 0], [1.1, 0, 0, 1, 0, 0, 0]]),
                               entity="operator/prediction")
    tel.close()
    s = summarize(tel.path)
    assert s["operator/camera"].rows == 1 and s["operator/prediction"].rows == 1
    _, blobs = column(tel.path, "operator/camera", "EncodedImage:blob")
    assert bytes(blobs[0][0]) == jpeg


def test_cutting_parts_leaves_no_rerun_stream_behind(tmp_path):
    """Each closed part's native Rerun stream is freed at the cut. Rerun keeps every stream in a
    process-wide list until swept, and each one holds a batcher and a sink thread (with their
    buffers and allocator arenas): unswept, 12 cuts left 24 threads behind and a long run's
    memory grew by one stream every part."""
    import psutil

    me = psutil.Process()
    tel = Telemetry("arm", tmp_path / "rerun" / "arm.rrd", str(uuid.uuid4()), start_time=0.0, flush_s=3600.0, part_s=0.0)
    tel.scalar("arm/valve_angle", 0.0, t=0.0)
    tel.flush()
    tel.next_part()  # one cut first: whatever a cut starts once is counted in the baseline
    threads = me.num_threads()
    for part in range(1, 13):
        tel.scalar("arm/valve_angle", float(part), t=float(part))
        tel.flush()
        tel.next_part()
    grown = me.num_threads() - threads
    tel.close()
    assert grown <= 2, f"{grown} threads more after 12 part cuts (2 per leaked stream)"
    assert len(tel.parts) == 14
    t, v = scalars(merge_run(tmp_path), "arm/valve_angle")
    np.testing.assert_allclose(np.sort(v), np.arange(13.0))  # every part still whole
