"""``fathom registry``: serve the model registry's Zenoh queryables."""

from __future__ import annotations

NAME = "registry"
HELP = "serve versioned TP-HSMM models over Zenoh (list, resolve, get, publish)"


def add_arguments(parser) -> None:
    from fathom.orchestration.commands._service import add_service_arguments

    add_service_arguments(parser, "registry", "Zenoh router endpoint of this island, e.g. tcp/127.0.0.1:7447")
    parser.add_argument("--store", dest="store_dir", help="store directory (registry.db + blobs/)")
    parser.add_argument("--seed-from", dest="seed_from",
                        help="model file or directory published on start for tasks that have no version yet")


def run(args) -> int:
    from fathom.orchestration.commands._service import common_overrides
    from fathom.config import load_settings
    from fathom.services.registry.service import main
    from fathom.services.registry.settings import RegistrySettings

    settings = load_settings(
        RegistrySettings, args.config, store_dir=args.store_dir, seed_from=args.seed_from, **common_overrides(args),
    )
    return main(settings)
