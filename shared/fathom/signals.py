"""Stopping on SIGINT and SIGTERM, the one way every service, runner and command does it."""

from __future__ import annotations

import signal
import threading
from collections.abc import Callable

STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM)


class StopOnSignal:
    """SIGINT and SIGTERM set ``event`` (a service's loop, or its wait for a router, ends at
    once) and call ``then`` if given; ``exit_code`` is the shell's convention for the signal
    that came (130, 143).

    ``with StopOnSignal(stop):`` puts the previous handlers back at the end (a runner that
    returns to its caller); without ``with`` the handlers stay for the process's life (a
    service's ``main``). Signal handlers belong to the main thread: called from another
    thread (a test running a service in a thread) it installs nothing, and the caller stops
    the work through ``event``.
    """

    def __init__(self, event: threading.Event | None = None, *, then: Callable[[], object] | None = None,
                 signals=STOP_SIGNALS):
        self.event = event if event is not None else threading.Event()
        self.signum: int | None = None
        self._then = then
        self._previous: dict = {}
        if threading.current_thread() is threading.main_thread():
            for sig in signals:
                self._previous[sig] = signal.signal(sig, self._handle)

    def _handle(self, signum, _frame) -> None:
        self.signum = signum
        self.event.set()
        if self._then is not None:
            self._then()

    @property
    def installed(self) -> bool:
        return bool(self._previous)

    @property
    def exit_code(self) -> int:
        return 128 + self.signum if self.signum else 130

    def restore(self) -> None:
        """Put back the handlers that were there before."""
        previous, self._previous = self._previous, {}
        for sig, handler in previous.items():
            signal.signal(sig, handler)

    def __enter__(self) -> "StopOnSignal":
        return self

    def __exit__(self, *exc) -> None:
        self.restore()
