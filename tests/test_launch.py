"""fathom.launch: services start as soon as what they need is ready, side by side, and stop a
stage at a time in reverse; a failed start names the service."""

from __future__ import annotations

import pytest

from fathom.bus import free_port
from fathom.launch import Deployment, ServiceSpec, StartFailed


def _router(name: str, needs=()) -> ServiceSpec:
    port = free_port()
    return ServiceSpec(name, ["router", "--listen", f"tcp/127.0.0.1:{port}"], ready_port=port, needs=tuple(needs))


def test_independent_services_start_together_and_dependents_after_them(tmp_path):
    events = []
    specs = [_router("a"), _router("b"), _router("c", needs=("a", "b"))]
    with Deployment(tmp_path) as dep:
        dep.start_all(specs, timeout=60, on_start=lambda s: events.append(("start", s.name)),
                      on_ready=lambda s: events.append(("ready", s.name)))
        assert events[:2] == [("start", "a"), ("start", "b")]  # neither waited for the other
        assert events.index(("start", "c")) > max(events.index(("ready", "a")), events.index(("ready", "b")))
        assert {r.spec.name: r.stage for r in dep.running} == {"a": 0, "b": 0, "c": 1}
        assert all(r.alive for r in dep.running)
        procs = [r.proc for r in dep.running]
    assert all(p.returncode is not None for p in procs)  # all stopped on leaving


def test_a_service_that_dies_while_starting_is_named(tmp_path):
    bad = ServiceSpec("broken", ["router", "--listen", "not-an-endpoint"], ready_port=free_port(), needs=("a",))
    with Deployment(tmp_path) as dep:
        with pytest.raises(StartFailed) as err:
            dep.start_all([_router("a"), bad], timeout=30)
        assert err.value.name == "broken" and "broken exited with code" in str(err.value)


def test_needs_outside_the_deployment_or_in_a_circle_are_refused(tmp_path):
    with Deployment(tmp_path) as dep:
        with pytest.raises(ValueError, match="needs ghost"):
            dep.start_all([_router("a", needs=("ghost",))])
        with pytest.raises(ValueError, match="circle"):
            dep.start_all([_router("x", needs=("y",)), _router("y", needs=("x",))])
        assert dep.running == []  # nothing was started
