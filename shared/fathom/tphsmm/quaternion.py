"""Unit quaternions (w, x, y, z) for orientation data (paper Sect. 3.1.1).

All functions accept a single quaternion (4,) or a batch (..., 4).
"""

from __future__ import annotations

import math

import numpy as np

_EPS = 1e-12


def normalize(q: np.ndarray) -> np.ndarray:
    q = np.asarray(q, dtype=float)
    if q.shape == (4,):  # one quaternion: plain floats avoid ~10 us of numpy calls
        w, x, y, z = q.tolist()
        n = math.sqrt(w * w + x * x + y * y + z * z)
        if n < _EPS:
            raise ValueError("quaternion of (near) zero norm cannot be normalized")
        return np.array([w / n, x / n, y / n, z / n])
    n = np.linalg.norm(q, axis=-1, keepdims=True)
    if np.any(n < _EPS):
        raise ValueError("quaternion of (near) zero norm cannot be normalized")
    return q / n


def conj(q: np.ndarray) -> np.ndarray:
    """Conjugate [v, -u] (the inverse of a unit quaternion)."""
    q = np.asarray(q, dtype=float)
    return q * np.array([1.0, -1.0, -1.0, -1.0])


def mul(q1: np.ndarray, q2: np.ndarray) -> np.ndarray:
    """Quaternion product q1 * q2 (Eq. 2), written out (np.cross is slow on small arrays)."""
    q1 = np.asarray(q1, dtype=float)
    q2 = np.asarray(q2, dtype=float)
    if q1.ndim == 1 and q2.ndim == 1:  # one pair: plain floats are ~20x faster than array ops
        w1, x1, y1, z1 = q1.tolist()
        w2, x2, y2, z2 = q2.tolist()
        return np.array([
            w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
        ])
    w1, x1, y1, z1 = q1[..., 0], q1[..., 1], q1[..., 2], q1[..., 3]
    w2, x2, y2, z2 = q2[..., 0], q2[..., 1], q2[..., 2], q2[..., 3]
    return np.stack(
        [
            w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
        ],
        axis=-1,
    )


def matrix(q: np.ndarray) -> np.ndarray:
    """Quaternion matrix E(q) with q * p = E(q) p (Eq. 3); orthogonal for unit q."""
    w, x, y, z = np.asarray(q, dtype=float)
    return np.array(
        [
            [w, -x, -y, -z],
            [x, w, -z, y],
            [y, z, w, -x],
            [z, -y, x, w],
        ]
    )


def log(q: np.ndarray) -> np.ndarray:
    """Log map of a unit quaternion to a 3-vector u*theta/2 (shortest arc: w >= 0 first)."""
    q = np.asarray(q, dtype=float)
    if q.shape == (4,):
        w, x, y, z = q.tolist()
        if w < 0.0:  # q and -q are the same rotation
            w, x, y, z = -w, -x, -y, -z
        s = math.sqrt(x * x + y * y + z * z)
        factor = math.atan2(s, min(w, 1.0)) / s if s > 1e-9 else 1.0
        return np.array([x * factor, y * factor, z * factor])
    q = np.where(q[..., :1] < 0.0, -q, q)  # q and -q are the same rotation
    w = np.clip(q[..., 0], -1.0, 1.0)
    u = q[..., 1:]
    s = np.linalg.norm(u, axis=-1)
    half = np.arctan2(s, w)
    # sinc-safe factor half/sin(half) with sin(half) = s
    factor = np.where(s > 1e-9, half / np.maximum(s, 1e-300), 1.0)
    return u * factor[..., None]


def exp(r: np.ndarray) -> np.ndarray:
    """Exp map of a 3-vector (u*theta/2) to a unit quaternion."""
    r = np.asarray(r, dtype=float)
    if r.shape == (3,):
        x, y, z = r.tolist()
        n = math.sqrt(x * x + y * y + z * z)
        factor = math.sin(n) / n if n > 1e-9 else 1.0
        return np.array([math.cos(n), x * factor, y * factor, z * factor])
    n = np.linalg.norm(r, axis=-1)
    factor = np.where(n > 1e-9, np.sin(n) / np.maximum(n, 1e-300), 1.0)
    return np.concatenate([np.cos(n)[..., None], r * factor[..., None]], axis=-1)


def rotation_error(q_desired: np.ndarray, q: np.ndarray) -> np.ndarray:
    """2 log(q_desired * conj(q)): the axis-angle error vector of Eq. 10 (world frame)."""
    return 2.0 * log(mul(q_desired, conj(q)))


def angle_between(q1: np.ndarray, q2: np.ndarray) -> np.ndarray:
    """Rotation angle (rad) from q1 to q2, sign-invariant."""
    d = np.abs(np.sum(normalize(q1) * normalize(q2), axis=-1))
    return 2.0 * np.arccos(np.clip(d, -1.0, 1.0))


def align_hemisphere(q: np.ndarray, reference: np.ndarray) -> np.ndarray:
    """Flip each quaternion of q onto the hemisphere of reference (q and -q are one rotation)."""
    q = np.asarray(q, dtype=float)
    s = np.sign(np.sum(q * reference, axis=-1, keepdims=True))
    return q * np.where(s == 0.0, 1.0, s)


def make_continuous(qs: np.ndarray) -> np.ndarray:
    """Sign-align a time series of quaternions so consecutive samples share a hemisphere."""
    qs = np.asarray(qs, dtype=float)
    if len(qs) < 2:
        return qs.copy()
    steps = np.sign(np.sum(qs[1:] * qs[:-1], axis=-1))
    steps[steps == 0] = 1.0
    signs = np.concatenate([[1.0], np.cumprod(steps)])
    return qs * signs[:, None]


def to_rotation_matrix(q: np.ndarray) -> np.ndarray:
    w, x, y, z = normalize(q)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def from_rotation_matrix(R: np.ndarray) -> np.ndarray:
    """Rotation matrix -> unit quaternion (w >= 0), Shepperd's method for stability."""
    R = np.asarray(R, dtype=float)
    tr = np.trace(R)
    if tr > 0:
        s = 2.0 * np.sqrt(tr + 1.0)
        q = [0.25 * s, (R[2, 1] - R[1, 2]) / s, (R[0, 2] - R[2, 0]) / s, (R[1, 0] - R[0, 1]) / s]
    elif R[0, 0] > R[1, 1] and R[0, 0] > R[2, 2]:
        s = 2.0 * np.sqrt(1.0 + R[0, 0] - R[1, 1] - R[2, 2])
        q = [(R[2, 1] - R[1, 2]) / s, 0.25 * s, (R[0, 1] + R[1, 0]) / s, (R[0, 2] + R[2, 0]) / s]
    elif R[1, 1] > R[2, 2]:
        s = 2.0 * np.sqrt(1.0 + R[1, 1] - R[0, 0] - R[2, 2])
        q = [(R[0, 2] - R[2, 0]) / s, (R[0, 1] + R[1, 0]) / s, 0.25 * s, (R[1, 2] + R[2, 1]) / s]
    else:
        s = 2.0 * np.sqrt(1.0 + R[2, 2] - R[0, 0] - R[1, 1])
        q = [(R[1, 0] - R[0, 1]) / s, (R[0, 2] + R[2, 0]) / s, (R[1, 2] + R[2, 1]) / s, 0.25 * s]
    q = normalize(np.array(q))
    return q if q[0] >= 0 else -q


def from_axis_angle(axis: np.ndarray, angle: float) -> np.ndarray:
    axis = np.asarray(axis, dtype=float)
    axis = axis / np.linalg.norm(axis)
    return np.concatenate([[np.cos(angle / 2.0)], np.sin(angle / 2.0) * axis])


def tangent_jacobian(q: np.ndarray) -> np.ndarray:
    """J (4x3) with dq ~= J @ dtheta for q' = exp(dtheta/2) * q (world-frame rotation vector).

    Used to turn stiffness on the quaternion coordinates into a rotational stiffness (Eq. 10).
    """
    w, x, y, z = np.asarray(q, dtype=float)
    # d(exp(r/2) * q)/dr at r=0 = 0.5 * [ -q_u^T ; w I - [q_u]x ]  (right factor of the product)
    return 0.5 * np.array(
        [
            [-x, -y, -z],
            [w, z, -y],
            [-z, w, x],
            [y, -x, w],
        ]
    )


def pose_compose(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a o b for 7-vector poses [p, q wxyz]: b expressed in a's frame, result in a's parent."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return np.concatenate([a[:3] + to_rotation_matrix(a[3:]) @ b[:3], normalize(mul(a[3:], b[3:]))])


def pose_inverse(a: np.ndarray) -> np.ndarray:
    """The pose b with a o b = identity."""
    a = np.asarray(a, dtype=float)
    qc = conj(normalize(a[3:]))
    return np.concatenate([-(to_rotation_matrix(qc) @ a[:3]), qc])
