"""docker/healthcheck.py against real sockets and a real Zenoh router on loopback."""

import socket
import threading

import pytest

from composetestlib import load_script

from fathom.bus import free_endpoint, open_session


@pytest.fixture()
def hc(tmp_path, monkeypatch):
    mod = load_script("healthcheck")
    monkeypatch.setattr(mod, "MARKER", str(tmp_path / "healthy"))
    monkeypatch.delenv("FATHOM_HEALTH_RECHECK_S", raising=False)
    return mod


@pytest.fixture()
def listener():
    with socket.socket() as srv:
        srv.bind(("127.0.0.1", 0))
        srv.listen()
        yield srv, srv.getsockname()[1]


def _closed_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_tcp(hc, listener, capsys):
    _, port = listener
    assert hc.main(["tcp", f"127.0.0.1:{port}"]) == 0
    hc.MARKER += ".fresh"  # as in a fresh container: no earlier success to lean on
    assert hc.main(["tcp", f"127.0.0.1:{_closed_port()}"]) == 1
    assert "healthcheck tcp: ConnectionRefusedError" in capsys.readouterr().err


def test_recheck_window(hc, listener, monkeypatch):
    _, port = listener
    dead = f"127.0.0.1:{_closed_port()}"
    assert hc.main(["tcp", f"127.0.0.1:{port}"]) == 0
    assert hc.main(["tcp", dead]) == 0  # within the window the marker answers
    monkeypatch.setenv("FATHOM_HEALTH_RECHECK_S", "0")
    assert hc.main(["tcp", dead]) == 1  # past it, the real question again


def test_marker_of_an_earlier_container_start_is_not_trusted(hc, listener, monkeypatch):
    _, port = listener
    dead = f"127.0.0.1:{_closed_port()}"
    assert hc.main(["tcp", f"127.0.0.1:{port}"]) == 0
    assert hc.main(["tcp", dead]) == 0  # the same start: the marker answers
    # the container restarted: /tmp kept, PID 1 new
    monkeypatch.setattr(hc, "container_start", lambda: "boot/999999")
    assert hc.main(["tcp", dead]) == 1  # the first check after the restart asks the service


def test_prepared_is_per_container_start(hc, tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(hc, "PREPARED", str(tmp_path / "prepared"))
    assert hc.main(["prepared"]) == 1
    assert "has not finished in this container start" in capsys.readouterr().err
    hc.mark(hc.PREPARED)
    assert hc.main(["prepared"]) == 0
    monkeypatch.setattr(hc, "container_start", lambda: "boot/1")
    assert hc.main(["prepared"]) == 1


def test_container_start_reads_pid1():
    import re

    mod = load_script("healthcheck")
    assert re.fullmatch(r"[0-9a-f-]{36}/[0-9]+", mod.container_start())


def test_connected_counts_established_sessions(hc, listener):
    srv, port = listener
    with socket.create_connection(("127.0.0.1", port)), socket.create_connection(("127.0.0.1", port)):
        a1, _ = srv.accept()
        a2, _ = srv.accept()
        with a1, a2:
            hc.check_connected("2", str(port))
            with pytest.raises(RuntimeError, match="2 established connection"):
                hc.check_connected("3", str(port))


def test_usage_errors(hc, capsys):
    assert hc.main([]) == 2
    assert hc.main(["nope"]) == 2
    assert hc.main(["tcp"]) == 2
    assert "wrong arguments" in capsys.readouterr().err


@pytest.mark.zenoh
def test_sample_against_a_router(hc):
    endpoint = free_endpoint()
    stop = threading.Event()
    with open_session(listen=[endpoint], mode="router"), open_session(endpoint) as pub_session:
        pub = pub_session.declare_publisher("fathom/test/healthcheck")

        def publish():
            while not stop.wait(0.05):
                pub.put(b"x")

        t = threading.Thread(target=publish)
        t.start()
        try:
            hc.check_sample(endpoint, "fathom/test/healthcheck", timeout_s=5.0)
            with pytest.raises(RuntimeError, match="nothing published on fathom/test/silent within 0.5 s"):
                hc.check_sample(endpoint, "fathom/test/silent", timeout_s=0.5)
        finally:
            stop.set()
            t.join()
            pub.undeclare()


@pytest.mark.zenoh
def test_sample_without_router(hc, capsys):
    assert hc.main(["sample", free_endpoint(), "fathom/test/x"]) == 1
    assert "ConnectionError" in capsys.readouterr().err
