"""The offshore router's access control on ROS 2 keys: only the arm backend puts the controller's
commands, only the face (or the arm behind ros2_control) /joint_states. Real router, real logins."""

import time

import pytest

from fathom.bus import free_endpoint, open_session, subscribe
from fathom.bus.access import write_credentials
from fathom.ros2 import names, types
from fathom.services.ros2.settings import DEFAULT_COMMAND_TOPIC

pytestmark = pytest.mark.zenoh


def _key(topic, type_name, domain=0):
    return names.topic_key(domain, names.fully_qualified(topic), type_name, types.type_info(type_name).hash)


TRAJ = _key(DEFAULT_COMMAND_TOPIC["trajectory"], "trajectory_msgs/msg/JointTrajectory")
FWD = _key(DEFAULT_COMMAND_TOPIC["forward"], "std_msgs/msg/Float64MultiArray", domain=3)
JS = _key("/rov1/joint_states", "sensor_msgs/msg/JointState")
TF = _key("/tf", "tf2_msgs/msg/TFMessage")


def _delivered(endpoint, creds, users, key) -> set[str]:
    """Of ``users``, each logged in on a session of its own and putting on ``key`` (its name as
    the payload), the ones whose puts a subscriber on the router got within a second."""
    with open_session(endpoint, credentials=creds, user="watch") as w:
        _, inbox = subscribe(w, key, max_bytes=4096)
        sessions = [(u, open_session(endpoint, credentials=creds, user=u)) for u in users]
        try:
            time.sleep(0.2)
            for _ in range(3):
                for u, s in sessions:
                    s.put(key, u.encode())
                time.sleep(0.05)
            got, deadline = set(), time.monotonic() + 1.0
            while time.monotonic() < deadline and got != set(users):
                item = inbox.get(0.1)
                if item is not None:
                    got.add(item.payload.decode())
            return got
        finally:
            for _, s in sessions:
                s.close()


@pytest.mark.slow
def test_only_the_backend_puts_commands_and_only_the_face_or_robot_joint_states(tmp_path):
    creds = write_credentials(tmp_path / "users.txt")
    ep = free_endpoint()
    with open_session(listen=[ep], mode="router", credentials=creds, island="offshore"):
        for key in (TRAJ, FWD):
            assert _delivered(ep, creds, ["arm", "engine", "ros2", "robot", "link", "watch"], key) == {"arm"}, key
        assert _delivered(ep, creds, ["ros2", "robot", "engine", "arm"], JS) == {"ros2", "robot"}
        assert _delivered(ep, creds, ["ros2", "engine"], TF) == {"ros2"}


def test_no_ros2_key_is_forwarded_over_the_link():
    """The link forwards its configured keys only (defaults below, and their queryables): none
    intersects a ROS 2 data key or a ROS 2 liveliness token, in any domain or namespace."""
    import zenoh

    from fathom.services.link.service import LinkSettings
    from fathom.wire import keys

    s = LinkSettings()
    forwarded = [*s.uplink_keys, *s.downlink_keys, *keys.ONSHORE_QUERYABLES, *keys.OFFSHORE_QUERYABLES]
    ros2 = [TRAJ, FWD, JS, TF, "@ros2_lv/**", *(f"{d}/**" for d in range(233))]  # every ROS_DOMAIN_ID
    for f in forwarded:
        for r in ros2:
            assert not zenoh.KeyExpr(f).intersects(zenoh.KeyExpr(r)), (f, r)
