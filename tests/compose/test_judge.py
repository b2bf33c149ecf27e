"""The judge's end of a run (fathom.runner.up.Supervisor, used by `fathom watch`): the link's
final accounting with its timeline, a bounded wait when the link does not answer, a silent
service named, the arm loop's timing in result.json."""

import json
import time

import pytest

from fathom.bus import free_endpoint, open_session
from fathom.runner import up
from fathom.scenario import load_scenario
from fathom.services.link.profile import parse_profile
from fathom.services.link.service import LinkService, LinkSettings
from fathom.wire.messages import ArmLoopTiming

KEY = b"fathom-test-key-0123456789abcdef"


@pytest.fixture()
def islands():
    on, off = free_endpoint(), free_endpoint()
    with open_session(listen=[on], mode="router"), open_session(listen=[off], mode="router"):
        yield on, off


def test_final_accounting_comes_from_the_link_with_its_timeline(islands, tmp_path):
    on, off = islands
    settings = LinkSettings(onshore=on, offshore=off, run_dir=tmp_path, stats_file=tmp_path / "link_stats.json")
    said = []
    with LinkService(settings, parse_profile({"name": "lab", "uplink": {"bandwidth_kbps": 64}}), KEY):
        with up.Supervisor(load_scenario("mixed-geo"), on, off, KEY, progress=said.append) as sup:
            sup.attach(timeout_s=10)
            time.sleep(1.2)
            stats = sup.final_accounting(5.0, tmp_path / "link_stats.json")
            # the mode timeline the judge saw, on the link's clock: split by mode
            sup.watch.modes = [(stats["t_start"] + 0.1, "hold", "up")]
            sup.link_stats = stats
            result = sup.finish("time limit 1 s", tmp_path, 1.0, stats_file=tmp_path / "link_stats.json")
    assert all(body["timeline"]["rows"] for body in stats["directions"].values())  # heartbeats crossed
    assert stats["profile_config"]["name"] == "lab"
    assert json.loads((tmp_path / "link_stats.json").read_text()) == stats  # the link wrote what it answered
    assert set(result.bandwidth_by_mode) == {"hold"} and result.bandwidth_by_mode["hold"]["uplink_kbit_s"] > 0
    md = (tmp_path / "link_stats-bandwidth.md").read_text()
    assert f"{stats['elapsed_s']:.1f} s" in md and "| 64 |" in md  # made from that file (its length), with the cap
    assert (tmp_path / "link_stats-bandwidth.png").stat().st_size > 0
    assert not said  # no waiting, no complaint


def test_no_link_the_wait_is_bounded_and_said(islands, tmp_path):
    on, off = islands
    said = []
    with up.Supervisor(load_scenario("mixed-geo"), on, off, KEY, progress=said.append) as sup:
        sup.attach(timeout_s=10)
        t0 = time.monotonic()
        assert sup.final_accounting(2.0, tmp_path / "link_stats.json") == {}
        took = time.monotonic() - t0
    assert 2.0 <= took < 9.0
    assert any("waiting for the link" in m for m in said) and any("did not answer within 2 s" in m for m in said)


def test_a_stats_file_written_by_the_link_is_taken(islands, tmp_path):
    on, off = islands
    doc = {"directions": {}, "elapsed_s": 3.0}
    (tmp_path / "link_stats.json").write_text(json.dumps(doc))
    with up.Supervisor(load_scenario("mixed-geo"), on, off, KEY, progress=lambda m: None) as sup:
        sup.attach(timeout_s=10)
        assert sup.final_accounting(5.0, tmp_path / "link_stats.json") == doc


def test_a_silent_stream_names_its_service():
    sup = up.Supervisor(load_scenario("mixed-geo"), "tcp/127.0.0.1:1", "tcp/127.0.0.1:2", KEY)
    now = time.monotonic()
    sup.watch.last_seen = {"arm": now - 0.2, "engine": now - 5.0}
    assert [s.split()[0] for s in sup.silent()] == ["engine"] and "silent for 5.0 s" in sup.silent()[0]
    sup.watch.last_seen["arm"] = now - 3.5
    assert [s.split()[0] for s in sup.silent()] == ["arm", "engine"]
    sup.watch.last_seen = {}  # never heard: not yet started, not dead
    assert sup.silent() == []


def test_loop_timing_prefers_the_arms_final_figures(tmp_path):
    latest = ArmLoopTiming(seq=3, stamp=1.0, steps=3000, late_steps=3, skipped=0, max_late_ms=0.5,
                           step_us_p99=90.0, step_us_max=400.0, priority="nice -10")
    got = up._loop_timing(latest, tmp_path / "missing.json")
    assert got["late_steps"] == 3 and got["late_fraction"] == pytest.approx(1e-3) and got["priority"] == "nice -10"
    (tmp_path / "arm_stats.json").write_text(json.dumps(
        {"steps": 4000, "late_steps": 2, "skipped": 1, "max_late_ms": 1.5, "step_us_p99": 80.0, "step_us_max": 900.0,
         "priority": "SCHED_FIFO 10", "camera": 0}))
    got = up._loop_timing(latest, tmp_path / "arm_stats.json")
    assert got["steps"] == 4000 and got["late_fraction"] == pytest.approx(2 / 4001) and "camera" not in got
    assert up._loop_timing(None, None) == {}


def test_a_silent_service_is_named_at_once_and_ends_the_run_after_the_restart_grace():
    said = []
    sup = up.Supervisor(load_scenario("mixed-geo"), "tcp/127.0.0.1:1", "tcp/127.0.0.1:2", KEY, progress=said.append)
    now = time.monotonic()
    sup.watch.last_seen = {"arm": now - 3.5, "engine": now - 0.5}
    assert sup.silent_beyond(30.0) == [] and len(said) == 1 and "WARNING arm silent for 3.5 s" in said[0]
    assert sup.silent_beyond(30.0) == [] and len(said) == 1  # named once
    sup.watch.last_seen["arm"] = now - 0.1  # back: Docker restarted it
    assert sup.silent_beyond(30.0) == [] and len(said) == 1
    sup.watch.last_seen["arm"] = now - 31.0  # silent past the grace: the run ends, named
    gone = sup.silent_beyond(30.0)
    assert [g.split()[0] for g in gone] == ["arm"] and "silent for 31.0 s" in gone[0] and len(said) == 2
