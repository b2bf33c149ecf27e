"""The failure classes and the arm's reach over a sweep: a report section and its figures.

From plain rows (a sweep's cases: ``success``, ``failure_class``, ``reach`` and the parameter
columns) and the parameters' bins: failures split by class (:mod:`fathom.failure`) with
replay commands, success among the cases the engine called reachable beside overall success,
and per pair of swept parameters the reach boundary (where the share of cases the engine called
out of reach crosses one half) drawn over the success rate.
"""

from __future__ import annotations

import itertools
from collections import Counter
from pathlib import Path

import numpy as np

from fathom.failure import CLASSES

MEANING = {
    "crashed": "the case or a service died",
    "bad_scene": "the engine could not use the perceived frames",
    "unreachable": "a key pose out of the arm's reach: the engine held and said so",
    "never_located": "the engine never had the robot's task frames",
    "link_lost_no_model": "link lost with no model on the engine",
    "operator_silent": "the operator's stream stopped, the engine waited",
    "joint_limit": "the arm ended at a joint limit short of the goal",
    "grasp_missed": "the tool reached the handle and did not grasp it",
    "grasp_slipped": "the grasp was lost before the turn was done",
    "grasp_inaccurate": "turned, but grasped outside the tolerance",
    "turn_stalled": "grasped, the valve stopped short",
    "approach_stalled": "the tool stopped short of the handle",
    "time_limit_progressing": "the time limit came while it still progressed",
    "requirement_unmet": "done, not the way the scenario asks",
    "unknown": "none of the classes fits",
}


def _pct(k: int, n: int) -> str:
    return "-" if n == 0 else f"{100.0 * k / n:.1f} %"


def summary(rows: list[dict]) -> dict:
    """Counts: overall, among cases called reachable (with margin), reachable or near a limit,
    and out of reach; failures per class."""
    ok = [bool(r.get("status") == "ok" and r.get("success")) for r in rows]
    reach = [r.get("reach") or "unknown" for r in rows]
    out = {"cases": len(rows), "success": sum(ok)}
    for name, keep in (("reachable", {"reachable"}), ("reachable_or_near_limit", {"reachable", "near_limit"}),
                       ("unreachable", {"unreachable"}), ("unknown_reach", {"unknown"})):
        idx = [i for i, v in enumerate(reach) if v in keep]
        out[name] = {"cases": len(idx), "success": sum(ok[i] for i in idx)}
    out["failures_by_class"] = dict(Counter(r.get("failure_class") or "unknown" for r, s in zip(rows, ok) if not s))
    return out


def class_section(rows: list[dict], names: list[str], binned: dict, replay, run_dir: Path, param_column) -> list[str]:
    """Markdown lines (and figures written into ``run_dir``) for a sweep report."""
    s = summary(rows)
    n, k = s["cases"], s["success"]
    r, rn, u = s["reachable"], s["reachable_or_near_limit"], s["unreachable"]
    lines = ["## Why the failed cases failed", "",
             "Each case's `failure` record (`fathom.failure`, docs/failures.md) is decided from what happened in the run: the "
             "engine's reasons and reach checks, the arm's samples, the link's states; never from the case's parameters.", "",
             "| cases | success |", "|---|---|",
             f"| all | {k} of {n} ({_pct(k, n)}) |",
             f"| the engine called reachable with margin | {r['success']} of {r['cases']} ({_pct(r['success'], r['cases'])}) |",
             f"| reachable, or only near a limit | {rn['success']} of {rn['cases']} ({_pct(rn['success'], rn['cases'])}) |",
             f"| the engine called out of reach (and held) | {u['success']} of {u['cases']} |", ""]
    failed = [row for row in rows if not (row.get("status") == "ok" and row.get("success"))]
    by_class: dict[str, list[dict]] = {}
    for row in failed:
        by_class.setdefault(row.get("failure_class") or "unknown", []).append(row)
    if failed:
        lines += ["| class | failed cases | what it means | replay (first three) |", "|---|---|---|---|"]
        for cls in sorted(by_class, key=lambda c: (-len(by_class[c]), CLASSES.index(c) if c in CLASSES else 99)):
            cases = sorted(by_class[cls], key=lambda row: row["case"])
            cmds = "<br>".join(f"`{replay(row['case'])}`" for row in cases[:3])
            lines.append(f"| `{cls}` | {len(cases)} | {MEANING.get(cls, '')} | {cmds} |")
        lines.append("")
    figs = reach_boundary_figures(rows, names, binned, run_dir, param_column)
    if figs:
        lines += ["### The reach boundary", "",
                  "Cells: success % (cases) over each pair of swept parameters; grey: the share of the cases the engine "
                  "called out of reach; the red line: where that share crosses one half.", ""]
        lines += [f"![reach boundary {a} x {b}]({f})" for a, b, f in figs] + [""]
    return lines


def reach_boundary_figures(rows, names, binned, run_dir: Path, param_column) -> list[tuple[str, str, str]]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ok = np.array([bool(r.get("status") == "ok" and r.get("success")) for r in rows], dtype=float)
    out_of_reach = np.array([r.get("reach") == "unreachable" for r in rows], dtype=float)
    figs = []
    for a, b in itertools.combinations(names, 2):
        la, ia = binned[a]
        lb, ib = binned[b]
        cell = ia * len(lb) + ib
        counts = np.bincount(cell, minlength=len(la) * len(lb)).reshape(len(la), len(lb))
        with np.errstate(invalid="ignore", divide="ignore"):
            succ = np.bincount(cell, weights=ok, minlength=counts.size).reshape(counts.shape) / counts
            far = np.bincount(cell, weights=out_of_reach, minlength=counts.size).reshape(counts.shape) / counts
        fig, ax = plt.subplots(figsize=(max(4.8, 1.6 + 0.75 * len(lb)), max(3.2, 1.1 + 0.55 * len(la))))
        ax.imshow(np.where(counts > 0, far, np.nan), origin="lower", cmap="Greys", vmin=0, vmax=1.6, aspect="auto")
        for y in range(len(la)):
            for x in range(len(lb)):
                if counts[y, x]:
                    colour = "tab:green" if succ[y, x] >= 0.99 else ("tab:orange" if succ[y, x] >= 0.5 else "tab:red")
                    ax.text(x, y, f"{100 * succ[y, x]:.0f}\n({counts[y, x]})", ha="center", va="center", fontsize=7, color=colour)
        if len(la) > 1 and len(lb) > 1 and np.nanmax(far) >= 0.5 > np.nanmin(far):
            ax.contour(np.arange(len(lb)), np.arange(len(la)), np.nan_to_num(far, nan=1.0), levels=[0.5], colors="red", linewidths=2)
        ax.set_xticks(range(len(lb)), lb, rotation=45, ha="right", fontsize=8)
        ax.set_yticks(range(len(la)), la, fontsize=8)
        ax.set_xlabel(b)
        ax.set_ylabel(a)
        ax.set_title("success % (cases); grey: called out of reach", fontsize=9)
        fig.tight_layout()
        fname = f"reach_{param_column(a)}__{param_column(b)}.png"
        fig.savefig(Path(run_dir) / fname, dpi=110)
        plt.close(fig)
        figs.append((a, b, fname))
    return figs


__all__ = ["summary", "class_section", "reach_boundary_figures", "MEANING"]
