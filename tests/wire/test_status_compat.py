"""EngineStatus's reason and reach fields: bounded, and senders of other versions still decode."""

import msgpack
import pytest

from fathom.wire.codec import HEADER, SCHEMA_VERSION, WireError, decode, encode
from fathom.wire.messages import EngineStatus
from fathom.wire.reasons import MAX_REASON_TEXT, REACH_VALUES, REASONS, Reason, clip_text

BASE = dict(seq=1, stamp=1.0, mode="hold", model_id="", h=(), link_up=True, link_health="up", phase=0.0, distance_to_goal=0.0)


def _body(msg: EngineStatus, fields: list) -> bytes:
    return HEADER.pack(SCHEMA_VERSION, EngineStatus.WIRE_ID) + msgpack.packb(fields, use_bin_type=True)


def test_the_reason_fields_round_trip():
    st = EngineStatus(**BASE, reason="unreachable", reason_text="the grasp is out of reach by 3.4 cm / 0.0 deg", reach="unreachable",
                      reach_miss_m=0.034, reach_miss_rad=0.0, reach_pose=(0.9, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0))
    back = decode(encode(st), EngineStatus)
    assert back.reason == "unreachable" and back.reach == "unreachable" and back.reach_miss_m == pytest.approx(0.034)
    assert back.reach_pose == pytest.approx(st.reach_pose)


def test_an_older_engines_status_decodes_with_the_reason_unknown():
    st = EngineStatus(**BASE)
    old = list(msgpack.unpackb(encode(st)[HEADER.size:]))[:9]  # the nine fields before the reason
    back = decode(_body(st, old), EngineStatus)
    assert back.reason == "unknown" and back.reach == "unknown" and back.reach_pose is None and back.reason_text == ""


def test_a_newer_engines_extra_trailing_field_is_ignored_but_a_short_message_is_not():
    st = EngineStatus(**BASE, reason="unreachable", reason_text="out of reach", reach="unreachable", reach_miss_m=0.1,
                      reach_pose=(0.9, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0))
    fields = list(msgpack.unpackb(encode(st)[HEADER.size:]))
    assert len(fields) == len(EngineStatus.model_fields)  # every field on the wire: none at its default at the end
    assert decode(_body(st, fields + ["something new"]), EngineStatus).reason == "unreachable"
    with pytest.raises(WireError):
        decode(_body(st, fields[:5]), EngineStatus)


def test_the_words_are_bounded_and_documented():
    with pytest.raises(ValueError):
        EngineStatus(**BASE, reason_text="x" * (MAX_REASON_TEXT + 1))
    with pytest.raises(ValueError):
        EngineStatus(**BASE, reach="far")
    assert len(clip_text("word " * 100)) == MAX_REASON_TEXT
    assert all(len(r.value) <= 32 for r in Reason) and "unreachable" in REASONS and REACH_VALUES >= {"unknown", "unreachable"}


def test_trailing_defaults_stay_off_the_wire_and_decode_as_defaults():
    plain = EngineStatus(**BASE, reason="operator_in_control", reason_text="operator in control", reach="reachable")
    data = encode(plain)
    assert len(msgpack.unpackb(data[HEADER.size:])) == len(EngineStatus.model_fields) - 3  # no miss, no pose
    assert decode(data, EngineStatus) == plain
