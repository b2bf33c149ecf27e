"""``fathom bench sim``: how much faster than real time the in-process simulator runs.

Each scenario runs ``repeats`` times in this process (after one warm-up run, which pays for the
imports); the figure is simulated seconds per wall second, median over the repeats. The direct
scenario renders and encodes its wrist-camera video when offscreen GL is available, as
``fathom eval`` does; that rendering (software GL here, ~3 ms a frame at 25 frames/s) bounds
it, so the target (>= 20x real time on a 2-core machine) is read on the mixed-mode scenarios.
"""

from __future__ import annotations

import numpy as np

from fathom.environment import library_default

SCENARIOS = ("mixed-geo", "cut-midway", "flapping-leo", "direct-geo")


def bench_sim(repeats: int = 3, scenarios: tuple[str, ...] = SCENARIOS, progress=None) -> dict:
    library_default("MUJOCO_GL", "egl")
    from fathom.orchestration.runner.sim import run_sim
    from fathom.scenario import load_scenario

    say = progress or (lambda m: None)
    out: dict = {}
    run_sim(load_scenario("mixed-geo"))  # warm-up: imports, first-call caches
    factors = {}
    for name in scenarios:
        say(name)
        sc = load_scenario(name)
        runs = [run_sim(sc) for _ in range(repeats)]
        f = float(np.median([r.sim_s / r.wall_s for r in runs]))
        factors[name] = f
        out[f"{name}_x_realtime"] = round(f, 1)
        out[f"{name}_wall_s"] = round(float(np.median([r.wall_s for r in runs])), 3)
    # the direct baseline renders its camera in software (no GPU here: ~3 ms a frame at 25 fps)
    mixed = [f for name, f in factors.items() if not name.startswith("direct")]
    if mixed:
        out["min_x_realtime_mixed"] = round(min(mixed), 1)
    return out
