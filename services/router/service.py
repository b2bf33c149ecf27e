"""``fathom router``: a Zenoh router (zenoh-python in router mode) for one island.

Runs until SIGINT or SIGTERM, then closes the session and exits 0.
"""

from __future__ import annotations

import logging
import os
import signal
import threading

from fathom.bus import open_session
from fathom.bus.access import ENV_CREDENTIALS

log = logging.getLogger("fathom.router")


def serve(listen: list[str], connect: list[str] | None = None, stop: threading.Event | None = None,
          credentials: str | None = None, island: str | None = None) -> int:
    stop = stop or threading.Event()
    previous = {}
    if threading.current_thread() is threading.main_thread():
        for sig in (signal.SIGINT, signal.SIGTERM):
            previous[sig] = signal.signal(sig, lambda *_: stop.set())
    try:
        with open_session(connect=connect, listen=listen, mode="router", credentials=credentials, island=island) as session:
            log.info("router %s listening on %s", session.zid(), ", ".join(listen))
            if credentials or os.environ.get(ENV_CREDENTIALS):
                log.info("only the deployment's users may connect%s", f"; {island} access control on" if island else "")
            print(f"fathom router: listening on {', '.join(listen)}", flush=True)
            while not stop.wait(0.2):
                pass
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)
    log.info("router stopped")
    return 0
