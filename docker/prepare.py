"""compose's first container: the link's pre-shared key and a fresh run folder, before any
service; at the stop, the run's recording put together from the services' parts.

    python docker/prepare.py [--keys /data/keys] [--runs /data/runs] [--keep 5] [--serve]

- Key: kept if the key volume has one, else a new random one (fathom.wire.auth.write_key_file,
  owner-only). It lives in a volume, never in the checkout.
- Zenoh users (``zenoh-users.txt`` beside the key): kept, else new random passwords for every
  service (fathom.bus.access.write_credentials); the routers admit only these users.
- Run folder: the services write this run into ``<runs>/current`` (FATHOM_RUN_DIR). What an
  earlier ``up`` left there moves to ``<runs>/previous-<UTC stamp>`` first, so this run's
  recording is not merged with the last one's; only the newest ``--keep`` of those are kept.
  Copying ``current`` out copies this run and nothing older.
- ``--serve`` (compose): then mark this container healthy and idle until SIGTERM (it must not
  exit: ``--exit-code-from`` stops everything at the first exit). On SIGTERM, i.e. when the
  stack stops, wait until the services have written their parts (the rerun parts stop changing,
  at most ``--merge-wait`` s) and merge them into ``current/recording.rrd``, as ``fathom up``
  does after its stop.
"""

from __future__ import annotations

import argparse
import shutil
import sys
import time
from datetime import datetime, timezone
from pathlib import Path

ARCHIVE_PREFIX = "previous-"
CURRENT = "current"


def ensure_key(folder: Path) -> str:
    from fathom.wire.auth import load_key, write_key_file

    path = folder / "link.key"
    if path.exists() and path.stat().st_size:
        load_key(path)  # an existing key must still be a valid one: fail here, clearly, not later
        return f"kept the existing key in {path}"
    return f"new key in {write_key_file(path)}"


def ensure_credentials(folder: Path) -> str:
    from fathom.bus.access import write_credentials

    path = folder / "zenoh-users.txt"
    existed = path.exists()
    write_credentials(path)  # an existing file must still be valid: fails clearly otherwise
    return f"{'kept the existing' if existed else 'new'} Zenoh users in {path}"


def archive_run(runs: Path, now: datetime | None = None, keep: int = 5) -> tuple[Path | None, list[Path]]:
    """Move ``runs/current`` (when it holds anything) to a new ``previous-*`` folder, keep the
    newest ``keep`` of those, and leave an empty ``current``. Returns (the archive, the removed)."""
    current = runs / CURRENT
    dest = None
    if current.is_dir() and any(current.iterdir()):
        stamp = (now or datetime.now(timezone.utc)).strftime("%Y%m%dT%H%M%S")
        dest = runs / f"{ARCHIVE_PREFIX}{stamp}"
        n = 1
        while dest.exists():
            n += 1
            dest = runs / f"{ARCHIVE_PREFIX}{stamp}-{n}"
        current.rename(dest)
    current.mkdir(parents=True, exist_ok=True)
    # oldest first: by the stamp in the name, then the -N of runs archived in the same second
    archives = sorted((p for p in runs.iterdir() if p.is_dir() and p.name.startswith(ARCHIVE_PREFIX)),
                      key=lambda p: (p.name.split("-")[1], int(p.name.split("-")[2]) if p.name.count("-") > 1 else 1))
    removed = archives[:max(0, len(archives) - keep)]
    for p in removed:
        shutil.rmtree(p)
    return dest, removed


def wait_for_parts(run: Path, quiet_s: float = 1.0, limit_s: float = 7.0) -> bool:
    """Until the run's recording parts and accounting stop changing (the services have closed
    them) or ``limit_s``; True if they went quiet."""
    deadline = time.monotonic() + limit_s
    last, since = None, time.monotonic()
    while time.monotonic() < deadline:
        files = sorted((run / "rerun").glob("*.rrd")) + [p for p in (run / "link_stats.json", run / "arm_stats.json") if p.exists()]
        state = [(p.name, p.stat().st_size, p.stat().st_mtime_ns) for p in files if p.exists()]
        if state != last:
            last, since = state, time.monotonic()
        elif time.monotonic() - since >= quiet_s:
            return True
        time.sleep(0.2)
    return False


def complete_from_link(run: Path) -> None:
    """When the judge could not get the link's final accounting (the link paused or unplugged
    from both islands until the stop), the link still wrote it at its stop: the bandwidth report
    and result.json's ``bandwidth`` come from it here (``bandwidth_by_mode`` needs the judge's
    clock and stays empty)."""
    import json

    stats_file, result_file = run / "link_stats.json", run / "result.json"
    if not stats_file.exists():
        return
    try:
        stats = json.loads(stats_file.read_text())
        if not (run / "link_stats-bandwidth.md").exists():
            from fathom.services.link.report import bandwidth_report

            bandwidth_report(stats_file, run)
            print("fathom prepare: bandwidth report made from the link's accounting at its stop", flush=True)
        if result_file.exists():
            result = json.loads(result_file.read_text())
            if not result.get("bandwidth"):
                from fathom.orchestration.runner.result import summarize_bandwidth

                result["bandwidth"] = summarize_bandwidth(stats)
                result_file.write_text(json.dumps(result, indent=2))
                print("fathom prepare: result.json's bandwidth filled from the link's accounting at its stop", flush=True)
    except (OSError, ValueError) as exc:
        print(f"fathom prepare: completing the run folder failed: {exc}", file=sys.stderr, flush=True)


def serve(run: Path, merge_wait_s: float) -> int:
    """Healthy, idle; at SIGTERM the run's recording."""
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from healthcheck import PREPARED, mark

    from fathom.signals import StopOnSignal

    stop = StopOnSignal().event
    mark(PREPARED)
    print("fathom prepare: ready; the recording is merged when the stack stops", flush=True)
    stop.wait()
    quiet = wait_for_parts(run, limit_s=merge_wait_s)
    complete_from_link(run)
    try:
        from fathom.telemetry import merge_run

        merged = merge_run(run)
        print(f"fathom prepare: recording {merged}" + ("" if quiet else " (parts still changing: merged what was there)"), flush=True)
    except Exception as exc:  # a torn part: the parts stay in rerun/, the message says which
        print(f"fathom prepare: recording merge failed: {exc}", file=sys.stderr, flush=True)
        return 1
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--keys", type=Path, default=Path("/data/keys"))
    parser.add_argument("--runs", type=Path, default=Path("/data/runs"), help="the runs volume (this run: RUNS/current)")
    parser.add_argument("--keep", type=int, default=5, help="earlier runs kept as RUNS/previous-* (default 5)")
    parser.add_argument("--serve", action="store_true", help="then idle, healthy; merge the recording at SIGTERM")
    parser.add_argument("--merge-wait", type=float, default=7.0, help="--serve: most seconds to wait for the parts")
    args = parser.parse_args(argv)
    if args.keep < 0:
        parser.error("--keep must be 0 or more")
    try:
        print(f"fathom prepare: {ensure_key(args.keys)}", flush=True)
        print(f"fathom prepare: {ensure_credentials(args.keys)}", flush=True)
        args.runs.mkdir(parents=True, exist_ok=True)
        moved, removed = archive_run(args.runs, keep=args.keep)
    except (ValueError, OSError) as exc:
        print(f"fathom prepare: error: {exc}", file=sys.stderr)
        return 1
    print(f"fathom prepare: {'earlier run moved to ' + str(moved) if moved else 'run folder empty'}"
          + (f"; removed {len(removed)} older run(s) (keeping {args.keep})" if removed else ""), flush=True)
    if args.serve:
        return serve(args.runs / CURRENT, args.merge_wait)
    return 0


if __name__ == "__main__":
    sys.exit(main())
