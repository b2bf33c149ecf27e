"""A picture of a demonstration set: tool paths in the world and in the valve frame, speeds."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from fathom.tphsmm.quaternion import pose_compose, pose_inverse


def plot_dataset(data: dict, path: str | Path) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    x, fp, dt = data["x"], data["frame_poses"], float(data["dt"])
    names = list(data["frame_names"])
    iv = names.index("valve")
    fig, ax = plt.subplots(1, 3, figsize=(14, 4.2))
    t = np.arange(x.shape[1]) * dt
    for m in range(len(x)):
        line = ax[0].plot(x[m, :, 0], x[m, :, 1], lw=1.2)[0]
        ax[0].plot(*fp[m, iv, :2], "o", color=line.get_color(), ms=5)
        local = np.array([pose_compose(pose_inverse(fp[m, iv]), p)[:3] for p in x[m]])
        ax[1].plot(local[:, 0], local[:, 2], lw=1.2, color=line.get_color())
        ax[2].plot(t, np.linalg.norm(np.gradient(x[m, :, :3], dt, axis=0), axis=1), lw=1.2, color=line.get_color())
    ax[0].set(title="tool paths, top view (dots: valves)", xlabel="x (m)", ylabel="y (m)")
    ax[0].axis("equal")
    ax[1].set(title="in the valve frame (z: out of the panel)", xlabel="x_valve (m)", ylabel="z_valve (m)")
    ax[1].axis("equal")
    ax[2].set(title="tool speed", xlabel="t (s)", ylabel="m/s")
    for a in ax:
        a.grid(alpha=0.3)
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path
