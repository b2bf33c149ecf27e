"""The simulated operator of the direct-teleoperation baseline (Sect. 5.4-5.5): move and wait.

Without a local model of the task, a person under a ~0.6 s round trip watches the (delayed)
video, makes a small move toward where the handle looks to be, waits until the picture shows
the arm has settled, and repeats. The video is stood in for by what it would show: the delayed
arm state and the valve pose estimated from the picture (with an estimation error). Pure and
clock-injected.
"""

from __future__ import annotations

import numpy as np

from fathom import scene
from fathom.tphsmm import quaternion as quat

from .script import minimum_jerk


class MoveAndWait:
    # Defaults: a cautious person on a delayed monocular wrist camera. Each move covers about
    # half of what remains (people undershoot when they cannot see depth well), at most 6 cm or
    # 12 degrees, over a second; the next one is decided about a second after the picture shows
    # the arm has stopped. Where the handle is, is read off the picture with ~1 cm of error.
    def __init__(self, robot_valve, start_pose, *, seed: int = 0, gain: float = 0.5, move_s: float = 1.0,
                 max_step_m: float = 0.06, max_step_deg: float = 12.0, settle_speed: float = 0.01,
                 pos_tol: float = 0.006, rot_tol_deg: float = 3.0, estimate_error_m: float = 0.01,
                 turn_step_deg: float = 30.0, turn_deg: float = 95.0, reaction_s: float = 1.0,
                 motor_noise: float = 0.2):
        self.rng = np.random.default_rng(seed)
        self.valve = np.asarray(robot_valve, dtype=float)
        self.estimate_error_m = estimate_error_m
        self.motor_noise = motor_noise
        self.goal = self._estimate(None)
        self.axis = quat.to_rotation_matrix(self.valve[3:])[:, 2]
        self.gain, self.move_s, self.reaction_s = gain, move_s, reaction_s
        self.max_step_m, self.max_step = max_step_m, np.radians(max_step_deg)
        self.settle_speed, self.pos_tol, self.rot_tol = settle_speed, pos_tol, np.radians(rot_tol_deg)
        self.turn_step, self.turn_total = np.radians(turn_step_deg), np.radians(turn_deg)
        self.command = np.asarray(start_pose, dtype=float)
        self.phase = "look"  # look -> move -> wait -> ... -> turn moves -> done
        self._from = self.command.copy()
        self._to = self.command.copy()
        self._t0 = 0.0
        self._t_end = 0.0
        self._seen: tuple[np.ndarray, bool, float] | None = None  # the latest picture: (tool pose, grasped, valve angle)
        self._rest_at: float | None = None  # when the picture first showed the arm at rest after the last move
        self._slow_before = False  # the previous picture since the move ended showed it at rest
        self.moves = 0
        self.directions: list[np.ndarray] = []

    def _estimate(self, tool_pose) -> np.ndarray:
        """Where the handle looks to be in the latest picture: the error scales with distance
        (a wrist camera judges depth better up close), at least 2 mm."""
        dist = 0.3 if tool_pose is None else float(np.linalg.norm(tool_pose[:3] - self.valve[:3]))
        sigma = max(0.002, self.estimate_error_m * dist / 0.3)
        seen = self.valve.copy()
        seen[:3] += self.rng.normal(0.0, sigma, 3)
        return scene.grasp_pose(seen)

    def on_feedback(self, now: float, tool_pose, tool_twist, grasped: bool, valve_angle: float) -> None:
        speed = float(np.linalg.norm(np.asarray(tool_twist[:3])))
        if now > self._t_end:  # pictures of the arm after the move was commanded to its end
            slow = speed < self.settle_speed
            if not slow:
                self._rest_at = None  # still (or again) moving
            elif self._slow_before and self._rest_at is None:
                self._rest_at = now  # two pictures in a row show it at rest
            self._slow_before = slow
        self._seen = (np.asarray(tool_pose, dtype=float), grasped, float(valve_angle))

    def _settled(self, now: float) -> bool:
        """reaction_s have passed since the (delayed) picture showed the arm at rest after the
        last move ended: the time to judge the picture and decide the next move."""
        return self._rest_at is not None and now >= self._rest_at + self.reaction_s

    def _started(self, now: float, duration: float) -> None:
        """A move (or a wait, with duration 0) begins now: watch for rest after it ends."""
        self._t0, self._t_end = now, now + duration
        self._rest_at, self._slow_before = None, False

    def _plan_move(self, now: float, target: np.ndarray) -> None:
        seen_pose = self._seen[0]
        err_p = target[:3] - seen_pose[:3]
        step_p = self.gain * err_p if np.linalg.norm(err_p) > 3 * self.pos_tol else err_p
        n = np.linalg.norm(step_p)
        if n > self.max_step_m:
            step_p *= self.max_step_m / n
            n = self.max_step_m
        # motor noise: a hand-made move is off by ~20 % of its length, sideways and along
        step_p = step_p + self.rng.normal(0.0, self.motor_noise * n, 3)
        r = quat.rotation_error(target[3:], quat.align_hemisphere(seen_pose[3:], target[3:]))
        step_r = self.gain * r if np.linalg.norm(r) > 3 * self.rot_tol else r
        a = np.linalg.norm(step_r)
        if a > self.max_step:
            step_r *= self.max_step / a
        self._from = self.command.copy()
        self._to = np.concatenate([self.command[:3] + step_p, quat.mul(quat.exp(step_r / 2), quat.align_hemisphere(self.command[3:], target[3:]))])
        if np.linalg.norm(step_p) > 1e-4:
            self.directions.append(step_p / np.linalg.norm(step_p))
        self._started(now, self.move_s)
        self.moves += 1
        self.phase = "move" if self.phase != "turn" else "turn-move"

    def step(self, now: float) -> np.ndarray:
        """The pose commanded to the robot now (sent unmapped: direct teleoperation)."""
        if self.phase in ("move", "turn-move"):
            u = minimum_jerk((now - self._t0) / self.move_s)
            r = quat.log(quat.mul(self._to[3:], quat.conj(self._from[3:])))
            self.command = np.concatenate([self._from[:3] + (self._to[:3] - self._from[:3]) * u, quat.mul(quat.exp(u * r), self._from[3:])])
            if now >= self._t_end:
                self.phase = "wait" if self.phase == "move" else "turn-wait"
            return self.command
        if self._seen is None:
            return self.command
        pose, grasped, angle = self._seen
        if self.phase == "done":
            return self.command
        if self.phase == "look" or (self.phase in ("wait", "turn-wait") and self._settled(now)):
            if angle >= self.turn_total - np.radians(6.0):
                self.phase = "done"
                return self.command
            if grasped:
                # turn in steps about the valve axis, watching the valve each time
                step = min(self.turn_step, self.turn_total - angle)
                self._from = self.command.copy()
                self._to = np.concatenate([self.command[:3], quat.mul(quat.from_axis_angle(self.axis, step), self.command[3:])])
                self._started(now, self.move_s * 1.5)
                self.moves += 1
                self.phase = "turn-move"
                return self.command
            self.goal = self._estimate(pose)
            close = np.linalg.norm(pose[:3] - self.goal[:3]) < self.pos_tol and quat.angle_between(pose[3:], self.goal[3:]) < self.rot_tol
            if close:
                self.phase = "wait"  # on the handle: the grasp closes by itself, keep still
                self._started(now, 0.0)
                return self.command
            self._plan_move(now, self.goal)
        return self.command

    def direction_changes(self) -> float:
        """Average change of direction between consecutive moves (rad), as in Fig. 11."""
        if len(self.directions) < 2:
            return 0.0
        d = np.array(self.directions)
        cos = np.clip(np.sum(d[1:] * d[:-1], axis=1), -1.0, 1.0)
        return float(np.mean(np.arccos(cos)))
