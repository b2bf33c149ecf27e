"""ROS 2 over Zenoh, following rmw_zenoh's conventions, without Zenoh.

What a ROS 2 system on ``rmw_zenoh_cpp`` expects to find on a Zenoh network, as pure functions
and values (the shells under ``services/`` do the Zenoh calls):

- :mod:`.names`: key expressions of topics, liveliness tokens of nodes and endpoints, name
  mangling, the compact QoS string;
- :mod:`.attachment`: the 33-byte attachment of every sample (sequence number, source
  timestamp, publisher GID) and the GID itself;
- :mod:`.types`: message types, CDR and RIHS01 type hashes, all from ``rosbags``;
- :mod:`.convert`: fathom's wire messages as ROS 2 messages (joint states, tf, poses, mode);
- :mod:`.inbound`: bounded, validated decoding of what arrives on a ROS 2 topic.
"""
