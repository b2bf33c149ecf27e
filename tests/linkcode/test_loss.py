"""What a lost packet costs the interpolating receiver: every single loss of a coded stream
(``fathom.linkcode.loss_probe``), the hedge's copies and the waiting receiver."""

from __future__ import annotations

import numpy as np
import pytest

from fathom.linkcode import CodecConfig, StreamDecoder, StreamEncoder, decode_packet, encode_packet
from fathom.linkcode.loss_probe import probe_single_losses
from fathom.linkcode.packet import OPERATOR_STREAM_TYPE, as_repeat


def _reach(seed=0, n=400, dt=0.02):
    """A minimum-jerk reach of 40 cm in 3 s (peak 0.25 m/s) with a 2 mm tremor, then a turn
    about z held still: the shape of the scripted operator's task."""
    rng = np.random.default_rng(seed)
    t = np.arange(n) * dt
    s = np.clip(t / 3.0, 0, 1)
    s = 10 * s**3 - 15 * s**4 + 6 * s**5
    pos = np.stack([0.35 * s, 0.15 * s, -0.1 * s], 1) + 0.002 * np.sin(2 * np.pi * rng.uniform(1, 2.2, 3) * t[:, None]
                                                                        + rng.uniform(0, 2 * np.pi, 3))
    turn = np.clip((t - 3.5) / 3.0, 0, 1)
    ang = np.radians(90) * (3 * turn**2 - 2 * turn**3)
    q = np.stack([np.cos(ang / 2), 0 * ang, 0 * ang, np.sin(ang / 2)], 1)
    return t + 1.0, np.hstack([pos, q])


GUESSING = dict(codec="predictive", lag_s=0.25, pos_tol_m=0.004, hedge_factor=0.0)


@pytest.mark.parametrize("seed", [0, 1])
def test_one_lost_packet_throws_the_guessing_receiver_centimetres_off(seed):
    t, x = _reach(seed)
    probe = probe_single_losses(CodecConfig(**GUESSING), t, x)
    assert probe.lossless_pos_max_m < 0.0045  # within the tolerance (and the quantisation) when nothing is lost
    assert probe.worst_pos_m > 0.02  # the control: a lost knot mid-reach leaves it extrapolating


@pytest.mark.parametrize("seed", [0, 1])
def test_the_waiting_receiver_costs_a_wait_not_a_wrong_pose_whichever_packet_is_lost(seed):
    t, x = _reach(seed)
    probe = probe_single_losses(CodecConfig(**GUESSING, wait_s=0.12), t, x)
    # at most the wait's extrapolation past a checked knot (a few mm at 0.25 m/s), every loss
    assert probe.worst_pos_m < 0.010 and probe.lossless_pos_max_m < 0.0045
    guessing = probe_single_losses(CodecConfig(**GUESSING), t, x)
    assert probe.packets < 1.4 * guessing.packets  # the wait's price: a packet at least every lag + wait


@pytest.mark.parametrize("seed", [0, 1])
def test_the_hedge_bounds_one_loss_by_its_factor_with_copies_of_the_packet(seed):
    t, x = _reach(seed)
    probe = probe_single_losses(CodecConfig(**{**GUESSING, "hedge_factor": 2.0}), t, x)
    assert probe.repeats > 0 and probe.worst_pos_m < 2 * 0.004 + 0.003  # two tolerances and the reaction of a tick or two


def _received(cfg, lose, delay=0.3, seed=0):
    """The reach through a fixed-delay link that drops the packets whose index is in ``lose``:
    (decoder, [(sender time played, position error m, receiver time)], packets sent)."""
    t, x = _reach(seed)
    enc, dec = StreamEncoder(cfg), StreamDecoder()
    sent = [(t[k], d) for k in range(len(t)) if (d := enc.offer(t[k], k + 1, x[k])) is not None]
    out, j = [], 0
    for k in range(len(t)):
        now = t[k] + delay
        while j < len(sent) and sent[j][0] + delay <= now + 1e-9:
            if j not in lose:
                dec.receive(sent[j][0] + delay, sent[j][1])
            j += 1
        est = dec.estimate(now)
        if est is not None:
            i = int(np.searchsorted(t, est[0]))
            if 0 < i < len(t):
                s = (est[0] - t[i - 1]) / (t[i] - t[i - 1])
                out.append((est[0], float(np.linalg.norm(np.asarray(est[1]) - ((1 - s) * x[i - 1, :3] + s * x[i, :3]))), now))
    return dec, np.asarray(out), sent


def test_the_waiting_receiver_plays_past_a_burst_and_catches_up_with_its_clock():
    cfg = CodecConfig(**GUESSING, wait_s=0.12)
    _, _, sent = _received(cfg, set())
    first = next(i for i, (ts, _) in enumerate(sent) if ts > 2.2)
    mid = {first, first + 1, first + 2}  # three in a row, mid-reach
    dec, played, _ = _received(cfg, set(mid))
    assert dec.stats.missed == 3
    assert dec.stats.skipped_s > 0.3  # what the lost packets held is played past, not guessed
    assert dec.stats.waited_s > 0.3
    assert played[:, 1].max() < 0.010  # each pose it gives is one the sender checked (or the wait's extrapolation)
    assert np.all(np.diff(played[:, 0]) >= -1e-9)  # its clock never goes back
    guessing, guessed, _ = _received(CodecConfig(**GUESSING), mid)
    assert guessing.stats.missed == 3 and guessed[:, 1].max() > 0.03  # the control: the same burst, guessed
    # caught up: by the end it plays on its nominal clock again (the delay and the lag behind)
    assert played[-1, 0] == pytest.approx(played[-1, 2] - 0.3 - 0.25, abs=1e-6)


def test_without_losses_the_waiting_receiver_never_waits():
    dec, played, _ = _received(CodecConfig(**GUESSING, wait_s=0.12), set())
    assert dec.stats.waited_s == 0.0 and dec.stats.skipped_s == 0.0 and played[:, 1].max() < 0.0045


def test_the_receiver_learns_the_wait_from_the_packets_and_a_copy_leaves_its_clock_alone():
    rows = [(10, 1.0, [0.1, 0.2, 0.3, 1, 0, 0, 0], [], [0.0] * 9)]
    data = encode_packet(OPERATOR_STREAM_TYPE, 1, bytes(8), rows, predictor="hermite", lag_s=0.25, wait_s=0.12)
    pkt = decode_packet(data)
    assert pkt.lag_s == pytest.approx(0.25) and pkt.wait_s == pytest.approx(0.12) and not pkt.repeat
    copy = decode_packet(as_repeat(data))
    assert copy.repeat and copy.samples == pkt.samples and copy.packet_seq == pkt.packet_seq
    dec = StreamDecoder()
    assert dec.receive(5.0, as_repeat(data))  # the first copy is lost: the repeat brings its samples
    assert dec.stats.recovered == 1 and dec.sender_time(5.0) is None  # ... but says nothing of the delay
    assert dec.receive(5.1, data) and dec.stats.recovered == 1  # the late first copy: nothing new


@pytest.mark.parametrize("bad, match", [
    (dict(wait_s=0.12, lag_s=0.0), "needs lag_s"),
    (dict(wait_s=0.12, hedge_factor=3.0), "exclude each other"),
    (dict(wait_s=-0.1), "wait_s must be"),
    (dict(wait_s=float("nan")), "wait_s must be"),
])
def test_codec_config_names_a_wait_it_cannot_keep(bad, match):
    with pytest.raises(ValueError, match=match):
        CodecConfig(**{**GUESSING, **bad})


def test_the_scenario_refuses_a_wait_with_the_hedge_by_name():
    from fathom.scenario import CodecPlan

    with pytest.raises(ValueError, match="exclude each other"):
        CodecPlan(lag_s=0.25, wait_s=0.12, hedge_factor=3.0)
    assert CodecPlan(lag_s=0.25, wait_s=0.12, hedge_factor=0).wait_s == 0.12


def test_the_probe_refuses_a_stream_it_cannot_replay():
    with pytest.raises(ValueError, match="increasing stamps"):
        probe_single_losses(CodecConfig(**GUESSING), [1.0, 1.0], np.zeros((2, 7)))


def test_the_display_can_wait_too_and_names_a_wait_without_a_lag():
    from fathom.scenario import DownlinkPlan

    plan = DownlinkPlan(codec="predictive", wait_s=0.12)
    assert plan.codec_config().wait_s == 0.12 and plan.codec_config().predictor_kind == "hermite"
    with pytest.raises(ValueError, match="needs lag_s"):
        DownlinkPlan(codec="predictive", lag_s=0.0, wait_s=0.12)
