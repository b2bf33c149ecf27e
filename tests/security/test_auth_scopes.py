"""Signing on every key: island scopes, replays across a receiver's restart, bounded windows."""

import time

import pytest

from fathom.wire import keys
from fathom.wire.auth import Signer, Verifier, derive_key, scope_of

KEY = b"fathom-security-test-key-0123456789"
ALL_KEYS = sorted(set(keys.UPLINK_PUTS + keys.DOWNLINK_PUTS + keys.OFFSHORE_LOCAL
                      + (keys.LINK_HEARTBEAT_UP, keys.LINK_HEARTBEAT_DOWN, keys.LINK_STATS, keys.LINK_CONTROL)))


def test_offshore_keys_have_their_own_derived_key():
    assert {scope_of(k) for k in keys.OFFSHORE_LOCAL} == {"offshore"}
    assert scope_of(keys.OPERATOR_STATE) == scope_of(keys.ARM_STATE_DOWN) == "link"
    assert len({derive_key(KEY, s) for s in ("link", "offshore", "onshore")}) == 3
    with pytest.raises(ValueError, match="unknown key scope"):
        derive_key(KEY, "elsewhere")


def test_ten_thousand_bad_messages_on_every_key_none_accepted():
    """>= 10^4 forged, tampered, unsigned, re-keyed and replayed messages spread over every key."""
    now = time.time()
    signer, attacker = Signer(KEY), Signer(b"not-the-deployment-key-000000000")
    rejected, genuine = 0, 0
    for key in ALL_KEYS:
        verifier = Verifier(KEY)
        sent = []
        for i in range(40):
            p = f"{key}:{i}".encode()
            a = signer.sign(key, p, now)
            assert verifier.verify(key, p, a, now)
            sent.append((p, a))
            genuine += 1
        other = next(k for k in ALL_KEYS if k != key)
        for i in range(10_000 // len(ALL_KEYS) + 1):
            p, a = sent[i % len(sent)]
            attack = [(p, attacker.sign(key, p, now)), (p + b"x", a), (p, None), (p, b""), (p, a),  # replay
                      (p, signer.sign(other, p, now))]  # signed for another key (incl. across islands)
            p2, a2 = attack[i % len(attack)]
            assert not verifier.verify(key, p2, a2, now)
            rejected += 1
        assert verifier.counts["accepted"] == 40
    assert rejected >= 10_000


def test_a_restarted_receiver_refuses_what_was_sent_before_it_started():
    """The replay after a restart the issue found: the new process's windows are empty, but
    everything captured before it started is older than its not_before."""
    signer = Signer(KEY)
    t0 = time.time()
    captured = []
    for i in range(200):
        p = bytes([i % 256]) * 20
        captured.append((p, signer.sign(keys.OPERATOR_STATE, p, t0 - 1.0 + i * 0.004)))
    before = Verifier(KEY)
    assert sum(before.verify(keys.OPERATOR_STATE, p, a, t0) for p, a in captured) == 200
    restarted = Verifier(KEY, not_before=t0)
    assert sum(restarted.verify(keys.OPERATOR_STATE, p, a, t0 + 0.5) for p, a in captured) == 0
    assert restarted.counts["stale"] == 200
    fresh = b"after the restart"
    assert restarted.verify(keys.OPERATOR_STATE, fresh, signer.sign(keys.OPERATOR_STATE, fresh, t0 + 0.1), t0 + 0.5)


def test_window_shift_is_bounded_even_without_a_key():
    """A forged sequence jump of 2^34 (accepted in insecure mode) must not allocate 2 GB."""
    v = Verifier(None)
    s = Signer(None)
    now = time.time()
    assert v.verify("k", b"a", s.sign("k", b"a", now), now)
    s.seq = 2**34
    t = time.perf_counter()
    assert v.verify("k", b"b", s.sign("k", b"b", now), now)
    s.seq = 2**63 - 10
    assert v.verify("k", b"c", s.sign("k", b"c", now), now)
    assert time.perf_counter() - t < 0.01
    assert max(w.bits.bit_length() for w in v._senders.values()) <= v.window


def test_the_compact_envelope_keeps_every_check():
    """The 27 B envelope of the coded stream: forged, tampered, re-keyed, replayed, stale
    and pre-restart messages are refused as with the 37 B one, and its tag does not verify as
    the other version's."""
    from fathom.wire.auth import COMPACT_ENVELOPE_BYTES, ENVELOPE_BYTES

    now = time.time()
    signer, attacker = Signer(KEY), Signer(b"not-the-deployment-key-000000000")
    key = keys.OPERATOR_STATE
    v = Verifier(KEY, not_before=now - 5.0)
    p = b"coded packet"
    a = signer.sign(key, p, now, compact=True)
    assert len(a) == COMPACT_ENVELOPE_BYTES == 27 < ENVELOPE_BYTES
    assert v.check(key, p, a, now) is None
    assert v.check(key, p, a, now) == "replay"
    assert v.check(key, p + b"x", a, now) == "bad_tag"  # tampered payload
    assert v.check(key, p, attacker.sign(key, p, now, compact=True), now) == "bad_tag"
    assert v.check(keys.OPERATOR_COMMAND, p, signer.sign(key, p, now, compact=True), now) == "bad_tag"
    b = bytearray(signer.sign(key, p, now, compact=True))
    b[9] ^= 1  # the stamp
    assert v.check(key, p, bytes(b), now) == "bad_tag"
    b[0] = 1  # claims version 1 at the compact length
    assert v.check(key, p, bytes(b), now) == "malformed"
    assert v.check(key, p, signer.sign(key, p, now - 20.0, compact=True), now) == "stale"
    assert v.check(key, p, signer.sign(key, p, now - 6.0, compact=True), now) == "stale"  # before not_before
    assert v.check(key, p, a[:-1], now) == "malformed"
    # both envelopes from one signer share its seq, so one window covers them
    c = signer.sign(key, p, now)
    assert v.check(key, p, c, now) is None and v.check(key, p, c, now) == "replay"
    with pytest.raises(ValueError, match="out of range"):
        signer.sign(key, p, -1.0, compact=True)
