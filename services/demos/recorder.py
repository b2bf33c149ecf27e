"""Record valve-reaching demonstrations in the MuJoCo scene and save them as a dataset file.

Each demonstration: a random valve pose (and a jittered start configuration), a scripted expert
(expert.py) streaming impedance targets at 500 Hz into the arm core, and the tool pose the arm
actually achieved, sampled every ``dt``. The dataset file (npz, loads with allow_pickle=False):

    x            (M, T, 7)  tool poses [x y z qw qx qy qz], hemisphere-consistent quaternions
    frame_poses  (M, P, 7)  task frames per demonstration (constant over it)
    frame_names  (P,)       ["base", "valve"]
    dt           ()         sample period (s)
    seed         ()         the seed the dataset was drawn with
    meta         ()         JSON: task, scene, grasp frame, per-demo styles and end errors
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np

from fathom import scene
from fathom.services.arm.api import ArmCore, Target
from fathom.tphsmm import quaternion as Q

from .expert import draw_style, reference, reference_twist

FRAME_NAMES = ("base", "valve")
FORMAT = "fathom-demos/1"
EXPERT_STIFFNESS = np.diag([800.0, 800.0, 800.0, 50.0, 50.0, 50.0])
EXPERT_DAMPING = np.diag([90.0, 90.0, 90.0, 4.0, 4.0, 4.0])
TARGET_PERIOD_STEPS = 2  # the expert streams targets at 500 Hz


class DatasetError(ValueError):
    """A demonstration dataset file that is missing, malformed or inconsistent."""


@dataclass(frozen=True)
class ValveRange:
    """Where demonstration valves are put: offsets from the default pose (m, rad)."""

    dx: float = 0.08
    dy: float = 0.20
    dz: float = 0.15
    yaw: float = math.radians(25)  # panel normal about world z
    pitch: float = math.radians(15)  # panel normal about world y
    roll: float = math.radians(30)  # handle about the valve axis


def sample_valve_pose(rng: np.random.Generator, span: ValveRange = ValveRange()) -> np.ndarray:
    """A random valve pose in front of the arm (uniform within ``span`` of the default)."""
    base = scene.DEFAULT_VALVE_POSE
    p = base[:3] + rng.uniform(-1, 1, 3) * np.array([span.dx, span.dy, span.dz])
    yaw, pitch, roll = rng.uniform(-1, 1, 3) * np.array([span.yaw, span.pitch, span.roll])
    q = Q.mul(Q.from_axis_angle(np.array([0.0, 0.0, 1.0]), yaw), Q.from_axis_angle(np.array([0.0, 1.0, 0.0]), pitch))
    q = Q.mul(Q.mul(q, base[3:]), Q.from_axis_angle(np.array([0.0, 0.0, 1.0]), roll))
    q = Q.normalize(q)
    return np.concatenate([p, q if q[0] >= 0 else -q])


def record_demo(valve_pose: np.ndarray, q0: np.ndarray, rng: np.random.Generator, T: int, dt: float,
                turn_deg: float = 0.0) -> tuple[np.ndarray, dict]:
    """One demonstration: (x (T, 7), info). With ``turn_deg`` the expert grasps and turns."""
    turning = turn_deg > 0
    core = ArmCore(valve_pose=valve_pose.tolist(), q0=q0.tolist(), grasp="auto" if turning else "off", target_timeout_s=0.05)
    every = int(round(dt / core.dt))
    if abs(every * core.dt - dt) > 1e-9 or every < 1:
        raise ValueError(f"dt={dt} must be a whole multiple of the control step {core.dt}")
    n_steps = T * every
    start = np.array(core.kinematics(core.mj_data.qpos[:6].copy())[0])
    # commanded a little past the end stop, so the valve seats at its quarter turn
    turn_rad = math.radians(turn_deg + 3.0) if turning else 0.0
    style = draw_style(rng, start, scene.pregrasp_pose(valve_pose, 0.11), max_motion_s=T * dt - 0.6, turn_rad=turn_rad)
    t = np.arange(n_steps) * core.dt
    ref = reference(style, start, valve_pose, t)
    twist = reference_twist(ref, core.dt)

    x = np.empty((T, 7))
    for k in range(n_steps):
        target = None
        if k % TARGET_PERIOD_STEPS == 0:
            target = Target.make(ref[k], twist[k], EXPERT_STIFFNESS, EXPERT_DAMPING, mode="direct")
        out = core.step(t[k], target)
        if k % every == 0:
            x[k // every] = out.tool_pose
    grasp = scene.grasp_pose(valve_pose, core.valve_angle if turning else 0.0)
    info = {
        "style": style.to_dict(),
        "q0": q0.tolist(),
        "valve_angle_deg": math.degrees(core.valve_angle),
        "end_pos_error_m": float(np.linalg.norm(x[-1, :3] - grasp[:3])),
        "end_rot_error_deg": math.degrees(float(Q.angle_between(x[-1, 3:], grasp[3:]))),
    }
    return x, info


def record_dataset(
    n: int = 8,
    seed: int = 0,
    T: int = 200,
    dt: float = 0.02,
    start_jitter: float = 0.1,
    span: ValveRange = ValveRange(),
    progress: Callable[[int, int, dict], None] | None = None,
    turn_deg: float = 0.0,
) -> dict:
    """Record ``n`` demonstrations; returns the dataset's arrays (see the module doc)."""
    if n < 1 or T < 2 or dt <= 0:
        raise ValueError(f"need n >= 1, T >= 2 and dt > 0, got n={n}, T={T}, dt={dt}")
    if start_jitter < 0:
        raise ValueError(f"start_jitter must be >= 0, got {start_jitter}")
    rng = np.random.default_rng(seed)
    xs, frames, infos = [], [], []
    for i in range(n):
        valve = sample_valve_pose(rng, span)
        q0 = scene.HOME_Q + rng.uniform(-start_jitter, start_jitter, 6)
        x, info = record_demo(valve, q0, rng, T, dt, turn_deg)
        info["valve_pose"] = valve.tolist()
        xs.append(x)
        frames.append(np.stack([scene.BASE_POSE, valve]))
        infos.append(info)
        if progress:
            progress(i + 1, n, info)
    x = np.stack(xs)
    # one hemisphere for the whole dataset: every demo starts on the side of the home
    # orientation's quaternion, then stays continuous in time
    ref = scene.grasp_pose(scene.DEFAULT_VALVE_POSE)[3:]
    for m in range(n):
        first = x[m, 0, 3:] if float(x[m, 0, 3:] @ ref) >= 0 else -x[m, 0, 3:]
        x[m, :, 3:] = Q.make_continuous(np.vstack([first, x[m, 1:, 3:]]))
    models = scene.models_dir()
    meta = {
        "format": FORMAT,
        "task": "valve_turn" if turn_deg > 0 else "valve_reach",
        "turn_deg": turn_deg,
        "n_demos": n,
        "T": T,
        "dt": dt,
        "seed": seed,
        "start_jitter_rad": start_jitter,
        "valve_range": span.__dict__,
        "pose_layout": ["x", "y", "z", "qw", "qx", "qy", "qz"],
        "frame_names": list(FRAME_NAMES),
        "grasp_in_valve": scene.GRASP_IN_VALVE.tolist(),
        "expert_stiffness_diag": np.diag(EXPERT_STIFFNESS).tolist(),
        "expert_damping_diag": np.diag(EXPERT_DAMPING).tolist(),
        "scene_sha256": {
            name: hashlib.sha256((models / name).read_bytes()).hexdigest() for name in ("rov_arm.xml", "valve_scene.xml")
        },
        "demos": infos,
    }
    return {
        "x": x,
        "frame_poses": np.stack(frames),
        "frame_names": np.array(FRAME_NAMES),
        "dt": np.float64(dt),
        "seed": np.int64(seed),
        "meta": np.array(json.dumps(meta, sort_keys=True)),
    }


def save_dataset(path: str | Path, data: dict) -> Path:
    """Write atomically (temp file + rename) so a crash never leaves half a dataset."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=path.name + ".", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as fh:
            np.savez_compressed(fh, **data)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes it private; a dataset is for sharing
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def load_dataset(path: str | Path) -> dict:
    """Read and check a dataset file; DatasetError names what is wrong."""
    path = Path(path)
    if not path.exists():
        raise DatasetError(f"dataset file not found: {path}")
    try:
        with np.load(path, allow_pickle=False) as z:
            data = {k: z[k] for k in z.files}
    except (OSError, ValueError) as exc:
        raise DatasetError(f"{path}: not a readable npz dataset ({exc})") from None
    missing = {"x", "frame_poses", "frame_names", "dt", "seed", "meta"} - set(data)
    if missing:
        raise DatasetError(f"{path}: missing arrays {sorted(missing)}")
    x, fp = data["x"], data["frame_poses"]
    if x.ndim != 3 or x.shape[2] != 7:
        raise DatasetError(f"{path}: x must be (M, T, 7), got {x.shape}")
    if fp.ndim != 3 or fp.shape[0] != x.shape[0] or fp.shape[2] != 7 or fp.shape[1] != len(data["frame_names"]):
        raise DatasetError(f"{path}: frame_poses {fp.shape} does not match x {x.shape} and frame_names {data['frame_names'].shape}")
    if not (np.all(np.isfinite(x)) and np.all(np.isfinite(fp))):
        raise DatasetError(f"{path}: non-finite values")
    try:
        data["meta"] = json.loads(str(data["meta"]))
    except json.JSONDecodeError as exc:
        raise DatasetError(f"{path}: meta is not JSON ({exc})") from None
    data["frame_names"] = [str(s) for s in data["frame_names"]]
    data["dt"] = float(data["dt"])
    data["seed"] = int(data["seed"])
    return data
