"""Authentication: forged, tampered, replayed and stale messages are all refused and counted."""

from __future__ import annotations


import numpy as np
import pytest

from fathom.config import ServiceSettings
from fathom.wire import keys
from fathom.wire.auth import (
    ENV_KEY,
    AuthConfigError,
    Signer,
    Verifier,
    load_key,
    require_key,
    write_key_file,
)
from fathom.wire.codec import encode
from fathom.wire.messages import OperatorState

KEY = b"k" * 32
MID = "0123456789abcdef"


def state(seq: int, t: float) -> bytes:
    return encode(OperatorState(seq=seq, stamp=t, model_id=MID, pose=(0, 0, 0, 1, 0, 0, 0), h=(0.5, 0.5)))


def test_authentic_messages_pass_once():
    signer, verifier = Signer(KEY), Verifier(KEY)
    for i in range(100):
        payload = state(i, 10.0 + i * 0.02)
        att = signer.sign(keys.OPERATOR_STATE, payload, 10.0 + i * 0.02)
        assert verifier.check(keys.OPERATOR_STATE, payload, att, now=10.3 + i * 0.02) is None
        assert verifier.check(keys.OPERATOR_STATE, payload, att, now=10.3 + i * 0.02) == "replay"
    assert verifier.counts["accepted"] == 100 and verifier.counts["replay"] == 100


def test_ten_thousand_attacks_zero_accepted_every_one_counted():
    rng = np.random.default_rng(3)
    signer, verifier = Signer(KEY), Verifier(KEY, max_age_s=5.0)
    attacker = Signer(b"not-the-key-but-long-enough")
    genuine, expected = [], {"malformed": 0, "bad_tag": 0, "stale": 0, "replay": 0}
    now = 1000.0
    for i in range(500):
        payload = state(i, now)
        att = signer.sign(keys.OPERATOR_STATE, payload, now)
        genuine.append((payload, att))
        assert verifier.verify(keys.OPERATOR_STATE, payload, att, now)
    attacks = 0
    for i in range(10_500):
        kind = i % 7
        payload, att = genuine[rng.integers(len(genuine))]
        if kind == 0:  # forged with the wrong key
            p = state(10_000 + i, now)
            a = attacker.sign(keys.OPERATOR_STATE, p, now)
            cause = "bad_tag"
        elif kind == 1:  # payload tampered (one bit)
            p = bytearray(payload)
            p[rng.integers(len(p))] ^= 1 << int(rng.integers(8))
            p, a, cause = bytes(p), att, "bad_tag"
        elif kind == 2:  # envelope tampered (seq, stamp, sender or tag)
            a = bytearray(att)
            a[rng.integers(1, len(a))] ^= 1 << int(rng.integers(8))
            p, a, cause = payload, bytes(a), "bad_tag"
        elif kind == 3:  # replayed as is
            p, a, cause = payload, att, "replay"
        elif kind == 4:  # moved to another key expression
            p, a, cause = payload, att, "bad_tag"
        elif kind == 5:  # no or truncated envelope
            p, a, cause = payload, [None, b"", att[:-1], att + b"x"][i % 4], "malformed"
        else:  # authentic but old
            old = now - 60.0
            p = state(20_000 + i, old)
            a = signer.sign(keys.OPERATOR_STATE, p, old)
            cause = "stale"
        key = keys.OPERATOR_COMMAND if kind == 4 else keys.OPERATOR_STATE
        assert verifier.check(key, p, a, now) == cause
        expected[cause] += 1
        attacks += 1
    assert attacks >= 10_000
    assert verifier.counts["accepted"] == 500
    assert {c: verifier.counts[c] for c in expected} == expected
    assert verifier.rejected == attacks


def test_sequence_window_accepts_late_but_unseen_and_refuses_too_old():
    signer, verifier = Signer(KEY), Verifier(KEY, window=64)
    msgs = []
    for i in range(200):
        p = state(i, 5.0)
        msgs.append((p, signer.sign(keys.OPERATOR_STATE, p, 5.0)))
    order = list(range(100, 200)) + [150, 170, 190]  # jump ahead, then late arrivals
    for i in order[:100]:
        assert verifier.verify(keys.OPERATOR_STATE, *msgs[i], now=5.0)
    assert verifier.check(keys.OPERATOR_STATE, *msgs[150], now=5.0) == "replay"
    assert verifier.check(keys.OPERATOR_STATE, *msgs[99], now=5.0) == "replay"  # outside the window
    fresh = Verifier(KEY, window=64)
    for i in [10, 5, 7, 6, 70, 20]:  # out of order but inside the window: each accepted once
        assert fresh.verify(keys.OPERATOR_STATE, *msgs[i], now=5.0)
    assert fresh.check(keys.OPERATOR_STATE, *msgs[7], now=5.0) == "replay"
    assert fresh.check(keys.OPERATOR_STATE, *msgs[2], now=5.0) == "replay"  # 70 - 2 >= 64


def test_future_stamps_are_stale_too():
    signer, verifier = Signer(KEY), Verifier(KEY, max_future_s=1.0)
    p = state(1, 100.0)
    assert verifier.check(keys.OPERATOR_STATE, p, signer.sign(keys.OPERATOR_STATE, p, 105.0), 100.0) == "stale"
    assert verifier.check(keys.OPERATOR_STATE, p, signer.sign(keys.OPERATOR_STATE, p, float("nan")), 100.0) == "stale"


def test_garbage_never_raises():
    verifier = Verifier(KEY)
    cases = [(None, None), (object(), b"x" * 37), (b"x", 12), (b"x", "y" * 37), (b"", b"\x00" * 37),
             (10**12, b"x" * 37), (b"x", 10**12)]  # huge ints must not allocate
    for payload, att in cases:
        assert verifier.check(keys.OPERATOR_STATE, payload, att, 0.0) in ("malformed", "bad_tag")


def test_insecure_mode_still_checks_format_replay_and_age():
    signer, verifier = Signer(None), Verifier(None)
    p = state(1, 10.0)
    att = signer.sign(keys.OPERATOR_STATE, p, 10.0)
    assert verifier.verify(keys.OPERATOR_STATE, p, att, 10.0)
    assert verifier.check(keys.OPERATOR_STATE, p, att, 10.0) == "replay"
    assert verifier.check(keys.OPERATOR_STATE, p, None, 10.0) == "malformed"
    # A keyed receiver refuses what an insecure sender sends.
    assert Verifier(KEY).check(keys.OPERATOR_STATE, p, att, 10.0) == "bad_tag"


def test_key_sources(tmp_path, monkeypatch):
    monkeypatch.delenv(ENV_KEY, raising=False)
    assert load_key(None) is None
    path = write_key_file(tmp_path / "secret" / "link.key")
    assert oct(path.stat().st_mode & 0o777) == "0o600"
    key = load_key(path)
    assert len(key) == 64
    monkeypatch.setenv(ENV_KEY, "environment-key-123456")
    assert load_key(None) == b"environment-key-123456"
    assert load_key(path) == key  # an explicit file wins over the environment
    monkeypatch.setenv(ENV_KEY, "short")
    with pytest.raises(AuthConfigError, match="at least 16 B"):
        load_key(None)
    with pytest.raises(AuthConfigError, match="cannot read auth key file"):
        load_key(tmp_path / "missing.key")


def test_services_refuse_to_start_without_a_key(tmp_path, monkeypatch):
    monkeypatch.delenv(ENV_KEY, raising=False)
    with pytest.raises(AuthConfigError, match="insecure development flag"):
        require_key(ServiceSettings())
    assert require_key(ServiceSettings(insecure_dev=True)) is None
    path = write_key_file(tmp_path / "k")
    assert require_key(ServiceSettings(auth_key_file=path)) == path.read_bytes().strip()
    assert isinstance(AuthConfigError("x"), ValueError)


def test_the_sender_id_names_the_process_that_signed():
    from fathom.wire.auth import sender_of

    boot1, boot2 = Signer(KEY), Signer(KEY)  # two process starts: two random ids (4 B)
    v = Verifier(KEY)
    got = []
    for signer in (boot1, boot1, boot2):
        payload = state(signer.seq + 1, 1000.0)
        att = signer.sign(keys.OPERATOR_STATE, payload, 1000.0)
        assert v.verify(keys.OPERATOR_STATE, payload, att, 1000.0)
        got.append(sender_of(att))
    assert got == [boot1.sender_id, boot1.sender_id, boot2.sender_id] and len(boot1.sender_id) == 4
    compact = boot2.sign(keys.OPERATOR_STATE, b"coded", 1000.0, compact=True)  # the 27 B envelope too
    assert len(compact) == 27 and sender_of(compact) == boot2.sender_id
    fixed = Signer(None, sender_id=b"\x01\x02\x03\x04").sign(keys.ARM_STATE, b"x", 1.0)
    assert sender_of(fixed) == b"\x01\x02\x03\x04" and sender_of(memoryview(fixed)) == b"\x01\x02\x03\x04"


def test_a_sender_id_from_garbage_is_none_never_an_error():
    from fathom.wire.auth import sender_of

    good = Signer(KEY).sign(keys.ARM_STATE, b"x", 1.0)
    for bad in (None, b"", b"\x01\x02", good[:-1], good + b"\x00", b"\x09" + good[1:], 37, "a" * 37, object(),
                bytes([2]) + good[1:], b"\x01" + bytes(26)):  # version 2 at 37 B, version 1 at 27 B
        assert sender_of(bad) is None, bad
