"""Settings of the ROS 2 services (YAML section ``ros2``, env ``FATHOM_ROS2_<FIELD>``, CLI flags).

One section for the face, the arm backend and the MuJoCo arm's ROS 2 node, so all three agree
on the domain, namespace, joint names and command topic.
"""

from __future__ import annotations

from typing import Literal

from pydantic import Field, field_validator

from fathom.config import ServiceSettings, settings_config
from fathom.ros2 import names

DEFAULT_JOINTS = ["j1", "j2", "j3", "j4", "j5", "j6"]
# the controller's command topic, by controller (ros2_control's usual names)
DEFAULT_COMMAND_TOPIC = {"trajectory": "/arm_controller/joint_trajectory",
                         "forward": "/forward_position_controller/commands"}


class Ros2Settings(ServiceSettings):
    model_config = settings_config("ros2")
    section: str = Field(default="ros2", exclude=True)

    router: str = Field(default="tcp/127.0.0.1:7448", description="the offshore island's Zenoh router (ROS 2 never crosses the link)")
    connect_wait_s: float = Field(default=30.0, ge=0.0, description="how long to wait for the router at start")
    domain_id: int = Field(default=0, ge=0, le=names.MAX_DOMAIN_ID, description="ROS_DOMAIN_ID of the ROS 2 graph")
    namespace: str = Field(default="", description="ROS 2 namespace of fathom's nodes ('' : the root)")
    node_name: str = Field(default="fathom_face", description="the face's node name")
    rate_hz: float = Field(default=0.0, ge=0.0, le=1000.0, description="face: /joint_states, /tf and the tool pose at this rate (0: at every arm state)")
    joint_names: list[str] = Field(default_factory=lambda: list(DEFAULT_JOINTS), min_length=1, max_length=32,
                                   description="the arm's joints, in fathom's order, as the ROS 2 arm names them")
    frame_world: str = Field(default="rov", description="tf frame of the ROV body (every fathom pose is in it)")
    frame_base: str = Field(default="base", description="tf frame of the arm's mounting plate")
    frame_tool: str = Field(default="tool", description="tf frame of the tool point")
    frame_valve: str = Field(default="valve_handle_perceived", description="tf frame of the valve handle as perceived")
    face_joint_states: bool = Field(default=True, description="face: publish /joint_states (off where the arm behind ros2_control publishes them itself)")
    nice: int = Field(default=-5, ge=-20, le=19, description="face: the process's nice value where permitted (the arm's 1 kHz loop runs under SCHED_FIFO, which any nice value yields to)")
    warm_lead_s: float = Field(default=0.001, ge=0.0, le=0.05, description="face: this long before the next arm state is due, its work is done once on the last state, nothing published, so that state's code and data are back in cache when it comes (0: off)")
    static_period_s: float = Field(default=1.0, gt=0.0, description="face: /tf_static is put again this often (besides its cache for late joiners)")
    # the backend (and the MuJoCo arm's ROS 2 node)
    command: Literal["trajectory", "forward"] = Field(default="trajectory", description="what the arm's controller takes: trajectory_msgs/JointTrajectory (JointTrajectoryController) or std_msgs/Float64MultiArray (forward command controller)")
    command_topic: str = Field(default="", description="the controller's command topic ('' : ros2_control's usual one for `command`)")
    command_rate_hz: float = Field(default=100.0, gt=0.0, le=1000.0, description="backend: joint targets sent this often")
    state_timeout_s: float = Field(default=0.5, gt=0.0, le=10.0, description="backend: no valid /joint_states for this long makes the engine hold")
    max_joint_step_rad: float = Field(default=0.2, gt=0.0, le=1.0, description="backend: a target's joints move at most this far from the measured ones per command")
    max_message_bytes: int = Field(default=4096, ge=256, le=1 << 20, description="the largest sample taken on a ROS 2 topic (bounded before decoding)")
    arm_node_name: str = Field(default="fathom_mujoco_arm", description="the MuJoCo arm's node name when it runs as a ROS 2 node")
    backend_node_name: str = Field(default="fathom_arm_backend", description="the arm backend's node name")

    @field_validator("namespace")
    @classmethod
    def _namespace(cls, v: str) -> str:
        return names.normalize_namespace(v)

    @field_validator("node_name", "arm_node_name", "backend_node_name")
    @classmethod
    def _node(cls, v: str) -> str:
        return names.check_node_name(v)

    @field_validator("command_topic")
    @classmethod
    def _topic(cls, v: str) -> str:
        return names.fully_qualified(v) if v else v

    def resolved_command_topic(self) -> str:
        return self.command_topic or DEFAULT_COMMAND_TOPIC[self.command]
