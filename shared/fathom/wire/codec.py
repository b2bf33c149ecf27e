"""Compact binary codec: ``[schema version][message type][body]``.

The body is msgpack: an array of the message's field values in declaration order, with float
vectors packed as little-endian float32 blocks (``bin``) and scalar floats (stamps, dt) kept as
float64. :class:`~fathom.wire.messages.OperatorState`, the 50 Hz uplink message with a 64 B
budget, has a fixed ``struct`` layout instead (51 + 4 P bytes, so <= 63 B for P <= 3):

    uint32 seq | float64 stamp | 8 B model id | uint8 flags (bit 7 direct, bits 0-1 P)
    | 7 x float32 pose | P x float32 h

Decoding validates everything (the pydantic schema included) and raises :class:`WireError`,
and nothing else, for any malformed input.
"""

from __future__ import annotations

import struct
from typing import Any, TypeVar

import msgpack
import numpy as np
from pydantic import ValidationError

from fathom.wire.messages import BY_WIRE_ID, OperatorState, WireMessage

SCHEMA_VERSION = 1
HEADER = struct.Struct("<BB")
_OPSTATE = struct.Struct("<Id8sB")  # then 7 + P float32
_DIRECT_BIT = 0x80

M = TypeVar("M", bound=WireMessage)


class WireError(ValueError):
    """Anything wrong with bytes on the wire: truncated, wrong version/type, invalid content."""


_F32_MAX = float(np.finfo(np.float32).max)


def _f32_block(values: Any) -> bytes:
    if type(values) in (list, tuple) and all(type(v) is float for v in values):
        # the common case, a flat vector of Python floats: struct is ~5x faster than numpy here.
        # Range check as numpy's: a finite value beyond float32 after rounding is refused.
        for v in values:
            if not -_F32_MAX <= v <= _F32_MAX:  # also refuses nan
                return _f32_block(np.asarray(values, dtype=float))
        return struct.pack(f"<{len(values)}f", *values)
    with np.errstate(over="ignore"):
        block = np.asarray(values, dtype="<f4")
    if not np.all(np.isfinite(block)):
        raise WireError("a vector value is outside the float32 range")
    return block.tobytes()


def _from_f32_block(block: Any, field: str, width: int = 1) -> tuple[float, ...] | np.ndarray:
    """A float32 block as Python floats: a flat tuple (struct, as the encoder's common case:
    ~2.5x faster than numpy for the few values of a vector), or for ``width`` > 1 an (n,
    width) array."""
    if not isinstance(block, bytes) or len(block) % (4 * width):
        raise WireError(f"field '{field}': expected a float32 block of {width}-vectors")
    if width == 1:
        return struct.unpack(f"<{len(block) // 4}f", block)
    return np.frombuffer(block, dtype="<f4").astype(np.float64).reshape(-1, width)


def as_bytes(data: Any) -> bytes:
    """Bytes from bytes-like objects or Zenoh's ZBytes; anything else (an int would make
    ``bytes(n)`` allocate n zero bytes) is a WireError."""
    if isinstance(data, bytes):
        return data
    if isinstance(data, (bytearray, memoryview)):
        return bytes(data)
    to_bytes = getattr(data, "to_bytes", None)
    if to_bytes is not None and not isinstance(data, int):
        try:
            out = to_bytes()
        except Exception:
            out = None
        if isinstance(out, bytes):
            return out
    raise WireError(f"expected bytes, got {type(data).__name__}")


# ---------------------------------------------------------------- encode


def _encode_opstate(msg: OperatorState) -> bytes:
    p = len(msg.h)
    flags = p | (_DIRECT_BIT if msg.direct else 0)
    return _OPSTATE.pack(msg.seq, msg.stamp, bytes.fromhex(msg.model_id), flags) + _f32_block(msg.pose + msg.h)


def _encode_generic(msg: WireMessage) -> bytes:
    values = []
    for name in type(msg).model_fields:
        value = getattr(msg, name)
        if name in msg.WIRE_F32:
            value = _f32_block(value)
        elif name in msg.WIRE_POSES:
            value = _f32_block(value)  # (n, 7) -> one block of 7n floats
        values.append(value)
    if msg.WIRE_EXTENSIBLE:  # trailing fields at their defaults stay off the wire (decoded as defaults)
        fields = type(msg).model_fields
        names = list(fields)
        while len(values) > 1 and not fields[names[len(values) - 1]].is_required() \
                and getattr(msg, names[len(values) - 1]) == fields[names[len(values) - 1]].default:
            values.pop()
    try:
        return msgpack.packb(values, use_bin_type=True)
    except (TypeError, ValueError, OverflowError) as exc:  # e.g. a LinkStats body that is not JSON-like
        raise WireError(f"cannot encode {type(msg).__name__}: {exc}") from None


def encode(msg: WireMessage) -> bytes:
    """Serialize a message (already validated by construction) to bytes."""
    if not isinstance(msg, WireMessage) or BY_WIRE_ID.get(msg.WIRE_ID) is not type(msg):
        raise WireError(f"not a wire message: {type(msg).__name__}")
    body = _encode_opstate(msg) if isinstance(msg, OperatorState) else _encode_generic(msg)
    return HEADER.pack(SCHEMA_VERSION, msg.WIRE_ID) + body


# ---------------------------------------------------------------- decode


def _decode_opstate(body: bytes) -> dict[str, Any]:
    fixed = _OPSTATE.size + 28
    if len(body) < fixed:
        raise WireError(f"OperatorState: body of {len(body)} B is shorter than the fixed {fixed} B")
    seq, stamp, model_id, flags = _OPSTATE.unpack_from(body)
    p = flags & 0x03
    if flags & 0x7C:  # only the direct bit and a 2-bit P may be set
        raise WireError(f"OperatorState: bad flags byte 0x{flags:02x}")
    if len(body) != fixed + 4 * p:
        raise WireError(f"OperatorState: body of {len(body)} B, expected {fixed + 4 * p} B for P={p}")
    floats = np.frombuffer(body, dtype="<f4", offset=_OPSTATE.size).astype(np.float64)
    return dict(
        seq=seq, stamp=stamp, model_id=model_id.hex(), pose=floats[:7], h=floats[7:], direct=bool(flags & _DIRECT_BIT)
    )


def _decode_generic(cls: type[WireMessage], body: bytes) -> dict[str, Any]:
    try:
        values = msgpack.unpackb(body, raw=False, use_list=True, strict_map_key=True)
    except Exception as exc:  # msgpack raises several unrelated types for garbage
        raise WireError(f"{cls.__name__}: body is not valid msgpack ({type(exc).__name__})") from None
    names = list(cls.model_fields)
    if not isinstance(values, list):
        raise WireError(f"{cls.__name__}: expected an array of {len(names)} fields")
    if len(values) != len(names):
        # an older sender leaves out trailing fields that have defaults; a newer one may append
        # fields to an extensible message (ignored here)
        required = max((i + 1 for i, n in enumerate(names) if cls.model_fields[n].is_required()), default=0)
        if len(values) < required or (len(values) > len(names) and not cls.WIRE_EXTENSIBLE):
            raise WireError(f"{cls.__name__}: expected an array of {len(names)} fields")
        values = values[:len(names)]
        names = names[:len(values)]
    out = dict(zip(names, values))
    for name in cls.WIRE_F32:
        out[name] = _from_f32_block(out[name], name)
    for name in cls.WIRE_POSES:
        out[name] = _from_f32_block(out[name], name, width=7)
    return out


def decode_any(data: bytes | bytearray | memoryview) -> WireMessage:
    """Decode bytes to whichever message type their header names."""
    data = as_bytes(data)
    if len(data) < HEADER.size:
        raise WireError(f"message of {len(data)} B is shorter than its {HEADER.size} B header")
    version, type_id = HEADER.unpack_from(data)
    if version != SCHEMA_VERSION:
        raise WireError(f"schema version {version} is not supported (this build speaks {SCHEMA_VERSION})")
    cls = BY_WIRE_ID.get(type_id)
    if cls is None:
        raise WireError(f"unknown message type id {type_id}")
    body = data[HEADER.size :]
    fields = _decode_opstate(body) if cls is OperatorState else _decode_generic(cls, body)
    try:
        return cls.model_validate(fields)
    except ValidationError as exc:
        problems = "; ".join(f"{'.'.join(map(str, e['loc'])) or '<root>'}: {e['msg']}" for e in exc.errors()[:3])
        raise WireError(f"invalid {cls.__name__}: {problems}") from None
    except (ValueError, TypeError) as exc:
        raise WireError(f"invalid {cls.__name__}: {exc}") from None


def decode(data: bytes | bytearray | memoryview, msg_type: type[M]) -> M:
    """Decode bytes that must hold a ``msg_type``; :class:`WireError` otherwise."""
    msg = decode_any(data)
    if type(msg) is not msg_type:
        raise WireError(f"expected {msg_type.__name__}, got {type(msg).__name__}")
    return msg
