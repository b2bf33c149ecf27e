"""``run.mcap``: a run's ROS 2 messages in MCAP, for Foxglove, ``ros2 bag`` and Rerun.

Written with the ``mcap`` library in its ROS 2 profile, as rosbag2 writes MCAP: one schema per
message type (``ros2msg`` encoding, the type's full definition text as rosbags generates it),
one channel per topic (``cdr`` messages), each message the CDR bytes rosbags serialises, stamped
with its log time (ns since the UNIX epoch). ``mcap-ros2-support``'s decoder reads it back from
the schemas alone.
"""

from __future__ import annotations

from pathlib import Path

from mcap.writer import CompressionType, Writer

from fathom.ros2 import types
from fathom.ros2.names import fully_qualified


class McapRun:
    """An MCAP file being written; ``write(topic, type_name, message, t)``; ``close()`` ends it."""

    def __init__(self, path: str | Path, namespace: str = "/"):
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._fh = open(self.path, "wb")
        self._writer = Writer(self._fh, compression=CompressionType.ZSTD)
        self._writer.start(profile="ros2", library="fathom")
        self._schemas: dict[str, int] = {}
        self._channels: dict[str, int] = {}
        self._seq: dict[str, int] = {}
        self.namespace = namespace
        self.counts: dict[str, int] = {}

    def _channel(self, topic: str, type_name: str) -> int:
        ch = self._channels.get(topic)
        if ch is None:
            sid = self._schemas.get(type_name)
            if sid is None:
                info = types.type_info(type_name)
                sid = self._schemas[type_name] = self._writer.register_schema(info.name, "ros2msg", info.msgdef.encode())
            ch = self._channels[topic] = self._writer.register_channel(
                fully_qualified(topic, self.namespace), "cdr", sid,
                metadata={"offered_qos_profiles": ""})
        return ch

    def write(self, topic: str, type_name: str, message, t: float) -> None:
        ch = self._channel(topic, type_name)
        seq = self._seq[topic] = self._seq.get(topic, 0) + 1
        ns = int(round(t * 1e9))
        self._writer.add_message(ch, log_time=ns, data=types.serialize(message, type_name), publish_time=ns, sequence=seq)
        self.counts[topic] = self.counts.get(topic, 0) + 1

    def close(self) -> None:
        if self._fh.closed:
            return
        self._writer.finish()
        self._fh.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
