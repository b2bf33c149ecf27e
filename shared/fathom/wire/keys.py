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

# downlink (offshore -> onshore, through the link)
ENGINE_STATUS = "fathom/engine/status"
ENGINE_PREDICTION = "fathom/engine/prediction"
ARM_STATE_DOWN = "fathom/arm/state/down"  # low-rate copy of the arm state (direct mode)
ARM_CAMERA = "fathom/arm/camera"  # JPEG frames (direct mode)

# offshore-local
ARM_STATE = "fathom/arm/state"
ARM_TARGET = "fathom/arm/target"
ARM_FRAMES = "fathom/arm/frames"  # perceived task frames
ARM_LOOP = "fathom/arm/loop"  # the 1 kHz loop's timing (ArmLoopTiming, 1 Hz)

# the link itself
LINK_CONTROL = "fathom/link/control"  # queryable (cut, restore, set_profile, stats)
LINK_STATS = "fathom/link/stats"  # accounting, 1 Hz, published on both islands
LINK_ALIVE = "fathom/link/alive"  # liveliness token on the offshore island
LINK_HEARTBEAT = "fathom/link/heartbeat"  # base; per direction below
LINK_HEARTBEAT_UP = f"{LINK_HEARTBEAT}/uplink"  # sent onshore, arrives offshore through shaping
LINK_HEARTBEAT_DOWN = f"{LINK_HEARTBEAT}/downlink"  # sent offshore, arrives onshore through shaping

# What the link forwards by default, per direction (subscriptions; queries listed separately).
UPLINK_PUTS = (OPERATOR_STATE, OPERATOR_FRAMES, OPERATOR_COMMAND)
ONSHORE_QUERYABLES = (REGISTRY_ALL,)  # answered onshore, queried from offshore across the link
DOWNLINK_PUTS = (ENGINE_STATUS, ENGINE_PREDICTION, ARM_STATE_DOWN, ARM_CAMERA)
OFFSHORE_QUERYABLES: tuple[str, ...] = ()  # answered offshore, queried from onshore

__all__ = [name for name in dir() if name.isupper()]
