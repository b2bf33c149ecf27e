"""Start fathom services as real processes and stop them cleanly (``fathom up``, tests).

Each service runs as ``python -m fathom <command> ...`` in its own process group, its output
in ``<run_dir>/logs/<name>.log``. A service is ready when its log shows its ready line, or its
TCP port accepts connections (routers). Stopping sends SIGTERM to the group, then SIGKILL after
a grace period, in reverse start order, so nothing is left behind, also on Ctrl-C.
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


@dataclass
class Running:
    spec: ServiceSpec
    proc: subprocess.Popen
    log_path: Path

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


class Deployment:
    """A set of service processes started in order and stopped in reverse."""

    def __init__(self, run_dir: Path, env: dict[str, str] | None = None):
        self.run_dir = Path(run_dir)
        (self.run_dir / "logs").mkdir(parents=True, exist_ok=True)
        self.env = child_env(env)
        self.running: list[Running] = []

    def start(self, spec: ServiceSpec, timeout: float = 60.0, wait_ready: bool = True) -> Running:
        log_path = self.run_dir / "logs" / f"{spec.name}.log"
        restart = any(r.spec.name == spec.name for r in self.running)
        log = open(log_path, "ab" if restart else "wb")  # a restart appends to the service's log
        proc = subprocess.Popen(
            [sys.executable, "-m", "fathom", *spec.args],
            stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
            env={**self.env, **spec.env, "PYTHONUNBUFFERED": "1"}, start_new_session=True,
        )
        log.close()
        run = Running(spec, proc, log_path)
        names = [r.spec.name for r in self.running]
        if spec.name in names:  # a restart keeps its place in the stop order
            self.running[names.index(spec.name)] = run
        else:
            self.running.append(run)
        if not wait_ready:
            return run
        deadline = time.monotonic() + timeout
        while True:
            if not run.alive:
                raise RuntimeError(f"{spec.name} exited with code {proc.returncode} while starting:\n{run.log_tail()}")
            if spec.ready_port is not None and _port_open(spec.ready_port):
                break
            if spec.ready_line is not None and spec.ready_line in log_path.read_text(errors="replace"):
                break
            if spec.ready_port is None and spec.ready_line is None:
                break
            if time.monotonic() > deadline:
                raise RuntimeError(f"{spec.name} not ready after {timeout:.0f} s:\n{run.log_tail()}")
            time.sleep(0.05)
        if spec.settle_s:
            time.sleep(spec.settle_s)
        return run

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
        for run in reversed(self.running):
            _terminate(run.proc, grace_s, signal.SIGTERM)

    def __enter__(self) -> "Deployment":
        return self

    def __exit__(self, *exc) -> None:
        self.stop_all()


def _terminate(proc: subprocess.Popen, grace_s: float, sig: int) -> None:
    if proc.poll() is not None:
        return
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
