"""Restart policy for a deployment's processes: when a service exits it is started again after
a back-off that doubles with each quick failure (``backoff_s``, 2x, 4x ... up to
``max_backoff_s``), and given up on after ``max_restarts`` restarts within ``window_s`` (a
service that keeps crashing is a fault to report, not to hide). Pure and clock-injected:
``fathom up`` feeds it exits and asks it what to start now.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field


@dataclass
class Restart:
    service: str
    exited_at: float  # supervisor clock
    exit_code: int | None
    restarted_at: float | None = None
    attempt: int = 1

    def as_dict(self, t0: float = 0.0) -> dict:
        d = asdict(self)
        d["exited_at"] = self.exited_at - t0
        d["restarted_at"] = None if self.restarted_at is None else self.restarted_at - t0
        return d


@dataclass
class RestartPolicy:
    backoff_s: float = 0.5
    max_backoff_s: float = 8.0
    max_restarts: int = 5
    window_s: float = 120.0
    history: list[Restart] = field(default_factory=list)
    _pending: dict = field(default_factory=dict)  # service -> (due time, Restart)
    gave_up: list[str] = field(default_factory=list)

    def _recent(self, service: str, now: float) -> int:
        return sum(1 for r in self.history if r.service == service and now - r.exited_at <= self.window_s)

    def exited(self, service: str, now: float, exit_code: int | None) -> float | None:
        """A service exited: when to start it again (None: given up on it)."""
        if service in self._pending or service in self.gave_up:
            return self._pending.get(service, (None,))[0]
        n = self._recent(service, now)
        if n >= self.max_restarts:
            self.gave_up.append(service)
            return None
        restart = Restart(service, now, exit_code, attempt=n + 1)
        self.history.append(restart)
        due = now + min(self.max_backoff_s, self.backoff_s * 2 ** n)
        self._pending[service] = (due, restart)
        return due

    def due(self, now: float) -> list[str]:
        """Services to start now (each marked restarted)."""
        out = []
        for service, (t, restart) in list(self._pending.items()):
            if now >= t:
                restart.restarted_at = now
                del self._pending[service]
                out.append(service)
        return out
