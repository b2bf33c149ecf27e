"""The wire: key expressions (:mod:`.keys`), message schemas (:mod:`.messages`), the binary
codec (:mod:`.codec`) and end-to-end authentication (:mod:`.auth`)."""

from fathom.wire import keys
from fathom.wire.auth import AuthConfigError, Signer, Verifier, require_key
from fathom.wire.codec import WireError, decode, decode_any, encode
from fathom.wire.messages import (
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
    WireMessage,
)

__all__ = [
    "keys", "encode", "decode", "decode_any", "WireError", "Signer", "Verifier", "require_key",
    "AuthConfigError", "WireMessage", "OperatorState", "OperatorFrames", "OperatorCommand",
    "PerceivedFrames", "ArmTarget", "ArmState", "EngineStatus", "EnginePrediction", "CameraFrame",
    "Heartbeat", "LinkStats",
]
