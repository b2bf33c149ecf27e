"""Task parameters: coordinate systems {A_j, b_j} (paper Sect. 3).

Convention: data seen from frame j is ``x^(j) = A_j^{-1} (x - b_j)`` (Eq. 1) with a general
invertible A (not A^T); back to global ``x = A_j x^(j) + b_j`` and covariances ``A Sigma A^T``
(Eq. 4). A frame is constant or per-step (A (T, D, D), b (T, D)).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from fathom.tphsmm import quaternion as quat

# Condition number beyond which A is treated as singular.
_MAX_COND = 1e12


def _check_finite(name: str, a: np.ndarray) -> None:
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} contains NaN or infinite values")


@dataclass(frozen=True, eq=False)
class Frame:
    """One coordinate system: ``A`` (D, D) or (T, D, D) invertible, ``b`` (D,) or (T, D)."""

    A: np.ndarray
    b: np.ndarray
    A_inv: np.ndarray = field(init=False, repr=False)

    def __post_init__(self) -> None:
        A = np.array(self.A, dtype=float)
        b = np.array(self.b, dtype=float)
        if A.ndim not in (2, 3) or A.shape[-1] != A.shape[-2]:
            raise ValueError(f"frame A must be (D, D) or (T, D, D), got shape {A.shape}")
        D = A.shape[-1]
        if b.shape[-1:] != (D,) or b.ndim != A.ndim - 1:
            raise ValueError(f"frame b must be (D,) or (T, D) matching A {A.shape}, got {b.shape}")
        if A.ndim == 3 and A.shape[0] != b.shape[0]:
            raise ValueError(f"per-step frame: A has {A.shape[0]} steps but b has {b.shape[0]}")
        _check_finite("frame A", A)
        _check_finite("frame b", b)
        cond = np.linalg.cond(A)
        if np.any(~np.isfinite(cond)) or np.any(cond > _MAX_COND):
            raise ValueError("frame A is singular (not invertible)")
        A.setflags(write=False)
        b.setflags(write=False)
        A_inv = np.linalg.inv(A)
        A_inv.setflags(write=False)
        object.__setattr__(self, "A", A)
        object.__setattr__(self, "b", b)
        object.__setattr__(self, "A_inv", A_inv)

    @property
    def dim(self) -> int:
        return self.A.shape[-1]

    @property
    def per_step(self) -> bool:
        return self.A.ndim == 3

    def at(self, t: int) -> "Frame":
        """The constant frame at step t (itself when constant)."""
        if not self.per_step:
            return self
        return Frame(self.A[t], self.b[t])

    def project(self, x: np.ndarray) -> np.ndarray:
        """Global -> local, Eq. 1. x (D,) or (T, D) (per-step frames need T rows)."""
        x = np.asarray(x, dtype=float)
        if self.per_step:
            return np.einsum("tij,tj->ti", self.A_inv, x - self.b)
        return (x - self.b) @ self.A_inv.T

    def to_global(self, x_local: np.ndarray) -> np.ndarray:
        x_local = np.asarray(x_local, dtype=float)
        if self.per_step:
            return np.einsum("tij,tj->ti", self.A, x_local) + self.b
        return x_local @ self.A.T + self.b

    def transform_gaussian(self, mu: np.ndarray, sigma: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Local Gaussian(s) -> global, Eq. 4: A mu + b, A Sigma A^T (constant frames)."""
        if self.per_step:
            raise ValueError("transform_gaussian needs a constant frame: use frame.at(t)")
        mu_g = mu @ self.A.T + self.b
        sigma_g = self.A @ sigma @ self.A.T
        return mu_g, sigma_g

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Frame) and np.array_equal(self.A, other.A) and np.array_equal(self.b, other.b)

    def __hash__(self) -> int:
        return hash((self.A.tobytes(), self.b.tobytes()))

    # -- pose frames ---------------------------------------------------------------------------
    @classmethod
    def from_pose(cls, pose: np.ndarray) -> "Frame":
        """Frame for pose states [p (3), q (4)]: A = blkdiag(R(q), E(q)), b = [p, 0] (Sect. 3.1.1).

        Projecting a pose gives its position in the frame and the relative orientation
        conj(q_j) * q, since E(q_j)^{-1} = E(q_j)^T = E(conj(q_j)).
        """
        pose = np.asarray(pose, dtype=float)
        if pose.shape != (7,):
            raise ValueError(f"a pose frame needs a 7-vector [x, y, z, qw, qx, qy, qz], got {pose.shape}")
        _check_finite("frame pose", pose)
        q = quat.normalize(pose[3:])
        A = np.zeros((7, 7))
        A[:3, :3] = quat.to_rotation_matrix(q)
        A[3:, 3:] = quat.matrix(q)
        b = np.zeros(7)
        b[:3] = pose[:3]
        return cls(A, b)

    @classmethod
    def planar(cls, origin: np.ndarray, angle: float, scale: float = 1.0) -> "Frame":
        """2-D frame: rotation by ``angle`` (rad), optional uniform scale, at ``origin``."""
        c, s = np.cos(angle), np.sin(angle)
        return cls(scale * np.array([[c, -s], [s, c]]), np.asarray(origin, dtype=float))


def as_frames(frames, dim: int) -> list[Frame]:
    """Validate a list of Frames (or (A, b) pairs) of dimension ``dim``."""
    out = []
    for j, f in enumerate(frames):
        if not isinstance(f, Frame):
            try:
                A, b = f
            except (TypeError, ValueError):
                raise ValueError(f"frame {j} must be a Frame or an (A, b) pair") from None
            f = Frame(A, b)
        if f.dim != dim:
            raise ValueError(f"frame {j} has dimension {f.dim}, the data has {dim}")
        out.append(f)
    if not out:
        raise ValueError("at least one frame is needed")
    return out
