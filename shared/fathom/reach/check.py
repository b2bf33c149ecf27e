"""Can the arm do the task in the robot's scene? The reach check of the task's key poses.

The key poses are where the task model takes the tool in the robot's frames: the approach (the
last state of the model at least ``approach_min_m`` before the grasp), the grasp (its last
state) and the turn's end (the grasp turned about the valve's axis). The check solves each with
joint-limited IK (:mod:`fathom.reach.ik`) as the arm would go through them: the approach from
the arm's present joints and a few fixed seeds (other elbow and wrist configurations), the grasp
from the approach's solution, the turn in steps from the grasp. A pose is reached within
``pos_tol_m`` / ``rot_tol_deg``; reached with margin when every joint stays ``limit_margin_rad``
off its limits and the weighted Jacobian's manipulability is at least ``min_manipulability``.

The handle is a bar, the same after half a turn about the valve's axis: the check also tries
the grasp from the other side (every key pose turned by 180 degrees about that axis) and
:class:`ReachReport.flip` says which one the engine should use.

The verdict: ``reachable`` (every key pose with margin), ``near_limit`` (reached, some without
margin), ``unreachable`` (some key pose missed: the first one that fails, by how much).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from fathom.reach.ik import IKResult, solve
from fathom.reach.kinematics import ArmKinematics
from fathom.tphsmm import quaternion as quat

REACHABLE, NEAR_LIMIT, UNREACHABLE = "reachable", "near_limit", "unreachable"
_RANK = {REACHABLE: 0, NEAR_LIMIT: 1, UNREACHABLE: 2}

#: seeds beside the arm's present joints: the retracted home, its elbow-up and flipped-wrist
#: twins (the same tool pose by j4 + pi, -j5, j6 + pi), and a stretched arm
SEEDS = np.array([
    [0.0, -1.2, 2.4, 0.0, -1.2, 0.0],
    [0.0, -1.2, 2.4, 3.0, 1.2, -3.0],
    [0.0, 0.6, -1.2, 0.0, 0.6, 0.0],
    [0.0, 0.0, 0.3, 0.0, -0.3, 0.0],
])


class ReachConfig(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    pos_tol_m: float = Field(default=0.008, gt=0.0, description="the grasp and the turn are reached within this (m; inside the arm's grasp capture, 1 cm)")
    rot_tol_deg: float = Field(default=4.0, gt=0.0, description="... and this (degrees; the capture: 5)")
    approach_pos_tol_m: float = Field(default=0.03, gt=0.0, description="the approach, a way point, within this (m)")
    approach_rot_tol_deg: float = Field(default=10.0, gt=0.0, description="... and this (degrees)")
    limit_margin_rad: float = Field(default=0.1, ge=0.0, description="reached with margin: every joint this far off its limits")
    min_manipulability: float = Field(default=0.001, ge=0.0, description="... and sqrt(det(J W J^T)) at least this (rotation weighted 0.3 m/rad)")
    approach_min_m: float = Field(default=0.05, gt=0.0, description="the approach: the last model state at least this far before the grasp")
    turn_deg: float = Field(default=90.0, gt=0.0, le=180.0, description="the turn's end: the grasp turned this much about the valve's axis")
    turn_steps: int = Field(default=2, ge=1, le=12, description="the turn solved in this many steps from the grasp")
    base_radius_m: float = Field(default=0.15, gt=0.0, description="a valve closer than this to the arm's base is inside it: a bad scene")
    try_flip: bool = Field(default=True, description="also try the grasp from the handle's other side")
    # the arm's own target limits (its ArmConfig.workspace_*): a tool target outside them is
    # clamped by the arm, so a key pose there is out of reach whatever the joints could do
    workspace_min: tuple[float, float, float] | None = Field(default=None, description="target box, world (m); None: no box")
    workspace_max: tuple[float, float, float] | None = None
    workspace_center: tuple[float, float, float] | None = Field(default=None, description="the reach shell's centre; None: no shell")
    workspace_radius: tuple[float, float] = (0.0, math.inf)
    workspace_margin_m: float = Field(default=0.01, ge=0.0, description="reached with margin: this far inside the target shell")


@dataclass(frozen=True)
class KeyResult:
    name: str  # approach | grasp | turn_end
    pose: np.ndarray  # world
    ik: IKResult
    verdict: str


@dataclass(frozen=True)
class ReachReport:
    verdict: str  # reachable | near_limit | unreachable | bad_scene
    text: str  # plain words with numbers
    flip: bool = False  # the grasp from the handle's other side is the one that works
    failing: str | None = None  # the key pose that fails (or the one nearest a limit)
    pose: np.ndarray | None = None  # that pose, world
    miss_m: float = 0.0
    miss_rad: float = 0.0
    limit_margin_rad: float = math.inf
    manipulability: float = math.inf
    keys: list[KeyResult] = field(default_factory=list)
    elapsed_ms: float = 0.0
    variants: dict = field(default_factory=dict)  # verdict per tried side: {"as_is": ..., "flipped": ...}


def key_poses(planner_mu: np.ndarray, valve_pose: np.ndarray, config: ReachConfig) -> list[tuple[str, np.ndarray]]:
    """(name, world pose) of the approach, the grasp and the turn's end, from the model's state
    means in the robot's frames (``planner.mu``, (K, 7)) and the valve's pose."""
    mu = np.asarray(planner_mu, dtype=float)
    grasp = mu[-1].copy()
    grasp[3:] = quat.normalize(grasp[3:])
    approach = None
    for k in range(len(mu) - 2, -1, -1):
        if np.linalg.norm(mu[k, :3] - grasp[:3]) >= config.approach_min_m:
            approach = mu[k].copy()
            break
    out = []
    if approach is not None:
        approach[3:] = quat.normalize(approach[3:])
        out.append(("approach", approach))
    out.append(("grasp", grasp))
    out.append(("turn_end", turn_about_valve(grasp, valve_pose, math.radians(config.turn_deg))))
    return out


def turn_about_valve(pose: np.ndarray, valve_pose: np.ndarray, angle: float) -> np.ndarray:
    """``pose`` turned by ``angle`` about the valve's axis (its z, through its origin)."""
    axis = quat.to_rotation_matrix(quat.normalize(valve_pose[3:]))[:, 2]
    r = quat.from_axis_angle(axis, angle)
    R = quat.to_rotation_matrix(r)
    p = valve_pose[:3] + R @ (pose[:3] - valve_pose[:3])
    return np.concatenate([p, quat.normalize(quat.mul(r, pose[3:]))])


class ReachChecker:
    """Checks key poses with the arm's kinematics; one per engine (it keeps a workspace)."""

    def __init__(self, kinematics: ArmKinematics | None = None, config: ReachConfig | None = None):
        self.kin = kinematics or ArmKinematics.from_mjcf()
        self.config = config or ReachConfig()
        self._data = self.kin.data()

    # ------------------------------------------------------------------ input checks
    def scene_problem(self, valve_pose) -> str | None:
        """Why a perceived valve pose cannot be used, or None."""
        v = np.asarray(valve_pose, dtype=float)
        if v.shape != (7,) or not np.all(np.isfinite(v)):
            return "the perceived valve pose is not 7 finite numbers"
        n = float(np.linalg.norm(v[3:]))
        if not 0.5 < n < 1.5:
            return f"the perceived valve orientation is not a rotation (quaternion norm {n:.3g})"
        d = float(np.linalg.norm(v[:3] - self.kin.base_pose[:3]))
        if d < self.config.base_radius_m:
            return f"the perceived valve is {100 * d:.1f} cm from the arm's base: inside it"
        return None

    # ------------------------------------------------------------------ the check
    def check(self, planner_mu, valve_pose, q_now=None) -> ReachReport:
        t0 = time.perf_counter()
        valve_pose = np.asarray(valve_pose, dtype=float)
        problem = self.scene_problem(valve_pose)
        mu = np.asarray(planner_mu, dtype=float)
        if problem is None and (mu.ndim != 2 or mu.shape[1] != 7 or not np.all(np.isfinite(mu))):
            problem = "the model's poses in the robot's frames are not finite"
        if problem is not None:
            return ReachReport("bad_scene", problem, elapsed_ms=1e3 * (time.perf_counter() - t0))
        valve_pose = np.concatenate([valve_pose[:3], quat.normalize(valve_pose[3:])])
        keys = key_poses(mu, valve_pose, self.config)
        seeds = list(SEEDS) if q_now is None else [np.asarray(q_now, dtype=float), *SEEDS]
        as_is = self._chain(keys, seeds)
        variants = {"as_is": as_is}
        best, flip = as_is, False
        if self.config.try_flip and _verdict_of(as_is) != REACHABLE and self._seeds_can_help(as_is):
            flipped = self._chain([(n, turn_about_valve(p, valve_pose, math.pi)) for n, p in keys], seeds)
            variants["flipped"] = flipped
            if _better(flipped, as_is):
                best, flip = flipped, True
        report = self._report(best, flip, valve_pose)
        return ReachReport(**{**report.__dict__, "elapsed_ms": 1e3 * (time.perf_counter() - t0),
                              "variants": {k: _verdict_of(v) for k, v in variants.items()}})

    def _chain(self, keys, seeds) -> list[KeyResult]:
        """Solve the key poses in order, each from the one before; the first from each seed
        until one goes through the whole chain with margin (the best chain otherwise)."""
        best = None
        for seed in seeds:
            chain = self._chain_from(keys, seed)
            if best is None or _score(chain) < _score(best):
                best = chain
            if _verdict_of(best) == REACHABLE or not self._seeds_can_help(best):
                break
        return best

    def _seeds_can_help(self, chain: list[KeyResult]) -> bool:
        """False where no other joint configuration (or side of the handle) can do better: a
        key pose whose wrist centre is beyond the shoulder's reach, or one reached only near a
        singularity with every joint off its limits (the pose, not the configuration, is it)."""
        c = self.config
        for k in chain:
            tol = self._tol(k.name)[0]
            if k.verdict == UNREACHABLE and (self.kin.wrist_out_of_reach(k.pose) > tol or self.workspace_miss(k.pose[:3]) > tol):
                return False
        near = [k for k in chain if k.verdict == NEAR_LIMIT]
        if near and _verdict_of(chain) == NEAR_LIMIT and all(k.ik.limit_margin_rad >= c.limit_margin_rad for k in near):
            return False
        return True

    def workspace_miss(self, p) -> float:
        """How far (m) a tool position lies outside the arm's target box and shell (<= 0:
        inside, by that much from the nearest face)."""
        c = self.config
        p = np.asarray(p, dtype=float)
        miss = -math.inf
        if c.workspace_min is not None and c.workspace_max is not None:
            lo, hi = np.asarray(c.workspace_min), np.asarray(c.workspace_max)
            miss = max(miss, float(np.max(np.maximum(lo - p, p - hi))))
        if c.workspace_center is not None:
            r = float(np.linalg.norm(p - np.asarray(c.workspace_center)))
            miss = max(miss, r - c.workspace_radius[1], c.workspace_radius[0] - r)
        return miss

    def _chain_from(self, keys, seed) -> list[KeyResult]:
        c = self.config
        q = seed
        out = []
        for name, pose in keys:
            outside = self.workspace_miss(pose[:3])
            if outside > self._tol(name)[0]:  # the arm clamps such a target: no joints can help
                r = IKResult(np.asarray(q, dtype=float), outside, 0.0, 0, 0.0, 0, 0.0)
                out.append(KeyResult(name, pose, r, UNREACHABLE))
                continue  # the next key poses' misses too (the grasp's is the task's)
            if name == "turn_end":  # the turn in steps from the grasp: the way the arm goes
                grasp = out[-1].pose if out and out[-1].name == "grasp" else pose
                r = None
                for s in range(1, c.turn_steps + 1):
                    frac = s / c.turn_steps
                    step_pose = _slerp_pose(grasp, pose, frac)
                    r = solve(self.kin, step_pose, q, self._data)
                    if not r.reached(*self._tol(name)):
                        break
                    q = r.q
            else:
                r = solve(self.kin, pose, q, self._data)
                q = r.q
            verdict = self._verdict(r, name)
            if verdict == REACHABLE and outside > -c.workspace_margin_m:
                verdict = NEAR_LIMIT  # at the edge of the arm's target shell
            out.append(KeyResult(name, pose, r, verdict))
            if out[-1].verdict == UNREACHABLE and outside <= self._tol(name)[0]:
                break  # the later poses depend on this one
        return out

    def _tol(self, name: str) -> tuple[float, float]:
        """(m, rad) within which a key pose counts as reached."""
        c = self.config
        if name == "approach":
            return c.approach_pos_tol_m, math.radians(c.approach_rot_tol_deg)
        return c.pos_tol_m, math.radians(c.rot_tol_deg)

    def _verdict(self, r: IKResult, name: str = "grasp") -> str:
        c = self.config
        if not r.reached(*self._tol(name)):
            return UNREACHABLE
        if r.limit_margin_rad < c.limit_margin_rad or r.manipulability < c.min_manipulability:
            return NEAR_LIMIT
        return REACHABLE

    def _report(self, chain: list[KeyResult], flip: bool, valve_pose) -> ReachReport:
        verdict = _verdict_of(chain)
        side = " (grasped from the handle's other side)" if flip else ""
        dist = float(np.linalg.norm(valve_pose[:3] - self.kin.shoulder))
        if verdict == UNREACHABLE:
            k = max((k for k in chain if k.verdict == UNREACHABLE), key=lambda k: k.ik.pos_error_m + 0.3 * k.ik.rot_error_rad)
            miss_m, miss_rad = k.ik.pos_error_m, k.ik.rot_error_rad
            shell = self.config.workspace_radius[1] if self.config.workspace_center is not None else self.kin.reach_m
            outside = self.workspace_miss(k.pose[:3]) > self._tol(k.name)[0]
            where = "outside the arm's workspace" if outside else "out of the arm's reach"
            text = (f"unreachable: the {k.name.replace('_', ' ')} is {where} by {100 * miss_m:.1f} cm / "
                    f"{math.degrees(miss_rad):.1f} deg (valve {dist:.2f} m from the shoulder, reach {min(shell, self.kin.reach_m):.2f} m){side}")
            return ReachReport(UNREACHABLE, text, flip, k.name, k.pose, miss_m, miss_rad,
                               k.ik.limit_margin_rad, k.ik.manipulability, chain)
        k = min(chain, key=lambda k: (k.ik.limit_margin_rad, k.ik.manipulability))
        margin = min(k.ik.limit_margin_rad for k in chain)
        manip = min(k.ik.manipulability for k in chain)
        if verdict == NEAR_LIMIT:
            near = next(k for k in chain if k.verdict == NEAR_LIMIT)
            inside = -self.workspace_miss(near.pose[:3])
            why = (f"joint j{near.ik.limit_joint + 1} {math.degrees(near.ik.limit_margin_rad):.1f} deg from its limit"
                   if near.ik.limit_margin_rad < self.config.limit_margin_rad else
                   f"the arm near a singularity (manipulability {near.ik.manipulability:.4f})"
                   if near.ik.manipulability < self.config.min_manipulability else
                   f"{100 * inside:.1f} cm inside the edge of the arm's workspace")
            text = f"reachable only near a limit: the {near.name.replace('_', ' ')} has {why}{side}"
            return ReachReport(NEAR_LIMIT, text, flip, near.name, near.pose, 0.0, 0.0, margin, manip, chain)
        text = (f"reachable: every key pose with margin (joints >= {math.degrees(margin):.0f} deg off their limits, "
                f"manipulability >= {manip:.3f}){side}")
        return ReachReport(REACHABLE, text, flip, k.name, None, 0.0, 0.0, margin, manip, chain)


def _slerp_pose(a: np.ndarray, b: np.ndarray, s: float) -> np.ndarray:
    qa, qb = a[3:], quat.align_hemisphere(b[3:], a[3:])
    rel = quat.mul(qb, quat.conj(qa))
    q = quat.mul(quat.exp(s * quat.log(rel)), qa)
    return np.concatenate([(1 - s) * a[:3] + s * b[:3], quat.normalize(q)])


def _verdict_of(chain: list[KeyResult]) -> str:
    if any(k.verdict == UNREACHABLE for k in chain) or not chain:
        return UNREACHABLE
    return NEAR_LIMIT if any(k.verdict == NEAR_LIMIT for k in chain) else REACHABLE


def _score(chain: list[KeyResult]):
    """Order chains: fewer failures, then further along, smaller miss, more margin."""
    v = _verdict_of(chain)
    last = chain[-1].ik
    miss = last.pos_error_m + 0.3 * last.rot_error_rad if v == UNREACHABLE else 0.0
    margin = min(k.ik.limit_margin_rad for k in chain)
    return (_RANK[v], -len(chain), miss, -margin)


def _better(a: list[KeyResult], b: list[KeyResult]) -> bool:
    return _score(a) < _score(b)


__all__ = ["ReachChecker", "ReachConfig", "ReachReport", "KeyResult", "key_poses", "turn_about_valve", "turn_room", "grasp_error",
           "REACHABLE", "NEAR_LIMIT", "UNREACHABLE"]


def turn_room(kin: ArmKinematics, q, valve_pose, turn_rad: float, margin_rad: float = 0.05, data=None) -> dict | None:
    """Whether the arm, holding the handle in joint configuration ``q``, can turn it by
    ``turn_rad`` about the valve's axis with its last joint (the wrist roll, the way a Cartesian
    impedance turns it), or after regrasping from the handle's other side (the roll half a turn
    away, the way that stays inside the limits). None where the last joint's axis is not along
    the valve's (the turn is not a roll). Else ``{"as_is": bool, "flip": +pi | -pi | None,
    "end_rad": the roll at the turn's end as is}``: ``flip`` is the turn of the valve frame about
    its axis that brings the roll to the side with room, None where neither side has it."""
    import pinocchio as pin

    data = data or kin.data()
    q = np.asarray(q, dtype=float)
    J = pin.computeFrameJacobian(kin.model, data, q, kin.tool_id, pin.LOCAL_WORLD_ALIGNED)
    axis = quat.to_rotation_matrix(quat.normalize(np.asarray(valve_pose[3:], dtype=float)))[:, 2]
    s = float(J[3:, -1] @ axis)  # the valve axis's rotation per unit of the last joint
    if abs(s) < 0.7:
        return None
    lo, hi = kin.lower[-1] + margin_rad, kin.upper[-1] - margin_rad
    end = q[-1] + turn_rad / s
    out = {"as_is": bool(lo <= end <= hi), "flip": None, "end_rad": float(end), "roll_rad": float(q[-1])}
    for alpha in (math.pi, -math.pi):
        start = q[-1] + alpha / s
        if lo <= start <= hi and lo <= start + turn_rad / s <= hi:
            out["flip"] = alpha
            break
    return out


def grasp_error(tool_pose, grasp_pose, valve_pose) -> tuple[float, float]:
    """(position error m, orientation error deg) of a tool pose against a grasp of the handle,
    from whichever side of the bar is nearer (the handle is the same after half a turn about
    the valve's axis)."""
    tool, grasp = np.asarray(tool_pose, dtype=float), np.asarray(grasp_pose, dtype=float)
    other = turn_about_valve(grasp, np.asarray(valve_pose, dtype=float), math.pi)
    rot = min(float(quat.angle_between(tool[3:], grasp[3:])), float(quat.angle_between(tool[3:], other[3:])))
    return float(np.linalg.norm(tool[:3] - grasp[:3])), math.degrees(rot)
