"""``fathom router --listen tcp/HOST:PORT``: the Zenoh router of one island."""

NAME = "router"
HELP = "run a Zenoh router for one island (scouting off) until SIGINT/SIGTERM"


def add_arguments(parser) -> None:
    parser.add_argument("--listen", action="append", required=True, metavar="ENDPOINT",
                        help="endpoint to listen on, e.g. tcp/127.0.0.1:7447 (repeatable)")
    parser.add_argument("--connect", action="append", default=None, metavar="ENDPOINT",
                        help="another router to connect to (same island only; repeatable)")


def run(args) -> int:
    import logging

    from fathom.services.router.service import serve

    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(name)s %(levelname)s %(message)s")
    return serve(args.listen, args.connect)
