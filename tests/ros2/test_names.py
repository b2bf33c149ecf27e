"""Keys and liveliness tokens against rmw_zenoh's own examples, character by character.

The vectors are quoted from rmw_zenoh's ``docs/design.md`` (github.com/ros2/rmw_zenoh, sections
"Topic and Service name mapping to Zenoh key expressions" and "Graph Cache"); the type hashes
in them are checked against the ones rosbags computes.
"""

import pytest

from fathom.ros2 import names, types
from fathom.ros2.names import QoS

STRING_HASH = "RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18"  # design.md
ADD_TWO_INTS_HASH = "RIHS01_e118de6bf5eeb66a2491b5bda11202e7b68f198d6f67922cf30364858239c81a"  # design.md

# design.md: "chatter topic (with ROS_DOMAIN_ID=0 by default)" and "using /robot1 as a namespace"
CHATTER_KEY = "0/chatter/std_msgs::msg::dds_::String_/RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18"
CHATTER_NS_KEY = "0/robot1/chatter/std_msgs::msg::dds_::String_/RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18"
# design.md's liveliness token examples (demo_nodes_cpp's listener and talker)
LISTENER_NODE = "@ros2_lv/2/aac3178e146ba6f1fc6e6a4085e77f21/0/0/NN/%/%/listener"
LISTENER_SUB = ("@ros2_lv/2/aac3178e146ba6f1fc6e6a4085e77f21/0/10/MS/%/%/listener/%chatter/std_msgs::msg::dds_::String_/"
                "RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18/::,10:,:,:,,")
TALKER_PUB = ("@ros2_lv/2/8b20917502ee955ac4476e0266340d5c/0/10/MP/%/%/talker/%chatter/std_msgs::msg::dds_::String_/"
              "RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18/::,7:,:,:,,")


def test_the_design_documents_type_hash_is_rosbags_hash():
    assert types.type_info("std_msgs/msg/String").hash == STRING_HASH


def test_topic_keys_match_the_design_document():
    h = types.type_info("std_msgs/msg/String").hash
    assert names.topic_key(0, names.fully_qualified("chatter"), "std_msgs/msg/String", h) == CHATTER_KEY
    assert names.topic_key(0, names.fully_qualified("chatter", "/robot1"), "std_msgs/msg/String", h) == CHATTER_NS_KEY


def test_service_key_shape_matches_the_design_document():
    # design.md: "add_two_ints service with DOMAIN_ID=2" (rosbags has no example_interfaces, so
    # the hash is the document's; the service name goes through the same mapping)
    assert (f"2/add_two_ints/{names.dds_type_name('example_interfaces/srv/AddTwoInts')}/{ADD_TWO_INTS_HASH}"
            == "2/add_two_ints/example_interfaces::srv::dds_::AddTwoInts_/RIHS01_e118de6bf5eeb66a2491b5bda11202e7b68f198d6f67922cf30364858239c81a")


def test_node_token_matches_the_design_document():
    assert names.node_token(2, "aac3178e146ba6f1fc6e6a4085e77f21", 0, "", "listener") == LISTENER_NODE


def test_subscription_and_publisher_tokens_match_the_design_document():
    h = types.type_info("std_msgs/msg/String").hash
    sub = names.endpoint_token(2, "aac3178e146ba6f1fc6e6a4085e77f21", 0, 10, "MS", "/", "listener", "/chatter",
                               "std_msgs/msg/String", h, QoS(depth=10))
    pub = names.endpoint_token(2, "8b20917502ee955ac4476e0266340d5c", 0, 10, "MP", "/", "talker", "/chatter",
                               "std_msgs/msg/String", h, QoS(depth=7))
    assert sub == LISTENER_SUB
    assert pub == TALKER_PUB


def test_namespaced_names_are_mangled():
    tok = names.endpoint_token(0, "ab", 0, 11, "MP", "/rov1/arm", "fathom_face", "/rov1/arm/joint_states",
                               "sensor_msgs/msg/JointState", types.type_info("sensor_msgs/msg/JointState").hash, QoS())
    parts = tok.split("/")
    assert parts[7:10] == ["%rov1%arm", "fathom_face", "%rov1%arm%joint_states"]
    assert parts[10] == "sensor_msgs::msg::dds_::JointState_"


def test_qos_fields_that_differ_from_rmw_zenohs_default_are_written():
    # transient local, depth 1 (tf_static); best effort keep-all
    assert names.qos_keyexpr(names.STATIC_QOS) == ":1:,1:,:,:,,"
    assert names.qos_keyexpr(QoS(reliability=2, history=2, depth=42)) == "2::2,:,:,:,,"
    assert names.qos_keyexpr(QoS(depth=42, deadline=(1, 500))) == "::,:1,500:,:,,"


@pytest.mark.parametrize("bad", ["", "a//b", "1abc", "tail/", "sp ace"])
def test_bad_topic_names_are_refused(bad):
    with pytest.raises(names.NameError_):
        names.fully_qualified(bad)


def test_bad_domain_and_type_names_are_refused():
    with pytest.raises(names.NameError_, match="domain"):
        names.topic_key(233, "/a", "std_msgs/msg/String", STRING_HASH)
    with pytest.raises(names.NameError_, match="type name"):
        names.dds_type_name("std_msgs/String")


@pytest.mark.parametrize("type_name", ["sensor_msgs/msg/JointState", "tf2_msgs/msg/TFMessage", "geometry_msgs/msg/PoseStamped",
                                       "std_msgs/msg/Float64MultiArray", "trajectory_msgs/msg/JointTrajectory",
                                       "diagnostic_msgs/msg/DiagnosticArray"])
def test_every_type_fathom_uses_has_rosbags_hash(type_name):
    info = types.type_info(type_name)
    assert info.hash == types.store().hash_rihs01(type_name)
    assert info.hash.startswith("RIHS01_") and len(info.hash) == 7 + 64
