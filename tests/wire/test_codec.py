"""Codec: round trips, the 64 B operator-state budget, and clear errors for bad input."""

from __future__ import annotations

import struct

import numpy as np
import pytest

from fathom.wire import codec
from fathom.wire.codec import WireError, decode, decode_any, encode
from fathom.wire.messages import (
    ALL_MESSAGES,
    ArmLoopTiming,
    ArmState,
    ArmTarget,
    CameraFrame,
    EnginePrediction,
    EngineStatus,
    Heartbeat,
    LinkStats,
    OperatorCommand,
    OperatorFrames,
    OperatorState,
    PerceivedFrames,
)

MID = "0123456789abcdef"
POSE = (0.5, -0.25, 1.5, 0.7071067811865476, 0.0, 0.7071067811865476, 0.0)


def examples():
    return [
        OperatorState(seq=7, stamp=1234.5678, model_id=MID, pose=POSE, h=(0.2, 0.3, 0.5)),
        OperatorState(seq=0, stamp=0.0, model_id=MID, pose=POSE, h=(), direct=True),
        OperatorFrames(seq=1, stamp=2.0, names=["valve", "base"], poses=[POSE, (0, 0, 0, 1, 0, 0, 0)]),
        OperatorCommand(seq=3, stamp=3.0, command="request_autonomous"),
        PerceivedFrames(seq=4, stamp=4.0, names=["valve"], poses=np.array([POSE])),
        ArmTarget(seq=5, stamp=5.0, pose=POSE, twist=np.arange(6.0), stiffness=np.eye(6) * 400,
                  damping=np.eye(6) * 40, mode="mixed"),
        ArmState(seq=6, stamp=6.0, q=np.linspace(-1, 1, 6), dq=np.zeros(6), tool_pose=POSE,
                 tool_twist=np.ones(6), tau=np.full(6, -2.5), grasped=True, valve_angle=0.75),
        EngineStatus(seq=8, stamp=8.0, mode="mixed", model_id=MID, h=(0.1, 0.9), link_up=True,
                     link_health="up", phase=0.4, distance_to_goal=0.12),
        EngineStatus(seq=8, stamp=8.0, mode="idle", model_id="", h=(), link_up=False,
                     link_health="down", phase=0.0, distance_to_goal=0.0),
        EnginePrediction(seq=9, stamp=9.0, dt=0.02, poses=np.tile(POSE, (50, 1))),
        CameraFrame(seq=10, stamp=10.0, width=320, height=240, jpeg=b"\xff\xd8" + bytes(range(256)) * 10),
        Heartbeat(seq=11, stamp=11.0, direction="downlink"),
        LinkStats(stamp=12.0, body={"uplink": {"messages": 3, "bytes": 1.5e3, "keys": ["a", "b"]}}),
        ArmLoopTiming(seq=13, stamp=13.0, steps=40000, late_steps=3, skipped=0, max_late_ms=0.8,
                      step_us_p99=92.5, step_us_max=640.0, priority="SCHED_FIFO 10"),
    ]


def assert_close(a, b):
    """Equal up to float32 rounding of vector fields (stamps and scalars are exact)."""
    assert type(a) is type(b)
    for name in type(a).model_fields:
        x, y = getattr(a, name), getattr(b, name)
        if name in a.WIRE_F32 or name in a.WIRE_POSES or (isinstance(a, OperatorState) and name in ("pose", "h")):
            np.testing.assert_allclose(np.asarray(x, float), np.asarray(y, float), rtol=1e-6, atol=1e-7)
        else:
            assert x == y, name


@pytest.mark.parametrize("msg", examples(), ids=lambda m: type(m).__name__)
def test_round_trip(msg):
    data = encode(msg)
    assert data[0] == codec.SCHEMA_VERSION and data[1] == msg.WIRE_ID
    assert_close(decode(data, type(msg)), msg)
    assert_close(decode_any(data), msg)


def test_every_message_type_has_an_example():
    assert {type(m) for m in examples()} == set(ALL_MESSAGES)


@pytest.mark.parametrize("p", [0, 1, 2, 3])
def test_operator_state_fits_64_bytes(p):
    msg = OperatorState(seq=2**32 - 1, stamp=1.7e9, model_id=MID, pose=POSE, h=(1.0 / 3,) * p, direct=True)
    assert len(encode(msg)) == 51 + 4 * p <= 64


def test_stamp_survives_exactly_as_float64():
    msg = OperatorState(seq=1, stamp=1765432109.123456, model_id=MID, pose=POSE, h=())
    assert decode(encode(msg), OperatorState).stamp == 1765432109.123456


@pytest.mark.parametrize(
    "data, fragment",
    [
        (b"", "shorter than its 2 B header"),
        (b"\x01", "shorter than its 2 B header"),
        (b"\x09\x01" + bytes(60), "schema version 9"),
        (b"\x01\xee", "unknown message type id 238"),
        (b"\x01\x03\xc1", "not valid msgpack"),
        (b"\x01\x03\x92\x01\x02", "array of 3 fields"),
    ],
)
def test_malformed_bytes_name_the_problem(data, fragment):
    with pytest.raises(WireError, match=fragment):
        decode_any(data)


def test_wrong_type_is_refused():
    data = encode(Heartbeat(seq=1, stamp=1.0, direction="uplink"))
    with pytest.raises(WireError, match="expected OperatorState, got Heartbeat"):
        decode(data, OperatorState)


def test_truncated_operator_state():
    data = encode(examples()[0])
    for n in range(2, len(data)):
        with pytest.raises(WireError):
            decode(data[:n], OperatorState)


def test_operator_state_bad_flags_and_trailing_bytes():
    data = bytearray(encode(examples()[0]))
    flags_at = 2 + 4 + 8 + 8
    data[flags_at] |= 0x10
    with pytest.raises(WireError, match="flags"):
        decode(bytes(data), OperatorState)
    with pytest.raises(WireError, match="body of 62 B, expected 61 B"):
        decode(encode(examples()[0]) + b"\x00", OperatorState)


def test_content_is_validated_after_decoding():
    # A quaternion that is not unit length, written straight into the float32 block.
    data = bytearray(encode(examples()[0]))
    struct.pack_into("<f", data, 2 + 21 + 12, 3.0)  # qw
    with pytest.raises(WireError, match="unit length"):
        decode(bytes(data), OperatorState)
    # NaN in a float block
    data = bytearray(encode(examples()[0]))
    struct.pack_into("<f", data, 2 + 21, float("nan"))
    with pytest.raises(WireError, match="finite"):
        decode(bytes(data), OperatorState)


def test_invalid_messages_are_refused_at_construction():
    with pytest.raises(ValueError, match="model_id"):
        OperatorState(seq=1, stamp=0, model_id="XYZ", pose=POSE, h=())
    with pytest.raises(ValueError, match="finite"):
        OperatorState(seq=1, stamp=float("inf"), model_id=MID, pose=POSE, h=())
    with pytest.raises(ValueError, match="at most 3"):
        OperatorState(seq=1, stamp=0, model_id=MID, pose=POSE, h=(0.25,) * 4)
    with pytest.raises(ValueError, match="expected 36 values"):
        ArmTarget(seq=1, stamp=0, pose=POSE, stiffness=np.eye(5), damping=np.eye(6), mode="hold")
    with pytest.raises(ValueError, match="names but"):
        OperatorFrames(seq=1, stamp=0, names=["a", "b"], poses=[POSE])
    with pytest.raises(ValueError, match="unique"):
        OperatorFrames(seq=1, stamp=0, names=["a", "a"], poses=[POSE, POSE])
    with pytest.raises(ValueError, match="SOI"):
        CameraFrame(seq=1, stamp=0, width=1, height=1, jpeg=b"PNG")
    with pytest.raises(ValueError, match="less than or equal to 4294967295"):
        Heartbeat(seq=2**32, stamp=0, direction="uplink")
    with pytest.raises(ValueError, match="Extra inputs"):
        Heartbeat(seq=1, stamp=0, direction="uplink", extra=1)


def test_messages_are_frozen():
    msg = examples()[0]
    with pytest.raises(ValueError):
        msg.seq = 3


def test_float32_overflow_is_a_wire_error_not_inf():
    msg = ArmTarget(seq=1, stamp=0, pose=POSE, stiffness=np.eye(6) * 1e39, damping=np.eye(6), mode="hold")
    with pytest.raises(WireError, match="float32 range"):
        encode(msg)


def test_encode_refuses_non_messages():
    with pytest.raises(WireError):
        encode({"seq": 1})


def test_unencodable_stats_body_is_a_wire_error():
    with pytest.raises(WireError, match="cannot encode LinkStats"):
        encode(LinkStats(stamp=1.0, body={"x": object()}))
    with pytest.raises(WireError, match="cannot encode LinkStats"):
        encode(LinkStats(stamp=1.0, body={"big": 2**70}))
