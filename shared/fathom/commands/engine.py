"""``fathom engine``: the offshore cognitive engine service."""

from __future__ import annotations

NAME = "engine"
HELP = "run the offshore cognitive engine (mixed mapping, autonomous completion) over Zenoh"


def add_arguments(parser) -> None:
    parser.add_argument("--config", help="YAML settings file (section 'engine')")
    parser.add_argument("--router", help="offshore Zenoh router endpoint, e.g. tcp/127.0.0.1:7448")
    parser.add_argument("--task", help="task whose model to fetch (default valve)")
    parser.add_argument("--model-ref", dest="model_ref", help="registry alias or version (default active)")
    parser.add_argument("--model-file", dest="model_file", help="start with this model file")
    parser.add_argument("--cache-dir", dest="cache_dir", help="where verified models are kept")
    parser.add_argument("--restore-policy", dest="restore_policy", choices=("resume_mixed", "finish_autonomous"))
    parser.add_argument("--rate", dest="rate_hz", type=float, help="arm-target rate (Hz)")
    parser.add_argument("--auth-key-file", dest="auth_key_file", help="pre-shared key file (else $FATHOM_AUTH_KEY)")
    parser.add_argument("--insecure-dev", action="store_const", const=True, dest="insecure_dev",
                        help="run without a pre-shared key (development only)")
    parser.add_argument("--log-level", dest="log_level")


def run(args) -> int:
    from fathom.config import load_settings
    from fathom.services.engine.service import main
    from fathom.services.engine.settings import EngineSettings

    settings = load_settings(
        EngineSettings, args.config, router=args.router, task=args.task, model_ref=args.model_ref,
        model_file=args.model_file, cache_dir=args.cache_dir, restore_policy=args.restore_policy,
        rate_hz=args.rate_hz, auth_key_file=args.auth_key_file, insecure_dev=args.insecure_dev,
        log_level=args.log_level,
    )
    return main(settings)
