"""LQT gains (per unit mass, on [p, q] coordinates) -> arm impedance (N/m, N m/rad) (Sect. 3.4).

The plan's gains act on the 7 pose coordinates; the arm's law (Eqs. 9-10) wants 6x6 matrices on
[position, rotation vector]. With dq ~= J(q) dtheta (J the 4x3 tangent Jacobian), a quadratic
form on dq becomes J^T K J on dtheta. Then a virtual mass / inertia turns accelerations into
forces, and eigenvalues are clipped to what the arm is configured to take.
"""

from __future__ import annotations

import numpy as np

from fathom.tphsmm import quaternion as quat


def _clip_spd(M: np.ndarray, lo: float, hi: float) -> np.ndarray:
    S = 0.5 * (M + M.T)
    w, v = np.linalg.eigh(S)
    return (v * np.clip(w, lo, hi)) @ v.T


def position_impedance(gain7: np.ndarray, mass: float, lo, hi) -> np.ndarray:
    """The position block of :func:`to_impedance` (it does not depend on the orientation)."""
    return _clip_spd(mass * gain7[:3, :3], lo[0], hi[0])


def to_impedance(gain7: np.ndarray, q: np.ndarray, mass: float, inertia: float, lo, hi, position=None) -> np.ndarray:
    """7x7 gain at orientation q -> 6x6 block-diagonal impedance, clipped per block.
    ``position``: the block :func:`position_impedance` gives for this gain, if already known."""
    J = quat.tangent_jacobian(q)
    out = np.zeros((6, 6))
    out[:3, :3] = position_impedance(gain7, mass, lo, hi) if position is None else position
    out[3:, 3:] = _clip_spd(inertia * (J.T @ gain7[3:, 3:] @ J), lo[1], hi[1])
    return out


def angular_velocity(q: np.ndarray, dq: np.ndarray) -> np.ndarray:
    """World angular velocity from a quaternion rate: omega = 2 (dq * conj(q)) vector part."""
    return 2.0 * quat.mul(dq, quat.conj(q))[1:]


def quaternion_rate(q: np.ndarray, omega: np.ndarray) -> np.ndarray:
    """dq = 0.5 [0, omega] * q (world angular velocity)."""
    return 0.5 * quat.mul(np.concatenate([[0.0], omega]), q)
