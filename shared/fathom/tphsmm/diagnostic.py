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


def warnings_for(diag: FitDiagnostic, *, goal_miss: float = GOAL_MISS_M) -> list[str]:
    """Plain-word warnings: a collapsed state, a demo whose replay misses where it ended."""
    out = []
    for k in diag.collapsed_states():
        out.append(f"state {k} is collapsed: some demonstration spends only {diag.min_occupancy[k]:.0f} step(s) in it "
                   f"(at least {diag.floor} expected); use fewer states or more demonstrations")
    missed = np.flatnonzero(diag.own_final_error > goal_miss)
    if len(missed):
        worst = int(missed[np.argmax(diag.own_final_error[missed])])
        out.append(f"the model replays {len(missed)} of its {len(diag.own_final_error)} demonstrations in their own frames "
                   f"ending more than {goal_miss * 100:.1f} cm from where they ended (worst: demo {worst}, "
                   f"{diag.own_final_error[worst] * 100:.1f} cm): the goal is not learned well; check the demonstrations "
                   "end at the same place in the goal frame, or try another number of states")
    return out


def report_lines(diag: FitDiagnostic) -> list[str]:
    """The diagnostic as a small table for a terminal."""
    lines = ["state  mean duration (steps)  fewest steps in a demo"]
    for k, (d, o) in enumerate(zip(diag.duration_mean, diag.min_occupancy)):
        lines.append(f"{k:<6} {d:>21.1f}  {o:>22.0f}{'  collapsed' if o < diag.floor else ''}")
    lines.append("demo   own-frame RMSE  final error")
    for m, (r, f) in enumerate(zip(diag.own_rmse, diag.own_final_error)):
        lines.append(f"{m:<6} {r * 100:>11.2f} cm  {f * 100:>8.2f} cm")
    return lines
