"""A ROS 2 node on Zenoh as rmw_zenoh makes one: tokens for the graph, keys and attachments for data.

:class:`RosNode` holds one Zenoh session's share of the ROS 2 graph: the node's liveliness
token, and for each publisher or subscription its own token, its data key and (publishers) its
GID and sequence counter. All names come from :mod:`fathom.ros2.names`; the attachment from
:mod:`fathom.ros2.attachment`; CDR from rosbags (:mod:`fathom.ros2.types`).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import zenoh
import zenoh.ext

from fathom.bus import subscribe
from fathom.bus.subscribe import Inbox
from fathom.ros2 import attachment, names, types
from fathom.ros2.names import QoS


@dataclass
class Publisher:
    topic: str  # fully qualified
    type_name: str
    key: str
    token_key: str
    gid: bytes
    zpub: object
    token: object
    sequence: int = 0
    sent: int = 0
    bytes_sent: int = 0

    def put_cdr(self, payload: bytes, t_ns: int | None = None) -> None:
        """Put one CDR payload with rmw_zenoh's attachment (sequence numbers start at 1)."""
        self.sequence += 1
        stamp = time.time_ns() if t_ns is None else int(t_ns)
        self.zpub.put(payload, attachment=attachment.pack(self.sequence, stamp, self.gid))
        self.sent += 1
        self.bytes_sent += len(payload)

    def publish(self, message, t_ns: int | None = None) -> bytes:
        payload = types.serialize(message, self.type_name)
        self.put_cdr(payload, t_ns)
        return payload


@dataclass
class Subscription:
    topic: str
    type_name: str
    key: str
    token_key: str
    inbox: Inbox
    zsub: object
    token: object


@dataclass
class RosNode:
    session: zenoh.Session
    name: str
    namespace: str = "/"
    domain_id: int = 0
    node_id: int = 0
    publishers: list[Publisher] = field(default_factory=list)
    subscriptions: list[Subscription] = field(default_factory=list)
    _next_entity: int = 10  # rmw_zenoh numbers a context's entities in one sequence; the node has its own id
    _token: object = None

    def __post_init__(self):
        self.namespace = names.normalize_namespace(self.namespace)
        names.check_node_name(self.name)
        names.check_domain(self.domain_id)
        self.session_id = str(self.session.info.zid())
        self.token_key = names.node_token(self.domain_id, self.session_id, self.node_id, self.namespace, self.name)
        self._token = self.session.liveliness().declare_token(self.token_key)

    def _entity(self) -> int:
        n = self._next_entity
        self._next_entity += 1
        return n

    def _keys(self, topic: str, type_name: str, kind: str, qos: QoS) -> tuple[str, str, str]:
        fq = names.fully_qualified(topic, self.namespace)
        info = types.type_info(type_name)
        key = names.topic_key(self.domain_id, fq, type_name, info.hash)
        token = names.endpoint_token(self.domain_id, self.session_id, self.node_id, self._entity(), kind, self.namespace,
                                     self.name, fq, type_name, info.hash, qos)
        return fq, key, token

    def publisher(self, topic: str, type_name: str, qos: QoS = QoS()) -> Publisher:
        fq, key, token_key = self._keys(topic, type_name, "MP", qos)
        if qos.durability == 1:
            # transient local: an advanced publisher with a cache of ``depth`` samples, which a
            # late-joining advanced subscriber queries (rmw_zenoh's design, "Quality of Service");
            # samples sequenced by number (timestamping is off in fathom's sessions)
            zpub = zenoh.ext.declare_advanced_publisher(
                self.session, key, cache=zenoh.ext.CacheConfig(max_samples=qos.depth),
                sample_miss_detection=zenoh.ext.MissDetectionConfig(), publisher_detection=True)
        else:
            zpub = self.session.declare_publisher(key)
        pub = Publisher(fq, type_name, key, token_key, attachment.gid_of(token_key), zpub,
                        self.session.liveliness().declare_token(token_key))
        self.publishers.append(pub)
        return pub

    def subscription(self, topic: str, type_name: str, max_bytes: int, qos: QoS = QoS(), inbox: Inbox | None = None) -> Subscription:
        """A subscription whose callback refuses samples over ``max_bytes`` by length and copies
        the rest into ``inbox``: nothing is decoded in Zenoh's thread."""
        fq, key, token_key = self._keys(topic, type_name, "MS", qos)
        zsub, inbox = subscribe(self.session, key, inbox if inbox is not None else Inbox(maxsize=1024, max_bytes=max_bytes))
        sub = Subscription(fq, type_name, key, token_key, inbox, zsub, self.session.liveliness().declare_token(token_key))
        self.subscriptions.append(sub)
        return sub

    def close(self) -> None:
        for ent in [*self.publishers, *self.subscriptions]:
            ent.token.undeclare()
            (ent.zpub if isinstance(ent, Publisher) else ent.zsub).undeclare()
        self.publishers.clear()
        self.subscriptions.clear()
        if self._token is not None:
            self._token.undeclare()
            self._token = None
