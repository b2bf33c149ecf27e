"""The engine core on a coded operator stream (fathom.linkcode): the same mapping and the same
mode machine as on raw 50 Hz states."""

import numpy as np

from fathom.linkcode import CodecConfig, StreamEncoder
from fathom.services.engine.config import EngineConfig
from fathom.services.engine.core import AUTONOMOUS, MIXED, EngineCore
from fathom.tphsmm import Frame
from fathom.wire.messages import ArmState, OperatorFrames, PerceivedFrames


def _arm_state(pose, stamp):
    return ArmState(seq=int(stamp * 1000) + 1, stamp=stamp, q=(0.0,) * 6, dq=(0.0,) * 6, tool_pose=tuple(pose),
                    tool_twist=(0.0,) * 6, tau=(0.0,) * 6, grasped=False, valve_angle=0.0)


def _engine(model, frame_poses, timeout=1.0):
    eng = EngineCore(EngineConfig(operator_timeout_s=timeout), model)
    names = ["base", "valve"]
    eng.on_perceived_frames(0.0, PerceivedFrames(seq=1, stamp=0.0, names=names, poses=[tuple(p) for p in frame_poses[7]]))
    eng.on_operator_frames(0.0, OperatorFrames(seq=1, stamp=0.0, names=names, poses=[tuple(p) for p in frame_poses[6]]))
    return eng


def test_coded_stream_maps_like_the_raw_one(valve_model, valve_data):
    """A demonstration replayed through the predictive codec with 0.3 s latency: the engine
    stays mixed, reconstructs the operator within the tolerances, and its targets stay within
    a few millimetres of the raw stream's mapping of the same sender times."""
    demos, frames, poses, dt = valve_data
    x = demos[6]
    op_frames = [Frame.from_pose(p) for p in poses[6]]
    weights = valve_model.mapper(op_frames).importance
    enc = StreamEncoder(CodecConfig(codec="predictive", pos_tol_m=0.003, rot_tol_deg=1.0), bytes.fromhex(valve_model.short_id),
                        weights=weights)
    eng = _engine(valve_model, poses)
    raw_mapper = valve_model.mapper(op_frames, [Frame.from_pose(p) for p in poses[7]])
    latency, errs, target_gap = 0.3, [], []
    flight = []
    for k in range(len(x)):
        t = k * dt
        h = weights(x[k])
        data = enc.offer(t, k + 1, x[k], h)
        if data is not None:
            flight.append((t + latency, data))
        now = t + latency
        while flight and flight[0][0] <= now:
            assert eng.on_operator_packet(*flight.pop(0))
        eng.on_arm_state(now, _arm_state(demos[7][0], now))
        out = eng.step(now)
        if k * dt > 0.5:
            assert eng.mode == MIXED
            ts, pose = eng.last_reconstruction
            j = int(round(ts / dt))
            errs.append(np.linalg.norm(pose[:3] - x[min(j, len(x) - 1), :3]))
            _, raw = raw_mapper.map(x[min(j, len(x) - 1)], weights(x[min(j, len(x) - 1)]))
            target_gap.append(np.linalg.norm(np.asarray(out.target.pose[:3]) - raw[:3]))
    assert enc.stats.packets < 0.4 * len(x)  # a demonstration moves throughout: still most samples stay home
    assert np.sqrt(np.mean(np.square(errs))) < 0.003
    assert np.max(target_gap) < 0.02 and np.median(target_gap) < 0.005
    assert eng.stream_stats.missed == 0 and eng.stream_stats.rejected == 0


def test_a_stale_coded_stream_is_a_lost_operator_as_before(valve_model, valve_data):
    demos, _, poses, _ = valve_data
    eng = _engine(valve_model, poses, timeout=1.0)
    enc = StreamEncoder(CodecConfig(codec="predictive"), bytes.fromhex(valve_model.short_id))
    def step(now):  # the arm's state streams on (only the operator's goes stale)
        eng.on_arm_state(now, _arm_state(demos[7][0], now))
        return eng.step(now)

    eng.on_arm_state(0.0, _arm_state(demos[7][0], 0.0))
    assert eng.on_operator_packet(0.3, enc.offer(0.0, 1, demos[6][0], (0.5, 0.5)))
    step(0.5)
    assert eng.mode == MIXED
    step(1.29)
    assert eng.mode == MIXED  # 0.99 s after the packet arrived
    out = step(1.31)
    assert eng.mode == AUTONOMOUS and eng.reason == "link lost"
    assert out.target.mode == "autonomous"


def test_garbage_on_the_state_key_is_counted_not_raised(valve_model, valve_data):
    _, _, poses, _ = valve_data
    eng = _engine(valve_model, poses)
    assert not eng.on_operator_packet(0.0, b"\x01\x0c" + bytes(30))
    assert eng.stream_stats.rejected == 1
    eng.step(0.1)
    assert eng.mode != MIXED
