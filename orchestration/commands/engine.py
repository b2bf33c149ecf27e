"""``fathom engine``: the offshore cognitive engine service."""

from __future__ import annotations

NAME = "engine"
HELP = "run the offshore cognitive engine (mixed mapping, autonomous completion) over Zenoh"


def add_arguments(parser) -> None:
    from fathom.orchestration.commands._service import add_service_arguments

    add_service_arguments(parser, "engine", "offshore Zenoh router endpoint, e.g. tcp/127.0.0.1:7448")
    parser.add_argument("--task", help="task whose model to fetch (default valve)")
    parser.add_argument("--model-ref", dest="model_ref", help="registry alias or version (default active)")
    parser.add_argument("--model-file", dest="model_file", help="start with this model file")
    parser.add_argument("--cache-dir", dest="cache_dir", help="where verified models are kept")
    parser.add_argument("--restore-policy", dest="restore_policy", choices=("resume_mixed", "finish_autonomous"))
    parser.add_argument("--rate", dest="rate_hz", type=float, help="arm-target rate (Hz)")


def run(args) -> int:
    from fathom.orchestration.commands._service import common_overrides
    from fathom.config import load_settings
    from fathom.services.engine.service import main
    from fathom.services.engine.settings import EngineSettings

    settings = load_settings(
        EngineSettings, args.config, task=args.task, model_ref=args.model_ref, model_file=args.model_file,
        cache_dir=args.cache_dir, restore_policy=args.restore_policy, rate_hz=args.rate_hz, **common_overrides(args),
    )
    return main(settings)
