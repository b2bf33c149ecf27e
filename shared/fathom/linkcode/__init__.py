"""Coding of the link's pose streams against a predictor both ends share.

``quantize`` (0.1 mm, smallest-three quaternion, 8-bit h_t), ``packet`` (the compact format),
``predictor`` (hold / linear / kinematic / hermite), ``stream`` (the encoder and decoder),
``display`` (the onshore view of the arm from the downlink). Pure: no transport, no
clock; time is an argument. The services and ``fathom sim`` use the same objects.
"""

from fathom.linkcode.packet import (
    ARM_STREAM_TYPE,
    OPERATOR_STREAM_TYPE,
    Packet,
    PacketError,
    Sample,
    decode_packet,
    encode_packet,
    is_stream_packet,
)
from fathom.linkcode.predictor import Predictor, angle_deg
from fathom.linkcode.stream import CODECS, CodecConfig, StreamDecoder, StreamEncoder
from fathom.linkcode.display import ArmDisplay

__all__ = ["ARM_STREAM_TYPE", "ArmDisplay", "CODECS", "OPERATOR_STREAM_TYPE", "CodecConfig", "Packet", "PacketError", "Predictor",
           "Sample", "StreamDecoder", "StreamEncoder", "angle_deg", "decode_packet", "encode_packet", "is_stream_packet"]
