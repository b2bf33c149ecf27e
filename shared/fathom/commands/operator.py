"""``fathom operator``: the onshore operator stand-in (scripted human in the local VR scene)."""

from __future__ import annotations

NAME = "operator"
HELP = "run the onshore operator stand-in: performs the scenario's task locally, sends pose + h_t"


def add_arguments(parser) -> None:
    parser.add_argument("--config", help="YAML settings file (section 'operator')")
    parser.add_argument("--router", help="onshore Zenoh router endpoint, e.g. tcp/127.0.0.1:7447")
    parser.add_argument("--scenario", help="scenario name (scenarios/NAME.yaml) or file")
    parser.add_argument("--model-file", dest="model_file", help="use this model instead of the registry's")
    parser.add_argument("--run-for", dest="run_for_s", type=float, help="stop after this many seconds")
    parser.add_argument("--auth-key-file", dest="auth_key_file", help="pre-shared key file (else $FATHOM_AUTH_KEY)")
    parser.add_argument("--insecure-dev", action="store_const", const=True, dest="insecure_dev",
                        help="run without a pre-shared key (development only)")
    parser.add_argument("--log-level", dest="log_level")


def run(args) -> int:
    from fathom.config import load_settings
    from fathom.services.operator.service import main
    from fathom.services.operator.settings import OperatorSettings

    settings = load_settings(
        OperatorSettings, args.config, router=args.router, scenario=args.scenario, model_file=args.model_file,
        run_for_s=args.run_for_s, auth_key_file=args.auth_key_file, insecure_dev=args.insecure_dev,
        log_level=args.log_level,
    )
    return main(settings)
