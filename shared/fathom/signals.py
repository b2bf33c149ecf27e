"""Stopping on SIGINT and SIGTERM, the one way every service, runner and command does it."""

from __future__ import annotations

import faulthandler
import os
import signal
import sys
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

    ``exit_within_s`` (a service's ``stop_timeout_s``) bounds the stop: a process still
    running that long after the first signal (stuck closing something) writes every thread's
    stack to stderr, so the hang says where it was, and exits with ``exit_code``.
    """

    def __init__(self, event: threading.Event | None = None, *, then: Callable[[], object] | None = None,
                 signals=STOP_SIGNALS, exit_within_s: float | None = None, name: str = "fathom"):
        if exit_within_s is not None and not exit_within_s > 0:
            raise ValueError(f"exit_within_s must be > 0 s, got {exit_within_s!r}")
        self.event = event if event is not None else threading.Event()
        self.signum: int | None = None
        self._then = then
        self._exit_within_s, self._name = exit_within_s, name
        self._deadline: threading.Timer | None = None
        self._previous: dict = {}
        if threading.current_thread() is threading.main_thread():
            for sig in signals:
                self._previous[sig] = signal.signal(sig, self._handle)

    def _handle(self, signum, _frame) -> None:
        first = self.signum is None
        self.signum = signum
        self.event.set()
        if first and self._exit_within_s is not None:
            self._deadline = threading.Timer(self._exit_within_s, self._overdue)
            self._deadline.daemon = True
            self._deadline.start()
        if self._then is not None:
            self._then()

    def _overdue(self) -> None:
        """The stop took longer than ``exit_within_s``: say where each thread is, then exit."""
        try:
            sys.stderr.write(f"{self._name}: still running {self._exit_within_s:g} s after "
                             f"{signal.Signals(self.signum).name}: exiting; where each thread was:\n")
            sys.stderr.flush()
            faulthandler.dump_traceback(file=sys.stderr, all_threads=True)
        except (OSError, ValueError):  # a closed stderr: exit all the same
            pass
        os._exit(self.exit_code)

    @property
    def installed(self) -> bool:
        return bool(self._previous)

    @property
    def exit_code(self) -> int:
        return 128 + self.signum if self.signum else 130

    def restore(self) -> None:
        """Put back the handlers that were there before (and drop a pending exit deadline)."""
        if self._deadline is not None:
            self._deadline.cancel()
        previous, self._previous = self._previous, {}
        for sig, handler in previous.items():
            signal.signal(sig, handler)

    def __enter__(self) -> "StopOnSignal":
        return self

    def __exit__(self, *exc) -> None:
        self.restore()
