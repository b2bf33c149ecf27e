"""``fathom up [SCENARIO]``: run the whole system locally (processes on loopback), in real time."""

from __future__ import annotations

from pathlib import Path

NAME = "up"
HELP = "start routers, registry, link, engine, arm and operator locally and run a scenario (default mixed-geo)"


def add_arguments(parser) -> None:
    parser.add_argument("scenario", nargs="?", default="mixed-geo", help="scenario name or file (default mixed-geo)")
    parser.add_argument("--runs", type=Path, default=None, help="where runs/<id>/ go (default ./runs)")
    parser.add_argument("--operator", choices=("script", "console"), default="script",
                        help="who operates: the scripted stand-in (default) or a person at `fathom console` (no time limit)")
    parser.add_argument("--console-port", dest="console_port", type=int, default=None, help="the console page's port (default: a free one)")


def run(args) -> int:
    from fathom.runner.up import run_up
    from fathom.scenario import ROOT, load_scenario

    scenario = load_scenario(args.scenario)
    result, run_dir = run_up(scenario, runs_dir=args.runs or ROOT / "runs", operator=args.operator, console_port=args.console_port)
    verdict = "SUCCESS" if result.success else "FAILED"
    t = "-" if result.time_to_complete_s is None else f"{result.time_to_complete_s:.1f} s"
    print(f"[up] {scenario.name}: {verdict} ({result.reason}); time to complete {t}; modes: "
          + " -> ".join(m for _, m, _ in result.modes))
    from fathom.runner.result import coding_line

    if coding_line(result):
        print(f"[up] {coding_line(result)}")
    print(f"[up] run folder: {run_dir}")
    if (run_dir / "recording.rrd").exists():
        print(f"[up] recording: fathom view {run_dir}")
    return 0 if result.success else 1
