"""``fathom watch SCENARIO``: judge a running deployment (compose's one-shot supervisor).

Attaches to both islands, applies the scenario's scheduled link cuts through the control API,
shows progress, writes result.json (and the bandwidth report) and exits 0 only on success.
"""

from __future__ import annotations

from pathlib import Path

NAME = "watch"
HELP = "supervise a running deployment for a scenario: cuts, progress, verdict (exit 0 on success)"


def add_arguments(parser) -> None:
    parser.add_argument("scenario", nargs="?", default="mixed-geo")
    parser.add_argument("--onshore", required=True, help="onshore router endpoint")
    parser.add_argument("--offshore", required=True, help="offshore router endpoint")
    parser.add_argument("--key-file", help="pre-shared key file (else $FATHOM_AUTH_KEY_FILE / $FATHOM_AUTH_KEY)")
    parser.add_argument("--out", type=Path, default=Path("runs/watch"), help="where result.json goes")


def run(args) -> int:
    import os
    import signal
    import threading
    import time

    from fathom.runner.up import Supervisor
    from fathom.scenario import load_scenario
    from fathom.wire.auth import load_key

    scenario = load_scenario(args.scenario)
    key = load_key(args.key_file or os.environ.get("FATHOM_AUTH_KEY_FILE"))
    if key is None:
        raise ValueError("fathom watch needs the link's pre-shared key (--key-file or $FATHOM_AUTH_KEY)")
    stop = threading.Event()
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda *_: stop.set())
    t0 = time.perf_counter()
    args.out.mkdir(parents=True, exist_ok=True)
    with Supervisor(scenario, args.onshore, args.offshore, key, progress=lambda m: print(m, flush=True)) as sup:
        sup.attach(timeout_s=120.0)
        reason = sup.run(stop)
        result = sup.finish(reason, args.out, time.perf_counter() - t0, runner="watch")
    verdict = "SUCCESS" if result.success else "FAILED"
    print(f"[watch] {scenario.name}: {verdict} ({result.reason}); result in {args.out / 'result.json'}", flush=True)
    return 0 if result.success else 1
