"""Inverse kinematics with joint limits: damped least squares, projected onto the joint box.

    dq = J^T (J J^T + lambda^2 I)^-1 W e,    q <- clip(q + dq, lower, upper)

with e = [p* - p; log(R* R^T)] in world axes, W weighting radians as ``rot_weight`` metres.
Where the target is out of reach the iteration settles at a nearby reachable pose, and what is
left of e is by how much it misses (a local answer: the caller tries several seeds).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fathom.reach.kinematics import ArmKinematics


@dataclass(frozen=True)
class IKResult:
    q: np.ndarray
    pos_error_m: float
    rot_error_rad: float
    iterations: int
    limit_margin_rad: float  # the least distance of any joint to its limit
    limit_joint: int  # which joint that is
    manipulability: float  # sqrt(det(J J^T)) of the weighted 6x6 Jacobian

    def reached(self, pos_tol: float, rot_tol: float) -> bool:
        return self.pos_error_m <= pos_tol and self.rot_error_rad <= rot_tol


def _rotation_matrix(q: np.ndarray) -> np.ndarray:
    w, x, y, z = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def solve(kin: ArmKinematics, target, q0, data=None, *, rot_weight: float = 0.3, damping: float = 0.02,
          max_iter: int = 60, max_step: float = 0.4, pos_tol: float = 5e-4, rot_tol: float = 2e-3) -> IKResult:
    """IK of the tool to ``target`` (world pose) from ``q0``, within the joint limits."""
    import pinocchio as pin

    model = kin.model
    data = data or kin.data()
    target = np.asarray(target, dtype=float)
    p_t = target[:3]
    R_t = _rotation_matrix(target[3:] / np.linalg.norm(target[3:]))
    W = np.array([1.0, 1.0, 1.0, rot_weight, rot_weight, rot_weight])
    lam2 = damping * damping
    q = np.clip(np.asarray(q0, dtype=float), kin.lower, kin.upper)
    best = None
    it = 0
    for it in range(1, max_iter + 1):
        J = pin.computeFrameJacobian(model, data, q, kin.tool_id, pin.LOCAL_WORLD_ALIGNED)
        M = data.oMf[kin.tool_id]
        e_p = p_t - M.translation
        e_r = pin.log3(R_t @ M.rotation.T)
        err = float(np.sqrt(e_p @ e_p + rot_weight**2 * (e_r @ e_r)))
        if best is None or err < best[0] - 1e-9:
            best = (err, q.copy(), float(np.linalg.norm(e_p)), float(np.linalg.norm(e_r)), J.copy())
        elif it > 8 and err >= best[0] - 1e-7:
            break  # no more progress: settled (out of reach, or at a limit)
        if best[2] <= pos_tol and best[3] <= rot_tol:
            break
        Jw = J * W[:, None]
        e = np.concatenate([e_p, e_r]) * W
        dq = Jw.T @ np.linalg.solve(Jw @ Jw.T + lam2 * np.eye(6), e)
        n = float(np.linalg.norm(dq))
        if n > max_step:
            dq *= max_step / n
        q = np.clip(q + dq, kin.lower, kin.upper)
    _, q, pe, re, J = best
    margins = np.minimum(q - kin.lower, kin.upper - q)
    k = int(np.argmin(margins))
    Jw = J * W[:, None]
    manip = float(np.sqrt(max(np.linalg.det(Jw @ Jw.T), 0.0)))
    return IKResult(q, pe, re, it, float(margins[k]), k, manip)


__all__ = ["IKResult", "solve"]
