"""``fathom link --onshore tcp/...:7447 --offshore tcp/...:7448 --profile netem/geo-vsat.yaml``.

With ``--control OP`` it is a client instead: it sends one control request (cut, restore,
set_profile, stats, state) to a running link through an island's router and prints the reply.
"""

NAME = "link"
HELP = "the satellite link: forward and shape traffic between the onshore and offshore islands"


def add_arguments(parser) -> None:
    parser.add_argument("--onshore", help="onshore island's router endpoint (default tcp/127.0.0.1:7447)")
    parser.add_argument("--offshore", help="offshore island's router endpoint (default tcp/127.0.0.1:7448)")
    parser.add_argument("--profile", help="link profile YAML (default netem/lab.yaml)")
    parser.add_argument("--config", help="fathom config YAML (section 'link:')")
    parser.add_argument("--seed", type=int, help="seed for jitter, loss and random outages")
    parser.add_argument("--stats-file", help="where to write the JSON accounting at stop")
    parser.add_argument("--run-dir", help="run directory (default runs/current)")
    parser.add_argument("--auth-key-file", help="pre-shared key file (else $FATHOM_AUTH_KEY)")
    parser.add_argument("--insecure-dev", action="store_true", default=None,
                        help="run without a pre-shared key (development only)")
    parser.add_argument("--control", choices=["cut", "restore", "set_profile", "stats", "state", "finish"],
                        help="send this request to a running link instead of running one")
    parser.add_argument("--via", help="router to send --control through (default: --onshore)")
    parser.add_argument("--duration-s", type=float, help="with --control cut: restore after this long")


def run(args) -> int:
    import logging
    import sys

    from fathom.bus.session import StopRequested
    from fathom.config import load_settings
    from fathom.signals import StopOnSignal
    from fathom.services.link.profile import load_profile
    from fathom.services.link.service import LinkSettings, serve
    from fathom.wire.auth import require_key

    settings = load_settings(
        LinkSettings, args.config, onshore=args.onshore, offshore=args.offshore, profile=args.profile,
        seed=args.seed, stats_file=args.stats_file, run_dir=args.run_dir, auth_key_file=args.auth_key_file,
        insecure_dev=args.insecure_dev,
    )
    logging.basicConfig(level=settings.log_level, format="%(asctime)s %(name)s %(levelname)s %(message)s")
    key = require_key(settings)
    if args.control:
        return _control(args, settings, key)
    profile = load_profile(settings.profile)
    stopper = StopOnSignal(exit_within_s=settings.stop_timeout_s, name="fathom link")
    try:
        stats = serve(settings, profile, key, stopper.event)
    except StopRequested as exc:  # a signal while waiting for a router: stop at once
        print(f"fathom link: {exc}", file=sys.stderr)
        return stopper.exit_code
    except ConnectionError as exc:
        print(f"fathom link: error: {exc}", file=sys.stderr)
        return 1
    path = settings.stats_file or settings.run_dir / "link_stats.json"
    print(f"fathom link: stopped; accounting in {path}", flush=True)
    return 0 if stats is not None else 1


def _control(args, settings, key) -> int:
    import json

    from fathom.bus import open_session
    from fathom.services.link.control import request_link

    extra = {}
    if args.control == "cut" and args.duration_s is not None:
        extra["duration_s"] = args.duration_s
    if args.control == "set_profile":
        if not args.profile:
            raise ValueError("--control set_profile needs --profile FILE (a path the link can read)")
        extra["profile"] = args.profile
    with open_session(args.via or settings.onshore) as session:
        reply = request_link(session, args.control, key=key, **extra)
    print(json.dumps(reply, indent=1))
    return 0
