"""The number of states from the data: leave-one-demo-out reproduction error.

:class:`StateCountSearch` wraps an estimator and searches K, as scikit-learn's GridSearchCV
searches a grid.

For each candidate K, every demonstration is held out in turn: a model fitted on the others
reproduces it from its own start in its own frames, and the error is measured over its steps.
The error is whitened per block by the demos' spread (position | orientation for poses, all
axes otherwise), so it is unit-free and position and orientation weigh alike. The chosen K is
the smallest whose mean error is within ``tolerance`` of the best (fewer states generalise
with fewer demonstrations, and a flat curve gives no reason for more).
"""

from __future__ import annotations

import warnings

import numpy as np

from fathom.tphsmm import quaternion as quat


def reproduction_error(model, demo: np.ndarray, frames) -> float:
    """Whitened RMS distance between ``demo`` and the model's plan from its first state."""
    plan = model.reproduce(frames, demo[0], n_steps=len(demo))
    x = plan.x
    y = np.asarray(demo, dtype=float)
    if model.layout_ == "pose":
        y = y.copy()
        y[:, 3:] = quat.normalize(y[:, 3:])
        x = x.copy()
        x[:, 3:] = quat.align_hemisphere(x[:, 3:], y[:, 3:])
    err = (x - y) ** 2 * model.control_weights_[None]
    return float(np.sqrt(np.mean(err.sum(axis=1))))


class StateCountSearch:
    """A meta-estimator choosing K for a TP-HSMM by leave-one-demo-out reproduction error.

    Like scikit-learn's GridSearchCV: it wraps an estimator (anything with ``clone(n_states=K)``
    and the fitted model's ``reproduce``), fits a clone per candidate K and held-out demo, then
    refits the chosen K on every demo. The wrapped estimator is never changed.

    Learned: ``n_states_`` (the chosen K), ``curve_`` ((K, mean error) for each K that could be
    fitted), ``best_estimator_`` (the chosen K fitted on all demos).
    """

    def __init__(self, estimator, *, states_range: tuple[int, int] = (2, 8), tolerance: float = 0.02):
        lo, hi = (int(v) for v in states_range)
        if not 1 <= lo <= hi:
            raise ValueError(f"states_range must be (lowest, highest) with 1 <= lowest <= highest, got {states_range!r}")
        if not (np.isfinite(tolerance) and tolerance >= 0):
            raise ValueError(f"tolerance must be a non-negative number, got {tolerance!r}")
        self.estimator = estimator
        self.states_range = (lo, hi)
        self.tolerance = float(tolerance)

    def fit(self, demos, frames) -> "StateCountSearch":
        M = len(demos)
        if M < 3:
            raise ValueError(f"n_states='auto' holds one demo out at a time and needs at least 3 demos, got {M}")
        lo, hi = self.states_range
        curve = []
        for K in range(lo, hi + 1):
            errors = []
            try:
                for held in range(M):
                    train = [m for m in range(M) if m != held]
                    with warnings.catch_warnings():
                        warnings.simplefilter("ignore")  # a candidate's warnings are not the fit's
                        model = self.estimator.clone(n_states=K).fit([demos[m] for m in train], [frames[m] for m in train])
                    errors.append(reproduction_error(model, demos[held], frames[held]))
            except ValueError:
                continue  # too many states for these demos: not a candidate
            curve.append((K, float(np.mean(errors))))
        if not curve:
            raise ValueError(f"no number of states in {lo}..{hi} can be fitted to these demonstrations")
        best = min(e for _, e in curve)
        self.n_states_ = min(K for K, e in curve if e <= (1.0 + self.tolerance) * best)
        self.curve_ = tuple(curve)
        self.best_estimator_ = self.estimator.clone(n_states=self.n_states_).fit(demos, frames)
        return self
