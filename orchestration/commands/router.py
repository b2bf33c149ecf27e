"""``fathom router --listen tcp/HOST:PORT``: the Zenoh router of one island."""

NAME = "router"
HELP = "run a Zenoh router for one island (scouting off) until SIGINT/SIGTERM"


def add_arguments(parser) -> None:
    parser.add_argument("--listen", action="append", required=True, metavar="ENDPOINT",
                        help="endpoint to listen on, e.g. tcp/127.0.0.1:7447 (repeatable)")
    parser.add_argument("--connect", action="append", default=None, metavar="ENDPOINT",
                        help="another router to connect to (same island only; repeatable)")
    parser.add_argument("--island", choices=["onshore", "offshore"], default=None,
                        help="the island this router serves: with credentials, its access control applies")
    parser.add_argument("--credentials", default=None,
                        help="the deployment's Zenoh users (user:password lines); else $FATHOM_ZENOH_CREDENTIALS. "
                             "With them only those users may connect")


def run(args) -> int:
    import logging

    from fathom.config import ServiceSettings, load_settings
    from fathom.services.router.service import serve

    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(name)s %(levelname)s %(message)s")
    from fathom.bus.access import CredentialsError

    try:
        stop_timeout_s = load_settings(ServiceSettings, None).stop_timeout_s  # (env FATHOM_STOP_TIMEOUT_S)
        return serve(args.listen, args.connect, credentials=args.credentials, island=args.island,
                     stop_timeout_s=stop_timeout_s)
    except CredentialsError as exc:
        print(f"fathom router: error: {exc}", file=__import__("sys").stderr)
        return 2
