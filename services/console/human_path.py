"""A person's valve task as the console's page would see it (pure, seeded): the tool poses of
a hand, to replay through the page in Chromium (``fathom bench console --path``).

Unlike the scripted operator's smooth reach, it has what a person's input has: reaches at
several speeds (minimum-jerk strokes of 0.2 to 1.6 s), hesitations (0.3 to 1.2 s still),
corrections (each reach overshoots its target by 5 to 25 mm, then comes back), fine
millimetre nudges near the handle, physiological tremor (8 to 12 Hz, about 0.4 mm) over a
slow drift of the hand (0.3 to 1 Hz, about 1 mm), and a turn of the valve in bursts with
pauses between them. Sampled at 60 Hz (a browser's pointer events).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from fathom import scene
from fathom.scene import HOME_TOOL_POSE
from fathom.tphsmm import quaternion as quat

RATE_HZ = 60.0


def minimum_jerk(s):
    s = np.clip(s, 0.0, 1.0)
    return s * s * s * (10.0 + s * (6.0 * s - 15.0))


def _stroke(t, p0, p1, q0, q1, duration):
    u = minimum_jerk(np.clip(t / duration, 0.0, 1.0))
    p = p0 + (p1 - p0) * u[:, None]
    r = quat.log(quat.mul(q1, quat.conj(q0)))
    q = quat.normalize(quat.mul(quat.exp(u[:, None] * r[None]), q0))
    return np.concatenate([p, q], axis=1)


def human_path(valve_pose, *, seed: int = 7, start_pose=HOME_TOOL_POSE, turn_deg: float = 100.0) -> tuple[np.ndarray, np.ndarray]:
    """(t (n,), poses (n, 7)) of one performance: reach, corrections, nudges, grasp, turn."""
    rng = np.random.default_rng(seed)
    valve = np.asarray(valve_pose, dtype=float)
    start = np.asarray(start_pose, dtype=float)
    pre = scene.pregrasp_pose(valve, rng.uniform(0.05, 0.08))
    grasp = scene.grasp_pose(valve)
    q_grasp = quat.align_hemisphere(grasp[3:], start[3:])
    dt = 1.0 / RATE_HZ
    pieces: list[np.ndarray] = []
    pose = start.copy()

    def hold(seconds):
        n = max(1, int(round(seconds * RATE_HZ)))
        pieces.append(np.repeat(pose[None], n, axis=0))

    def move(target_p, target_q, seconds):
        nonlocal pose
        n = max(2, int(round(seconds * RATE_HZ)))
        q1 = quat.align_hemisphere(target_q, pose[3:])
        seg = _stroke(np.arange(1, n + 1) * dt, pose[:3], np.asarray(target_p, dtype=float), pose[3:], q1, seconds)
        pieces.append(seg)
        pose = seg[-1].copy()

    hold(rng.uniform(0.4, 0.8))
    # the reach in strokes of several speeds, each overshooting and corrected
    via = start[:3] + (pre[:3] - start[:3]) * rng.uniform(0.35, 0.55) + rng.normal(0.0, 0.02, 3)
    for target, seconds in ((via, rng.uniform(0.9, 1.6)), (pre[:3], rng.uniform(0.5, 0.9))):
        direction = target - pose[:3]
        overshoot = target + direction / max(np.linalg.norm(direction), 1e-9) * rng.uniform(0.005, 0.025)
        q_mid = quat.mul(quat.exp(0.5 * quat.log(quat.mul(q_grasp, quat.conj(pose[3:])))), pose[3:])
        move(overshoot, q_mid if target is via else q_grasp, seconds)
        hold(rng.uniform(0.1, 0.3))
        move(target, pose[3:], rng.uniform(0.2, 0.45))  # the correction
        hold(rng.uniform(0.3, 1.2))  # a hesitation
    # in to the handle: a quick stroke that stops short, then millimetre nudges
    move(grasp[:3] + (pre[:3] - grasp[:3]) * 0.25, q_grasp, rng.uniform(0.6, 1.0))
    for _ in range(int(rng.integers(3, 6))):
        hold(rng.uniform(0.15, 0.5))
        move(pose[:3] + (grasp[:3] - pose[:3]) * 0.5 + rng.normal(0.0, 0.0008, 3), q_grasp, 0.2)
    move(grasp[:3], q_grasp, 0.2)
    hold(rng.uniform(0.8, 1.2))  # the grasp
    # the turn about the valve axis, in bursts of several speeds
    axis = quat.to_rotation_matrix(valve[3:])[:, 2]
    remaining = np.radians(turn_deg)
    q_turn = pose[3:].copy()
    while remaining > 1e-6:
        step = min(remaining, np.radians(rng.uniform(20.0, 45.0)))
        remaining -= step
        q_turn = quat.mul(quat.from_axis_angle(axis, step), q_turn)
        move(grasp[:3], q_turn, rng.uniform(0.4, 1.1))
        hold(rng.uniform(0.2, 0.7))
    hold(1.0)
    poses = np.concatenate(pieces)
    t = np.arange(len(poses)) * dt
    # the hand: tremor (8-12 Hz) and a slow drift on the position, fading at the handle, where
    # the gripper holds it; a little rotational tremor throughout
    at_handle = np.linalg.norm(poses[:, :3] - grasp[:3], axis=1) < 0.004
    fade = np.where(at_handle, 0.25, 1.0)
    noise = np.zeros((len(t), 3))
    for f_lo, f_hi, amp in ((8.0, 12.0, 0.0004), (0.3, 1.0, 0.001)):
        for axis_i in range(3):
            f, ph = rng.uniform(f_lo, f_hi), rng.uniform(0.0, 2.0 * np.pi)
            noise[:, axis_i] += amp * np.sin(2.0 * np.pi * f * t + ph) * rng.uniform(0.6, 1.0)
    poses[:, :3] += noise * fade[:, None]
    wobble = np.column_stack([np.radians(0.15) * np.sin(2.0 * np.pi * rng.uniform(8.0, 12.0) * t + rng.uniform(0, 6.28))
                              for _ in range(3)])
    poses[:, 3:] = quat.normalize(quat.mul(quat.exp(0.5 * wobble), poses[:, 3:]))
    return t, poses


def save_path(path: Path, t, poses, *, seed: int, valve) -> Path:
    """The path as a small JSON file (0.1 mm, 1e-5 quaternion steps)."""
    doc = {"what": "a person's valve task at the console's page (fathom.services.console.human_path)", "seed": seed,
           "rate_hz": RATE_HZ, "valve": [round(float(v), 6) for v in valve],
           "t": [round(float(v), 4) for v in t],
           "pose": [[round(float(v), 4) for v in p[:3]] + [round(float(v), 5) for v in p[3:]] for p in poses]}
    Path(path).write_text(json.dumps(doc, separators=(",", ":")))
    return Path(path)


def load_path(path: Path) -> tuple[np.ndarray, np.ndarray]:
    doc = json.loads(Path(path).read_text())
    t, poses = np.asarray(doc["t"], dtype=float), np.asarray(doc["pose"], dtype=float)
    if t.ndim != 1 or poses.shape != (len(t), 7) or not np.all(np.diff(t) > 0):
        raise ValueError(f"{path}: expected increasing times and one 7-number pose each")
    poses[:, 3:] /= np.linalg.norm(poses[:, 3:], axis=1, keepdims=True)
    return t, poses


PATHS_DIR = Path(__file__).resolve().parent / "paths"
