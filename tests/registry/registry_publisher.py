"""Child process for the durability tests: publishes stand-in models until it is killed.

    python registry_publisher.py STORE FIRST_SEED [CRASH_POINT|tphsmm]

With ``tphsmm`` it publishes real fitted TP-HSMMs through the default validator instead of
stand-in files. Prints ``ready`` once the store is open (recovery done), then one line
``committed <version> <sha256>`` after each publish returns. With CRASH_POINT the process
SIGKILLs itself at that point of its first publish:
  before-rename  the temp blob is written and fsynced, not yet renamed
  after-rename   the blob is in place, no version row yet
  before-commit  the version row is inserted, the transaction not yet committed
"""

from __future__ import annotations

import os
import signal
import sys
from contextlib import contextmanager
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))

from registry_testlib import real_model, standin_model, standin_validator  # noqa: E402

from fathom.services.registry import store as store_mod  # noqa: E402


def die() -> None:
    os.kill(os.getpid(), signal.SIGKILL)


def arm_crash(point: str) -> None:
    real_replace = os.replace

    if point == "before-rename":
        def replace(src, dst):
            die()
        os.replace = replace
    elif point == "after-rename":
        def replace(src, dst):
            real_replace(src, dst)
            die()
        os.replace = replace
    elif point == "before-commit":
        @contextmanager
        def transaction(self):
            self._db.execute("BEGIN IMMEDIATE")
            yield self._db
            die()  # the INSERT ran inside the open transaction; COMMIT never happens
        store_mod.Store._transaction = transaction
    else:
        raise SystemExit(f"unknown crash point {point!r}")


def main() -> None:
    root, first = sys.argv[1], int(sys.argv[2])
    mode = sys.argv[3] if len(sys.argv) > 3 else None
    real = mode == "tphsmm"
    crash = None if real else mode
    store = store_mod.Store(root) if real else store_mod.Store(root, standin_validator)
    if real:  # import and warm up the learning library first, so kills land in publishes
        store.validator(real_model(seed=999_999).to_bytes())  # never published
    print("ready", flush=True)
    if crash:
        arm_crash(crash)
    seed = first
    while True:
        alias = "active" if seed % 3 == 0 else None
        data = real_model(seed=seed).to_bytes() if real else standin_model(seed=seed)
        r = store.publish(data, by="durability", now=float(seed), alias=alias)
        print(f"committed {r.info.version} {r.info.sha256}", flush=True)
        seed += 1


if __name__ == "__main__":
    main()
