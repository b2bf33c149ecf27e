"""ROS 2 message types, CDR and RIHS01 type hashes, from ``rosbags`` (nothing written by hand).

One type store (ROS 2 Jazzy's message definitions) serves the whole process: its CDR
serializer, its deserializer and its REP-2016 hashes. :func:`topic_type` bundles what the
network needs of one type: the names, the hash and the schema text MCAP files carry.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

from rosbags.typesys import Stores, get_typestore

from .names import dds_type_name

STORE = Stores.ROS2_JAZZY


@lru_cache(maxsize=1)
def store():
    return get_typestore(STORE)


@dataclass(frozen=True)
class TypeInfo:
    name: str  # "sensor_msgs/msg/JointState"
    dds_name: str  # "sensor_msgs::msg::dds_::JointState_"
    hash: str  # "RIHS01_<64 hex>"
    msgdef: str  # the concatenated .msg text (ros2msg), as MCAP schemas carry it

    @property
    def cls(self):
        return store().types[self.name]


@lru_cache(maxsize=None)
def type_info(name: str) -> TypeInfo:
    ts = store()
    if name not in ts.types:
        raise KeyError(f"no ROS 2 message type {name!r} in rosbags' {STORE.value} store")
    msgdef, _md5 = ts.generate_msgdef(name, ros_version=2)
    return TypeInfo(name, dds_type_name(name), ts.hash_rihs01(name), msgdef)


def serialize(msg, name: str) -> bytes:
    return bytes(store().serialize_cdr(msg, name))


def deserialize(data: bytes, name: str):
    return store().deserialize_cdr(data, name)


def msg(type_name: str, /, **fields):
    """A message of type ``type_name`` (rosbags' dataclass) from keyword fields."""
    return store().types[type_name](**fields)
