"""Perceived task frames: the true frame poses seen through a seeded noise + bias model.

Stands in for the ROV's perception of the valve (Sect. 5): a constant bias (calibration error)
plus fresh Gaussian noise on every sample. The arm base frame is known exactly (it is bolted to
the ROV), the valve frame is perceived.
"""

from __future__ import annotations

import numpy as np

from fathom.tphsmm import quaternion as quat


class FramePerception:
    def __init__(self, pos_std: float, rot_std: float, bias_pos, bias_rot, seed: int):
        self._pos_std = float(pos_std)
        self._rot_std = float(rot_std)
        # bias as a small rigid transform applied on the world side of the true pose
        self._bias_pos = np.asarray(bias_pos, dtype=float)
        self._bias_q = quat.exp(0.5 * np.asarray(bias_rot, dtype=float))
        self._rng = np.random.default_rng(seed)

    def perceive(self, true_pose: np.ndarray) -> np.ndarray:
        true_pose = np.asarray(true_pose, dtype=float)
        p = true_pose[:3] + self._bias_pos + self._rng.normal(0.0, self._pos_std, 3) if self._pos_std else true_pose[:3] + self._bias_pos
        dq = quat.exp(0.5 * self._rng.normal(0.0, self._rot_std, 3)) if self._rot_std else _IDENTITY
        # orientation error about the frame's own origin: q = dq * bias * q_true
        q = quat.normalize(quat.mul(quat.normalize(quat.mul(dq, self._bias_q)), true_pose[3:]))
        if q[0] < 0.0:
            q = -q
        return np.concatenate([p, q])


_IDENTITY = np.array([1.0, 0.0, 0.0, 0.0])
