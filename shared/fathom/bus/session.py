"""Zenoh sessions for the fathom islands: explicit endpoints, no multicast, clean close.

Every service is a Zenoh *client* of its own island's router; each island has one *router*.
With Zenoh's default config, processes on one host find each other over multicast scouting
and the two islands would silently merge, so scouting (multicast and gossip) is switched off
and every connection is an explicit endpoint.
"""

from __future__ import annotations

import json
import re
import socket
import threading
import time
from collections.abc import Iterable
from pathlib import Path
from typing import Literal

import zenoh

from fathom.bus import access
from fathom.environment import environment
from fathom.wire import keys

Mode = Literal["client", "router", "peer"]
MAX_MESSAGE_BYTES = keys.MAX_BYTES_DEFAULT + 64 * 1024  # the largest key bound plus headers

# Zenoh's errors end with the Rust source location that raised them: noise for a user.
_RUST_LOCATION = re.compile(r"\s+at \S+\.rs:\d+\.?")


class StopRequested(Exception):
    """A stop (SIGINT/SIGTERM) arrived while waiting for a router: the caller exits at once."""


def zenoh_error_text(exc: BaseException) -> str:
    """A Zenoh error as one plain sentence (its Rust source path cut off)."""
    return _RUST_LOCATION.sub("", str(exc)).strip()


def session_config(
    connect: Iterable[str] | str | None = None,
    listen: Iterable[str] | str | None = None,
    mode: Mode = "client",
    *,
    connect_timeout_ms: int | None = None,
    credentials: str | Path | None = None,
    user: str | None = None,
    island: str | None = None,
    max_message_bytes: int | None = None,
) -> zenoh.Config:
    """A Zenoh config with scouting off and only the given endpoints.

    ``credentials`` (default env ``FATHOM_ZENOH_CREDENTIALS``), the deployment's dictionary of
    users (:mod:`fathom.bus.access`): a router admits only those users (and, given its
    ``island``, applies that island's access control); a client logs in as ``user`` (default
    env ``FATHOM_ZENOH_USER``). Without credentials nothing is authenticated (tests, dev).

    ``max_message_bytes`` bounds a reassembled message in Zenoh itself (default: just above the
    largest key bound): a session that only receives small messages (the arm: targets) sets it
    low, so a big message is dropped in Rust fragment by fragment and its Python callback never
    runs for it."""
    connect = [connect] if isinstance(connect, str) else list(connect or [])
    listen = [listen] if isinstance(listen, str) else list(listen or [])
    if mode == "client" and not connect:
        raise ValueError("a client session needs at least one router endpoint to connect to")
    if mode == "router" and not listen:
        raise ValueError("a router needs at least one endpoint to listen on (e.g. tcp/127.0.0.1:7447)")
    for endpoint in connect + listen:
        if not isinstance(endpoint, str) or "/" not in endpoint:
            raise ValueError(f"not a Zenoh endpoint (expected e.g. tcp/127.0.0.1:7447): {endpoint!r}")
    cfg = zenoh.Config()
    cfg.insert_json5("mode", json.dumps(mode))
    cfg.insert_json5("connect/endpoints", json.dumps(connect))
    # An empty listen list matters: a router or peer would otherwise listen on every interface.
    cfg.insert_json5("listen/endpoints", json.dumps(listen))
    cfg.insert_json5("scouting/multicast/enabled", "false")
    cfg.insert_json5("scouting/gossip/enabled", "false")
    # With scouting off there is nothing to wait for (a router otherwise waits 500 ms at open).
    cfg.insert_json5("scouting/delay", "0")
    if connect_timeout_ms is not None:
        cfg.insert_json5("connect/timeout_ms", json.dumps(connect_timeout_ms))
    # Nothing on any key is larger than its bound (fathom.wire.keys.MAX_BYTES): Zenoh's
    # reassembly bound just above the largest (the default is 1 GiB). Measured, some larger
    # messages still reach the callbacks, which refuse them by length (fathom.bus.subscribe).
    cfg.insert_json5("transport/link/rx/max_message_size", json.dumps(MAX_MESSAGE_BYTES if max_message_bytes is None
                                                                        else int(max_message_bytes)))
    # Shared memory off: between processes of one host Zenoh otherwise hands a large payload
    # over as a shared-memory buffer, which skips reassembly and so the bound above (measured:
    # a 10 MB put reached a subscriber whose bound was 64 kB; with shared memory off, none did).
    # Nothing here is large enough to need it, and compose's containers share no memory anyway.
    cfg.insert_json5("transport/shared_memory/enabled", "false")
    env = environment()
    credentials = credentials or env.zenoh_credentials or None
    if credentials is not None:
        if mode == "router":
            access.read_credentials(credentials)  # a clear error here rather than a silent open router
            cfg.insert_json5("transport/auth/usrpwd/dictionary_file", json.dumps(str(credentials)))
            if island is not None:
                cfg.insert_json5("access_control", json.dumps(access.acl_config(island)))
        else:
            user = user or env.zenoh_user
            if not user:
                raise access.CredentialsError(f"Zenoh credentials given but no user: set ${access.ENV_USER}")
            name, password = access.client_login(credentials, user)
            cfg.insert_json5("transport/auth/usrpwd/user", json.dumps(name))
            cfg.insert_json5("transport/auth/usrpwd/password", json.dumps(password))
    return cfg


def open_session(
    connect: Iterable[str] | str | None = None,
    listen: Iterable[str] | str | None = None,
    mode: Mode = "client",
    *,
    retry_s: float = 0.0,
    stop: threading.Event | None = None,
    announce=None,
    **kwargs,
) -> zenoh.Session:
    """Open a session (usable as ``with open_session(...) as s:``, which closes it).

    A client cannot open while its router is unreachable; ``retry_s`` keeps trying that long
    (services started before their island's router). A callback subscriber keeps a non-daemon
    thread alive, so always close the session (the ``with`` form does); an unclosed one hangs
    process exit.

    While it waits, ``stop`` (an event a signal handler sets) ends the wait at once with
    :class:`StopRequested`, and ``announce`` (e.g. ``print``) is told once what it waits for.
    """
    endpoints = [connect] if isinstance(connect, str) else list(connect or [])
    endpoints += [listen] if isinstance(listen, str) else list(listen or [])
    deadline = time.monotonic() + retry_s
    announced = False
    while True:
        cfg = session_config(connect, listen, mode, **kwargs)  # zenoh.open consumes its config
        try:
            return zenoh.open(cfg)
        except zenoh.ZError as exc:
            error = zenoh_error_text(exc)
            if time.monotonic() >= deadline:
                break
        if announce is not None and not announced:
            announced = True
            announce(f"waiting up to {retry_s:g} s for the Zenoh router at {', '.join(endpoints)} ({error})")
        if stop is None:
            time.sleep(0.2)
        elif stop.wait(0.2):
            raise StopRequested(f"stopped while waiting for the Zenoh router at {', '.join(endpoints)}")
    raise ConnectionError(f"cannot open Zenoh {mode} session ({', '.join(endpoints)}): {error}")


def blocking_publisher(session: zenoh.Session, key_expr: str):
    """A publisher whose puts wait for room instead of being dropped (tests, benchmarks)."""
    return session.declare_publisher(key_expr, congestion_control=zenoh.CongestionControl.BLOCK)


def free_port(host: str = "127.0.0.1") -> int:
    """A TCP port that was free a moment ago (for tests and ``fathom up`` on loopback)."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind((host, 0))
        return s.getsockname()[1]


def free_endpoint(host: str = "127.0.0.1") -> str:
    return f"tcp/{host}:{free_port(host)}"
