"""A fit a user can check: how each state is used and how well the model replays its own demos.

:func:`diagnose` measures, on the training demonstrations, each state's mean duration and the
fewest steps any demo spent in it (a state that some demo enters and leaves at once has
collapsed), and each demo reproduced from its own start in its own frames (the RMS position
error over its length and the error at its end). :func:`warnings_for` turns that into
plain-word warnings, which ``fathom learn`` prints.
"""

from __future__ import annotations

import numpy as np

from fathom.tphsmm.params import FitDiagnostic, POSITION

# a plan that ends further than this from where its own demo ended misses the goal (m)
GOAL_MISS_M = 0.015


def diagnose(model, demos, frames, labels, floor: int) -> FitDiagnostic:
    """``model`` fitted on ``demos`` seen in ``frames``, ``labels`` its state labels per demo;
    ``floor``: the fewest steps a state must hold in every demo."""
    K = model.n_states_
    occ = np.array([np.bincount(np.asarray(lab), minlength=K) for lab in labels])  # (M, K)
    pos = POSITION if model.layout_ == "pose" else slice(0, model.dim_)
    rmse, final = [], []
    for x, fs in zip(demos, frames):
        plan = model.reproduce(fs, x[0], n_steps=len(x), warn=False).x
        d = plan[:, pos] - np.asarray(x, dtype=float)[:, pos]
        rmse.append(float(np.sqrt(np.mean(np.sum(d**2, axis=1)))))
        final.append(float(np.linalg.norm(d[-1])))
    return FitDiagnostic(
        duration_mean=np.asarray(model.duration_mean_, dtype=float).copy(),
        min_occupancy=occ.min(axis=0).astype(float),
        own_rmse=np.array(rmse),
        own_final_error=np.array(final),
        floor=int(floor),
    )


def _length(value: float, pose: bool) -> str:
    return f"{value * 100:.1f} cm" if pose else f"{value:.3g}"


def warnings_for(diag: FitDiagnostic, *, pose: bool = True, goal_miss: float | None = None) -> list[str]:
    """Plain-word warnings: a collapsed state, a demo whose replay misses where it ended
    (by more than ``goal_miss``: GOAL_MISS_M for poses, 5 % of the largest own-frame RMSE
    scale otherwise)."""
    if goal_miss is None:
        goal_miss = GOAL_MISS_M if pose else 0.05 * max(float(np.max(diag.own_rmse)), 1e-12) * 10
    out = []
    for k in diag.collapsed_states():
        out.append(f"state {k} is collapsed: some demonstration spends only {diag.min_occupancy[k]:.0f} step(s) in it "
                   f"(at least {diag.floor} expected); use fewer states or more demonstrations")
    missed = np.flatnonzero(diag.own_final_error > goal_miss)
    if len(missed):
        worst = int(missed[np.argmax(diag.own_final_error[missed])])
        out.append(f"the model replays {len(missed)} of its {len(diag.own_final_error)} demonstrations in their own frames "
                   f"ending more than {_length(goal_miss, pose)} from where they ended (worst: demo {worst}, "
                   f"{_length(diag.own_final_error[worst], pose)}): the goal is not learned well; check that the "
                   "demonstrations end at the same place in the goal frame, or try another number of states")
    return out


def report_lines(diag: FitDiagnostic, *, pose: bool = True) -> list[str]:
    """The diagnostic as a small table for a terminal (lengths in cm for poses)."""
    lines = ["state  mean duration (steps)  fewest steps in a demo"]
    for k, (d, o) in enumerate(zip(diag.duration_mean, diag.min_occupancy)):
        lines.append(f"{k:<6} {d:>21.1f}  {o:>22.0f}{'  collapsed' if o < diag.floor else ''}")
    unit, scale = ("cm", 100.0) if pose else ("", 1.0)
    lines.append(f"demo   own-frame RMSE{' (' + unit + ')' if unit else ''}  final error{' (' + unit + ')' if unit else ''}")
    for m, (r, f) in enumerate(zip(diag.own_rmse, diag.own_final_error)):
        lines.append(f"{m:<6} {r * scale:>19.2f}  {f * scale:>16.2f}")
    return lines
