"""``fathom operator``: the onshore operator stand-in (scripted human in the local VR scene)."""

from __future__ import annotations

NAME = "operator"
HELP = "run the onshore operator stand-in: performs the scenario's task locally, sends pose + h_t"


def add_arguments(parser) -> None:
    from fathom.orchestration.commands._service import add_service_arguments

    add_service_arguments(parser, "operator", "onshore Zenoh router endpoint, e.g. tcp/127.0.0.1:7447")
    parser.add_argument("--scenario", help="scenario name (scenarios/NAME.yaml) or file")
    parser.add_argument("--model-file", dest="model_file", help="use this model instead of the registry's")
    parser.add_argument("--run-for", dest="run_for_s", type=float, help="stop after this many seconds")


def run(args) -> int:
    from fathom.orchestration.commands._service import common_overrides
    from fathom.config import load_settings
    from fathom.services.operator.service import main
    from fathom.services.operator.settings import OperatorSettings

    settings = load_settings(
        OperatorSettings, args.config, scenario=args.scenario, model_file=args.model_file, run_for_s=args.run_for_s,
        **common_overrides(args),
    )
    return main(settings)
