"""Container healthchecks for compose.yaml: each asks the running service a real question.

    python docker/healthcheck.py tcp HOST:PORT                 # a router accepts connections
    python docker/healthcheck.py registry ROUTER [TASK]        # the registry resolves TASK's active model
    python docker/healthcheck.py link ROUTER                   # the link answers a signed 'state' request
    python docker/healthcheck.py sample ROUTER KEY             # someone publishes on KEY (arm, engine)
    python docker/healthcheck.py connected N PORT              # this container holds N TCP sessions to PORT
    python docker/healthcheck.py prepared                      # docker/prepare.py finished in this start

Exit 0 healthy, 1 not (with one line on stderr saying why). A real check opens a Zenoh session
and imports the library (~0.5 CPU-s); Docker repeats checks for a container's whole life, so
after a success further checks within ``FATHOM_HEALTH_RECHECK_S`` (default 30 s) pass on the
marker file alone. Start-up stays quick (compose polls every few seconds) while the steady cost
on a small machine stays far below the real-time services' needs.

The marker names the container start it belongs to (the boot id and the start time of the
container's PID 1): a restarted container keeps its /tmp, but its first checks ask the service
again, since the marker of the earlier start no longer matches.
"""

from __future__ import annotations

import os
import sys
import time

MARKER = "/tmp/fathom-healthy"
PREPARED = "/tmp/fathom-prepared"  # written by docker/prepare.py, with the same identity


def container_start() -> str:
    """This container start's identity: boot id and PID 1's start time (clock ticks since boot)."""
    try:
        boot = open("/proc/sys/kernel/random/boot_id").read().strip()
        stat = open("/proc/1/stat").read()
        start = stat[stat.rindex(")") + 2:].split()[19]  # field 22, counted after "pid (comm)"
    except (OSError, ValueError, IndexError):
        return "unknown"
    return f"{boot}/{start}"


def mark(path: str) -> None:
    with open(path, "w") as fh:
        fh.write(container_start())


def marked(path: str, max_age_s: float | None = None) -> bool:
    """The marker was written in this container start (and, with ``max_age_s``, recently)."""
    try:
        if open(path).read() != container_start():
            return False
        return max_age_s is None or time.time() - os.stat(path).st_mtime < max_age_s
    except OSError:
        return False


def _recent_success() -> bool:
    return marked(MARKER, float(os.environ.get("FATHOM_HEALTH_RECHECK_S", "30")))


def check_prepared() -> None:
    if not marked(PREPARED):
        raise RuntimeError("docker/prepare.py has not finished in this container start")


def _key() -> bytes | None:
    from fathom.wire.auth import load_key

    return load_key(os.environ.get("FATHOM_AUTH_KEY_FILE"))


def check_tcp(address: str) -> None:
    import socket

    host, _, port = address.rpartition(":")
    with socket.create_connection((host or "127.0.0.1", int(port)), timeout=3.0):
        pass


def check_registry(router: str, task: str = "valve") -> None:
    from fathom.bus import open_session
    from fathom.registry.client import RegistryClient

    with open_session(router) as session:
        ref = RegistryClient(session, key=_key(), timeout=3.0).resolve(task, "active")
    if not ref:
        raise RuntimeError(f"no active model for task {task!r}")


def check_link(router: str) -> None:
    from fathom.bus import open_session
    from fathom.services.link.control import request_link

    with open_session(router) as session:
        request_link(session, "state", key=_key(), timeout_s=3.0)


def check_sample(router: str, key_expr: str, timeout_s: float = 5.0) -> None:
    import threading

    from fathom.bus import open_session

    got = threading.Event()
    with open_session(router) as session:
        sub = session.declare_subscriber(key_expr, lambda _sample: got.set())
        try:
            if not got.wait(timeout_s):
                raise RuntimeError(f"nothing published on {key_expr} within {timeout_s:g} s")
        finally:
            sub.undeclare()


def check_connected(count: str, port: str) -> None:
    # /proc/net/tcp{,6} list this network namespace's sockets: state 01 is ESTABLISHED and the
    # remote address is "HEXIP:HEXPORT".
    want, hexport = int(count), f"{int(port):04X}"
    n = 0
    for name in ("/proc/net/tcp", "/proc/net/tcp6"):
        try:
            lines = open(name).read().splitlines()[1:]
        except OSError:
            continue
        for line in lines:
            fields = line.split()
            if fields[3] == "01" and fields[2].rsplit(":", 1)[1] == hexport:
                n += 1
    if n < want:
        raise RuntimeError(f"{n} established connection(s) to port {port}, want {want}")


CHECKS = {"tcp": check_tcp, "registry": check_registry, "link": check_link, "sample": check_sample,
          "connected": check_connected, "prepared": check_prepared}


def main(argv: list[str]) -> int:
    if not argv or argv[0] not in CHECKS:
        print(f"usage: healthcheck.py {{{'|'.join(CHECKS)}}} ARGS...", file=sys.stderr)
        return 2
    if argv[0] != "prepared" and _recent_success():
        return 0
    try:
        CHECKS[argv[0]](*argv[1:])
    except TypeError as exc:
        print(f"healthcheck {argv[0]}: wrong arguments: {exc}", file=sys.stderr)
        return 2
    except Exception as exc:  # any failure is "not healthy", said in one line
        print(f"healthcheck {argv[0]}: {type(exc).__name__}: {exc}", file=sys.stderr)
        return 1
    if argv[0] != "prepared":
        mark(MARKER)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
