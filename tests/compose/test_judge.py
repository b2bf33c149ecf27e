"""The judge's end of a run (fathom.orchestration.runner.judge.Supervisor, used by `fathom watch`): the link's
final accounting with its timeline, a bounded wait when the link does not answer, a silent
service named, the arm loop's timing in result.json."""

import json
import time

import pytest

from fathom.bus import free_endpoint, open_session
from fathom.orchestration.runner import judge, up_result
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
        with judge.Supervisor(load_scenario("mixed-geo"), on, off, KEY, progress=said.append) as sup:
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
    with judge.Supervisor(load_scenario("mixed-geo"), on, off, KEY, progress=said.append) as sup:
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
    with judge.Supervisor(load_scenario("mixed-geo"), on, off, KEY, progress=lambda m: None) as sup:
        sup.attach(timeout_s=10)
        assert sup.final_accounting(5.0, tmp_path / "link_stats.json") == doc


def test_a_silent_stream_names_its_service():
    sup = judge.Supervisor(load_scenario("mixed-geo"), "tcp/127.0.0.1:1", "tcp/127.0.0.1:2", KEY)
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
    got = up_result.loop_timing(latest, tmp_path / "missing.json")
    assert got["late_steps"] == 3 and got["late_fraction"] == pytest.approx(1e-3) and got["priority"] == "nice -10"
    (tmp_path / "arm_stats.json").write_text(json.dumps(
        {"steps": 4000, "late_steps": 2, "skipped": 1, "max_late_ms": 1.5, "step_us_p99": 80.0, "step_us_max": 900.0,
         "priority": "SCHED_FIFO 10", "camera": 0}))
    got = up_result.loop_timing(latest, tmp_path / "arm_stats.json")
    assert got["steps"] == 4000 and got["late_fraction"] == pytest.approx(2 / 4001) and "camera" not in got
    assert up_result.loop_timing(None, None) == {}


def test_a_silent_service_is_named_at_once_and_ends_the_run_after_the_restart_grace():
    said = []
    sup = judge.Supervisor(load_scenario("mixed-geo"), "tcp/127.0.0.1:1", "tcp/127.0.0.1:2", KEY, progress=said.append)
    now = time.monotonic()
    sup.watch.last_seen = {"arm": now - 3.5, "engine": now - 0.5}
    assert sup.silent_beyond(30.0) == [] and len(said) == 1 and "WARNING arm silent for 3.5 s" in said[0]
    assert sup.silent_beyond(30.0) == [] and len(said) == 1  # named once
    sup.watch.last_seen["arm"] = now - 0.1  # back: Docker restarted it
    assert sup.silent_beyond(30.0) == [] and len(said) == 1
    sup.watch.last_seen["arm"] = now - 31.0  # silent past the grace: the run ends, named
    gone = sup.silent_beyond(30.0)
    assert [g.split()[0] for g in gone] == ["arm"] and "silent for 31.0 s" in gone[0] and len(said) == 2


class _Bytes:
    def __init__(self, b):
        self.b = b

    def __len__(self):
        return len(self.b)

    def to_bytes(self):
        return self.b


class _Sample:
    """What a Zenoh callback gets, without Zenoh: key, payload, attachment."""

    def __init__(self, key_expr, payload, attachment):
        self.key_expr, self.payload = key_expr, _Bytes(payload)
        self.attachment = None if attachment is None else _Bytes(attachment)


class _Tel:
    enabled = True

    def __init__(self):
        self.rows = []

    def text(self, entity, text, level="INFO", t=None):
        self.rows.append((entity, text, level, t))

    def close(self):
        pass


def _status(signer, mode="mixed"):
    from fathom.wire.codec import encode
    from fathom.wire.keys import ENGINE_STATUS
    from fathom.wire.messages import EngineStatus

    now = time.time()
    payload = encode(EngineStatus(seq=signer.seq + 1, stamp=now, mode=mode, model_id="", h=(), link_up=True,
                                  link_health="up", phase=0.0, distance_to_goal=0.0))
    return _Sample(ENGINE_STATUS, payload, signer.sign(ENGINE_STATUS, payload, now))


def test_a_new_sender_id_on_a_services_stream_is_its_restart(tmp_path):
    from fathom.wire.auth import Signer

    said, tel = [], _Tel()
    sup = judge.Supervisor(load_scenario("mixed-geo"), "tcp/127.0.0.1:1", "tcp/127.0.0.1:2", KEY, progress=said.append,
                        open_recording=lambda: tel)
    w = sup.watch
    boot1, boot2 = Signer(KEY), Signer(KEY)  # the engine's first process, then its restart
    for _ in range(3):
        w.on_status(_status(boot1))
    assert w.restarts_seen == [] and w.status.mode == "mixed"
    forged = _status(Signer(b"not-the-key-0123456789abcdef0123"))  # a new id, but not authentic
    unsigned = _status(boot2)
    unsigned.attachment = None
    w.on_status(forged)
    w.on_status(unsigned)
    assert w.restarts_seen == [] and w.verifier.counts["bad_tag"] == 1 and w.verifier.counts["malformed"] == 1
    w.on_status(_status(boot2))
    w.on_status(_status(boot2))
    w.on_status(_status(boot1))  # the old process heard again (two at once): no new restart
    assert [(r["service"], r["boot"], r["sender"]) for r in w.restarts_seen] == [("engine", 2, boot2.sender_id.hex())]
    assert w.restarts_seen[0]["silent_s"] >= 0.0
    # silent for: from the old process's last message to the new one's first (the clock given)
    assert w.heard_from("arm", b"\x00\x00\x00\x01", 100.0) is None  # the first id heard: no restart
    assert w.heard_from("arm", b"\x00\x00\x00\x01", 101.0) is None
    seen = w.heard_from("arm", b"\x00\x00\x00\x02", 108.5)
    assert seen["silent_s"] == pytest.approx(7.5) and seen["boot"] == 2
    assert w.heard_from("arm", None, 109.0) is None  # no envelope to read: nothing
    sup._say_restarts_seen(time.monotonic())
    sup._say_restarts_seen(time.monotonic())  # each said once
    assert len(said) == 2 and "s engine restarted: a new process" in said[0] and "s arm restarted" in said[1]
    assert "silent for 7.5 s before" in said[1]
    assert [(e, t.split()[0], lv) for e, t, lv, _ in tel.rows] == [("supervisor/restarts", "engine", "WARN"),
                                                                    ("supervisor/restarts", "arm", "WARN")]
    assert tel.rows[1][3] == pytest.approx(108.5 - sup.origin)  # on the run clock, when it was heard
    w.restarts_seen[1]["heard_at"] = sup.origin + 12.25  # run time 12.25 s
    result = sup.finish("interrupted", tmp_path, 1.0, runner="watch")
    doc = json.loads((tmp_path / "result.json").read_text())
    assert doc["restarts"] == [] and [r["service"] for r in doc["restarts_seen"]] == ["engine", "arm"]
    assert doc["restarts_seen"][1] == {"service": "arm", "heard_at": pytest.approx(12.25), "silent_s": pytest.approx(7.5),
                                       "boot": 2, "sender": "00000002"}
    assert result.restarts_seen == doc["restarts_seen"]
    sup.close()


def test_the_restarts_kept_are_bounded():
    w = judge._Watch(KEY)
    for i in range(judge.MAX_RESTARTS_SEEN + 45):  # a new process every second, forever
        w.heard_from("link", i.to_bytes(4, "big"), float(i))
    assert len(w.restarts_seen) == judge.MAX_RESTARTS_SEEN and w.restarts_unkept == 44  # the first id is no restart
    assert len(w.boots["link"]) == judge.MAX_BOOTS and w.boot["link"] == ((judge.MAX_RESTARTS_SEEN + 44).to_bytes(4, "big"), 300.0)


def test_fathom_watch_runs_and_stops_on_sigterm_with_its_verdict_on_the_run_clock(islands, tmp_path):
    """`fathom watch` itself (compose's judge), as a process: it reads the run's clock and
    recording from the common settings (env, as compose sets them: an empty FATHOM_RUN_START is
    unset), attaches to both islands, and on SIGTERM writes result.json (interrupted, not a
    success: exit 1) on that clock."""
    import os
    import signal
    import subprocess
    import sys

    on, off = islands
    key = tmp_path / "link.key"
    key.write_bytes(KEY)
    out = tmp_path / "run"
    env = {**os.environ, "FATHOM_RECORDING_ID": "watch-test", "FATHOM_RUN_START": ""}
    proc = subprocess.Popen([sys.executable, "-m", "fathom", "watch", "mixed-geo", "--onshore", on, "--offshore", off,
                             "--key-file", str(key), "--out", str(out), "--accounting-wait", "1"],
                            env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    deadline = time.monotonic() + 60
    while not (out / "rerun" / "run_start").exists() and time.monotonic() < deadline and proc.poll() is None:
        time.sleep(0.2)
    time.sleep(2.0)
    proc.send_signal(signal.SIGTERM)
    text, _ = proc.communicate(timeout=60)
    assert proc.returncode == 1, text[-2000:]
    result = json.loads((out / "result.json").read_text())
    assert result["success"] is False and result["reason"] == "interrupted" and result["runner"] == "watch"
    # its clock is the recording's zero, which it wrote into the run folder (no service had)
    start = float((out / "rerun" / "run_start").read_text())
    assert abs(start - time.time()) < 120
