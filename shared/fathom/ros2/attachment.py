"""The attachment rmw_zenoh puts beside every sample, and the GIDs in it.

rmw_zenoh's ``docs/design.md`` ("Publishers"): 8 bytes sequence number (int64, little-endian),
8 bytes source timestamp (ns since the UNIX epoch, int64, little-endian), 1 byte the GID's
length (16), 16 bytes the publisher's GID: 33 bytes in all.

A GID is what rmw_zenoh derives from the endpoint's liveliness token: the 128-bit XXH3 hash of
the token's characters, its low 64 bits then its high 64 bits, each in the machine's (little-
endian) byte order.
"""

from __future__ import annotations

import struct
from dataclasses import dataclass

import xxhash

GID_BYTES = 16
ATTACHMENT_BYTES = 8 + 8 + 1 + GID_BYTES
_LAYOUT = struct.Struct("<qqB16s")


class AttachmentError(ValueError):
    """An attachment that is not rmw_zenoh's 33-byte layout."""


@dataclass(frozen=True, slots=True)
class Attachment:
    sequence: int
    source_timestamp_ns: int
    gid: bytes

    def pack(self) -> bytes:
        if len(self.gid) != GID_BYTES:
            raise AttachmentError(f"a GID is {GID_BYTES} bytes, got {len(self.gid)}")
        return _LAYOUT.pack(self.sequence, self.source_timestamp_ns, GID_BYTES, self.gid)


def pack(sequence: int, source_timestamp_ns: int, gid: bytes) -> bytes:
    return Attachment(sequence, source_timestamp_ns, gid).pack()


def unpack(data: bytes | None) -> Attachment:
    if data is None or len(data) != ATTACHMENT_BYTES:
        raise AttachmentError(f"expected a {ATTACHMENT_BYTES}-byte rmw_zenoh attachment, got "
                              f"{'none' if data is None else f'{len(data)} bytes'}")
    seq, stamp, n, gid = _LAYOUT.unpack(data)
    if n != GID_BYTES:
        raise AttachmentError(f"attachment's GID length byte is {n}, expected {GID_BYTES}")
    return Attachment(seq, stamp, gid)


def gid_of(token: str) -> bytes:
    """The GID rmw_zenoh gives the entity announced by ``token``."""
    return xxhash.xxh3_128_intdigest(token.encode()).to_bytes(GID_BYTES, "little")
