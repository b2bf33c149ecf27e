"""``fathom sim SCENARIO``: the same cores in one process on a virtual clock (no Zenoh)."""

from __future__ import annotations

from pathlib import Path

NAME = "sim"
HELP = "run a scenario in one process with a virtual clock: deterministic for a seed, faster than real time"


def add_arguments(parser) -> None:
    parser.add_argument("scenario", nargs="?", default="mixed-geo", help="scenario name or file (default mixed-geo)")
    parser.add_argument("--seed", type=int, default=None, help="override the scenario's operator seed")
    parser.add_argument("--out", type=Path, default=None, help="write the result JSON here")
    parser.add_argument("--quiet", action="store_true", help="no progress lines, only the verdict")


def run(args) -> int:
    import os

    os.environ.setdefault("MUJOCO_GL", "egl")  # offscreen camera for the direct baseline's video
    from fathom.runner.sim import run_sim
    from fathom.scenario import load_scenario

    scenario = load_scenario(args.scenario)
    progress = None if args.quiet else (lambda msg: print(f"[sim] {msg}", flush=True))
    result = run_sim(scenario, seed=args.seed, progress=progress)
    if args.out:
        result.write(args.out)
    verdict = "SUCCESS" if result.success else "FAILED"
    t = "-" if result.time_to_complete_s is None else f"{result.time_to_complete_s:.2f} s"
    print(f"[sim] {scenario.name}: {verdict} ({result.reason}); time to complete {t}; "
          f"{result.sim_s:.1f} s simulated in {result.wall_s:.1f} s ({result.sim_s / max(result.wall_s, 1e-9):.1f}x real time)")
    return 0 if result.success else 1
