"""Parameters of the engine core; the service settings (YAML section ``engine``) extend them."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field


class EngineConfig(BaseModel):
    model_config = ConfigDict(extra="ignore", validate_default=True)

    rate_hz: float = Field(default=200.0, gt=0.0, le=1000.0, description="arm-target rate (Hz)")
    status_hz: float = Field(default=2.0, gt=0.0, le=50.0, description="status downlink rate (Hz)")
    prediction_period_s: float = Field(default=2.0, gt=0.0, description="how often the predicted motion is offered (a display path: 2 s)")
    prediction_poses: int = Field(default=16, ge=2, le=200, description="most poses in one prediction (the plan, evenly thinned): a display path, ~0.5 kB on the downlink")
    operator_timeout_s: float = Field(default=1.5, gt=0.0, description="no operator state for this long: the link is lost")
    arm_state_timeout_s: float = Field(default=0.5, gt=0.0, le=10.0, description="no arm state for this long: hold the arm where it is (arm_silent) until it is back (100 periods of the arm's 200 Hz state)")
    restore_policy: Literal["resume_mixed", "finish_autonomous"] = Field(
        default="resume_mixed", description="on link restore: hand back to the operator, or finish until the operator confirms"
    )
    autonomous_on_link_loss: bool = True
    mixed_stiffness: list[float] = Field(default_factory=lambda: [400.0, 400.0, 400.0, 30.0, 30.0, 30.0], description="diag K in mixed mode (N/m, N m/rad)")
    mixed_damping: list[float] = Field(default_factory=lambda: [60.0, 60.0, 60.0, 3.0, 3.0, 3.0])
    virtual_mass: float = Field(default=2.0, gt=0.0, description="kg: LQT gains are per unit mass (Eq. 6); scaled to the arm")
    virtual_inertia: float = Field(default=0.05, gt=0.0, description="kg m^2 for the rotational gains")
    max_stiffness: list[float] = Field(default_factory=lambda: [1500.0, 80.0], description="[N/m, N m/rad] ceiling on LQT stiffness")
    max_damping: list[float] = Field(default_factory=lambda: [150.0, 8.0], description="[N s/m, N m s/rad] ceiling on LQT damping")
    min_stiffness: list[float] = Field(default_factory=lambda: [100.0, 5.0], description="floor so a broad state still pulls")
    replan_period_s: float = Field(default=0.5, gt=0.0, description="autonomous replanning period")
    history_s: float = Field(default=4.0, gt=0.0, description="recent robot trajectory the forward variable is conditioned on")
    plan_margin: float = Field(default=1.5, ge=1.0, description="plan horizon = margin x the expected remaining duration")
    goal_pos_tol: float = Field(default=0.01, gt=0.0)
    goal_rot_tol_deg: float = Field(default=5.0, gt=0.0)
    turn_angle_deg: float = Field(default=90.0, gt=0.0, le=180.0)
    turn_duration_s: float = Field(default=3.0, gt=0.0)
    turn_tol_deg: float = Field(default=1.0, gt=0.0, description="done when the valve is within this of the turn angle")
    turn_overshoot_deg: float = Field(default=5.0, ge=0.0, description="commanded past the end stop so the valve seats")
    grasped_frame: str | None = Field(default="valve", description="mixed mode: frame that maps the operator while the arm holds the handle (None: always the operator's h)")
    reach_check: bool = Field(default=True, description="check the task's key poses against the arm's reach when the robot's frames move (fathom.reach)")
    reach_hold: bool = Field(default=True, description="hold the arm where it is while the task is out of reach (False: drive it anyway)")
    reach_recheck_m: float = Field(default=0.005, gt=0.0, description="check again when the perceived valve moved this far since the last check (m)")
    reach_recheck_deg: float = Field(default=1.0, gt=0.0, description="... or turned this much (degrees)")
    turn_check_m: float = Field(default=0.06, gt=0.0, description="this near the handle, check the wrist's room for the turn from the arm's joints")
    turn_check_deg: float = Field(default=15.0, gt=0.0, description="... once the tool is lined up with the handle within this (degrees)")
    flip_step_s: float = Field(default=0.3, gt=0.0, description="grasping from the handle's other side: the valve frame turned an eighth of a turn per this")
    frame_map: dict[str, str] = Field(default_factory=dict, description="perceived frame name -> model frame name (default: same)")
