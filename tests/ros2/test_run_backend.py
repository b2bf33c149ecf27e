"""``fathom up`` with the ROS 2 arm backend: the engine drives the MuJoCo arm running as a ROS 2
node through ROS 2 topics, and the valve turns, with the link up and with it cut midway. In the
link-up run the ROS 2 arm hangs for 1.5 s (SIGSTOP): /joint_states stops, the engine holds the arm
(arm_silent), and goes on when it is back."""

import pytest

from fathom.orchestration.runner.up import run_up
from fathom.scenario import load_scenario

pytestmark = [pytest.mark.zenoh, pytest.mark.slow]


@pytest.mark.parametrize("name", ["mixed-geo", "cut-midway"])
def test_the_valve_turns_through_the_ros2_backend(name, tmp_path):
    # the ROS 2 arm stops for 1.5 s, 1 s after the operator's start (early: the task takes no longer)
    hang = [(1.0, "robot", 1.5)] if name == "mixed-geo" else None
    result, folder = run_up(load_scenario(name).with_ros2(backend="ros2"), runs_dir=tmp_path, registry_dir=tmp_path / "registry",
                            progress=lambda m: None, kill_plan=hang)
    assert result.success, result.reason
    assert "ROS 2 backend" in (folder / "logs" / "arm.log").read_text()
    robot = (folder / "logs" / "robot.log").read_text()
    assert "fathom ros2 arm-node ready" in robot
    assert "refused a command" not in robot  # every command the backend sent was valid
    if name == "cut-midway":
        assert "autonomous" in [m for _, m, _ in result.modes]
    words = [r[2] for r in result.reasons]
    if hang:
        # /joint_states silent: the backend says so, the engine holds with the seconds, then drives on
        assert "no valid /joint_states" in (folder / "logs" / "arm.log").read_text()
        k = words.index("arm_silent")
        assert "no arm state for" in result.reasons[k][3]
        assert words[k + 1] in ("operator_in_control", "link_lost", "operator_silent", "handed_over")
        assert 0.5 <= result.reasons[k + 1][0] - result.reasons[k][0] <= 2.0  # 1.5 s stopped, less the 0.5 s before the hold
    else:
        assert "arm_silent" not in words  # a healthy run under load never trips the arm's timeout
