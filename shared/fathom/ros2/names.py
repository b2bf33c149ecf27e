"""rmw_zenoh's names: topic key expressions and liveliness tokens.

From rmw_zenoh's ``docs/design.md`` ("Topic and Service name mapping to Zenoh key expressions",
"Graph Cache"):

- a topic's data key is ``<domain_id>/<fully_qualified_name>/<type_name>/<type_hash>``, the
  fully qualified name without its leading ``/``, the type name as DDS declares it
  (``std_msgs::msg::dds_::String_``), the type hash as REP-2016 defines it (``RIHS01_<hex>``);
- a node announces itself with the token
  ``@ros2_lv/<domain_id>/<session_id>/<node_id>/<node_id>/NN/<enclave>/<namespace>/<node_name>``,
  each endpoint with
  ``@ros2_lv/<domain_id>/<session_id>/<node_id>/<entity_id>/<kind>/<enclave>/<namespace>/<node_name>/<topic>/<type_name>/<type_hash>/<qos>``,
  where a "mangled" name has every ``/`` replaced by ``%`` and an empty enclave or namespace is
  ``%``;
- ``<qos>`` is the compact form of the endpoint's QoS (rmw_zenoh's ``qos_to_keyexpr``): each
  field left empty where it equals rmw_zenoh's default profile (reliable, volatile, keep-last
  42, infinite deadline, lifespan and lease, automatic liveliness), ``:`` between fields and
  ``,`` between a field's parts.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

ADMIN_SPACE = "@ros2_lv"
ENTITY_KINDS = ("NN", "MP", "MS", "SS", "SC")  # node, publisher, subscription, service server, client
_NAME_TOKEN = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
MAX_DOMAIN_ID = 232  # the largest ROS_DOMAIN_ID ROS 2 allows


class NameError_(ValueError):
    """A ROS 2 name that is not valid (topic, namespace or node name)."""


def check_domain(domain_id: int) -> int:
    if not isinstance(domain_id, int) or not 0 <= domain_id <= MAX_DOMAIN_ID:
        raise NameError_(f"ROS domain id must be an integer in 0..{MAX_DOMAIN_ID}, got {domain_id!r}")
    return domain_id


def check_node_name(name: str) -> str:
    if not _NAME_TOKEN.match(name or ""):
        raise NameError_(f"not a valid ROS 2 node name (letters, digits, '_', not starting with a digit): {name!r}")
    return name


def normalize_namespace(namespace: str) -> str:
    """``""``/``"/"`` -> ``"/"``; ``"robot1"`` or ``"/robot1/"`` -> ``"/robot1"``."""
    parts = [p for p in (namespace or "").strip().split("/") if p]
    for p in parts:
        if not _NAME_TOKEN.match(p):
            raise NameError_(f"not a valid ROS 2 namespace {namespace!r}: bad part {p!r}")
    return "/" + "/".join(parts)


def fully_qualified(topic: str, namespace: str = "/") -> str:
    """The fully qualified name of ``topic``: absolute names stay, relative ones go under the
    namespace (``chatter`` in ``/robot1`` -> ``/robot1/chatter``)."""
    if not topic or topic.endswith("/") or "//" in topic:
        raise NameError_(f"not a valid ROS 2 topic name: {topic!r}")
    parts = [p for p in topic.split("/") if p]
    for p in parts:
        if not _NAME_TOKEN.match(p):
            raise NameError_(f"not a valid ROS 2 topic name {topic!r}: bad part {p!r}")
    if topic.startswith("/"):
        return topic
    ns = normalize_namespace(namespace)
    return ("" if ns == "/" else ns) + "/" + "/".join(parts)


def mangle(name: str) -> str:
    """Every ``/`` as ``%`` (a liveliness token's name fields)."""
    return name.replace("/", "%")


def demangle(name: str) -> str:
    return name.replace("%", "/")


def dds_type_name(ros_type: str) -> str:
    """``std_msgs/msg/String`` -> ``std_msgs::msg::dds_::String_`` (the name DDS and CDR use)."""
    parts = ros_type.split("/")
    if len(parts) != 3 or parts[1] not in ("msg", "srv", "action") or not all(parts):
        raise NameError_(f"expected a ROS 2 type name like 'std_msgs/msg/String', got {ros_type!r}")
    return f"{parts[0]}::{parts[1]}::dds_::{parts[2]}_"


def topic_key(domain_id: int, fq_name: str, ros_type: str, type_hash: str) -> str:
    """The Zenoh key expression a topic's samples are put on."""
    check_domain(domain_id)
    if not fq_name.startswith("/"):
        raise NameError_(f"expected a fully qualified topic name (leading '/'), got {fq_name!r}")
    return f"{domain_id}/{fq_name.strip('/')}/{dds_type_name(ros_type)}/{type_hash}"


INFINITE = (9223372036, 854775807)  # RMW_DURATION_INFINITE


@dataclass(frozen=True)
class QoS:
    """The fields of an endpoint's QoS that its token carries. Values are rmw's enum numbers:
    reliability 1 reliable / 2 best effort, durability 1 transient local / 2 volatile,
    history 1 keep last / 2 keep all, liveliness 1 automatic; durations are (sec, nsec).
    The defaults are ROS 2's usual profile (rclcpp's ``QoS(10)``)."""

    reliability: int = 1
    durability: int = 2
    history: int = 1
    depth: int = 10
    deadline: tuple[int, int] = INFINITE
    lifespan: tuple[int, int] = INFINITE
    liveliness: int = 1
    liveliness_lease: tuple[int, int] = INFINITE


# rmw_zenoh's reference profile: what a token leaves out (RMW_ZENOH_DEFAULT_* in its qos.cpp)
RMW_ZENOH_DEFAULT = QoS(depth=42)
# /tf_static is latched in ROS 2 (tf2_ros' StaticTransformBroadcaster): transient local, depth 1
STATIC_QOS = QoS(durability=1, depth=1)


def qos_keyexpr(qos: QoS, default: QoS = RMW_ZENOH_DEFAULT) -> str:
    def f(value, ref) -> str:
        return "" if value == ref else str(value)

    return (f(qos.reliability, default.reliability) + ":" + f(qos.durability, default.durability) + ":"
            + f(qos.history, default.history) + "," + f(qos.depth, default.depth) + ":"
            + f(qos.deadline[0], default.deadline[0]) + "," + f(qos.deadline[1], default.deadline[1]) + ":"
            + f(qos.lifespan[0], default.lifespan[0]) + "," + f(qos.lifespan[1], default.lifespan[1]) + ":"
            + f(qos.liveliness, default.liveliness) + "," + f(qos.liveliness_lease[0], default.liveliness_lease[0])
            + "," + f(qos.liveliness_lease[1], default.liveliness_lease[1]))


def _mangled_or_root(name: str) -> str:
    return "%" if name in ("", "/") else mangle(name)


def node_token(domain_id: int, session_id: str, node_id: int, namespace: str, node_name: str, enclave: str = "/") -> str:
    check_domain(domain_id)
    return "/".join([ADMIN_SPACE, str(domain_id), session_id, str(node_id), str(node_id), "NN",
                     _mangled_or_root(enclave), _mangled_or_root(normalize_namespace(namespace)), check_node_name(node_name)])


def endpoint_token(domain_id: int, session_id: str, node_id: int, entity_id: int, kind: str, namespace: str,
                   node_name: str, fq_name: str, ros_type: str, type_hash: str, qos: QoS = QoS(),
                   enclave: str = "/") -> str:
    if kind not in ENTITY_KINDS[1:]:
        raise NameError_(f"endpoint kind must be one of {', '.join(ENTITY_KINDS[1:])}, got {kind!r}")
    check_domain(domain_id)
    return "/".join([ADMIN_SPACE, str(domain_id), session_id, str(node_id), str(entity_id), kind,
                     _mangled_or_root(enclave), _mangled_or_root(normalize_namespace(namespace)), check_node_name(node_name),
                     mangle(fq_name), dds_type_name(ros_type), type_hash, qos_keyexpr(qos)])
