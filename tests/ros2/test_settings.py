"""The ROS 2 settings and the scenario's ``ros2:`` / ``arm:`` sections."""

import pytest

from fathom.config import load_settings
from fathom.scenario import Scenario, load_scenario
from fathom.services.ros2.settings import Ros2Settings


def test_the_face_is_off_unless_turned_on():
    sc = load_scenario("mixed-geo")
    assert sc.ros2.face is False and sc.arm.backend == "mujoco"
    on = sc.with_ros2(face=True, backend="ros2")
    assert on.ros2.face is True and on.arm.backend == "ros2"
    assert sc.ros2.face is False  # the loaded scenario is unchanged


def test_the_scenarios_section_becomes_the_services_settings(monkeypatch):
    sc = Scenario.model_validate({"name": "t", "ros2": {"face": True, "domain_id": 42, "namespace": "rov1", "rate_hz": 50,
                                                        "command": "forward"}})
    for k, v in sc.ros2.env().items():
        monkeypatch.setenv(k, v)
    s = load_settings(Ros2Settings, None)
    assert (s.domain_id, s.namespace, s.rate_hz, s.command) == (42, "/rov1", 50.0, "forward")
    assert s.resolved_command_topic() == "/forward_position_controller/commands"


@pytest.mark.parametrize("field,value,match", [("domain_id", 300, "domain_id"), ("namespace", "a b", "namespace"),
                                               ("command_topic", "x//y", "topic"), ("node_name", "9x", "node")])
def test_bad_ros2_settings_get_one_clear_error(field, value, match):
    with pytest.raises(ValueError, match=match):
        load_settings(Ros2Settings, None, **{field: value})


def test_a_misspelt_scenario_key_is_refused():
    with pytest.raises(Exception, match="domainid"):
        Scenario.model_validate({"name": "t", "ros2": {"domainid": 1}})
