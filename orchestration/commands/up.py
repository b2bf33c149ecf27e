"""``fathom up [SCENARIO]``: run the whole system locally (processes on loopback), in real time."""

from __future__ import annotations

from pathlib import Path

NAME = "up"
HELP = "start routers, registry, link, engine, arm and operator locally and run a scenario (default mixed-geo)"


def add_arguments(parser) -> None:
    parser.add_argument("scenario", nargs="?", default="mixed-geo", help="scenario name or file (default mixed-geo)")
    parser.add_argument("--runs", type=Path, default=Path("runs"),
                        help="where <id>/ run folders go, relative to the current directory (default ./runs)")
    parser.add_argument("--registry-store", type=Path, default=Path("var/registry"),
                        help="the registry's store, relative to the current directory (default ./var/registry, "
                             "where `fathom model list` looks)")
    parser.add_argument("--operator", choices=("script", "console", "none"), default="script",
                        help="who operates: the scripted stand-in (default), a person at `fathom console` (no time limit), "
                             "or none (a person attaches later: `fathom console --run RUN`)")
    parser.add_argument("--console-port", dest="console_port", type=int, default=None, help="the console page's port (default: a free one)")
    parser.add_argument("--ros2-face", dest="ros2_face", action="store_true", help="also publish the offshore state as ROS 2 topics (the scenario's ros2.face)")
    parser.add_argument("--arm-backend", dest="arm_backend", choices=("mujoco", "ros2"), default=None,
                        help="the arm the engine drives (the scenario's arm.backend): ros2 drives the MuJoCo arm as a ROS 2 node through the ROS 2 backend")


def run(args) -> int:
    """0: success; 1: the scenario failed; 2: bad input (before anything starts); 130: Ctrl-C."""
    from fathom.orchestration.runner.up import run_up
    from fathom.scenario import load_scenario

    scenario = load_scenario(args.scenario)
    scenario = scenario.with_ros2(face=getattr(args, "ros2_face", False), backend=getattr(args, "arm_backend", None))
    result, run_dir = run_up(scenario, runs_dir=args.runs, registry_dir=args.registry_store, operator=args.operator,
                             console_port=args.console_port)
    verdict = "SUCCESS" if result.success else "FAILED"
    t = "-" if result.time_to_complete_s is None else f"{result.time_to_complete_s:.1f} s"
    print(f"[up] {scenario.name}: {verdict} ({result.reason}); time to complete {t}; modes: "
          + " -> ".join(m for _, m, _ in result.modes))
    from fathom.orchestration.runner.result import coding_line, display_line

    for line in (coding_line(result), display_line(result)):
        if line:
            print(f"[up] {line}")
    print(f"[up] run folder: {run_dir}")
    if (run_dir / "recording.rrd").exists():
        print(f"[up] recording: fathom view {run_dir}")
    if result.reason == "interrupted":
        return 130
    return 0 if result.success else 1
