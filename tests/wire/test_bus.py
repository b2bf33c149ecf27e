"""fathom.bus: sessions with explicit endpoints only; islands do not merge; clean close."""

from __future__ import annotations

import time

import pytest

from fathom.bus import Inbox, LivelinessWatch, declare_token, free_endpoint, open_session, session_config, subscribe

pytestmark = pytest.mark.zenoh


def test_config_refuses_what_would_not_work():
    with pytest.raises(ValueError, match="router endpoint"):
        session_config(mode="client")
    with pytest.raises(ValueError, match="listen on"):
        session_config(mode="router")
    with pytest.raises(ValueError, match="not a Zenoh endpoint"):
        session_config(connect=["localhost:7447"])


def test_unreachable_router_is_a_clear_error():
    with pytest.raises(ConnectionError, match="cannot open Zenoh client session"):
        open_session(free_endpoint(), connect_timeout_ms=300)


def test_two_islands_stay_apart_one_island_talks():
    a_ep, b_ep = free_endpoint(), free_endpoint()
    with open_session(listen=a_ep, mode="router"), open_session(listen=b_ep, mode="router"):
        with open_session(a_ep) as a1, open_session(a_ep) as a2, open_session(b_ep) as b1:
            _, same = subscribe(a2, "t/**")
            _, other = subscribe(b1, "t/**")
            watch = LivelinessWatch(b1, "alive/**")
            token = declare_token(a1, "alive/a1")
            time.sleep(0.3)
            a1.put("t/x", b"hello", attachment=b"att")
            got = same.get(timeout=2.0)
            assert (got.key, got.payload, got.attachment) == ("t/x", b"hello", b"att")
            assert other.get(timeout=1.0) is None
            assert not watch.is_alive()
            watch.close()
            token.undeclare()
    assert a1.is_closed() and b1.is_closed()


def test_a_session_bound_drops_big_messages_before_python_sees_them():
    """A session's ``max_message_bytes`` is enforced in Zenoh's reassembly, also between processes
    of one host (shared memory, which would skip it, is off): the callback never runs for them."""
    import os

    ep = free_endpoint()
    sizes = []
    with open_session(listen=ep, mode="router"):
        with open_session(ep, max_message_bytes=64 * 1024) as small, open_session(ep) as big, open_session(ep) as pub:
            small.declare_subscriber("t/x", lambda s: sizes.append(len(s.payload)))
            _, everything = subscribe(big, "t/x", max_bytes=1 << 30)
            time.sleep(0.3)
            for n in (1000, 100_000, 3_000_000, 1000):
                pub.put("t/x", os.urandom(n))
                time.sleep(0.1)
            got = [len(everything.get(timeout=3.0).payload) for _ in range(4)]
    assert got == [1000, 100_000, 3_000_000, 1000]  # the default bound lets them all through
    assert sizes == [1000, 1000]


def test_inbox_is_bounded():
    inbox = Inbox(maxsize=2)
    for i in range(5):
        inbox.put(i)
    assert inbox.drain() == [0, 1] and inbox.overflow == 3


def test_client_waits_for_a_late_router():
    import threading

    ep = free_endpoint()
    routers = []
    starter = threading.Timer(0.6, lambda: routers.append(open_session(listen=ep, mode="router")))
    starter.start()
    t0 = time.monotonic()
    try:
        with open_session(ep, retry_s=5.0) as client:
            assert time.monotonic() - t0 >= 0.5
            assert not client.is_closed()
    finally:
        starter.join()
        for r in routers:
            r.close()


def test_waiting_for_a_router_announces_itself_and_ends_on_stop():
    import threading

    from fathom.bus import StopRequested

    stop, said = threading.Event(), []
    threading.Timer(0.5, stop.set).start()
    t0 = time.monotonic()
    with pytest.raises(StopRequested, match="stopped while waiting"):
        open_session(free_endpoint(), retry_s=30.0, stop=stop, announce=said.append)
    assert time.monotonic() - t0 < 2.0  # not the 30 s
    assert len(said) == 1 and "waiting up to 30 s for the Zenoh router" in said[0]


def test_zenoh_errors_lose_their_rust_source_path():
    from fathom.bus import zenoh_error_text

    text = "Unable to connect to any of [Single(tcp/127.0.0.1:1)]!  at /root/.cargo/git/x/zenoh/src/net/orchestrator.rs:447."
    assert zenoh_error_text(Exception(text)) == "Unable to connect to any of [Single(tcp/127.0.0.1:1)]!"
    with pytest.raises(ConnectionError) as info:
        open_session(free_endpoint(), connect_timeout_ms=300)
    assert ".rs:" not in str(info.value)
