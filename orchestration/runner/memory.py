"""``fathom bench memory``: every service's resident memory over a long real run.

One ``fathom up`` deployment of mixed-geo whose judge never calls it done (the valve's
success angle set out of reach), so after the task the system runs on in its steady state for
``duration_s``: the operator streaming at 50 Hz, the link forwarding and shaping, the engine
holding with the task done (where its unlocated samples used to pile up), the arm's 1 kHz
loop, both routers and the registry. Each process's RSS is sampled every 10 s; the figure is
its growth from the first sample after ``warmup_s`` to the last taken while the deployment still
ran (none from its stop, when services write their files and exit), and the least-squares slope
of the samples after ``warmup_s`` scaled to 10 minutes (a shorter run's estimate).
"""

from __future__ import annotations

import tempfile
import threading
import time
from pathlib import Path

import numpy as np
import psutil


def _sample(stop: threading.Event, samples: dict, period_s: float, t0: float) -> None:
    me = psutil.Process()
    while not stop.wait(period_s):
        for p in me.children(recursive=True):  # the deployment's processes
            try:
                cmd, rss = p.cmdline(), p.memory_info().rss
            except psutil.Error:
                continue
            if "fathom" not in cmd:
                continue
            name = cmd[cmd.index("fathom") + 1]
            if name == "router" and "--island" in cmd:
                name = "router-" + cmd[cmd.index("--island") + 1]
            samples.setdefault(name, []).append((time.monotonic() - t0, rss))


def bench_memory(duration_s: float = 600.0, warmup_s: float = 60.0, progress=None, telemetry: bool = True,
                 sample_s: float = 10.0) -> dict:
    """``telemetry=False``: the services record nothing (env FATHOM_TELEMETRY=off), to tell the
    recording's share of the growth from the services' own."""
    from fathom.environment import set_for_children

    if not telemetry:
        set_for_children("FATHOM_TELEMETRY", "off")
    from fathom.orchestration.runner.up import run_up
    from fathom.scenario import load_scenario

    sc = load_scenario("mixed-geo")
    sc = sc.model_copy(update={"time_limit_s": duration_s, "success": sc.success.model_copy(update={"turn_deg": 1e6})})
    samples: dict = {}
    stop = threading.Event()
    with tempfile.TemporaryDirectory(prefix="fathom-memory-") as tmp:
        runs = Path(tmp) / "runs"
        t0 = time.monotonic()
        sampler = threading.Thread(target=_sample, args=(stop, samples, sample_s, t0), daemon=True)
        sampler.start()
        if progress:
            progress(f"mixed-geo held for {duration_s:g} s")
        running = [None]  # when the supervisor last printed a status line: the deployment ran

        def seen(line: str) -> None:
            if line.startswith("[up] t="):
                running[0] = time.monotonic() - t0

        try:
            run_up(sc, runs_dir=runs, registry_dir=Path(tmp) / "registry", progress=seen)
        finally:
            stop.set()
            sampler.join(15)
    # samples taken once the deployment began to stop (a service writing its files at exit, or
    # half of them gone) are not its steady state: only those up to the last status line count
    until = running[0] if running[0] is not None else float("inf")
    out = {}
    for name, rows in sorted(samples.items()):
        rows = [(t, rss) for t, rss in rows if t <= until]
        steady = [rss for t, rss in rows if t >= warmup_s]
        if len(steady) >= 2:
            out[f"{name}_growth_kB"] = round((steady[-1] - steady[0]) / 1024)
            out[f"{name}_rss_MB"] = round(steady[-1] / 2**20, 1)
        if len(steady) >= 3:  # the least-squares slope: a shorter run's figure for 10 minutes
            ts = np.array([t for t, _ in rows if t >= warmup_s])
            out[f"{name}_slope_kB_per_10min"] = round(float(np.polyfit(ts, np.array(steady) / 1024, 1)[0]) * 600)
    out["duration_s"], out["warmup_s"], out["sample_s"] = duration_s, warmup_s, sample_s
    return out
