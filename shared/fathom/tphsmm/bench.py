"""Benchmark of the learning core: ``fathom bench core``.

Medians over repeated runs on the seeded synthetic valve-reach set (P=2 frames, M=6 demos,
T=200, D=7 pose, K=5), the configuration the paper quotes ~3 s for; ``fit_ms_family`` is the
same fit on a task of the pose-task family (tuning seed 0), which needs more EM iterations. The fit is the default
full TP-HSMM EM (left-right); ``fit_ms_paper`` is the paper's method (TP-GMM EM, then counts).
"""

from __future__ import annotations

import time

import numpy as np


def _median_ms(fn, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return float(np.median(times) * 1e3)


def bench_core(repeats: int = 20, progress=None) -> dict:
    from fathom.synthetic import pose_reach
    from fathom.tphsmm import TPHSMM, hsmm

    say = progress or (lambda msg: None)
    demos, frames, _ = pose_reach(8, 200, seed=1)
    fit = lambda: TPHSMM(n_states=5, seed=0).fit(demos[:6], frames[:6])  # noqa: E731
    say("fit")
    fit_ms = _median_ms(fit, max(5, repeats // 2))
    model = fit()
    fit_paper = lambda: TPHSMM(n_states=5, seed=0, method="paper").fit(demos[:6], frames[:6])  # noqa: E731
    fit_paper_ms = _median_ms(fit_paper, max(5, repeats // 2))
    new_frames = frames[7]
    x0 = demos[7][0]

    say("fit on a pose-task family task")
    from fathom.tphsmm.families import TUNING_SEEDS, pose_task

    task = pose_task(TUNING_SEEDS[0])
    fit_family = lambda: TPHSMM(n_states=5, seed=0).fit(task.demos, task.frames)  # noqa: E731
    fit_family_ms = _median_ms(fit_family, max(5, repeats // 2))
    family_model = fit_family()

    say("product of Gaussians")
    product_us = _median_ms(lambda: model.gaussians_in(new_frames), repeats * 10) * 1e3
    planner = model.planner(new_frames)

    say("forward variable")
    obs200 = planner.log_observation(demos[7])
    forward200 = _median_ms(
        lambda: hsmm.forward(model.transitions_, model.duration_pmf_, 200, initial=model.initial_, log_obs=obs200),
        repeats,
    )
    # T = 2000 observed steps with d_max = 300: the long-horizon, no-underflow case
    long_obs = np.repeat(obs200, 10, axis=0)
    long_dur = hsmm.duration_pmf(model.duration_mean_ * 10, model.duration_var_ * 100, 300)
    forward2000 = _median_ms(
        lambda: hsmm.forward(model.transitions_, long_dur, 2000, initial=model.initial_, log_obs=long_obs),
        max(3, repeats // 4),
    )

    say("LQT gains")
    gains_ms = _median_ms(lambda: model.lqt_gains(planner.sigma), repeats)

    say("replan")

    def replan():
        model.gaussians_in(new_frames)  # the product, as if the frames had just been perceived
        return planner.plan(x0, 200)  # forward (generative) + LQT rollout with the state's gains

    replan_ms = _median_ms(replan, repeats * 5)

    say("importance + mapping")
    mapper = model.mapper(frames[6], new_frames)
    x = demos[6][100]
    mapper.map(x)
    imp_us = _median_ms(lambda: mapper.map(x), repeats * 50) * 1e3

    return {
        "fit_ms": round(fit_ms, 3),
        "fit_em_iterations": int(model.n_iter_),
        "fit_ms_paper": round(fit_paper_ms, 3),
        "fit_ms_family": round(fit_family_ms, 3),
        "fit_em_iterations_family": int(family_model.n_iter_),
        "product_us": round(product_us, 2),
        "forward_ms_T200": round(forward200, 3),
        "forward_ms_T2000": round(forward2000, 3),
        "lqt_gains_ms": round(gains_ms, 3),
        "replan_ms": round(replan_ms, 3),
        "importance_map_us": round(imp_us, 2),
        "config": {"P": 2, "M": 6, "T": 200, "D": 7, "K": 5, "method": model.method, "topology": model.topology, "repeats": repeats},
    }
