"""``fathom eval``'s figures: reproduction, direct vs mixed teleoperation, bandwidth per link."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .evaluate import BANDWIDTH_MODES


def figures(r: dict, out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    # Fig. 9-like: reproduced vs demonstrated positions for the test demos
    rows = [row for row in r["rmse"]["rows"] if row["set"] == "test"]
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
    for row in rows:
        plan, demo = np.asarray(row["plan"]), np.asarray(row["demo_x"])
        for a, ax in enumerate(axes):
            ax.plot(demo[:, a], "r-", lw=1)
            ax.plot(plan[:, a], "b-", lw=1)
    for row in r["rmse"]["rows"]:
        if row["set"] == "train":
            demo = np.asarray(row["demo_x"])
            for a, ax in enumerate(axes):
                ax.plot(demo[:, a], "k-", lw=0.5, alpha=0.5)
    for a, ax in enumerate(axes):
        ax.set_title(f"tool {'xyz'[a]} (m): train (black), test (red), model (blue)")
        ax.set_xlabel("step")
    fig.tight_layout()
    fig.savefig(out / "reproduction.png", dpi=100)
    plt.close(fig)
    # Fig. 11-like: time to complete and change of direction, direct vs mixed
    tele = r["teleop"]
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.6))
    modes = ["direct", "mixed"]
    means = [tele[m].get("reach_s_mean") or 0 for m in modes]
    stds = [tele[m].get("reach_s_std") or 0 for m in modes]
    axes[1].bar(modes, means, yerr=stds, color=["tab:grey", "tab:blue"], ecolor="red")
    axes[1].set_ylabel("time to reach the handle (s)")
    x = np.arange(len(modes))
    axes[0].bar(x - 0.2, [tele[m]["direction_change_rad_mean"] or 0 for m in modes], 0.4, color="tab:grey", label="operator's hand")
    axes[0].bar(x + 0.2, [tele[m].get("tool_direction_change_rad_mean") or 0 for m in modes], 0.4, color="tab:blue", label="robot's tool")
    axes[0].set_xticks(x, modes)
    axes[0].set_ylabel("mean change of direction per cm (rad)")
    axes[0].legend()
    fig.suptitle("simulated operators over GEO")
    fig.tight_layout()
    fig.savefig(out / "teleop.png", dpi=100)
    plt.close(fig)
    # bandwidth per mode and profile, against the link's capacity
    bw = r["bandwidth"]
    names = list(bw)
    x = np.arange(len(names))
    fig, axes = plt.subplots(1, 2, figsize=(12, 3.8), sharey=True)
    for ax, direction in zip(axes, ("uplink", "downlink")):
        for k, mode in enumerate(BANDWIDTH_MODES):
            ax.bar(x + (k - 1) * 0.27, [max(bw[p][mode][direction], 1e-3) for p in names], 0.27, label=mode)
        caps = [bw[p]["capacity_kbps"][direction] for p in names]
        ax.scatter([i for i, c in enumerate(caps) if c], [c for c in caps if c], marker="_", s=900, color="k", label="link capacity")
        ax.set_yscale("log")
        ax.set_ylim(0.5, 3e4)
        ax.set_xticks(x, names)
        ax.set_title(direction)
    axes[0].set_ylabel("mean kbit/s while in the mode")
    axes[1].legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    fig.savefig(out / "bandwidth.png", dpi=100)
    plt.close(fig)
