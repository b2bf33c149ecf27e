"""The coded link (fathom.linkcode): quantisation, packet format, predictor, encoder/decoder."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fathom.linkcode import (
    ARM_STREAM_TYPE,
    OPERATOR_STREAM_TYPE,
    ArmDisplay,
    CodecConfig,
    PacketError,
    Predictor,
    StreamDecoder,
    StreamEncoder,
    angle_deg,
    decode_packet,
    encode_packet,
    is_stream_packet,
)
from fathom.linkcode.packet import MAX_PACKET_BYTES, Sample, quantized
from fathom.linkcode.quantize import (
    QuantizeError,
    position_from_bytes,
    position_to_bytes,
    quaternion_from_bytes,
    quaternion_to_bytes,
    weights_from_bytes,
    weights_to_bytes,
)

RNG = np.random.default_rng(12)


def _unit(q):
    q = np.asarray(q, dtype=float)
    return q / np.linalg.norm(q)


def test_position_quantisation_is_within_half_a_step_and_signed():
    for _ in range(500):
        p = RNG.uniform(-50, 50, 3)
        r = position_from_bytes(position_to_bytes(p))
        assert np.max(np.abs(np.array(r) - p)) <= 0.5e-4 + 1e-12
    assert position_from_bytes(position_to_bytes([-1e-4, 0.0, 1e-4])) == pytest.approx((-1e-4, 0.0, 1e-4))
    with pytest.raises(QuantizeError, match="beyond the coded range"):
        position_to_bytes([900.0, 0.0, 0.0])
    with pytest.raises(QuantizeError, match="not finite"):
        position_to_bytes([math.nan, 0.0, 0.0])


def test_smallest_three_quaternion_within_a_hundredth_of_a_degree_and_sign_free():
    worst = 0.0
    for _ in range(2000):
        q = _unit(RNG.normal(size=4))
        r = quaternion_from_bytes(quaternion_to_bytes(q))
        assert abs(np.linalg.norm(r) - 1.0) < 1e-12
        worst = max(worst, angle_deg(q, r))
        assert angle_deg(q, quaternion_from_bytes(quaternion_to_bytes(-q))) < 0.01
    assert worst < 0.01
    assert len(quaternion_to_bytes([1, 0, 0, 0])) == 6
    with pytest.raises(QuantizeError, match="unused high bits"):
        quaternion_from_bytes(b"\xff" * 6)


def test_weights_one_byte_each_renormalised():
    h = weights_from_bytes(weights_to_bytes([0.3, 0.7]))
    assert sum(h) == pytest.approx(1.0)
    assert h[0] == pytest.approx(0.3, abs=1 / 255)
    with pytest.raises(QuantizeError):
        weights_to_bytes([1.5, -0.5])


def _samples(n, p=2):
    out = []
    for i in range(n):
        pose = [*RNG.uniform(-2, 2, 3), *_unit(RNG.normal(size=4))]
        h = _unit(RNG.uniform(0.1, 1, p)) ** 2 if p else []
        out.append((100 - 3 * i, 12.5 - 0.06 * i, pose, list(h / np.sum(h)) if p else []))
    return out


def test_packet_round_trip_sizes_and_flags():
    rows = _samples(2)
    data = encode_packet(OPERATOR_STREAM_TYPE, 7, bytes(range(8)), rows, keyframe=True, predictor="linear")
    assert len(data) == 16 + 8 + 2 * 21 - 4  # head, stream id, two samples (the newest without its offsets)
    assert is_stream_packet(data)
    pkt = decode_packet(data)
    assert pkt.packet_seq == 7 and pkt.keyframe and not pkt.direct and pkt.predictor == "linear"
    assert pkt.stream_id == bytes(range(8))
    for (seq, stamp, pose, h), s in zip(rows, pkt.samples):
        assert s.seq == seq
        assert s.stamp == pytest.approx(stamp, abs=5e-4)
        assert np.max(np.abs(np.array(s.position) - pose[:3])) <= 0.5e-4 + 1e-12
        assert angle_deg(s.quaternion, pose[3:]) < 0.01
        assert np.max(np.abs(np.array(s.h) - h)) < 1 / 255
    assert len(encode_packet(OPERATOR_STREAM_TYPE, 1, bytes(8), _samples(1))) == 41  # raw OperatorState: 59 B
    without = decode_packet(encode_packet(OPERATOR_STREAM_TYPE, 2, None, _samples(1)))
    assert without.stream_id is None and len(encode_packet(OPERATOR_STREAM_TYPE, 2, None, _samples(1))) == 33
    stamp = decode_packet(encode_packet(OPERATOR_STREAM_TYPE, 3, None, [(5, 1.8e9 + 0.123, rows[0][2], rows[0][3])])).samples[0].stamp
    assert stamp == round((1.8e9 + 0.123) * 1000) / 1000  # a wall-clock stamp, exact on the ms grid


@pytest.mark.parametrize("mutate, match", [
    (lambda d: d[:12], "shorter than"),
    (lambda d: d + b"\x00", "expected"),
    (lambda d: d[:2] + bytes([d[2] ^ 0x20]) + d[3:], "expected"),  # the stream id flag without the id
    (lambda d: d[:3] + b"\x00" + d[4:], "0 samples"),
    (lambda d: d[:3] + b"\x09" + d[4:], "9 samples"),
    (lambda d: bytes([1, 1]) + d[2:], "not a stream packet"),
    (lambda d: d + bytes(MAX_PACKET_BYTES), "longer than"),
])
def test_malformed_packets_raise_packet_error_only(mutate, match):
    data = encode_packet(OPERATOR_STREAM_TYPE, 1, bytes(8), _samples(2))
    with pytest.raises(PacketError, match=match):
        decode_packet(mutate(data))


def test_random_bytes_never_raise_anything_but_packet_error():
    base = encode_packet(OPERATOR_STREAM_TYPE, 1, bytes(8), _samples(3))
    for _ in range(3000):
        d = bytearray(base)
        for _ in range(int(RNG.integers(1, 6))):
            d[int(RNG.integers(0, len(d)))] = int(RNG.integers(0, 256))
        try:
            decode_packet(bytes(d[: int(RNG.integers(0, len(d) + 1))]))
        except PacketError:
            pass


def test_encoder_refuses_samples_it_cannot_code():
    with pytest.raises(PacketError, match="share P"):
        encode_packet(OPERATOR_STREAM_TYPE, 1, bytes(8), [(2, 1.0, [0, 0, 0, 1, 0, 0, 0], [0.5, 0.5]), (1, 0.9, [0, 0, 0, 1, 0, 0, 0], [1.0])])
    with pytest.raises(PacketError, match="1 to 8 samples"):
        encode_packet(OPERATOR_STREAM_TYPE, 1, bytes(8), [])
    with pytest.raises(ValueError, match="codec must be one of"):
        CodecConfig(codec="zip")
    with pytest.raises(ValueError, match="pos_tol_m"):
        CodecConfig(pos_tol_m=-1.0)
    with pytest.raises(ValueError, match="raw codec"):
        StreamEncoder(CodecConfig(codec="raw"))


def _sample(seq, t, p, angle=0.0):
    q = (math.cos(angle / 2), 0.0, 0.0, math.sin(angle / 2))
    return Sample(seq, t, tuple(p), q, (0.5, 0.5))


def test_linear_predictor_extrapolates_position_and_rotation_up_to_its_horizon():
    pr = Predictor("linear")
    pr.add(_sample(1, 0.0, (0.0, 0.0, 0.0), 0.0))
    pr.add(_sample(2, 0.1, (0.01, 0.0, 0.0), math.radians(1.0)))
    p, q, h = pr.predict(0.2)
    assert p[0] == pytest.approx(0.02)
    assert angle_deg(q, (1, 0, 0, 0)) == pytest.approx(2.0, abs=1e-9)
    p, _, _ = pr.predict(5.0)
    assert p[0] == pytest.approx(0.01 + 0.1 * 0.3)  # 0.1 m/s, capped at 0.3 s past the last sample
    hold = Predictor("hold")
    hold.add(_sample(2, 0.1, (0.01, 0.0, 0.0)))
    assert hold.predict(0.5)[0] == (0.01, 0.0, 0.0)


def test_predictor_takes_an_older_sample_that_fills_its_window_but_not_duplicates():
    pr = Predictor("linear")
    assert pr.add(_sample(5, 0.5, (0.05, 0, 0)))
    assert pr.add(_sample(3, 0.3, (0.03, 0, 0)))
    assert not pr.add(_sample(5, 0.5, (0.05, 0, 0)))
    assert [s.seq for s in pr.history] == [3, 5]
    assert pr.predict(0.6)[0][0] == pytest.approx(0.06)


def _stream(n=400, dt=0.02, seed=0):
    """A reach with a pause and a 2 mm tremor, turning about z."""
    rng = np.random.default_rng(seed)
    t = np.arange(n) * dt
    s = np.clip(t / (n * dt * 0.7), 0, 1)
    s = 10 * s**3 - 15 * s**4 + 6 * s**5
    pos = np.stack([0.5 * s, 0.2 * s, -0.1 * s], 1) + 0.002 * np.sin(2 * np.pi * rng.uniform(1, 2, 3) * t[:, None])
    ang = np.radians(60) * s
    q = np.stack([np.cos(ang / 2), 0 * ang, 0 * ang, np.sin(ang / 2)], 1)
    h = np.stack([1 - s, s], 1)
    return t + 1.0, np.hstack([pos, q]), h


def _through_link(cfg, loss=0.0, latency=0.3, seed=0):
    """The test stream through the encoder, a link of fixed latency that loses ``loss`` of the
    packets, and the decoder: (encoder, decoder, stream, [(now, estimate)], packet sizes)."""
    rng = np.random.default_rng(seed + 100)
    t, x, h = _stream(seed=seed)
    enc, dec = StreamEncoder(cfg), StreamDecoder()
    flight, estimates, sizes = [], [], []
    for k in range(len(t)):
        data = enc.offer(t[k], k + 1, x[k], h[k])
        if data is not None:
            sizes.append(len(data))
            if rng.random() >= loss:
                flight.append((t[k] + latency, data))
        now = t[k] + latency
        for arr, d in [f for f in flight if f[0] <= now]:
            assert dec.receive(arr, d)
        flight = [f for f in flight if f[0] > now]
        est = dec.estimate(now)
        if est is not None:
            estimates.append((now, est))
    return enc, dec, (t, x, h), estimates, sizes


def _run(cfg, loss=0.0, latency=0.3, seed=0):
    enc, dec, (t, x, h), estimates, _ = _through_link(cfg, loss, latency, seed)
    err = []
    for _, (ts, p, q, hh) in estimates:
        j = int(np.searchsorted(t, ts + 1e-9)) - 1
        err.append((np.linalg.norm(np.array(p) - x[j, :3]), angle_deg(q, x[j, 3:]), np.max(np.abs(np.array(hh) - h[j]))))
    return enc, dec, np.array(err)


@pytest.mark.parametrize("codec", ["deadband", "predictive"])
def test_reconstruction_stays_within_tolerance_without_loss(codec):
    cfg = CodecConfig(codec=codec, pos_tol_m=0.003, rot_tol_deg=1.0, h_tol=0.05, keyframe_s=0.5)
    enc, dec, err = _run(cfg)
    # the receiver evaluates exactly the sender's prediction: within tolerance + quantisation
    assert err[:, 0].max() <= 0.003 + 1e-4
    assert err[:, 1].max() <= 1.0 + 0.02
    assert err[:, 2].max() <= 0.05 + 1 / 255
    assert dec.stats.missed == 0
    assert enc.stats.packets < 0.5 * enc.stats.samples


def test_predictive_needs_fewer_packets_than_deadband():
    db, _, _ = _run(CodecConfig(codec="deadband"))
    pr, _, _ = _run(CodecConfig(codec="predictive"))
    assert pr.stats.packets < 0.7 * db.stats.packets


def test_keyframes_bound_the_silence_of_a_still_stream():
    cfg = CodecConfig(codec="predictive", keyframe_s=0.5)
    enc = StreamEncoder(cfg)
    sent = [k for k in range(200) if enc.offer(k * 0.02, k + 1, [0.1, 0, 0, 1, 0, 0, 0], [1.0, 0.0]) is not None]
    assert np.all(np.diff(sent) == 25)  # one packet every 0.5 s, nothing else


def test_loss_is_counted_and_recovered_by_the_next_packet():
    cfg = CodecConfig(codec="predictive", pos_tol_m=0.003)
    enc, dec, _ = _run(cfg, loss=0.2, seed=3)
    assert dec.stats.missed > 0.1 * enc.stats.packets
    # every loss before the last arrival is counted (trailing losses cannot be seen)
    assert enc.stats.packets - 3 <= dec.stats.missed + dec.stats.packets <= enc.stats.packets


def test_any_packet_that_arrives_leaves_the_receiver_in_the_senders_predictor_state():
    t, x, h = _stream(seed=4)
    enc, dec = StreamEncoder(CodecConfig(codec="predictive")), StreamDecoder()
    rng = np.random.default_rng(5)
    checked = 0
    for k in range(len(t)):
        data = enc.offer(t[k], k + 1, x[k], h[k])
        if data is not None and rng.random() < 0.5:  # half the packets lost
            dec.receive(t[k] + 0.3, data)
            assert dec.predictor.history == enc.predictor.history
            for dt in (0.0, 0.05, 0.2, 0.6):
                assert dec.predictor.predict(t[k] + dt) == enc.predictor.predict(t[k] + dt)
            checked += 1
    assert checked > 10 and dec.stats.missed > 5


def test_decoder_counts_garbage_and_ignores_duplicates():
    cfg = CodecConfig(codec="predictive")
    enc, dec = StreamEncoder(cfg), StreamDecoder()
    d1 = enc.offer(0.0, 1, [0, 0, 0, 1, 0, 0, 0], [1.0])
    assert dec.receive(0.3, d1)
    assert not dec.receive(0.31, b"\x01\x0c garbage")
    assert dec.stats.rejected == 1
    assert dec.receive(0.32, d1) and dec.stats.packets == 2 and dec.stats.samples == 1
    assert dec.sender_time(1.3) == pytest.approx(1.0)


def test_quantized_matches_what_the_decoder_sees():
    s = quantized(9, 1.234, [0.12345, -0.5, 0.2, *_unit([1, 2, 3, 4])], [0.2, 0.8])
    pkt = decode_packet(encode_packet(OPERATOR_STREAM_TYPE, 1, bytes(8), [s]))
    assert pkt.samples[0].position == s.position and pkt.samples[0].quaternion == s.quaternion


# ---------------------------------------------------------------- the interpolating receiver (lag_s > 0)

def _truth_at(t, x, ts):
    """The true stream at sender time ``ts`` (position linear between samples, orientation the
    nearer sample's: the stream turns < 0.3 degree a tick)."""
    j = int(np.clip(np.searchsorted(t, ts, side="right") - 1, 0, len(t) - 2))
    a = float(np.clip((ts - t[j]) / (t[j + 1] - t[j]), 0.0, 1.0))
    return (1 - a) * x[j, :3] + a * x[j + 1, :3], x[j if a < 0.5 else j + 1, 3:]


def _lagged_run(cfg, loss=0.0, latency=0.3, seed=0):
    enc, dec, (t, x, _), estimates, sizes = _through_link(cfg, loss, latency, seed)
    err, behind = [], []
    for now, (ts, p, q, _) in estimates:
        if ts >= t[0]:
            tp, tq = _truth_at(t, x, ts)
            err.append((ts, np.linalg.norm(np.array(p) - tp), angle_deg(q, tq)))
            behind.append(now - ts)
    return enc, dec, np.array(err), np.array(behind), sizes


def test_interpolating_receiver_stays_within_tolerance_lag_behind_with_fewer_packets():
    lagged = CodecConfig(codec="predictive", pos_tol_m=0.003, rot_tol_deg=1.0, lag_s=0.2, hedge_factor=0)
    enc, dec, err, behind, sizes = _lagged_run(lagged)
    # it plays the stream the link's delay plus the lag behind (the delay measured to the ms)
    assert np.allclose(behind, 0.3 + 0.2, atol=1.5e-3)
    # within the tolerances plus the quantisation steps (0.1 mm; knots chosen before they are
    # quantised) everywhere, also where it extrapolates past its newest knot
    assert err[:, 1].max() <= 0.003 + 2e-4
    assert err[:, 2].max() <= 1.0 + 0.05
    assert dec.stats.missed == 0 and dec.predictor.kind == "hermite" and dec.predictor.lag_s == pytest.approx(0.2)
    extrapolating, _, _ = _run(CodecConfig(codec="predictive", pos_tol_m=0.003, rot_tol_deg=1.0, hedge_factor=0))
    assert enc.stats.packets < 0.7 * extrapolating.stats.packets
    # a packet at least every keyframe_s, one or a few knots each: the 50 Hz stream in < 10 %
    assert enc.stats.packets < 0.10 * enc.stats.samples
    assert max(sizes) <= 17 + 8 + 8 * 39 and np.mean(sizes) < 17 + 2 + 1.5 * 39


def test_each_packet_ends_with_the_sample_it_was_sent_at_and_the_receiver_holds_the_senders_knots():
    t, x, h = _stream(seed=2)
    enc, dec = StreamEncoder(CodecConfig(codec="predictive", lag_s=0.25, hedge_factor=0)), StreamDecoder()
    n = 0
    for k in range(len(t)):
        data = enc.offer(t[k], k + 1, x[k], h[k])
        if data is None:
            continue
        pkt = decode_packet(data)
        assert pkt.predictor == "hermite" and pkt.lag_s == pytest.approx(0.25)
        assert pkt.samples[0].seq == k + 1 and len(pkt.samples[0].motion) == 9  # newest first: now
        dec.receive(t[k] + 0.3, data)
        assert dec.predictor.history == enc.predictor.history
        for dt in (-0.4, -0.25, -0.1, 0.0, 0.1):
            assert dec.predictor.predict(t[k] + dt) == enc.predictor.predict(t[k] + dt)
        n += 1
    assert n > 10


def test_a_lost_packet_costs_accuracy_until_the_next_one_then_it_interpolates_again():
    lagged = CodecConfig(codec="predictive", pos_tol_m=0.003, lag_s=0.2, hedge_factor=0)
    enc, dec, err, _, _ = _lagged_run(lagged, loss=0.2, seed=3)
    assert dec.stats.missed > 0.1 * enc.stats.packets
    # most of the stream is still within tolerance; what is not lasts until the next packet
    # (a packet at least every 0.5 s: 25 ticks), not for ever
    within = err[:, 1] <= 0.003 + 2e-4
    run, longest = 0, 0
    for ok in within:
        run = 0 if ok else run + 1
        longest = max(longest, run)
    assert within.mean() > 0.7 and longest <= 25 and err[:, 1].max() < 0.05


def test_the_loss_hedge_sends_the_lost_packets_knots_again():
    t, x, h = _stream(seed=1)
    hedged = StreamEncoder(CodecConfig(codec="predictive", lag_s=0.2, hedge_factor=3.0))
    previous, repeats = set(), 0
    for k in range(len(t)):
        data = hedged.offer(t[k], k + 1, x[k], h[k])
        if data is not None:
            seqs = {s.seq for s in decode_packet(data).samples}
            repeats += bool(seqs & previous)  # knots of the packet before, again
            previous = seqs
    assert hedged.stats.hedges > 0 and repeats == hedged.stats.hedges


def test_hermite_segment_passes_through_its_knots_with_their_velocities():
    from fathom.linkcode.predictor import hermite_pose

    q0 = tuple(_unit([1, 0.1, 0, 0.2]))
    k0 = Sample(1, 1.0, (0.1, 0.2, 0.3), q0, (), (0.5, -0.2, 0.1, 0, 0, 0, 0.3, 0.0, -0.2))
    q1 = tuple(_unit([0.9, 0.2, 0.1, 0.2]))
    k1 = Sample(21, 1.4, (0.3, 0.1, 0.33), q1, (), (0.1, 0.0, 0.2, 0, 0, 0, 0.1, 0.1, 0.0))
    p, q = hermite_pose(k0, k1, 1.0)
    assert np.allclose(p, k0.position) and angle_deg(q, q0) < 1e-4
    p, q = hermite_pose(k0, k1, 1.4)
    assert np.allclose(p, k1.position) and angle_deg(q, q1) < 1e-4
    eps = 1e-6
    v = (np.array(hermite_pose(k0, k1, 1.0 + eps)[0]) - np.array(k0.position)) / eps
    assert np.allclose(v, k0.motion[:3], atol=1e-4)


def test_codec_config_bounds_the_lag():
    with pytest.raises(ValueError, match="lag_s"):
        CodecConfig(codec="predictive", lag_s=1.5)
    with pytest.raises(ValueError, match="needs codec: predictive"):
        CodecConfig(codec="deadband", lag_s=0.2)
    assert CodecConfig(codec="predictive", lag_s=0.2).predictor_kind == "hermite"
    with pytest.raises(PacketError, match="lag"):
        encode_packet(OPERATOR_STREAM_TYPE, 1, None, [(1, 1.0, [0, 0, 0, 1, 0, 0, 0], [1.0], (0.0,) * 9)],
                      predictor="hermite", lag_s=3.0)
    from fathom.scenario import load_scenario

    link = load_scenario("mixed-geo").link
    assert link.codec_config().lag_s == 0.25 and link.codec_config("deadband").lag_s == 0.0


@pytest.mark.parametrize("lag", [0.0, 0.2])
def test_a_restarted_sender_is_followed_not_taken_for_late_packets(lag):
    """A restarted operator begins its packet and sample seqs again; its packets are newer than
    anything received, so the receiver follows the new stream at once (it took them for late
    ones until the new seqs passed the old)."""
    cfg = CodecConfig(codec="predictive", lag_s=lag, hedge_factor=0)
    t, x, h = _stream(seed=6)
    dec = StreamDecoder()
    first = StreamEncoder(cfg)
    for k in range(200):
        if (d := first.offer(t[k], k + 1, x[k], h[k])) is not None:
            assert dec.receive(t[k] + 0.3, d)
            old = d
    again = StreamEncoder(cfg)  # the new process: seqs from 1, stamps go on
    for k in range(200, 260):
        if (d := again.offer(t[k], k - 199, x[k], h[k])) is not None:
            assert dec.receive(t[k] + 0.3, d)
    assert dec.stats.restarts == 1 and dec.stats.missed == 0
    assert dec.predictor.history == again.predictor.history
    ts, p, _, _ = dec.estimate(t[259] + 0.3)
    assert ts == pytest.approx(t[259] - lag, abs=2e-3)
    # a duplicate of the old stream's last packet is still refused as late
    packets = dec.stats.packets
    assert dec.receive(t[259] + 0.31, old) and dec.stats.restarts == 1 and dec.predictor.history == again.predictor.history
    assert dec.stats.packets == packets + 1


def test_a_sender_that_measures_its_velocity_sends_that_velocity_in_its_knots():
    """The arm knows its tool twist: given as ``velocity``, the knots carry it (on the motion
    grid) instead of finite differences, and the acceleration is the change between offers."""
    t, x, _ = _stream()
    dt = t[1] - t[0]
    vel = np.zeros((len(t), 6))
    vel[1:, :3] = np.diff(x[:, :3], axis=0) / dt
    vel[:, 5] = 0.25  # a turn rate the positions alone would not give
    enc = StreamEncoder(CodecConfig(codec="predictive", pos_tol_m=0.003, lag_s=0.2, hedge_factor=0), type_id=ARM_STREAM_TYPE)
    dec = StreamDecoder(type_id=ARM_STREAM_TYPE)
    for k in range(len(t)):
        data = enc.offer(t[k], k + 1, x[k], velocity=vel[k])
        if data is not None:
            assert dec.receive(t[k] + 0.3, data)
    knots = dec.predictor.history
    assert knots and dec.stats.rejected == 0
    for s in knots:
        k = int(round((s.stamp - t[0]) / dt))
        assert np.allclose(s.motion[:3], vel[k, :3], atol=1e-4) and np.allclose(s.motion[6:], vel[k, 3:], atol=1e-3)
    # an operator-stream decoder refuses the arm's packets (another stream type)
    other = StreamDecoder()
    assert other.receive(0.0, enc._packet(t[-1], [knots[-1]], True, False)) is False
    with pytest.raises(ValueError, match="velocity must be 6 finite numbers"):
        enc.offer(t[-1] + dt, len(t) + 1, x[-1], velocity=[0.0, float("nan"), 0, 0, 0, 0])


def test_the_arm_display_shows_the_coded_pose_while_it_flows_else_the_last_full_state():
    from fathom.linkcode.display import CODED_STALE_S
    from fathom.wire.messages import ArmState

    disp = ArmDisplay()
    assert disp.tool_pose(0.0) is None and not disp.coded
    held = (0.1, 0.2, 0.3, 1.0, 0.0, 0.0, 0.0)
    state = ArmState(seq=1, stamp=1.0, q=(0.0,) * 6, dq=(0.0,) * 6, tool_pose=held, tool_twist=(0.0,) * 6,
                     tau=(0.0,) * 6, grasped=False, valve_angle=0.0)
    disp.on_state(1.3, state)
    ts, pose = disp.tool_pose(1.5)
    assert ts == 1.0 and np.allclose(pose, held)
    t, x, _ = _stream()
    enc = StreamEncoder(CodecConfig(codec="predictive", pos_tol_m=0.003, lag_s=0.2, hedge_factor=0), type_id=ARM_STREAM_TYPE)
    last = None
    for k in range(len(t)):
        data = enc.offer(t[k], k + 1, x[k])
        if data is not None:
            assert disp.on_packet(t[k] + 0.3, data)
            last = t[k] + 0.3
        if k > 100 and data is not None:
            ts, pose = disp.tool_pose(t[k] + 0.3)
            tp, _ = _truth_at(t, x, ts)
            assert np.linalg.norm(pose[:3] - tp) <= 0.003 + 2e-4 and ts == pytest.approx(t[k] - 0.2, abs=2e-3)
    assert disp.coded
    assert disp.on_packet(last, b"\x01\x0d garbage") is False
    # the coded stream gone quiet for longer than the arm's longest keyframe: the full state again
    ts, pose = disp.tool_pose(last + CODED_STALE_S + 0.1)
    assert ts == 1.0 and np.allclose(pose, held)
