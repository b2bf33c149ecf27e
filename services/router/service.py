"""``fathom router``: a Zenoh router (zenoh-python in router mode) for one island.

Runs until SIGINT or SIGTERM, then closes the session and exits 0.
"""

from __future__ import annotations

import logging
import threading

from fathom.bus import open_session
from fathom.environment import environment
from fathom.signals import StopOnSignal

log = logging.getLogger("fathom.router")


def serve(listen: list[str], connect: list[str] | None = None, stop: threading.Event | None = None,
          credentials: str | None = None, island: str | None = None, stop_timeout_s: float | None = None) -> int:
    stop = stop or threading.Event()
    with StopOnSignal(stop, exit_within_s=stop_timeout_s, name="fathom router"):
        with open_session(connect=connect, listen=listen, mode="router", credentials=credentials, island=island) as session:
            log.info("router %s listening on %s", session.zid(), ", ".join(listen))
            if credentials or environment().zenoh_credentials:
                log.info("only the deployment's users may connect%s", f"; {island} access control on" if island else "")
            print(f"fathom router: listening on {', '.join(listen)}", flush=True)
            while not stop.wait(0.2):
                pass
    log.info("router stopped")
    return 0
