"""``fathom console``: the onshore operator station in the browser (a person as the operator)."""

from __future__ import annotations

NAME = "console"
HELP = "run the onshore operator station: a local web page to drive the tool, publishes what the scripted operator does"


def add_arguments(parser) -> None:
    from fathom.orchestration.commands._service import add_service_arguments

    add_service_arguments(parser, "console", "onshore Zenoh router endpoint, e.g. tcp/127.0.0.1:7447")
    parser.add_argument("--scenario", help="scenario name (scenarios/NAME.yaml) or file: the operator's scene")
    parser.add_argument("--model-file", dest="model_file", help="use this model instead of the registry's")
    parser.add_argument("--host", help="address to serve the page on (default 127.0.0.1)")
    parser.add_argument("--port", type=int, help="page port (default 8765; 0: a free one)")
    parser.add_argument("--stats-file", dest="stats_file", help="write counters and input-to-publish latencies here on exit")
    parser.add_argument("--run-for", dest="run_for_s", type=float, help="stop after this many seconds (default: no limit)")


def run(args) -> int:
    from fathom.orchestration.commands._service import common_overrides
    from fathom.config import load_settings
    from fathom.services.console.service import main
    from fathom.services.console.settings import ConsoleSettings

    settings = load_settings(
        ConsoleSettings, args.config, scenario=args.scenario, model_file=args.model_file, host=args.host, port=args.port,
        stats_file=args.stats_file, run_for_s=args.run_for_s, **common_overrides(args),
    )
    return main(settings)
