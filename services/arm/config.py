"""Parameters of the arm core (validated once, read as numpy arrays by the core).

The service settings (``ArmSettings`` in settings.py, YAML section ``arm``) extend this class, so
every field here can be set in the config file, as ``FATHOM_ARM_<FIELD>`` or by the CLI.
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator

from fathom.scene import ARM_LINKS, DEFAULT_VALVE_POSE, HOME_Q, as_pose, buoyancy_map


def _floats(v, n: int, name: str, positive: bool = False) -> list[float]:
    """``v`` as n floats, or a ValueError naming the setting."""
    if len(v) != n:
        raise ValueError(f"{name} needs {n} numbers, got {len(v)}")
    if positive and any(x <= 0 for x in v):
        raise ValueError(f"{name} must be positive, got {list(v)}")
    return [float(x) for x in v]


class ArmConfig(BaseModel):
    model_config = ConfigDict(extra="ignore", validate_default=True)

    dt: float = Field(default=0.001, gt=0.0, le=0.01, description="physics and control step (s)")
    valve_pose: list[float] = Field(default_factory=lambda: DEFAULT_VALVE_POSE.tolist(), description="true valve pose [x y z qw qx qy qz] in the ROV frame")
    buoyancy: float | dict[str, float] = Field(default=0.0, description="per-link buoyancy fraction as gravcomp (one number for all links, or per link)")
    q0: list[float] = Field(default_factory=lambda: HOME_Q.tolist(), description="start joint configuration (rad)")

    target_timeout_s: float = Field(default=0.2, gt=0.0, description="a target older than this is stale: hold")
    default_stiffness: list[float] = Field(default_factory=lambda: [400.0, 400.0, 400.0, 30.0, 30.0, 30.0], description="diag K (N/m, N m/rad) when a target carries none; the mixed-mode compliance")
    default_damping: list[float] = Field(default_factory=lambda: [60.0, 60.0, 60.0, 3.0, 3.0, 3.0], description="diag D (N s/m, N m s/rad) when a target carries none")
    hold_stiffness: list[float] = Field(default_factory=lambda: [600.0, 600.0, 600.0, 40.0, 40.0, 40.0])
    hold_damping: list[float] = Field(default_factory=lambda: [90.0, 90.0, 90.0, 4.0, 4.0, 4.0])

    max_pos_error: float = Field(default=0.10, gt=0.0, description="m; a farther target is approached at this error")
    max_rot_error: float = Field(default=0.6, gt=0.0, description="rad")
    max_force: float = Field(default=150.0, gt=0.0, description="N at the tool")
    max_moment: float = Field(default=20.0, gt=0.0, description="N m at the tool")
    torque_limit: list[float] = Field(default_factory=lambda: [80.0, 80.0, 60.0, 20.0, 20.0, 20.0], description="N m per joint")
    joint_velocity_limit: list[float] = Field(default_factory=lambda: [1.5, 1.5, 2.0, 3.0, 3.0, 3.0], description="rad/s per joint")
    velocity_limit_gain: float = Field(default=40.0, ge=0.0, description="N m s/rad of braking beyond the velocity limit")
    workspace_min: list[float] = Field(default_factory=lambda: [0.75, -0.9, -1.0], description="target box, ROV frame (m)")
    workspace_max: list[float] = Field(default_factory=lambda: [1.9, 0.9, 0.7])
    workspace_center: list[float] = Field(default_factory=lambda: [0.73, 0.0, -0.2], description="shoulder; reach shell centre (m)")
    workspace_radius: list[float] = Field(default_factory=lambda: [0.25, 0.98], description="[min, max] reach from the shoulder (m)")

    grasp: Literal["auto", "manual", "off"] = Field(default="auto", description="auto: weld when at the handle; manual: only when requested")
    grasp_pos_tol: float = Field(default=0.01, gt=0.0, description="m")
    grasp_rot_tol_deg: float = Field(default=5.0, gt=0.0)
    grasp_max_speed: float = Field(default=0.02, gt=0.0, description="m/s; the tool must be this slow to grasp")
    grasp_dwell_s: float = Field(default=0.02, ge=0.0, description="time within tolerance before the weld engages")

    frame_noise_pos_std: float = Field(default=0.0, ge=0.0, description="perceived frame position noise (m, per sample)")
    frame_noise_rot_std: float = Field(default=0.0, ge=0.0, description="perceived frame orientation noise (rad, per sample)")
    frame_bias_pos: list[float] = Field(default_factory=lambda: [0.0, 0.0, 0.0], description="constant perception bias of the valve position (m)")
    frame_bias_rot: list[float] = Field(default_factory=lambda: [0.0, 0.0, 0.0], description="constant perception bias of the valve orientation (rotation vector, rad)")
    seed: int = 0

    @field_validator("valve_pose")
    @classmethod
    def _valve_pose(cls, v):
        return as_pose(v, "valve_pose").tolist()

    @field_validator("buoyancy")
    @classmethod
    def _buoyancy(cls, v):
        buoyancy_map(v)  # raises a clear error
        return v

    @field_validator("q0", "default_stiffness", "hold_stiffness", "default_damping", "hold_damping")
    @classmethod
    def _six(cls, v, info):
        return _floats(v, 6, info.field_name)

    @field_validator("torque_limit", "joint_velocity_limit")
    @classmethod
    def _six_positive(cls, v, info):
        return _floats(v, 6, info.field_name, positive=True)

    @field_validator("workspace_min", "workspace_max", "workspace_center", "frame_bias_pos", "frame_bias_rot")
    @classmethod
    def _three(cls, v, info):
        return _floats(v, 3, info.field_name)

    @field_validator("workspace_radius")
    @classmethod
    def _radius(cls, v, info):
        lo, hi = _floats(v, 2, info.field_name, positive=True)
        if lo >= hi:
            raise ValueError(f"workspace_radius: min {lo} must be below max {hi}")
        return [lo, hi]


__all__ = ["ArmConfig", "ARM_LINKS"]
