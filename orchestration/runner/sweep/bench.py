"""``fathom bench sweep``: what the sweep machinery costs per case, and how it scales.

The same ``CASES`` cases (mixed teleop over GEO, robot valve moved <= 20 cm / turned <= 45 deg:
cases that all succeed, so each takes about the same time) run three ways:

1. directly: a loop of ``run_sim`` in this process (the reference: no Ray, no Parquet);
2. a sweep on local Ray with one worker; 3. the same with two workers.

Overhead per case (one worker) = (the sweep's time from its worker being ready to the last
case stored - the sum of the cases' own ``run_sim`` times, as the worker measured them) / cases,
given as a percentage of the mean case time: Ray's calls, the transfer of the row, the
Parquet part written per case and the progress. The reference for the two-worker speed-up is
what the machine itself allows: the same cases on a pool of one and of two plain OS processes
(``multiprocessing``, spawned and warmed like Ray's workers, no Ray, no Parquet), timed the same
way; ``ray_scaling_efficiency`` is Ray's speed-up over the pool's. Ray's start and the worker's imports (paid
once per sweep) are given apart (``startup_s``). The two-worker speed-up compares cases per
second over the same window. On a machine shared with other work these move with the load:
each sweep runs ``REPEATS`` times, one and two workers in turn, and the best run of each counts
(the one least slowed by the others); the load average is printed beside the figures.
"""

from __future__ import annotations

import os
import tempfile
import time

import numpy as np

from fathom.environment import library_default

CASES = 24
REPEATS = 2
_POOL_RUNNER = None  # a pool process's CaseRunner (set by _pool_warm)


def bench_spec(cases: int = CASES):
    from fathom.orchestration.runner.sweep.spec import SweepSpec

    return SweepSpec(name="bench", base="mixed-geo", seed=3, cases=cases,
                     parameters={"valve_offset_m": {"uniform": [0.0, 0.2]}, "valve_rotation_deg": {"uniform": [0.0, 45.0]}})


def _pool_warm(spec_json: str) -> None:
    global _POOL_RUNNER
    from fathom.orchestration.runner.sweep.case import CaseRunner
    from fathom.orchestration.runner.sweep.spec import SweepSpec

    _POOL_RUNNER = CaseRunner(SweepSpec.model_validate_json(spec_json))
    _POOL_RUNNER.warm()


def _pool_case(index: int) -> float:
    row = _POOL_RUNNER.run(index)
    return float(row["wall_s"])


def _pool_ready(_: int) -> int:
    time.sleep(0.3)  # long enough that each process takes one: all have warmed before timing
    return os.getpid()


def plain_processes(spec, workers: int) -> float:
    """Seconds the spec's cases take on a warm pool of ``workers`` plain processes."""
    import multiprocessing as mp

    with mp.get_context("spawn").Pool(workers, initializer=_pool_warm, initargs=(spec.model_dump_json(),)) as pool:
        pool.map(_pool_ready, range(workers), chunksize=1)
        t0 = time.perf_counter()
        list(pool.imap_unordered(_pool_case, range(spec.cases), chunksize=1))
        return time.perf_counter() - t0


def bench_sweep(cases: int = CASES, repeats: int = REPEATS, workers: tuple[int, ...] = (1, 2), progress=None) -> dict:
    """``workers``: the worker counts to run (the speed-up figures need both 1 and 2)."""
    library_default("MUJOCO_GL", "egl")
    from fathom.orchestration.runner.sim import run_sim
    from fathom.orchestration.runner.sweep.execute import run_sweep
    from fathom.orchestration.runner.sweep.store import read_results
    from fathom.tphsmm import TPHSMM

    say = progress or (lambda m: None)
    spec = bench_spec(cases)
    base = spec.base_scenario()
    model = TPHSMM.load(base.path(base.model))
    built = [spec.case(i, base) for i in range(cases)]
    run_sim(built[0].scenario, seed=built[0].run_seed, model=model)  # warm-up: imports, caches
    say(f"direct: {cases} cases in this process")
    t0 = time.perf_counter()
    direct = [run_sim(c.scenario, seed=c.run_seed, model=model) for c in built]
    direct_s = time.perf_counter() - t0
    out: dict = {"cases": cases, "cpu_count": os.cpu_count(), "load_avg_1min_before": round(os.getloadavg()[0], 2),
                 "direct_s": round(direct_s, 2), "direct_case_s_mean": round(direct_s / cases, 3)}
    best: dict[int, tuple] = {}
    pool_s: dict[int, float] = {}
    for rep in range(repeats):
        for n_workers in workers:
            say(f"reference: a pool of {n_workers} plain process(es), run {rep + 1} of {repeats}")
            pool_s[n_workers] = min(pool_s.get(n_workers, float("inf")), plain_processes(spec, n_workers))
            say(f"sweep on local Ray, {n_workers} worker(s), run {rep + 1} of {repeats}")
            with tempfile.TemporaryDirectory(prefix="fathom-bench-sweep-") as tmp:
                res = run_sweep(spec, tmp, workers=n_workers)
                rows = read_results(tmp).to_pylist()
            if n_workers not in best or res.loop_s < best[n_workers][0].loop_s:
                best[n_workers] = (res, rows)
    rates = {}
    for n_workers, (res, rows) in best.items():
        case_s = float(np.sum([r["wall_s"] for r in rows]))
        rates[n_workers] = cases / res.loop_s
        out[f"w{n_workers}_startup_s"] = round(res.startup_s, 2)
        out[f"w{n_workers}_loop_s"] = round(res.loop_s, 2)
        out[f"w{n_workers}_cases_per_s"] = round(rates[n_workers], 3)
        if n_workers == 1:
            overhead = (res.loop_s - case_s) / cases
            out["w1_case_s_mean"] = round(case_s / cases, 3)
            out["w1_overhead_per_case_ms"] = round(1000 * overhead, 1)
            out["w1_overhead_pct"] = round(100 * overhead / (case_s / cases), 2)
            out["w1_vs_direct"] = round(res.loop_s / direct_s, 3)
        same = all(r["success"] == d.success and r["time_to_complete_s"] == d.time_to_complete_s for r, d in
                   zip(sorted(rows, key=lambda r: r["case"]), direct))
        out[f"w{n_workers}_rows_match_direct"] = bool(same)
    for n_workers, seconds in pool_s.items():
        out[f"pool_w{n_workers}_s"] = round(seconds, 2)
    if 1 in rates and 2 in rates:
        out["speedup_2_vs_1"] = round(rates[2] / rates[1], 2)
        out["pool_speedup_2_vs_1"] = round(pool_s[1] / pool_s[2], 2)
        out["ray_scaling_efficiency"] = round(out["speedup_2_vs_1"] / out["pool_speedup_2_vs_1"], 3)
    out["load_avg_1min_after"] = round(os.getloadavg()[0], 2)
    return out
