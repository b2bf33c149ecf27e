"""The pose-task families in ``fathom bench generalize`` (:mod:`fathom.tphsmm.families`).

For each number of states K in 3..10 and each report seed: the TP-HSMM fitted with its
defaults on the task's six demonstrations, its plan for each held-out pair of frames from the
reference's start, against the noise-free reference motion; beside it the time-aligned
per-step product (the oracle, which knows the time index), time-driven TP-GMR with K
components, and the same fit planned the paper's way (``stepwise``: each state's mean held
for its segment, the forward variable's most likely state at each step) on the same splits.
The figures are medians over seeds of the per-seed medians; each K's RMSE is also given as a
ratio to the best K's (``vs_best_k``); ``targets`` sets each against the goal it is measured for.
"""

from __future__ import annotations

import time
import warnings

import numpy as np

from fathom.tphsmm import quaternion as quat
from fathom.tphsmm.families import REPORT_SEEDS, TUNING_SEEDS, pose_task

KS = tuple(range(3, 11))
TARGETS = {"rmse_vs_oracle": 1.2, "final_m": 0.01, "rot_rad": 0.15, "k_spread": 1.5, "fit_ms_k5": 100.0}


def _errors(x, y) -> dict:
    return {"rmse": float(np.sqrt(np.mean(np.sum((x[:, :3] - y[:, :3]) ** 2, axis=1)))),
            "final": float(np.linalg.norm(x[-1, :3] - y[-1, :3])),
            "rot_rmse": float(np.sqrt(np.mean(quat.angle_between(x[:, 3:], y[:, 3:]) ** 2)))}


def _median(rows: list[dict]) -> dict:
    return {k: float(np.median([r[k] for r in rows])) for k in rows[0]}


def families(seeds=REPORT_SEEDS, ks=KS, progress=None) -> dict:
    from fathom.tphsmm import TPHSMM
    from fathom.tphsmm.references import TimeGMR, per_step_product

    say = progress or (lambda msg: None)
    by_k = {}
    for K in ks:
        say(f"families K={K}")
        per_seed = {"tphsmm": [], "stepwise": [], "oracle": [], "gmr": []}
        fit_ms, iters, collapsed = [], [], 0
        for seed in seeds:
            task = pose_task(seed)
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                t0 = time.perf_counter()
                model = TPHSMM(n_states=K).fit(task.demos, task.frames)
                fit_ms.append((time.perf_counter() - t0) * 1e3)
                # the same EM (the paths and the timing change the plan only), planned as the paper does
                stepwise = TPHSMM(n_states=K, path_degree=0, timing="forward").fit(task.demos, task.frames)
            iters.append(model.n_iter_)
            collapsed += len(model.diagnostic_.collapsed_states())
            gmr = TimeGMR(n_states=K).fit(task.demos, task.frames)
            rows = {"tphsmm": [], "stepwise": [], "oracle": [], "gmr": []}
            for fs, ref in zip(task.test_frames, task.test_references):
                rows["tphsmm"].append(_errors(model.reproduce(fs, ref[0], len(ref), warn=False).x, ref))
                rows["stepwise"].append(_errors(stepwise.reproduce(fs, ref[0], len(ref), warn=False).x, ref))
                rows["oracle"].append(_errors(per_step_product(task.demos, task.frames, fs), ref))
                rows["gmr"].append(_errors(gmr.predict(fs, len(ref)), ref))
            for name, r in rows.items():
                per_seed[name].append(_median(r))
        by_k[str(K)] = {name: _median(r) for name, r in per_seed.items()}
        by_k[str(K)].update(fit_ms_median=float(np.median(fit_ms)), em_iterations_median=float(np.median(iters)),
                            collapsed_states=int(collapsed))
    for name in ("tphsmm", "stepwise"):
        best = min(v[name]["rmse"] for v in by_k.values())
        for v in by_k.values():
            v[name]["vs_best_k"] = v[name]["rmse"] / best
    return {"seeds": list(seeds), "tuning_seeds": list(TUNING_SEEDS), "by_k": by_k, "targets": targets(by_k)}


def targets(by_k: dict) -> dict:
    """Each goal with its measured figure and whether it is met."""
    rmse = {k: v["tphsmm"]["rmse"] for k, v in by_k.items()}
    best = min(rmse.values())
    worst_ratio = max(v["tphsmm"]["rmse"] / v["oracle"]["rmse"] for v in by_k.values())
    final = max(v["tphsmm"]["final"] for v in by_k.values())
    rot = max(v["tphsmm"]["rot_rmse"] for v in by_k.values())
    spread = max(rmse.values()) / best
    out = {
        "rmse_vs_oracle": {"measured": worst_ratio, "target": TARGETS["rmse_vs_oracle"], "met": worst_ratio <= TARGETS["rmse_vs_oracle"]},
        "final_m": {"measured": final, "target": TARGETS["final_m"], "met": final <= TARGETS["final_m"]},
        "rot_rad": {"measured": rot, "target": TARGETS["rot_rad"], "met": rot <= TARGETS["rot_rad"]},
        "k_spread": {"measured": spread, "target": TARGETS["k_spread"], "met": spread <= TARGETS["k_spread"],
                     "outside": [k for k, e in rmse.items() if e > TARGETS["k_spread"] * best]},
        "collapsed_states": {"measured": sum(v["collapsed_states"] for v in by_k.values()), "target": 0},
    }
    out["collapsed_states"]["met"] = out["collapsed_states"]["measured"] == 0
    if all("stepwise" in v for v in by_k.values()):
        # the same goal for the paper's step-wise plan of the same fits: the reference
        step = [v["stepwise"]["rmse"] for v in by_k.values()]
        out["k_spread"]["stepwise"] = max(step) / min(step)
    if "5" in by_k:
        ms = by_k["5"]["fit_ms_median"]
        out["fit_ms_k5"] = {"measured": ms, "target": TARGETS["fit_ms_k5"], "met": ms <= TARGETS["fit_ms_k5"],
                            "em_iterations": by_k["5"]["em_iterations_median"]}
    return out


def report_lines(r: dict) -> list[str]:
    lines = [f"(d) Pose-task families (fathom.tphsmm.families), report seeds {r['seeds']} (defaults chosen on "
             f"{r['tuning_seeds']}), six demos each, plans for held-out frames against the noise-free reference. "
             "Position RMSE / final error (m) / orientation RMSE (rad):", "",
             "| K | TP-HSMM (EM) plan | vs best K | step-wise plan (paper's reference) | vs best K | time-aligned oracle "
             "| TP-GMR (K) | fit (ms, median) | EM iterations | collapsed states |",
             "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    cell = lambda e: f"{e['rmse']:.4f} / {e['final']:.4f} / {e['rot_rmse']:.3f}"  # noqa: E731
    for k, v in r["by_k"].items():
        step = v.get("stepwise")
        step_cells = f"{cell(step)} | {step['vs_best_k']:.2f}x" if step else "- | -"
        lines.append(f"| {k} | {cell(v['tphsmm'])} | {v['tphsmm'].get('vs_best_k', float('nan')):.2f}x | {step_cells} | "
                     f"{cell(v['oracle'])} | {cell(v['gmr'])} | {v['fit_ms_median']:.0f} | "
                     f"{v['em_iterations_median']:.0f} | {v['collapsed_states']} |")
    lines += ["", "| goal | measured | target | met |", "|---|---:|---:|---|"]
    for name, t in r["targets"].items():
        extra = f" (outside: K = {', '.join(t['outside'])})" if t.get("outside") else ""
        if "stepwise" in t:
            extra += f"; step-wise plan {t['stepwise']:.3g}"
        lines.append(f"| {name} | {t['measured']:.4g}{extra} | {t['target']:g} | {'yes' if t['met'] else 'no'} |")
    return lines + [""]
