"""Reading run.mcap back with readers fathom did not write."""

import pytest
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory
from rosbags.typesys import Stores, get_typestore

ROSBAGS = get_typestore(Stores.ROS2_HUMBLE)  # another distribution's store than fathom's: the wire format is the same


def _read(path):
    """{topic: [(log_time_s, schema_name, rosbags message, mcap-ros2-support message)]}"""
    out = {}
    with open(path, "rb") as fh:
        reader = make_reader(fh, decoder_factories=[DecoderFactory()])
        for schema, channel, message, decoded in reader.iter_decoded_messages():
            rb = ROSBAGS.deserialize_cdr(message.data, schema.name)
            out.setdefault(channel.topic, []).append((message.log_time * 1e-9, schema.name, rb, decoded))
    return out


@pytest.fixture()
def read_mcap():
    return _read
