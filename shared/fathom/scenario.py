"""Scenario files (``scenarios/*.yaml``): one run of the whole system, validated by pydantic.

The same file drives ``fathom up`` (real processes), ``docker compose`` and ``fathom sim`` (one
process, virtual clock), so a scenario's verdict can be compared between them.
"""

from __future__ import annotations

from pathlib import Path
from typing import Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from fathom.linkcode.stream import MAX_LAG_S
from fathom.yamlio import read_mapping


def project_root() -> Path:
    """Where ``scenarios/``, ``models/`` and ``netem/`` live: $FATHOM_HOME, else the checkout
    this package runs from (an editable install), else the current directory."""
    from fathom.environment import environment

    home = environment().home
    if home is not None:
        return home.expanduser().resolve()
    checkout = Path(__file__).resolve().parents[2]
    if (checkout / "scenarios").is_dir():
        return checkout
    return Path.cwd()


ROOT = project_root()
SCENARIO_DIR = ROOT / "scenarios"
# The arm's state copy for the operator (ARM_STATE_DOWN) in direct teleoperation, which closes
# its loop on it; in mixed mode the engine maps the operator's stream and the copy is for the
# display only: ``link.downlink`` (DownlinkPlan) says how it goes there
DIRECT_STATE_DOWN_HZ = 5.0
PERSON_FULL_STATE_HZ = 1.0  # the least full-state rate for a person at the console beside a coded pose
DEFAULT_VALVE = [1.5, 0.0, -0.2, 0.7071067811865476, 0.0, -0.7071067811865476, 0.0]


def _pose(v):
    a = np.asarray(v, dtype=float)
    if a.shape != (7,) or not np.all(np.isfinite(a)):
        raise ValueError(f"a pose is 7 finite numbers [x, y, z, qw, qx, qy, qz], got {v!r}")
    n = np.linalg.norm(a[3:])
    if abs(n - 1.0) > 1e-3:
        raise ValueError(f"the quaternion of pose {v!r} has norm {n:.4f}, not 1")
    a[3:] /= n
    return a.tolist()


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid")


class Outage(_Strict):
    start_s: float = Field(ge=0.0, description="seconds after the operator starts")
    duration_s: float = Field(gt=0.0)


class CodecPlan(_Strict):
    """Tolerances of a coded operator stream (fathom.linkcode): a sample goes when the shared
    prediction is off by more than one of them, and a packet at least every ``keyframe_s``."""

    pos_tol_m: float = Field(default=0.003, gt=0.0, le=0.05, description="position tolerance (m)")
    rot_tol_deg: float = Field(default=1.0, gt=0.0, le=20.0, description="orientation tolerance (degrees)")
    h_tol: float = Field(default=0.05, gt=0.0, le=1.0, description="tolerance on each importance weight h_t")
    keyframe_s: float = Field(default=0.5, gt=0.0, le=1.0, description="longest time without a packet (below the engine's operator timeout)")
    hedge_factor: float = Field(default=3.0, ge=0.0, le=20.0, description="send again when a receiver that lost the last packets would be off by this many tolerances (0: off)")
    hedge_depth: int = Field(default=1, ge=1, le=16, description="how many of the last packets that receiver lost (a burst)")
    lag_s: float = Field(default=0.0, ge=0.0, le=MAX_LAG_S, description="predictive codec: the engine plays the operator stream this far behind and interpolates between knots (far fewer packets for this much latency); 0: it extrapolates")
    wait_s: float = Field(default=0.0, ge=0.0, le=MAX_LAG_S, description="with lag_s > 0: the engine extrapolates at most this far past the newest knot, then waits, and plays past what lost packets held instead of guessing it (a loss costs latency, not a wrong pose); 0: it extrapolates on")

    @model_validator(mode="after")
    def _wait_needs_lag_without_hedge(self):
        if self.wait_s > 0 and not self.lag_s > 0:
            raise ValueError("wait_s > 0 needs lag_s > 0 (only the interpolating receiver waits)")
        if self.wait_s > 0 and self.hedge_factor > 0:
            raise ValueError("wait_s > 0 and hedge_factor > 0 exclude each other (the waiting receiver plays past a lost packet; the hedge resends it): set hedge_factor: 0")
        return self


class DownlinkPlan(_Strict):
    """The arm's state on the downlink in mixed mode, for the operator's display.

    ``raw``: the full ArmState at ``full_state_hz`` (1 Hz). ``predictive``: the tool pose as a
    coded stream (the arm offers its pose and measured twist ``sample_hz`` times a second; the
    display plays ``lag_s`` behind and interpolates between knots, as the engine does with the
    operator's stream) beside the full state at ``full_state_hz`` for the joints, the grasp and
    the valve. Direct teleoperation always gets the raw state (its loop closes on it)."""

    codec: Literal["raw", "predictive"] = Field(default="raw", description="raw: the full ArmState only; predictive: a coded tool pose beside it")
    full_state_hz: float = Field(default=1.0, gt=0.0, le=50.0, description="the full ArmState copy's rate in mixed mode")
    sample_hz: float = Field(default=50.0, gt=0.0, le=200.0, description="predictive: tool poses offered to the coder a second")
    pos_tol_m: float = Field(default=0.003, gt=0.0, le=0.05, description="predictive: display position tolerance (m)")
    rot_tol_deg: float = Field(default=2.0, gt=0.0, le=20.0, description="predictive: display orientation tolerance (degrees)")
    keyframe_s: float = Field(default=1.0, gt=0.0, le=5.0, description="predictive: longest time without a packet")
    lag_s: float = Field(default=0.25, ge=0.0, le=MAX_LAG_S, description="predictive: the display plays this far behind and interpolates (0: it extrapolates)")
    wait_s: float = Field(default=0.0, ge=0.0, le=MAX_LAG_S, description="predictive, with lag_s > 0: the display extrapolates at most this far past its newest knot, then waits, and plays past what lost packets held (0: it extrapolates on)")

    @model_validator(mode="after")
    def _wait_needs_lag(self):
        if self.wait_s > 0 and not self.lag_s > 0:
            raise ValueError("downlink wait_s > 0 needs lag_s > 0 (only the interpolating display waits)")
        return self

    def codec_config(self):
        """The arm's encoder configuration (None for raw)."""
        from fathom.linkcode import CodecConfig

        if self.codec == "raw":
            return None
        return CodecConfig(codec="predictive", pos_tol_m=self.pos_tol_m, rot_tol_deg=self.rot_tol_deg, keyframe_s=self.keyframe_s,
                           hedge_factor=0.0, lag_s=self.lag_s, wait_s=self.wait_s)


class LinkPlan(_Strict):
    profile: str = Field(default="netem/lab.yaml", description="link profile file, relative to the project")
    outages: list[Outage] = Field(default_factory=list, description="cuts through the control API")
    cut_at_fraction: float | None = Field(default=None, gt=0.0, lt=1.0, description="cut (for good) at this fraction of the operator's nominal task time")
    seed: int = 0
    codec: Literal["raw", "deadband", "predictive"] = Field(default="raw", description="coding of the operator stream: raw 50 Hz states, a deadband (hold) or the shared linear predictor")
    tolerances: CodecPlan = Field(default_factory=CodecPlan)
    downlink: DownlinkPlan = Field(default_factory=DownlinkPlan, description="the arm's state for the operator's display in mixed mode")

    def codec_config(self, codec: str | None = None):
        """The operator encoder's configuration (None for raw)."""
        from fathom.linkcode import CodecConfig

        codec = codec or self.codec
        if codec == "raw":
            return None
        t = self.tolerances
        return CodecConfig(codec=codec, pos_tol_m=t.pos_tol_m, rot_tol_deg=t.rot_tol_deg, h_tol=t.h_tol, keyframe_s=t.keyframe_s,
                           hedge_factor=t.hedge_factor, hedge_depth=t.hedge_depth,
                           lag_s=t.lag_s if codec == "predictive" else 0.0,  # only the predictive receiver interpolates
                           wait_s=t.wait_s if codec == "predictive" else 0.0)


class ScenePlan(_Strict):
    operator_valve: list[float] = Field(default_factory=lambda: list(DEFAULT_VALVE), description="valve pose in the operator's (VR) scene")
    robot_valve: list[float] = Field(default_factory=lambda: list(DEFAULT_VALVE), description="true valve pose offshore")
    perception_noise_m: float = Field(default=0.0, ge=0.0)
    perception_bias_m: list[float] = Field(default_factory=lambda: [0.0, 0.0, 0.0])

    @field_validator("operator_valve", "robot_valve")
    @classmethod
    def _poses(cls, v):
        return _pose(v)


class OperatorPlan(_Strict):
    mode: Literal["mixed", "direct"] = "mixed"
    behaviour: Literal["scripted", "replay"] = "scripted"
    rate_hz: float = Field(default=50.0, gt=0.0, le=500.0)
    start_delay_s: float = Field(default=1.0, ge=0.0)
    speed: float = Field(default=1.0, gt=0.0, description="multiplies the operator's pace")
    hesitations: int = Field(default=1, ge=0, le=10, description="pauses during the reach")
    tremor_m: float = Field(default=0.002, ge=0.0)
    request_autonomous_at_s: float | None = Field(default=None, ge=0.0)
    confirm_after_restore: bool = False
    reaction_s: float = Field(default=1.0, gt=0.0, le=30.0,
                              description="direct mode: the person's time to judge the delayed picture of the arm at rest and decide the next move")
    seed: int = 0


class EnginePlan(_Strict):
    restore_policy: Literal["resume_mixed", "finish_autonomous"] = "resume_mixed"
    operator_timeout_s: float = Field(default=1.5, gt=0.0)
    reach_check: bool = Field(default=True, description="the engine checks the task against the arm's reach (docs/failures.md)")
    preloaded_model: bool = Field(default=True, description="fathom sim: the engine starts with the model; False: it fetches it "
                                  "across the link first, as fathom up's engine does from the registry")


class ArmPlan(_Strict):
    backend: Literal["mujoco", "ros2"] = Field(default="mujoco", description="the arm the engine drives: fathom's MuJoCo arm, or an arm behind ros2_control on the offshore island (docs/ros2.md)")


class Ros2Plan(_Strict):
    """ROS 2 on the offshore island (rmw_zenoh's conventions; docs/ros2.md)."""

    face: bool = Field(default=False, description="publish joint states, tf, the tool pose and the engine's mode as ROS 2 topics")
    domain_id: int = Field(default=0, ge=0, le=232, description="ROS_DOMAIN_ID")
    namespace: str = Field(default="", description="ROS 2 namespace ('' : the root)")
    rate_hz: float = Field(default=0.0, ge=0.0, le=1000.0, description="the face's joint states / tf rate (0: at the arm's state rate)")
    command: Literal["trajectory", "forward"] = Field(default="trajectory", description="ros2 backend: JointTrajectory (JointTrajectoryController) or Float64MultiArray (forward command controller)")

    def env(self, backend: str = "mujoco") -> dict[str, str]:
        """The ROS 2 services' settings for this scenario (their FATHOM_ROS2_* environment); with
        the ros2 backend the arm publishes /joint_states itself, so the face does not."""
        return {"FATHOM_ROS2_DOMAIN_ID": str(self.domain_id), "FATHOM_ROS2_NAMESPACE": self.namespace,
                "FATHOM_ROS2_RATE_HZ": repr(self.rate_hz), "FATHOM_ROS2_COMMAND": self.command,
                "FATHOM_ROS2_FACE_JOINT_STATES": "false" if backend == "ros2" else "true"}


class Success(_Strict):
    pos_tol_m: float = Field(default=0.01, gt=0.0)
    rot_tol_deg: float = Field(default=5.0, gt=0.0)
    turn_deg: float = Field(default=89.0, gt=0.0, description="valve angle that counts as turned")
    require_autonomous: bool = False


class Scenario(_Strict):
    name: str
    description: str = ""
    link: LinkPlan = Field(default_factory=LinkPlan)
    scene: ScenePlan = Field(default_factory=ScenePlan)
    operator: OperatorPlan = Field(default_factory=OperatorPlan)
    engine: EnginePlan = Field(default_factory=EnginePlan)
    arm: ArmPlan = Field(default_factory=ArmPlan)
    ros2: Ros2Plan = Field(default_factory=Ros2Plan)
    time_limit_s: float = Field(default=60.0, gt=0.0)
    success: Success = Field(default_factory=Success)
    model: str = Field(default="models/valve.tphsmm", description=(
        "the task model file. fathom sim and fathom eval run this file; fathom up and compose publish it into "
        "the registry (alias 'active') only while its task has no version there, and the services then run "
        "the registry's task@active: a registry that already holds the task keeps its own model and this "
        "file is not used (fathom model publish FILE --alias active to run it)"))

    def with_ros2(self, face: bool = False, backend: str | None = None) -> "Scenario":
        """This scenario with the ROS 2 face turned on and/or another arm backend (CLI flags)."""
        out = self
        if face:
            out = out.model_copy(update={"ros2": out.ros2.model_copy(update={"face": True})})
        if backend:
            out = out.model_copy(update={"arm": ArmPlan(backend=backend)})
        return out

    def arm_downlink_env(self, direct: bool, person: bool = False) -> dict[str, str]:
        """The arm service's downlink settings for this scenario (its FATHOM_ARM_* environment,
        the same for ``fathom up`` and compose): the direct rate for direct teleoperation,
        else ``link.downlink``'s full-state rate and, when coded, its plan. A ``person`` at the
        console watching a raw downlink gets the direct rate, and beside a coded one the full
        state at least every second (its grasp and valve angle are not in the coded pose)."""
        d = self.link.downlink
        if direct or (person and d.codec == "raw"):
            return {"FATHOM_ARM_STATE_DOWN_RATE_HZ": str(DIRECT_STATE_DOWN_HZ)}
        env = {"FATHOM_ARM_STATE_DOWN_RATE_HZ": str(max(d.full_state_hz, PERSON_FULL_STATE_HZ) if person else d.full_state_hz)}
        if d.codec != "raw":
            env["FATHOM_ARM_STATE_DOWN_CODING"] = d.model_dump_json()
        return env

    @model_validator(mode="after")
    def _check(self):
        if self.link.cut_at_fraction is not None and self.link.outages:
            raise ValueError("give either link.outages or link.cut_at_fraction, not both")
        return self

    def path(self, relative: str) -> Path:
        p = Path(relative)
        return p if p.is_absolute() else ROOT / p


def load_scenario(name_or_path: str | Path) -> Scenario:
    """A scenario by name (``scenarios/<name>.yaml``) or path, with a clear error if invalid."""
    p = Path(name_or_path)
    if not p.suffix:
        p = SCENARIO_DIR / f"{p.name}.yaml"
    try:
        doc = read_mapping(p, "scenario")
    except FileNotFoundError:
        if not SCENARIO_DIR.is_dir():
            raise FileNotFoundError(
                f"scenario not found: {name_or_path} (no scenarios folder at {SCENARIO_DIR}: run from a fathom "
                "checkout, or set FATHOM_HOME to one)") from None
        known = ", ".join(sorted(f.stem for f in SCENARIO_DIR.glob("*.yaml")))
        raise FileNotFoundError(f"scenario not found: {name_or_path} (known: {known})") from None
    doc.setdefault("name", p.stem)
    try:
        return Scenario(**doc)
    except ValidationError as exc:
        problems = "; ".join(f"{'.'.join(str(x) for x in e['loc'])}: {e['msg']}" for e in exc.errors())
        raise ValueError(f"scenario {p}: {problems}") from None
