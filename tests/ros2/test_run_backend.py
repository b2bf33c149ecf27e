"""``fathom up`` with the ROS 2 arm backend: the engine drives the MuJoCo arm running as a ROS 2
node through ROS 2 topics, and the valve turns, with the link up and with it cut midway."""

import pytest

from fathom.orchestration.runner.up import run_up
from fathom.scenario import load_scenario

pytestmark = [pytest.mark.zenoh, pytest.mark.slow]


@pytest.mark.parametrize("name", ["mixed-geo", "cut-midway"])
def test_the_valve_turns_through_the_ros2_backend(name, tmp_path):
    result, folder = run_up(load_scenario(name).with_ros2(backend="ros2"), runs_dir=tmp_path, registry_dir=tmp_path / "registry",
                            progress=lambda m: None)
    assert result.success, result.reason
    assert "ROS 2 backend" in (folder / "logs" / "arm.log").read_text()
    robot = (folder / "logs" / "robot.log").read_text()
    assert "fathom ros2 arm-node ready" in robot
    assert "refused a command" not in robot  # every command the backend sent was valid
    if name == "cut-midway":
        assert "autonomous" in [m for _, m, _ in result.modes]
