"""Cartesian impedance law of the arm (paper Sect. 3.4).

    tau = J^T f + tau_G                                   (Eq. 8)
    f_p = K_p (x_hat - x) - K_v xdot                      (Eq. 9)
    f_o = K_o 2 log(q_hat * conj(q)) - K_w omega          (Eq. 10)

generalised to full 6x6 stiffness K and damping D (the LQT gains couple position and
orientation) with a feed-forward twist: f = K e + D (twist_hat - twist), e = [e_p; e_o].
Errors and the wrench are clamped in norm so a far target or a large gain can never make the
arm jump; each joint is braked beyond its speed limit and clamped to its torque limit.

This runs every control step of a simulator that must run 20x faster than real time, where
numpy's ~1 us per call on 3- to 12-vectors would dominate: the law is compiled with Numba
(cached on disk after the first run) and :func:`arm_torques` does the whole step between the
kinematics (Pinocchio) and the physics (MuJoCo) in one call.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit


@dataclass(frozen=True)
class WrenchLimits:
    max_pos_error: float  # m: a farther target is approached at this error
    max_rot_error: float  # rad
    max_force: float  # N
    max_moment: float  # N m


@njit(cache=True)
def _pose_error(x, y, z, qw, qx, qy, qz, ref, max_pos, max_rot, e):
    """e[:6] = [x_hat - x; 2 log(q_hat * conj(q))] (clamped); ref = [p_hat (3), q_hat wxyz (4), ...]."""
    ex, ey, ez = ref[0] - x, ref[1] - y, ref[2] - z
    n = math.sqrt(ex * ex + ey * ey + ez * ez)
    if n > max_pos:
        k = max_pos / n
        ex, ey, ez = ex * k, ey * k, ez * k
    aw, ax, ay, az = ref[3], ref[4], ref[5], ref[6]
    # q_hat * conj(q)
    w = aw * qw + ax * qx + ay * qy + az * qz
    rx = -aw * qx + ax * qw - ay * qz + az * qy
    ry = -aw * qy + ax * qz + ay * qw - az * qx
    rz = -aw * qz - ax * qy + ay * qx + az * qw
    if w < 0.0:  # hemisphere check: q and -q are one rotation, take the short way round
        w, rx, ry, rz = -w, -rx, -ry, -rz
    s = math.sqrt(rx * rx + ry * ry + rz * rz)
    r = 2.0 if s < 1e-12 else 2.0 * math.atan2(s, w) / s  # 2 log(.) = axis * angle
    ox, oy, oz = rx * r, ry * r, rz * r
    n = math.sqrt(ox * ox + oy * oy + oz * oz)
    if n > max_rot:
        k = max_rot / n
        ox, oy, oz = ox * k, oy * k, oz * k
    e[0], e[1], e[2], e[3], e[4], e[5] = ex, ey, ez, ox, oy, oz


@njit(cache=True)
def _wrench(e, KD, max_force, max_moment, f):
    """f = [K D] [e; twist_hat - twist] (Eqs. 9-10), force and moment clamped in norm."""
    for i in range(6):
        s = 0.0
        for j in range(12):
            s += KD[i, j] * e[j]
        f[i] = s
    nf = math.sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2])
    nm = math.sqrt(f[3] * f[3] + f[4] * f[4] + f[5] * f[5])
    if nf > max_force:
        k = max_force / nf
        f[0], f[1], f[2] = f[0] * k, f[1] * k, f[2] * k
    if nm > max_moment:
        k = max_moment / nm
        f[3], f[4], f[5] = f[3] * k, f[4] * k, f[5] * k


# arm_torques' constant parameters, one float64 vector (see kernel_params)
_LIM, _GAIN, _VMAX, _TMAX, _HANDLE_P, _HANDLE_A, _HANDLE_B, N_PARAMS = 0, 4, 5, 11, 17, 20, 24, 28
# arm_torques' outputs: tool pose [p, q wxyz], twist [v; w], joint torques, handle errors
POSE, TWIST, TAU, HANDLE_POS_ERR, HANDLE_ROT_ERR, N_OUT = 0, 7, 13, 19, 20, 21


def kernel_params(limits: WrenchLimits, speed_limit, torque_limit, brake_gain: float, handle_p, handle_A, handle_B) -> np.ndarray:
    """The constants of :func:`arm_torques`: wrench limits, per-joint speed and torque limits,
    the braking gain, and the handle's grasp pose (position, and quaternions A, B with the grasp
    orientation cos(a/2) A + sin(a/2) B at valve angle a)."""
    p = np.empty(N_PARAMS)
    p[_LIM:_GAIN] = limits.max_pos_error, limits.max_rot_error, limits.max_force, limits.max_moment
    p[_GAIN] = brake_gain
    p[_VMAX:_TMAX] = speed_limit
    p[_TMAX:_HANDLE_P] = torque_limit
    p[_HANDLE_P:_HANDLE_A] = handle_p
    p[_HANDLE_A:_HANDLE_B] = handle_A
    p[_HANDLE_B:] = handle_B
    return p


@njit(cache=True)
def arm_torques(xyzquat, J, dq, tau_g, ref, KD, params, valve_angle, latch, out):
    """One control step: from the tool placement (Pinocchio's [x y z qx qy qz qw]), the
    world-aligned Jacobian J (6, 6), joint speeds and gravity torques to the joint torques.

    ``ref`` (13,) = [p_hat, q_hat wxyz, twist_hat]; with ``latch`` it is first set to where the
    tool is now, at rest (a hold that never moves the arm). Writes ``out`` (N_OUT,): the tool
    pose (qw >= 0), its twist J dq, the torques (Eq. 8, braked and clamped) and the tool's
    position and rotation errors to the handle's grasp pose.
    """
    x, y, z = xyzquat[0], xyzquat[1], xyzquat[2]
    qx, qy, qz, qw = xyzquat[3], xyzquat[4], xyzquat[5], xyzquat[6]
    if qw < 0.0:
        qw, qx, qy, qz = -qw, -qx, -qy, -qz
    out[0], out[1], out[2], out[3], out[4], out[5], out[6] = x, y, z, qw, qx, qy, qz
    for i in range(6):
        s = 0.0
        for j in range(6):
            s += J[i, j] * dq[j]
        out[TWIST + i] = s
    if latch:
        for i in range(7):
            ref[i] = out[i]
        for i in range(7, 13):
            ref[i] = 0.0
    e = np.empty(12)
    _pose_error(x, y, z, qw, qx, qy, qz, ref, params[0], params[1], e)
    for i in range(6):
        e[6 + i] = ref[7 + i] - out[TWIST + i]
    f = np.empty(6)
    _wrench(e, KD, params[2], params[3], f)
    gain = params[_GAIN]
    for j in range(6):
        t = tau_g[j]  # tau = J^T f + tau_G (Eq. 8)
        for i in range(6):
            t += J[i, j] * f[i]
        v, v_max, t_max = dq[j], params[_VMAX + j], params[_TMAX + j]
        if v > v_max:
            t -= gain * (v - v_max)
        elif v < -v_max:
            t -= gain * (v + v_max)
        out[TAU + j] = t_max if t > t_max else (-t_max if t < -t_max else t)
    dx, dy, dz = params[_HANDLE_P] - x, params[_HANDLE_P + 1] - y, params[_HANDLE_P + 2] - z
    out[HANDLE_POS_ERR] = math.sqrt(dx * dx + dy * dy + dz * dz)
    c, s = math.cos(0.5 * valve_angle), math.sin(0.5 * valve_angle)
    cos_half = 0.0
    cos_other = 0.0  # the bar is the same after half a turn: the grasp from its other side
    for i, qi in enumerate((qw, qx, qy, qz)):
        cos_half += (c * params[_HANDLE_A + i] + s * params[_HANDLE_B + i]) * qi
        cos_other += (c * params[_HANDLE_B + i] - s * params[_HANDLE_A + i]) * qi
    cos_half = max(abs(cos_half), abs(cos_other))
    out[HANDLE_ROT_ERR] = 2.0 * math.acos(cos_half if cos_half < 1.0 else 1.0)


def _ref(pos_ref, quat_ref, twist_ref=None) -> np.ndarray:
    ref = np.zeros(13)
    ref[:3], ref[3:7] = pos_ref, quat_ref
    if twist_ref is not None:
        ref[7:] = twist_ref
    return ref


def pose_error(pos, quat, pos_ref, quat_ref, limits: WrenchLimits) -> list[float]:
    """e = [x_hat - x; 2 log(q_hat * conj(q))] (clamped), as 6 floats; quaternions wxyz."""
    e = np.empty(12)
    (x, y, z), (qw, qx, qy, qz) = np.asarray(pos, dtype=float).tolist(), np.asarray(quat, dtype=float).tolist()
    _pose_error(x, y, z, qw, qx, qy, qz, _ref(pos_ref, quat_ref), limits.max_pos_error, limits.max_rot_error, e)
    return e[:6].tolist()


def impedance_wrench(pos, quat, twist, pos_ref, quat_ref, twist_ref, KD: np.ndarray, limits: WrenchLimits) -> np.ndarray:
    """Wrench [f_p; f_o] of Eqs. 9-10 at the tool point, world-aligned; ``KD`` is [K D] (6x12)."""
    e = np.empty(12)
    e[:6] = pose_error(pos, quat, pos_ref, quat_ref, limits)
    e[6:] = np.asarray(twist_ref, dtype=float) - np.asarray(twist, dtype=float)
    f = np.empty(6)
    _wrench(e, np.ascontiguousarray(KD, dtype=float), limits.max_force, limits.max_moment, f)
    return f
