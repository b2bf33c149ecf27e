"""``fathom console``: the onshore operator station in the browser (a person as the operator)."""

from __future__ import annotations

NAME = "console"
HELP = "run the onshore operator station: a local web page to drive the tool, publishes what the scripted operator does"


def add_arguments(parser) -> None:
    from fathom.orchestration.commands._service import add_service_arguments

    add_service_arguments(parser, "console", "onshore Zenoh router endpoint, e.g. tcp/127.0.0.1:7447")
    parser.add_argument("--run", dest="run", help="attach to the running deployment of this run folder "
                                                  "(`fathom up --operator none`): its router, key, credentials and scenario")
    parser.add_argument("--scenario", help="scenario name (scenarios/NAME.yaml) or file: the operator's scene")
    parser.add_argument("--codec", choices=("raw", "deadband", "predictive"),
                        help="operator stream coding (default: the scenario's link.codec)")
    parser.add_argument("--model-file", dest="model_file", help="use this model instead of the registry's")
    parser.add_argument("--host", help="address to serve the page on (default 127.0.0.1)")
    parser.add_argument("--port", type=int, help="page port (default 8765; 0: a free one)")
    parser.add_argument("--allow-remote", dest="allow_remote", action="store_const", const=True,
                        help="allow --host beyond loopback (the page is then reachable from the network; a warning is logged)")
    parser.add_argument("--token-file", dest="token_file", help="the page's secret token (default: a new one at each start)")
    parser.add_argument("--origin", dest="origins", action="append",
                        help="the page's origin as the browser sees it (scheme://host:port; repeatable), e.g. a published container port")
    parser.add_argument("--stats-file", dest="stats_file", help="write counters and input-to-publish latencies here on exit")
    parser.add_argument("--run-for", dest="run_for_s", type=float, help="stop after this many seconds (default: no limit)")


START_HINT = ("start a deployment with a person at the controls: `fathom up --operator console` "
              "(or `fathom up --operator none`, then `fathom console --run RUN`)")


def attach(run_dir: str) -> dict:
    """The settings a console needs to join the deployment of ``run_dir`` (written by ``fathom
    up``): its onshore router, key, Zenoh credentials (as the operator) and scenario; ValueError
    (one line) when there is none to join."""
    import json
    from pathlib import Path

    from fathom.bus.access import ENV_CREDENTIALS, ENV_USER
    from fathom.environment import set_for_children

    run = Path(run_dir)
    try:
        dep = json.loads((run / "deployment.json").read_text())
    except (OSError, ValueError):
        raise ValueError(f"{run} is not a run folder of `fathom up` (no deployment.json): {START_HINT}") from None
    if (run / "result.json").exists():
        raise ValueError(f"the run in {run} is over (it has its result.json): {START_HINT}")
    if dep.get("operator") == "script":
        raise ValueError(f"the run in {run} has the scripted operator at the controls: {START_HINT}")
    if dep.get("operator") == "console":
        raise ValueError(f"the run in {run} has its own console (its URL is in `fathom up`'s output): {START_HINT}")
    key, credentials = run / "link.key", run / "zenoh-users.txt"
    if not key.is_file():
        raise ValueError(f"{run} has no link.key: {START_HINT}")
    if credentials.is_file():  # (read by the Zenoh session this process opens)
        set_for_children(ENV_CREDENTIALS, str(credentials))
        set_for_children(ENV_USER, "operator")  # the console publishes what the operator would
    return {"router": dep.get("onshore"), "auth_key_file": str(key), "scenario": dep.get("scenario"),
            "stats_file": str(run / "console_stats.json"), "run_dir": str(run)}


def run(args) -> int:
    import sys

    from fathom.orchestration.commands._service import common_overrides
    from fathom.config import load_settings
    from fathom.services.console.settings import ConsoleSettings
    from fathom.wire.auth import load_key

    overrides = common_overrides(args)
    if args.run:
        try:
            joined = attach(args.run)
        except ValueError as exc:
            print(f"fathom console: {exc}", file=sys.stderr)
            return 2
        overrides.update({k: v for k, v in joined.items() if k in overrides and overrides[k] is None})
        args.scenario = args.scenario or joined["scenario"]
        args.stats_file = args.stats_file or joined["stats_file"]
        overrides["run_dir"] = joined["run_dir"]  # its counters and coded-stream accounting go into that run
    settings = load_settings(
        ConsoleSettings, args.config, scenario=args.scenario, codec=args.codec, model_file=args.model_file, host=args.host, port=args.port,
        allow_remote=args.allow_remote, token_file=args.token_file, origins=args.origins,
        stats_file=args.stats_file, run_for_s=args.run_for_s, **overrides,
    )
    if not args.run and settings.auth_key_file is None and not settings.insecure_dev and load_key(None) is None:
        # on its own, with no deployment to publish to: say how to get one
        print(f"fathom console: no deployment to drive (no key, no --run): {START_HINT}", file=sys.stderr)
        return 2
    from fathom.services.console.service import main  # (seconds of imports: after the checks)

    return main(settings)
