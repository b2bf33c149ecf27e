"""Arguments every service command shares (the rest of its settings come from the same
pydantic settings: env FATHOM_<SECTION>_<FIELD> and the YAML section)."""

from __future__ import annotations


def add_service_arguments(parser, section: str, router_help: str) -> None:
    parser.add_argument("--config", help=f"YAML settings file (section '{section}')")
    parser.add_argument("--router", help=router_help)
    parser.add_argument("--auth-key-file", dest="auth_key_file", help="pre-shared key file (else $FATHOM_AUTH_KEY)")
    parser.add_argument("--insecure-dev", action="store_const", const=True, dest="insecure_dev",
                        help="run without a pre-shared key (development only)")
    parser.add_argument("--log-level", dest="log_level")


def common_overrides(args) -> dict:
    """The shared arguments as settings overrides (None: not given, keep env/YAML/default)."""
    return {"router": args.router, "auth_key_file": args.auth_key_file, "insecure_dev": args.insecure_dev,
            "log_level": args.log_level}
