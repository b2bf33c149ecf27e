"""compose's first container: the link's pre-shared key and a fresh run folder, before any service.

    python docker/prepare.py [--keys /data/keys] [--run /data/run]

- Key: kept if the key volume has one, else a new random one (fathom.wire.auth.write_key_file,
  owner-only). It lives in a volume, never in the checkout.
- Zenoh users (``zenoh-users.txt`` beside the key): kept, else new random passwords for every
  service (fathom.bus.access.write_credentials); the routers admit only these users.
- Run folder: what an earlier `up` left in it (result, accounting, recording parts and the run's
  start instant) moves to ``previous-<UTC stamp>/`` in the same volume, so this run's recording
  is not merged with the last one's and nothing earlier is lost.
"""

from __future__ import annotations

import argparse
import sys
from datetime import datetime, timezone
from pathlib import Path

ARCHIVE_PREFIX = "previous-"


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


def archive_run(run: Path, now: datetime | None = None) -> Path | None:
    """Move the run folder's contents (not earlier archives) into a new ``previous-*`` folder."""
    leftovers = [p for p in sorted(run.iterdir()) if not p.name.startswith(ARCHIVE_PREFIX)]
    if not leftovers:
        return None
    stamp = (now or datetime.now(timezone.utc)).strftime("%Y%m%dT%H%M%S")
    dest = run / f"{ARCHIVE_PREFIX}{stamp}"
    n = 1
    while dest.exists():
        n += 1
        dest = run / f"{ARCHIVE_PREFIX}{stamp}-{n}"
    dest.mkdir()
    for p in leftovers:
        p.rename(dest / p.name)
    return dest


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--keys", type=Path, default=Path("/data/keys"))
    parser.add_argument("--run", type=Path, default=Path("/data/run"))
    args = parser.parse_args(argv)
    try:
        print(f"fathom prepare: {ensure_key(args.keys)}", flush=True)
        print(f"fathom prepare: {ensure_credentials(args.keys)}", flush=True)
        args.run.mkdir(parents=True, exist_ok=True)
        moved = archive_run(args.run)
    except (ValueError, OSError) as exc:
        print(f"fathom prepare: error: {exc}", file=sys.stderr)
        return 1
    print(f"fathom prepare: {'earlier run moved to ' + str(moved) if moved else 'run folder empty'}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
