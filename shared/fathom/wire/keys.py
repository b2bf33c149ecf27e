"""Zenoh key expressions, in one place: services never spell a key as a string literal.

Directions are as seen from the satellite link: *uplink* goes onshore -> offshore through the
link, *downlink* offshore -> onshore, *offshore-local* never crosses it.
"""

from __future__ import annotations

ROOT = "fathom"

# uplink (onshore -> offshore, through the link)
OPERATOR_STATE = "fathom/operator/state"
OPERATOR_FRAMES = "fathom/operator/frames"
OPERATOR_COMMAND = "fathom/operator/command"
# Registry queryables live onshore; the offshore engine queries them across the link.
REGISTRY_PREFIX = "fathom/registry"
REGISTRY_LIST = f"{REGISTRY_PREFIX}/list"
REGISTRY_RESOLVE = f"{REGISTRY_PREFIX}/resolve"
REGISTRY_GET = f"{REGISTRY_PREFIX}/get"
REGISTRY_ALL = f"{REGISTRY_PREFIX}/**"
# liveliness token of the registry process, one per boot (its session id ends the key): the
# judge tells a restarted registry by a new id (it sends no stream a sender id could tell)
REGISTRY_ALIVE = f"{REGISTRY_PREFIX}/alive"

# downlink (offshore -> onshore, through the link)
ENGINE_STATUS = "fathom/engine/status"
ENGINE_PREDICTION = "fathom/engine/prediction"
ARM_STATE_DOWN = "fathom/arm/state/down"  # low-rate copy of the arm state; in mixed mode also the coded tool pose
ARM_CAMERA = "fathom/arm/camera"  # JPEG frames (direct mode)

# offshore-local
ARM_STATE = "fathom/arm/state"
ARM_TARGET = "fathom/arm/target"
ARM_FRAMES = "fathom/arm/frames"  # perceived task frames
ARM_LOOP = "fathom/arm/loop"  # the 1 kHz loop's timing (ArmLoopTiming, 1 Hz)

# the link itself
LINK_CONTROL = "fathom/link/control"  # queryable (cut, restore, set_profile, stats)
LINK_CONTROL_REPLY = f"{LINK_CONTROL}/reply"  # what the link's control replies are signed as (never put)
LINK_STATS = "fathom/link/stats"  # accounting, 1 Hz, published on both islands
LINK_ALIVE = "fathom/link/alive"  # liveliness token on the offshore island
LINK_HEARTBEAT = "fathom/link/heartbeat"  # base; per direction below
LINK_HEARTBEAT_UP = f"{LINK_HEARTBEAT}/uplink"  # sent onshore, arrives offshore through shaping
LINK_HEARTBEAT_DOWN = f"{LINK_HEARTBEAT}/downlink"  # sent offshore, arrives onshore through shaping

# Keys that stay on one island (signed with that island's derived key, fathom.wire.auth)
OFFSHORE_LOCAL = (ARM_STATE, ARM_TARGET, ARM_FRAMES)
ONSHORE_LOCAL: tuple[str, ...] = ()

# What the link forwards by default, per direction (subscriptions; queries listed separately).
UPLINK_PUTS = (OPERATOR_STATE, OPERATOR_FRAMES, OPERATOR_COMMAND)
ONSHORE_QUERYABLES = (REGISTRY_ALL,)  # answered onshore, queried from offshore across the link
DOWNLINK_PUTS = (ENGINE_STATUS, ENGINE_PREDICTION, ARM_STATE_DOWN, ARM_CAMERA)
OFFSHORE_QUERYABLES: tuple[str, ...] = ()  # answered offshore, queried from onshore

# The most bytes (payload + attachment) a receiver takes on a key before decoding: each is a
# few times the largest valid message (MAX_* in fathom.wire.messages), so anything larger is
# refused with a length check alone (never copied, never decoded).
MAX_BYTES = {
    OPERATOR_STATE: 256,
    OPERATOR_FRAMES: 8 * 1024,
    OPERATOR_COMMAND: 1024,
    ARM_TARGET: 2048,
    ARM_STATE: 2048,
    ARM_STATE_DOWN: 2048,
    ARM_FRAMES: 8 * 1024,
    ARM_LOOP: 1024,
    ENGINE_STATUS: 2048,
    ENGINE_PREDICTION: 128 * 1024,  # MAX_PREDICTION_POSES x 28 B
    ARM_CAMERA: 4 * 1024 * 1024 + 1024,  # MAX_JPEG_BYTES
    LINK_HEARTBEAT_UP: 256,
    LINK_HEARTBEAT_DOWN: 256,
    LINK_STATS: 1024 * 1024,
}
MAX_BYTES_DEFAULT = 8 * 1024 * 1024  # registry queries and replies, anything not listed
# The largest model file anywhere (file validation, the registry's store and its messages): a
# registry reply or publish request carries one with its fields under MAX_BYTES_DEFAULT, and
# Zenoh drops a larger message unreassembled, so a file that passed a bigger bound could be
# stored and never fetched.
MODEL_FILE_MAX_BYTES = MAX_BYTES_DEFAULT - 64 * 1024


def max_bytes(key_expr: str) -> int:
    """The size bound of a key (``MAX_BYTES``, else ``MAX_BYTES_DEFAULT``)."""
    return MAX_BYTES.get(key_expr, MAX_BYTES_DEFAULT)


__all__ = [name for name in dir() if name.isupper()] + ["max_bytes"]
