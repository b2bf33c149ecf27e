"""``fathom sim SCENARIO``: the same cores in one process on a virtual clock (no Zenoh).

``fathom sim SPEC --case N`` replays case N of a sweep spec alone (the same scenario and seed
the sweep ran) and records it with Rerun into ``--record`` (default ``runs/sim-<spec>-case-N``).
"""

from __future__ import annotations

from pathlib import Path

NAME = "sim"
HELP = "run a scenario in one process with a virtual clock: deterministic for a seed, faster than real time"


def add_arguments(parser) -> None:
    parser.add_argument("scenario", nargs="?", default="mixed-geo", help="scenario name or file, or a sweep spec with --case (default mixed-geo)")
    parser.add_argument("--seed", type=int, default=None, help="override the scenario's operator seed")
    parser.add_argument("--case", type=int, default=None, help="with a sweep spec: run its case N alone, recorded with Rerun")
    parser.add_argument("--record", type=Path, default=None, help="with --case: the run folder for the recording (default runs/sim-<spec>-case-N)")
    parser.add_argument("--out", type=Path, default=None, help="write the result JSON here")
    parser.add_argument("--quiet", action="store_true", help="no progress lines, only the verdict")
    parser.add_argument("--codec", choices=("raw", "deadband", "predictive"), default=None,
                        help="coding of the operator stream (default: the scenario's link.codec)")


def run(args) -> int:

    from fathom.environment import library_default

    library_default("MUJOCO_GL", "egl")
    from fathom.orchestration.runner.sim import run_sim
    from fathom.scenario import ROOT, load_scenario

    progress = None if args.quiet else (lambda msg: print(f"[sim] {msg}", flush=True))
    from fathom.orchestration.runner.sweep.spec import is_spec

    if is_spec(args.scenario):
        if args.case is None:
            raise ValueError(f"{args.scenario} is a sweep spec: give --case N to run one of its cases (or run it with fathom sweep)")
        if args.seed is not None:
            raise ValueError("--seed does not go with --case: the case has its own seed")
        from fathom.orchestration.runner.sweep.replay import replay_case
        from fathom.orchestration.runner.sweep.spec import load_spec

        spec = load_spec(args.scenario)
        run_dir = args.record or Path("runs") / f"sim-{spec.name}-case-{args.case}"
        case, result, recording = replay_case(spec, args.case, run_dir, progress=progress)
        scenario = case.scenario
        if not args.quiet:
            params = ", ".join(f"{k}={v}" for k, v in case.params.items())
            print(f"[sim] case {case.index} of {spec.name} (seed {case.run_seed}): {params}")
            print(f"[sim] recording: {recording} (fathom view {run_dir})")
    else:
        if args.case is not None:
            raise ValueError("--case needs a sweep spec (a file with `base` and `parameters`), not a scenario")
        scenario = load_scenario(args.scenario)
        result = run_sim(scenario, seed=args.seed, progress=progress, codec=args.codec)
    if args.out:
        result.write(args.out)
    verdict = "SUCCESS" if result.success else "FAILED"
    t = "-" if result.time_to_complete_s is None else f"{result.time_to_complete_s:.2f} s"
    print(f"[sim] {scenario.name}: {verdict} ({result.reason}); time to complete {t}; "
          f"{result.sim_s:.1f} s simulated in {result.wall_s:.1f} s ({result.sim_s / max(result.wall_s, 1e-9):.1f}x real time)")
    from fathom.orchestration.runner.result import coding_line, display_line

    for line in (coding_line(result), display_line(result)):
        if line:
            print(f"[sim] {line}")
    return 0 if result.success else 1
