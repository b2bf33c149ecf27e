"""rmw_zenoh's attachment (design.md, "Publishers") and the GID it carries."""

import struct

import pytest
import xxhash

from fathom.ros2 import attachment


def test_attachment_is_33_bytes_in_the_documented_layout():
    gid = bytes(range(16))
    data = attachment.pack(7, 1_700_000_000_123_456_789, gid)
    assert len(data) == 33
    # 8 B int64 LE sequence, 8 B int64 LE ns timestamp, 1 B GID length (16), 16 B GID
    assert data[:8] == (7).to_bytes(8, "little")
    assert data[8:16] == (1_700_000_000_123_456_789).to_bytes(8, "little")
    assert data[16] == 16
    assert data[17:] == gid
    back = attachment.unpack(data)
    assert (back.sequence, back.source_timestamp_ns, back.gid) == (7, 1_700_000_000_123_456_789, gid)


@pytest.mark.parametrize("bad", [None, b"", b"\x00" * 32, b"\x00" * 34])
def test_a_wrong_size_attachment_is_refused(bad):
    with pytest.raises(attachment.AttachmentError, match="33-byte"):
        attachment.unpack(bad)


def test_a_wrong_gid_length_byte_is_refused():
    data = bytearray(attachment.pack(1, 2, b"\x01" * 16))
    data[16] = 12
    with pytest.raises(attachment.AttachmentError, match="length byte is 12"):
        attachment.unpack(bytes(data))


def test_gid_is_xxh3_128_of_the_token_low_half_first():
    token = "@ros2_lv/0/ab/0/10/MP/%/%/talker/%chatter/std_msgs::msg::dds_::String_/RIHS01_x/::,7:,:,:,,"
    h = xxhash.xxh3_128(token.encode())
    low, high = h.intdigest() & (2**64 - 1), h.intdigest() >> 64
    gid = attachment.gid_of(token)
    assert gid == struct.pack("<QQ", low, high)
    # the canonical (big-endian) digest is the same 16 bytes reversed
    assert gid == h.digest()[::-1]
