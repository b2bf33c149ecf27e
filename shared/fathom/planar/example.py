"""Run one planar example end to end: learn, reproduce, map operator motion, draw Fig. 5."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from fathom.planar import tasks
from fathom.tphsmm import TPHSMM

# (frames, demonstrations, states): 3 and 4 demos, a little above the paper's 2 and 3.
SETUPS = {2: (3, 6), 3: (4, 6)}


@dataclass
class PlanarResult:
    n_frames: int
    model: TPHSMM
    demos: list
    operator_scene: tasks.PlanarScene
    robot_scene: tasks.PlanarScene
    operator_path: np.ndarray  # the operator's motion in operator space
    h: np.ndarray  # (T, P) frame importances along it
    mapped_path: np.ndarray  # its mapping onto the robot's frames (Eqs. 13-15)
    plan_operator: np.ndarray  # reproduction in operator space
    plan_robot: np.ndarray  # reproduction in the changed robot space

    def success(self) -> dict:
        goal = self.robot_scene.poses[1]
        out = {
            "plan_reaches_target": tasks.reached(self.plan_robot, goal),
            "mapped_reaches_target": tasks.reached(self.mapped_path, goal),
            "plan_final_error_m": float(np.linalg.norm(self.plan_robot[-1] - goal[:2])),
            "mapped_final_error_m": float(np.linalg.norm(self.mapped_path[-1] - goal[:2])),
        }
        if self.n_frames == 3:
            mid = self.robot_scene.poses[2]
            out["plan_between_lines"] = tasks.passes_between_lines(self.plan_robot, mid)
            out["mapped_between_lines"] = tasks.passes_between_lines(self.mapped_path, mid)
        return out


def changed_scene(scene: tasks.PlanarScene, rng: np.random.Generator) -> tasks.PlanarScene:
    """The robot's space: frame 2 (and 3) moved and turned w.r.t. the operator's (Sect. 4)."""
    poses = scene.poses.copy()
    for j in range(1, len(poses)):
        poses[j, :2] += rng.uniform(-0.08, 0.08, 2)
        poses[j, 2] += rng.uniform(-0.35, 0.35)
    return tasks.PlanarScene(poses)


def run(n_frames: int, seed: int = 0, n_steps: int = 300) -> PlanarResult:
    n_demos, n_states = SETUPS[n_frames]
    demos, frames, _ = tasks.make_task(n_frames, n_demos, seed=seed)
    model = TPHSMM(n_states=n_states, seed=seed, task=f"planar-{n_frames}", frame_names=["start", "target", "cylinder"][:n_frames])
    model.fit(demos, frames)
    rng = np.random.default_rng(seed + 1000)
    op_scene = tasks.random_scene(n_frames, rng)
    rb_scene = changed_scene(op_scene, rng)
    # the operator performs the task locally (a fresh demonstration in the operator's scene)
    op_path = tasks.demo_path(op_scene, 200, rng)
    mapper = model.mapper(op_scene.frames, rb_scene.frames)
    h, mapped = mapper.map(op_path)
    plan_op = model.reproduce(op_scene.frames, op_path[0], n_steps).x
    plan_rb = model.reproduce(rb_scene.frames, mapped[0], n_steps).x
    return PlanarResult(n_frames, model, demos, op_scene, rb_scene, op_path, h, mapped, plan_op, plan_rb)


def _draw_scene(ax, scene: tasks.PlanarScene, colors):
    for j, pose in enumerate(scene.poses):
        c, s = np.cos(pose[2]), np.sin(pose[2])
        R = np.array([[c, -s], [s, c]])
        if j < 2:  # a "U" opening along the frame's +x axis
            u = np.array([[0.05, 0.04], [-0.02, 0.04], [-0.02, -0.04], [0.05, -0.04]])
            pts = u @ R.T + pose[:2]
            ax.plot(pts[:, 0], pts[:, 1], "-", color=colors[j], lw=3)
        else:  # two lines: the cylinder's walls
            for side in (-1, 1):
                seg = np.array([[-0.05, side * tasks.GAP / 2], [0.05, side * tasks.GAP / 2]]) @ R.T + pose[:2]
                ax.plot(seg[:, 0], seg[:, 1], "-", color=colors[j], lw=3)


def _ellipse(ax, mu, sigma, color):
    w, v = np.linalg.eigh(sigma)
    t = np.linspace(0, 2 * np.pi, 60)
    pts = (v @ (np.sqrt(np.maximum(w, 0))[:, None] * np.stack([np.cos(t), np.sin(t)]))).T + mu
    ax.fill(pts[:, 0], pts[:, 1], color=color, alpha=0.25, lw=0)


def figure(result: PlanarResult, path: Path) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    colors = ["tab:green", "tab:orange", "tab:purple"]
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.8))
    model = result.model
    ax = axes[0]
    ax.set_title(f"{result.n_frames}-frame task: demonstrations and learned states")
    for x in result.demos:
        ax.plot(x[:, 0], x[:, 1], "k-", lw=0.8, alpha=0.6)
    mu, sigma = model.gaussians_in(result.operator_scene.frames)
    ax = axes[1]
    ax.set_title("operator space (local, VR)")
    _draw_scene(ax, result.operator_scene, colors)
    for k in range(model.n_states_):
        _ellipse(ax, mu[k], sigma[k], "tab:blue")
    ax.plot(result.operator_path[:, 0], result.operator_path[:, 1], "k-", lw=1.5, label="operator motion")
    ax.plot(result.plan_operator[:, 0], result.plan_operator[:, 1], "b--", lw=1.5, label="model prediction")
    ax.legend(loc="lower left", fontsize=8)
    ax = axes[2]
    ax.set_title("robot space (frames changed)")
    _draw_scene(ax, result.robot_scene, colors)
    mu_r, sigma_r = model.gaussians_in(result.robot_scene.frames)
    for k in range(model.n_states_):
        _ellipse(ax, mu_r[k], sigma_r[k], "tab:red")
    ax.plot(result.mapped_path[:, 0], result.mapped_path[:, 1], "r-", lw=1.5, label="mapped operator motion (Eq. 15)")
    ax.plot(result.plan_robot[:, 0], result.plan_robot[:, 1], "b--", lw=1.5, label="autonomous reproduction")
    # what direct teleoperation would do: the operator's pose unmapped
    ax.plot(result.operator_path[:, 0], result.operator_path[:, 1], ":", color="grey", lw=1, label="direct teleoperation")
    ax.legend(loc="lower left", fontsize=8)
    for a in axes:
        a.set_aspect("equal")
        a.set_xlim(-0.75, 0.75)
        a.set_ylim(-0.5, 0.5)
        a.grid(alpha=0.3)
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
