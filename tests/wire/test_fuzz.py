"""Property-based fuzzing of the decoder: nothing but WireError ever escapes."""

from __future__ import annotations

import msgpack
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from fathom.wire.codec import SCHEMA_VERSION, WireError, decode, decode_any, encode
from fathom.wire.messages import ALL_MESSAGES, WireMessage

from test_codec import examples

FUZZ = settings(max_examples=500, deadline=None, suppress_health_check=[HealthCheck.too_slow])
ENCODED = [encode(m) for m in examples()]


def _decodes_or_wire_error(data: bytes, msg_type=None) -> None:
    try:
        msg = decode_any(data) if msg_type is None else decode(data, msg_type)
    except WireError:
        return
    assert isinstance(msg, WireMessage)
    # Whatever decodes must encode again (it is a valid message).
    encode(msg)


@FUZZ
@given(st.binary(max_size=512))
def test_random_bytes(data):
    _decodes_or_wire_error(data)


@FUZZ
@given(st.sampled_from([m.WIRE_ID for m in ALL_MESSAGES]), st.binary(max_size=400))
def test_random_body_behind_a_valid_header(type_id, body):
    _decodes_or_wire_error(bytes([SCHEMA_VERSION, type_id]) + body)


json_like = st.recursive(
    st.none() | st.booleans() | st.integers(-(2**63), 2**64 - 1) | st.floats() | st.text(max_size=20)
    | st.binary(max_size=40),
    lambda inner: st.lists(inner, max_size=6) | st.dictionaries(st.text(max_size=8), inner, max_size=6),
    max_leaves=30,
)


@settings(max_examples=250, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.sampled_from([m for m in ALL_MESSAGES]), st.lists(json_like, max_size=12))
def test_well_formed_msgpack_with_wrong_content(msg_type, fields):
    body = msgpack.packb(fields, use_bin_type=True)
    _decodes_or_wire_error(bytes([SCHEMA_VERSION, msg_type.WIRE_ID]) + body, msg_type)


@FUZZ
@given(st.sampled_from(ENCODED), st.data())
def test_mutated_valid_messages(data, draw):
    buf = bytearray(data)
    for _ in range(draw.draw(st.integers(1, 6))):
        op = draw.draw(st.sampled_from(["flip", "cut", "insert"]))
        i = draw.draw(st.integers(0, max(0, len(buf) - 1)))
        if op == "flip" and buf:
            buf[i] ^= 1 << draw.draw(st.integers(0, 7))
        elif op == "cut":
            del buf[i:]
        else:
            buf[i:i] = draw.draw(st.binary(min_size=1, max_size=8))
    _decodes_or_wire_error(bytes(buf))


def test_non_bytes_input_is_a_wire_error():
    for bad in (None, 12, 10**12, "text", 3.5, object()):
        try:
            decode_any(bad)
        except WireError:
            continue
        raise AssertionError(f"{bad!r} did not raise WireError")
