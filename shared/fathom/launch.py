"""Start fathom services as real processes and stop them cleanly (``fathom up``, tests).

Each service runs as ``python -m fathom <command> ...`` in its own process group, its output
in ``<run_dir>/logs/<name>.log``. A service is ready when its log shows its ready line, or its
TCP port accepts connections (routers). :meth:`Deployment.start_all` starts each service as soon
as the services it ``needs`` are ready (the same graph as compose's ``depends_on``), so services
that do not wait on one another start side by side. Stopping sends SIGTERM to the group, then
SIGKILL after a grace period, a stage at a time in reverse (the services nothing needed first,
the routers last), each stage's services together, so nothing is left behind, also on Ctrl-C.
"""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

from fathom.environment import child_env


@dataclass
class ServiceSpec:
    name: str
    args: list[str]  # after "fathom"
    ready_line: str | None = None
    ready_port: int | None = None  # a TCP port on 127.0.0.1 that accepts once ready
    settle_s: float = 0.0  # extra wait after ready (subscriptions to propagate)
    env: dict[str, str] = field(default_factory=dict)
    needs: tuple[str, ...] = ()  # services that must be ready before this one starts (start_all)


@dataclass
class Running:
    spec: ServiceSpec
    proc: subprocess.Popen
    log_path: Path
    stage: int = 0  # its place in the dependency order (0: needs nothing); stopped in reverse

    def log_tail(self, n: int = 30) -> str:
        try:
            lines = self.log_path.read_text(errors="replace").splitlines()
        except FileNotFoundError:
            return ""
        return "\n".join(lines[-n:])

    @property
    def alive(self) -> bool:
        return self.proc.poll() is None


def _port_open(port: int) -> bool:
    with socket.socket() as s:
        s.settimeout(0.2)
        return s.connect_ex(("127.0.0.1", port)) == 0


class StartFailed(RuntimeError):
    """A service exited while starting, or was not ready in time (``name``; the message holds
    its log's tail)."""

    def __init__(self, name: str, message: str):
        super().__init__(message)
        self.name = name


class Deployment:
    """A set of service processes started in dependency order and stopped in reverse."""

    def __init__(self, run_dir: Path, env: dict[str, str] | None = None):
        self.run_dir = Path(run_dir)
        (self.run_dir / "logs").mkdir(parents=True, exist_ok=True)
        self.env = child_env(env)
        self.running: list[Running] = []

    def start(self, spec: ServiceSpec, timeout: float = 60.0, wait_ready: bool = True) -> Running:
        run = self._spawn(spec)
        if wait_ready:
            deadline = time.monotonic() + timeout
            while not self._ready(run, deadline, timeout):
                time.sleep(0.05)
            if spec.settle_s:
                time.sleep(spec.settle_s)
        return run

    def start_all(self, specs: list[ServiceSpec], timeout: float = 60.0, should_stop=lambda: False,
                  on_start=lambda spec: None, on_ready=lambda spec: None) -> None:
        """Start every spec as soon as all it ``needs`` are ready, side by side, and wait until
        all are ready. A service that exits or is not ready within ``timeout`` of its own start
        raises :class:`StartFailed` with its log's tail (the ones already started keep running: the
        caller stops them). ``should_stop()`` true: start no more and return."""
        names = {spec.name for spec in specs}
        for spec in specs:
            missing = [n for n in spec.needs if n not in names]
            if missing:
                raise ValueError(f"{spec.name} needs {', '.join(missing)}, which is not in this deployment")
        pending, waiting, ready = list(specs), {}, set()
        stage = {}
        while pending or waiting:
            if should_stop():
                return
            for spec in [s for s in pending if all(n in ready for n in s.needs)]:
                pending.remove(spec)
                on_start(spec)
                stage[spec.name] = 1 + max((stage[n] for n in spec.needs), default=-1)
                run = self._spawn(spec, stage[spec.name])
                waiting[spec.name] = (run, time.monotonic() + timeout, None)
            if pending and not waiting:
                raise ValueError(f"{', '.join(s.name for s in pending)}: their needs form a circle")
            for name, (run, deadline, settled_at) in list(waiting.items()):
                if settled_at is None and self._ready(run, deadline, timeout):
                    settled_at = time.monotonic() + run.spec.settle_s
                    waiting[name] = (run, deadline, settled_at)
                if settled_at is not None and time.monotonic() >= settled_at:
                    del waiting[name]
                    ready.add(name)
                    on_ready(run.spec)
            time.sleep(0.02)

    def _spawn(self, spec: ServiceSpec, stage: int | None = None) -> Running:
        log_path = self.run_dir / "logs" / f"{spec.name}.log"
        names = [r.spec.name for r in self.running]
        restart = spec.name in names
        log = open(log_path, "ab" if restart else "wb")  # a restart appends to the service's log
        proc = subprocess.Popen(
            [sys.executable, "-m", "fathom", *spec.args],
            stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
            env={**self.env, **spec.env, "PYTHONUNBUFFERED": "1"}, start_new_session=True,
        )
        log.close()
        if restart:  # a restart keeps its place in the stop order
            i = names.index(spec.name)
            run = self.running[i] = Running(spec, proc, log_path, self.running[i].stage)
        else:
            run = Running(spec, proc, log_path, len(self.running) if stage is None else stage)
            self.running.append(run)
        return run

    @staticmethod
    def _ready(run: Running, deadline: float, timeout: float) -> bool:
        spec = run.spec
        if not run.alive:
            raise StartFailed(spec.name, f"{spec.name} exited with code {run.proc.returncode} while starting:\n{run.log_tail()}")
        if spec.ready_port is None and spec.ready_line is None:
            return True
        if spec.ready_port is not None and _port_open(spec.ready_port):
            return True
        if spec.ready_line is not None and spec.ready_line in run.log_path.read_text(errors="replace"):
            return True
        if time.monotonic() > deadline:
            raise StartFailed(spec.name, f"{spec.name} not ready after {timeout:.0f} s:\n{run.log_tail()}")
        return False

    def get(self, name: str) -> Running:
        for run in self.running:
            if run.spec.name == name:
                return run
        raise KeyError(name)

    def stop(self, name: str, grace_s: float = 5.0, sig: int = signal.SIGTERM) -> int | None:
        run = self.get(name)
        _terminate(run.proc, grace_s, sig)
        return run.proc.returncode

    def stop_all(self, grace_s: float = 5.0) -> None:
        """Stop every service: the last stage first, each stage's services together."""
        for stage in sorted({r.stage for r in self.running}, reverse=True):
            procs = [r.proc for r in self.running if r.stage == stage]
            _terminate_together(procs, grace_s, signal.SIGTERM)

    def __enter__(self) -> "Deployment":
        return self

    def __exit__(self, *exc) -> None:
        self.stop_all()


def _terminate_together(procs: list[subprocess.Popen], grace_s: float, sig: int) -> None:
    """``sig`` to every process group at once, then each waited for within one shared grace
    period; those still there after it are killed."""
    live = []
    for proc in procs:
        if proc.poll() is None:
            try:
                os.killpg(proc.pid, sig)
                live.append(proc)
            except ProcessLookupError:
                pass
    deadline = time.monotonic() + grace_s
    for proc in live:
        _terminate(proc, max(0.0, deadline - time.monotonic()), None)


def _terminate(proc: subprocess.Popen, grace_s: float, sig: int | None) -> None:
    """``sig`` to the process's group (None: already sent), wait ``grace_s``, then SIGKILL."""
    if proc.poll() is not None:
        return
    if sig is not None:
        try:
            os.killpg(proc.pid, sig)
        except ProcessLookupError:
            return
    try:
        proc.wait(timeout=grace_s)
    except subprocess.TimeoutExpired:
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        proc.wait(timeout=5)
