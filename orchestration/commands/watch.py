"""``fathom watch SCENARIO``: judge a running deployment (compose's one-shot supervisor).

Attaches to both islands, applies the scenario's scheduled link cuts through the control API,
shows progress (and a warning when the arm's 1 kHz loop misses deadlines), and ends the run at
the verdict: it prints it and writes result.json at once, then ends the link's accounting with a
"finish" request (the link writes its final accounting, timeline included, into the run folder)
and completes result.json (bandwidth, bandwidth_by_mode, arm loop timing) and the bandwidth
report from it, as ``fathom up`` does after its stop. A link that does not answer (paused,
unplugged from both islands) is waited for ``--accounting-wait`` seconds. It sees no processes,
so a service whose stream falls silent (arm state 3 s, engine status 4 s) is named at once, and
ends the run as stopped if it stays silent for ``--restart-grace`` seconds (Docker may be
restarting it). A service that comes back is seen as a new process by its messages' sender id
(random per process start, :func:`fathom.wire.auth.sender_of`): said at once, and recorded in
result.json's ``restarts_seen`` and the recording's ``supervisor/restarts`` (the judge's part of
the run's recording, opened at the first restart when the run has a recording id). Exits 0
only on success.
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
    parser.add_argument("--restart-grace", type=float, default=None,
                        help="seconds a silent service may take to come back (Docker restarting it) before the run fails "
                             "(default 30: Supervisor.RESTART_GRACE_S); it is named at once")
    parser.add_argument("--person", action="store_true",
                        help="a person drives (the console): no time limit, the judge waits for them")
    parser.add_argument("--accounting-wait", type=float, default=20.0,
                        help="seconds to wait for the link's final accounting after the verdict (default 20)")


def run(args) -> int:
    import time

    from fathom.config import ServiceSettings, load_settings
    from fathom.orchestration.runner.judge import Supervisor
    from fathom.scenario import load_scenario
    from fathom.signals import StopOnSignal
    from fathom.telemetry import Telemetry
    from fathom.telemetry.recording import run_start as recording_start
    from fathom.wire.auth import load_key

    scenario = load_scenario(args.scenario)
    # The run's clock, recording and key: the common settings the services read too (env
    # FATHOM_RUN_START, FATHOM_RECORDING_ID, FATHOM_TELEMETRY, FATHOM_AUTH_KEY_FILE).
    common = load_settings(ServiceSettings, None)
    key = load_key(args.key_file or common.auth_key_file)
    if key is None:
        raise ValueError("fathom watch needs the link's pre-shared key (--key-file or $FATHOM_AUTH_KEY)")
    stop = StopOnSignal().event
    t0 = time.perf_counter()
    args.out.mkdir(parents=True, exist_ok=True)
    # Without a run start, in a recorded run (compose sets a recording id), the recording's
    # zero, which the run's first service wrote into the run folder; so result.json's run times
    # are the recording's run_time (without either: this start)
    run_start = common.run_start
    if run_start is None and common.recording_id:
        (args.out / "rerun").mkdir(exist_ok=True)
        run_start = recording_start(args.out / "rerun")
    # the judge's part of the run's recording (none without a recording id): opened at the
    # first restart it hears, as fathom up's supervisor does
    with Supervisor(scenario, args.onshore, args.offshore, key, progress=lambda m: print(m, flush=True),
                    open_recording=lambda: Telemetry.open("supervisor", args.out, common.recording_id, enabled=common.telemetry,
                                                          start_time=run_start, part_s=common.telemetry_part_s),
                    run_start=run_start, time_limit=not args.person) as sup:
        sup.attach(timeout_s=120.0)
        reason = sup.run(stop, dead=lambda: sup.silent_beyond(args.restart_grace))
        wall = time.perf_counter() - t0
        result = sup.finish(reason, args.out, wall, runner="watch")  # the verdict, before any wait
        verdict = "SUCCESS" if result.success else "FAILED"
        print(f"[watch] {scenario.name}: {verdict} ({result.reason}); result in {args.out / 'result.json'}", flush=True)
        stats_file = args.out / "link_stats.json"
        sup.link_stats = sup.final_accounting(args.accounting_wait, stats_file)
        result = sup.finish(reason, args.out, wall, stats_file=stats_file if stats_file.exists() else None, runner="watch")
    for r in result.restarts_seen:
        print(f"[watch] restart seen: {r['service']} (a new process at run time {r['heard_at']:.1f} s, "
              f"silent {r['silent_s']:.1f} s before)", flush=True)
    loop = result.arm_loop
    if loop:
        print(f"[watch] arm loop: {loop['late_steps']} of {loop['steps'] + loop['skipped']} steps late "
              f"({100 * loop['late_fraction']:.3f} %), max {loop['max_late_ms']:.2f} ms late, "
              f"p99 step {loop['step_us_p99']:.0f} us ({loop['priority']})", flush=True)
    print(f"[watch] run folder complete: {', '.join(sorted(p.name for p in args.out.iterdir()))}", flush=True)
    return 0 if result.success else 1
