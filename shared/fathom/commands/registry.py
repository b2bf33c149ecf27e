"""``fathom registry``: serve the model registry's Zenoh queryables."""

from __future__ import annotations

NAME = "registry"
HELP = "serve versioned TP-HSMM models over Zenoh (list, resolve, get, publish)"


def add_arguments(parser) -> None:
    parser.add_argument("--config", help="YAML settings file (section 'registry')")
    parser.add_argument("--router", help="Zenoh router endpoint of this island, e.g. tcp/127.0.0.1:7447")
    parser.add_argument("--store", dest="store_dir", help="store directory (registry.db + blobs/)")
    parser.add_argument("--seed-from", dest="seed_from",
                        help="model file or directory published on start for tasks that have no version yet")
    parser.add_argument("--auth-key-file", dest="auth_key_file", help="pre-shared key file (else $FATHOM_AUTH_KEY)")
    parser.add_argument("--insecure-dev", action="store_const", const=True, dest="insecure_dev",
                        help="run without a pre-shared key (development only)")
    parser.add_argument("--log-level", dest="log_level")


def run(args) -> int:
    from fathom.config import load_settings
    from fathom.services.registry.service import main
    from fathom.services.registry.settings import RegistrySettings

    settings = load_settings(
        RegistrySettings, args.config, router=args.router, store_dir=args.store_dir,
        seed_from=args.seed_from, log_level=args.log_level, insecure_dev=args.insecure_dev,
        auth_key_file=args.auth_key_file,
    )
    return main(settings)
