"""``fathom demos record --console``: demonstrations from a person at the operator station.

The same recording as ``fathom demos record`` (services/demos/recorder.py): a random valve pose
per demonstration, the MuJoCo arm tracking impedance targets at 500 Hz, the tool pose the arm
actually achieved sampled every ``dt``, the same dataset file. Only the expert differs: the
targets are the tool poses a person drags on the page (clamped and checked by
:class:`ConsoleCore`), and a demonstration lasts from the page's "record" to its "stop"; it is
resampled in time to T samples (the dataset's fixed length). Pure and clock-injected: the
shell steps it with its clock.
"""

from __future__ import annotations

import math

import numpy as np

from fathom import scene
from fathom.services.arm.api import ArmCore, Target
from fathom.services.demos.api import EXPERT_DAMPING, EXPERT_STIFFNESS, TARGET_PERIOD_STEPS, ValveRange, sample_valve_pose
from fathom.tphsmm import quaternion as Q

MIN_DEMO_S = 0.5


def resample(times: np.ndarray, poses: np.ndarray, T: int) -> np.ndarray:
    """(T, 7) poses at T evenly spaced times over the recording: positions linearly,
    quaternions componentwise on a continuous hemisphere, renormalized."""
    times = np.asarray(times, dtype=float)
    poses = np.asarray(poses, dtype=float).copy()
    poses[:, 3:] = Q.make_continuous(poses[:, 3:])
    grid = np.linspace(times[0], times[-1], T)
    out = np.stack([np.interp(grid, times, poses[:, i]) for i in range(7)], axis=1)
    out[:, 3:] /= np.linalg.norm(out[:, 3:], axis=1, keepdims=True)
    return out


class PersonDemoRecorder:
    def __init__(self, n: int, *, seed: int = 0, T: int = 200, dt: float = 0.02, turn: bool = False,
                 start_jitter: float = 0.1, span: ValveRange = ValveRange()):
        if n < 1 or T < 2 or dt <= 0:
            raise ValueError(f"need n >= 1, T >= 2 and dt > 0, got n={n}, T={T}, dt={dt}")
        self.n, self.T, self.dt, self.turn, self.span, self.start_jitter = n, T, dt, turn, span, start_jitter
        self.rng = np.random.default_rng(seed)
        self.seed = seed
        self.xs: list[np.ndarray] = []
        self.frames: list[np.ndarray] = []
        self.infos: list[dict] = []
        self.recording = False
        self._samples: list[tuple[float, np.ndarray]] = []
        self._t_rec = 0.0
        self.new_demo()

    @property
    def done(self) -> bool:
        return len(self.xs) >= self.n

    def new_demo(self) -> None:
        self.valve = sample_valve_pose(self.rng, self.span)
        self.q0 = scene.HOME_Q + self.rng.uniform(-self.start_jitter, self.start_jitter, 6)
        self.arm = ArmCore(valve_pose=self.valve.tolist(), q0=self.q0.tolist(), grasp="auto" if self.turn else "off",
                           target_timeout_s=0.05)
        self.every = int(round(self.dt / self.arm.dt))
        if abs(self.every * self.arm.dt - self.dt) > 1e-9 or self.every < 1:
            raise ValueError(f"dt={self.dt} must be a whole multiple of the control step {self.arm.dt}")
        self.sim_t = 0.0
        self.k = 0
        self.out = self.arm.step(0.0, None)
        self.recording = False
        self._samples = []

    def start(self) -> str:
        if self.done:
            return "all demonstrations are recorded"
        self.recording = True
        self._samples = []
        self._t_rec = self.sim_t
        return f"recording demonstration {len(self.xs) + 1}/{self.n}"

    def advance(self, t: float, pose: np.ndarray) -> None:
        """Step the arm up to time ``t`` (s since this demo began) tracking ``pose``."""
        target = Target.make(pose, None, EXPERT_STIFFNESS, EXPERT_DAMPING, mode="direct")
        while self.sim_t + self.arm.dt <= t:
            self.k += 1
            self.sim_t = self.k * self.arm.dt
            self.out = self.arm.step(self.sim_t, target if self.k % TARGET_PERIOD_STEPS == 0 else None)
            if self.recording and self.k % self.every == 0:
                self._samples.append((self.sim_t, np.asarray(self.out.tool_pose, dtype=float)))

    def stop(self) -> str:
        """End the running demonstration: keep it (resampled to T) and set up the next valve."""
        if not self.recording:
            return "not recording"
        self.recording = False
        if len(self._samples) < 2 or self._samples[-1][0] - self._samples[0][0] < MIN_DEMO_S:
            return f"too short (under {MIN_DEMO_S} s): not kept, record it again"
        times = np.array([t for t, _ in self._samples])
        x = resample(times, np.array([p for _, p in self._samples]), self.T)
        grasp = scene.grasp_pose(self.valve, self.out.valve_angle if self.turn else 0.0)
        info = {"source": "person at fathom console", "duration_s": float(times[-1] - times[0]), "q0": self.q0.tolist(),
                "valve_pose": self.valve.tolist(), "valve_angle_deg": math.degrees(self.out.valve_angle),
                "end_pos_error_m": float(np.linalg.norm(x[-1, :3] - grasp[:3])),
                "end_rot_error_deg": math.degrees(float(Q.angle_between(x[-1, 3:], grasp[3:]))),
                "style": {"onset_s": 0.0, "approach_s": float(times[-1] - times[0]), "pause_s": 0.0, "final_s": 0.0}}
        self.xs.append(x)
        self.frames.append(np.stack([scene.BASE_POSE, self.valve]))
        self.infos.append(info)
        kept = f"demonstration {len(self.xs)}/{self.n} kept ({info['duration_s']:.1f} s, ends {1000 * info['end_pos_error_m']:.0f} mm from the handle)"
        if not self.done:
            self.new_demo()
        return kept

    def dataset(self) -> dict:
        """The dataset arrays in the format of services/demos/recorder.py."""
        import json

        from fathom.services.demos.api import FORMAT, FRAME_NAMES

        if not self.xs:
            raise ValueError("no demonstration was recorded")
        x = np.stack(self.xs)
        ref = scene.grasp_pose(scene.DEFAULT_VALVE_POSE)[3:]
        for m in range(len(x)):  # one hemisphere for the whole dataset, as the scripted recorder
            first = x[m, 0, 3:] if float(x[m, 0, 3:] @ ref) >= 0 else -x[m, 0, 3:]
            x[m, :, 3:] = Q.make_continuous(np.vstack([first, x[m, 1:, 3:]]))
        meta = {"format": FORMAT, "task": "valve_turn" if self.turn else "valve_reach", "n_demos": len(x), "T": self.T,
                "dt": self.dt, "seed": self.seed, "source": "person at fathom console (time-resampled to T)",
                "valve_range": self.span.__dict__, "pose_layout": ["x", "y", "z", "qw", "qx", "qy", "qz"],
                "frame_names": list(FRAME_NAMES), "grasp_in_valve": scene.GRASP_IN_VALVE.tolist(),
                "expert_stiffness_diag": np.diag(EXPERT_STIFFNESS).tolist(), "expert_damping_diag": np.diag(EXPERT_DAMPING).tolist(),
                "demos": self.infos}
        return {"x": x, "frame_poses": np.stack(self.frames), "frame_names": np.array(FRAME_NAMES), "dt": np.float64(self.dt),
                "seed": np.int64(self.seed), "meta": np.array(json.dumps(meta, sort_keys=True))}
