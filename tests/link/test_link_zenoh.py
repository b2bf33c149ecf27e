"""The link service on real Zenoh: two routers on free loopback ports, the link between."""

from __future__ import annotations

import json
import os
import signal
import struct
import subprocess
import sys
import time

import numpy as np
import pytest
import yaml
import zenoh

from linktestlib import TEST_KEY, Islands, link_settings, running_link, wait_until
from fathom.bus import LinkMonitor, free_endpoint, open_session, subscribe
from fathom.services.link.profile import parse_profile
from fathom.services.link.service import LinkService
from fathom.services.link.control import ControlError, request_link
from fathom.wire import keys
from fathom.wire.auth import Signer, Verifier
from fathom.wire.codec import decode, encode
from fathom.wire.messages import LinkStats, OperatorState

pytestmark = pytest.mark.zenoh

STAMP = struct.Struct("<d")
SIGNER = Signer(TEST_KEY)  # the link forwards only what verifies


def put_signed(session, key, payload: bytes, **kw) -> bytes:
    attachment = SIGNER.sign(key, payload, time.time())
    session.put(key, payload, attachment=attachment, **kw)
    return attachment


def put_stamped(session, key=keys.OPERATOR_STATE, pad: int = 0) -> float:
    t = time.monotonic()
    put_signed(session, key, STAMP.pack(t) + bytes(pad))
    return t


def sent_at(received) -> float:
    return STAMP.unpack_from(received.payload)[0]


def test_without_the_link_nothing_crosses(islands):
    with open_session(islands.onshore) as on, open_session(islands.offshore) as off:
        _, offshore_in = subscribe(off, "fathom/**")
        _, onshore_in = subscribe(on, "fathom/**")
        time.sleep(0.3)
        on.put(keys.OPERATOR_STATE, b"hello offshore")
        off.put(keys.ENGINE_STATUS, b"hello onshore")
        time.sleep(1.0)
        assert [r.key for r in offshore_in.drain()] == [keys.ENGINE_STATUS]  # only its own put
        assert [r.key for r in onshore_in.drain()] == [keys.OPERATOR_STATE]


def test_forwards_configured_keys_only_both_ways(islands, tmp_path):
    with running_link(islands, tmp_path, {"name": "lab"}):
        with open_session(islands.onshore) as on, open_session(islands.offshore) as off:
            _, up = subscribe(off, "fathom/operator/**")
            _, local = subscribe(off, keys.ARM_TARGET)
            _, down = subscribe(on, "fathom/engine/**")
            _, on_local = subscribe(on, keys.ARM_TARGET)
            _, stats_in = subscribe(off, keys.LINK_STATS)
            time.sleep(0.3)
            tag = put_signed(on, keys.OPERATOR_COMMAND, b"cmd")
            on.put(keys.ARM_TARGET, b"not forwarded")
            put_signed(off, keys.ENGINE_STATUS, b"status")
            got = up.get(timeout=2.0)
            assert (got.key, got.payload, got.attachment) == (keys.OPERATOR_COMMAND, b"cmd", tag)  # byte for byte
            assert down.get(timeout=2.0).payload == b"status"
            assert local.get(timeout=0.5) is None
            assert on_local.get(timeout=0.1).payload == b"not forwarded"  # it stays onshore
            # 1 Hz accounting on each island, as a LinkStats message
            delivered = None
            deadline = time.monotonic() + 3.0
            while delivered is None and time.monotonic() < deadline:
                sample = stats_in.get(timeout=1.5)
                up_keys = decode(sample.payload, LinkStats).body["directions"]["uplink"]["keys"]
                delivered = up_keys.get(keys.OPERATOR_COMMAND, {}).get("delivered", {}).get("messages")
            assert delivered == 1


def test_300_ms_latency_median(islands, tmp_path):
    profile = {"name": "geo", "uplink": {"latency_ms": 300, "jitter": {"distribution": "normal", "ms": 2}}}
    with running_link(islands, tmp_path, profile):
        with open_session(islands.onshore) as on, open_session(islands.offshore) as off:
            _, inbox = subscribe(off, keys.OPERATOR_STATE)
            time.sleep(0.3)
            for _ in range(80):
                put_stamped(on)
                time.sleep(0.025)
            assert wait_until(lambda: inbox.queue.qsize() >= 80, timeout=3.0)
            delays = [(r.t_recv - sent_at(r)) * 1e3 for r in inbox.drain()]
    assert len(delays) == 80
    assert np.median(delays) == pytest.approx(300.0, abs=5.0)
    assert min(delays) > 290.0


def test_64_kbit_cap_over_10_s(islands, tmp_path):
    profile = {"name": "thin", "overhead_bytes": 40,
               "uplink": {"bandwidth_kbps": 64, "bucket_bytes": 1000, "queue_bytes": 6000}}
    size = 200 + 37 + len(keys.OPERATOR_STATE) + 40  # payload + auth envelope + key + overhead per message
    with running_link(islands, tmp_path, profile) as link:
        with open_session(islands.onshore) as on, open_session(islands.offshore) as off:
            _, inbox = subscribe(off, keys.OPERATOR_STATE)
            time.sleep(0.3)
            t_end = time.monotonic() + 11.5
            while time.monotonic() < t_end:  # ~2.6x the cap
                put_stamped(on, pad=200 - STAMP.size)
                time.sleep(0.012)
            time.sleep(0.2)
            arrivals = np.array([r.t_recv for r in inbox.drain()])
        stats = link.stats_now()
    t0 = arrivals[0] + 1.0  # skip the initial bucket burst
    n = np.sum((arrivals >= t0) & (arrivals < t0 + 10.0))
    rate = n * size * 8 / 10.0
    assert rate == pytest.approx(64_000, rel=0.05)
    # one key alone fills its share of the queue first (the per-key budget)
    assert stats["directions"]["uplink"]["totals"]["dropped"]["key_budget"]["messages"] > 0


def test_scheduled_outage_starts_and_ends_on_time(islands, tmp_path):
    profile = {"name": "gap", "uplink": {"latency_ms": 50}, "outages": {"scheduled": [{"start_s": 1.2, "duration_s": 1.0}]}}
    with running_link(islands, tmp_path, profile) as link:
        t_start = link.core.t_start
        with open_session(islands.onshore) as on, open_session(islands.offshore) as off:
            _, inbox = subscribe(off, keys.OPERATOR_STATE)
            time.sleep(0.2)
            sends = []
            while time.monotonic() < t_start + 3.0:
                sends.append(put_stamped(on))
                time.sleep(0.004)
            time.sleep(0.3)
            got = {sent_at(r) for r in inbox.drain()}
    lost = np.array([t - t_start for t in sends if t not in got])
    assert len(lost) > 100
    # (The tolerance covers the put's trip to the link on a loaded 2-core machine; the core
    # test checks the window to the millisecond.)
    assert lost.min() == pytest.approx(1.2, abs=0.025)
    assert lost.max() == pytest.approx(2.2, abs=0.025)
    # Everything sent outside the window arrived.
    assert np.all((lost >= 1.2 - 0.025) & (lost <= 2.2 + 0.025))


def test_cut_and_restore_through_the_control_api(islands, tmp_path):
    with running_link(islands, tmp_path, {"name": "lab", "uplink": {"latency_ms": 20}}):
        with open_session(islands.onshore) as on, open_session(islands.offshore) as off:
            _, inbox = subscribe(off, keys.OPERATOR_STATE)
            time.sleep(0.3)
            assert request_link(on, "state", key=TEST_KEY)["state"] == "up"
            assert request_link(on, "cut", key=TEST_KEY)["state"] == "cut"
            for _ in range(20):
                put_stamped(on)
                time.sleep(0.02)
            assert inbox.get(timeout=0.3) is None
            assert request_link(off, "restore", key=TEST_KEY)["state"] == "up"  # from either island
            put_stamped(on)
            assert inbox.get(timeout=1.0) is not None
            # A timed cut ends by itself.
            request_link(on, "cut", key=TEST_KEY, duration_s=0.5)
            put_stamped(on)
            assert inbox.get(timeout=0.3) is None
            time.sleep(0.3)
            put_stamped(on)
            assert inbox.get(timeout=1.0) is not None
            # A profile switch at runtime.
            reply = request_link(on, "set_profile", key=TEST_KEY, profile={"name": "slow", "uplink": {"latency_ms": 200}})
            assert reply["profile"] == "slow"
            t = put_stamped(on)
            r = inbox.get(timeout=1.0)
            assert r.t_recv - t == pytest.approx(0.2, abs=0.02)
            # Refused: unauthenticated, and nonsense; each says why and is counted.
            with pytest.raises(ControlError, match="not authenticated"):
                request_link(on, "cut", key=b"someone-else-entirely-0000")
            with pytest.raises(ControlError, match="unknown control op"):
                request_link(on, "explode", key=TEST_KEY)
            with pytest.raises(ControlError, match="not found"):
                request_link(on, "set_profile", key=TEST_KEY, profile="netem/nope.yaml")
            stats = request_link(on, "stats", key=TEST_KEY)["stats"]
            assert stats["state"] == "up" and stats["control_rejected"]["bad_tag"] == 1
            assert stats["directions"]["uplink"]["keys"][keys.OPERATOR_STATE]["dropped"]["cut"]["messages"] == 21


def test_control_replies_are_signed_and_bound_to_their_request(islands, tmp_path):
    """A reply from anyone but the link (a rogue queryable answering first) is skipped, and the
    link's own reply to one request does not verify as the answer to another."""
    from fathom.services.link.control import verify_reply

    with running_link(islands, tmp_path, {"name": "lab"}):
        with open_session(islands.onshore) as on, open_session(islands.onshore) as rogue:
            fake = rogue.declare_queryable(keys.LINK_CONTROL, lambda q: q.reply(keys.LINK_CONTROL, b'{"ok": true, "state": "up"}'))
            time.sleep(0.3)
            assert request_link(on, "cut", key=TEST_KEY)["state"] == "cut"  # the link's, the rogue's skipped
            fake.undeclare()
            with pytest.raises(ControlError, match="unknown control op"):  # a signed refusal
                request_link(on, "explode", key=TEST_KEY)
            # the link's signed reply, taken apart: valid for its own request only
            payload = json.dumps({"op": "restore"}).encode()
            att = Signer(TEST_KEY).sign(keys.LINK_CONTROL, payload, time.time())
            reply = next(iter(on.get(keys.LINK_CONTROL, payload=payload, attachment=att, timeout=5.0))).ok
            body, tag = reply.payload.to_bytes(), reply.attachment.to_bytes()
            assert json.loads(body)["state"] == "up"
            assert verify_reply(TEST_KEY, att, body, tag, time.time()) is None
            other = Signer(TEST_KEY).sign(keys.LINK_CONTROL, payload, time.time())
            assert verify_reply(TEST_KEY, other, body, tag, time.time()) == "bad_tag"
            assert verify_reply(TEST_KEY, att, body.replace(b"up", b"cut"), tag, time.time()) == "bad_tag"
            assert verify_reply(TEST_KEY, att, body, None, time.time()) == "malformed"
    # an island where only the rogue answers: its reply is never taken for the link's
    ep = free_endpoint()
    with open_session(listen=ep, mode="router"), open_session(ep) as on, open_session(ep) as rogue:
        rogue.declare_queryable(keys.LINK_CONTROL, lambda q: q.reply(keys.LINK_CONTROL, b'{"ok": true, "state": "up"}'))
        time.sleep(0.3)
        with pytest.raises(ControlError, match="not verified: malformed"):
            request_link(on, "state", key=TEST_KEY, timeout_s=1.0)


def test_queries_cross_with_the_shaped_delay_both_ways(islands, tmp_path):
    profile = {"name": "q", "uplink": {"latency_ms": 100}, "downlink": {"latency_ms": 200}}
    with running_link(islands, tmp_path, profile):
        with open_session(islands.onshore) as on, open_session(islands.offshore) as off:
            def answer(query):
                name = query.parameters.get("name")
                if name == "missing":
                    query.reply_err(b"no such model")
                else:
                    body = query.payload.to_bytes() if query.payload else b""
                    query.reply(keys.REGISTRY_GET, b"model:" + body, attachment=b"sig1")
                    query.reply(keys.REGISTRY_GET, b"second", attachment=query.attachment)
            qa = on.declare_queryable(keys.REGISTRY_ALL, answer)
            time.sleep(0.3)
            t = time.monotonic()
            replies = list(off.get(f"{keys.REGISTRY_GET}?name=valve", payload=b"P", attachment=b"A", timeout=3.0,
                                   consolidation=zenoh.ConsolidationMode.NONE))  # both replies, same key
            elapsed = time.monotonic() - t
            ok = [(r.ok.payload.to_bytes(), r.ok.attachment.to_bytes()) for r in replies if r.ok is not None]
            assert elapsed == pytest.approx(0.300, abs=0.03)
            assert sorted(ok) == [(b"model:P", b"sig1"), (b"second", b"A")]
            errs = [r.err.payload.to_bytes() for r in off.get(f"{keys.REGISTRY_GET}?name=missing", timeout=3.0)
                    if r.err is not None]
            assert errs == [b"no such model"]
            # During a cut the query gets no answer; the asker's own timeout ends it.
            request_link(on, "cut", key=TEST_KEY)
            t = time.monotonic()
            replies = list(off.get(keys.REGISTRY_GET, timeout=0.8))
            assert [r.err.payload.to_bytes() for r in replies] == [b"Timeout"]  # Zenoh's own timeout reply
            assert time.monotonic() - t >= 0.7
            qa.undeclare()


def _write_profile(tmp_path, data) -> str:
    path = tmp_path / "profile.yaml"
    path.write_text(yaml.safe_dump(data))
    return str(path)


def test_heartbeat_and_liveliness_tell_outage_from_crash(islands, tmp_path):
    profile = _write_profile(tmp_path, {"name": "hb", "heartbeat_hz": 20, "uplink": {"latency_ms": 50}})
    env = dict(os.environ, FATHOM_AUTH_KEY=TEST_KEY.decode())
    proc = subprocess.Popen(
        [sys.executable, "-m", "fathom", "link", "--onshore", islands.onshore, "--offshore", islands.offshore,
         "--profile", profile, "--run-dir", str(tmp_path)], env=env,
        stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    try:
        with open_session(islands.onshore) as on, open_session(islands.offshore) as off:
            with LinkMonitor(off, TEST_KEY, "uplink", timeout_s=0.3) as monitor:
                assert wait_until(lambda: monitor.state() == "up", timeout=20.0), proc.stderr.read1().decode()
                request_link(on, "cut", key=TEST_KEY)
                assert wait_until(lambda: monitor.state() == "outage", timeout=1.0)
                time.sleep(0.5)
                assert monitor.state() == "outage"  # stays an outage: the link is alive
                request_link(on, "restore", key=TEST_KEY)
                assert wait_until(lambda: monitor.state() == "up", timeout=1.0)
                beats = monitor.heartbeats
                time.sleep(0.5)
                assert monitor.heartbeats - beats >= 7  # 20 Hz through the shaped path
                assert monitor.verifier.rejected == 0  # signed with the shared key
                proc.send_signal(signal.SIGKILL)
                proc.wait(timeout=5)
                assert wait_until(lambda: monitor.state() == "down", timeout=5.0)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()


def test_data_stands_in_for_the_heartbeat_while_it_flows(islands, tmp_path):
    """While the uplink carries data the link sends no heartbeat over it; its far end
    publishes the heartbeat itself, so the engine's monitor stays up on 0 B of heartbeats. Once
    the data stops, the heartbeats go through the shaped path again."""
    profile = {"name": "hb-data", "heartbeat_hz": 10, "uplink": {"latency_ms": 20}}
    with running_link(islands, tmp_path, profile):
        with open_session(islands.onshore) as on, open_session(islands.offshore) as off:
            with LinkMonitor(off, TEST_KEY, "uplink", timeout_s=0.35) as monitor:
                time.sleep(0.3)
                t_end = time.monotonic() + 1.5
                while time.monotonic() < t_end:  # a 50 Hz stream
                    put_stamped(on)
                    time.sleep(0.02)
                assert monitor.state() == "up"
                beats = monitor.heartbeats
                time.sleep(1.0)  # idle: heartbeats over the link again
                assert monitor.state() == "up"
                assert monitor.heartbeats - beats >= 7
                assert monitor.verifier.rejected == 0
    body = json.loads((tmp_path / "link_stats.json").read_text())
    hb = body["directions"]["uplink"]["keys"][keys.LINK_HEARTBEAT_UP]["offered"]["messages"]
    local = body["heartbeats_local"]["uplink"]
    assert local >= 12  # ~15 ticks of the 1.5 s stream (the first may still go over the link)
    # over the link: the 0.3 s before the stream, the idle second and the teardown (~17 ticks of
    # 10 Hz), none of the stream's 15
    assert hb <= 20
    assert body["directions"]["uplink"]["keys"][keys.OPERATOR_STATE]["delivered"]["messages"] >= 60


def test_accounting_totals_are_exact(islands, tmp_path):
    profile = {"name": "lossy", "overhead_bytes": 33, "uplink": {"latency_ms": 20, "loss": {"model": "bernoulli", "p": 0.3}},
               "downlink": {"loss": {"model": "gilbert_elliott", "loss_rate": 0.2, "mean_burst": 3}}}
    rng = np.random.default_rng(1)
    sent = {}
    received = {}
    with running_link(islands, tmp_path, profile):
        with open_session(islands.onshore) as on, open_session(islands.offshore) as off:
            _, up = subscribe(off, "fathom/operator/**")
            _, down = subscribe(on, "fathom/engine/**")
            time.sleep(0.3)
            for i in range(1500):
                direction = "uplink" if i % 4 else "downlink"
                key = [keys.OPERATOR_STATE, keys.OPERATOR_FRAMES][i % 2] if direction == "uplink" else keys.ENGINE_STATUS
                payload = bytes(int(rng.integers(1, 200)))  # within OPERATOR_STATE's 256 B bound
                att = put_signed(on if direction == "uplink" else off, key, payload,
                                 congestion_control=zenoh.CongestionControl.BLOCK)
                s = sent.setdefault((direction, key), [0, 0, 0])
                s[0] += 1; s[1] += len(payload); s[2] += len(att)
                if i % 50 == 0:
                    time.sleep(0.005)
            time.sleep(0.5)
            for direction, inbox in (("uplink", up), ("downlink", down)):
                for r in inbox.drain():
                    g = received.setdefault((direction, r.key), [0, 0, 0])
                    g[0] += 1; g[1] += len(r.payload); g[2] += len(r.attachment or b"")
    body = json.loads((tmp_path / "link_stats.json").read_text())
    for (direction, key), (count, payload, att) in sent.items():
        k = body["directions"][direction]["keys"][key]
        got = received[(direction, key)]
        dropped = k["dropped"]["loss"]
        assert (k["offered"]["messages"], k["offered"]["payload"], k["offered"]["attachment"]) == (count, payload, att)
        assert [k["delivered"]["messages"], k["delivered"]["payload"], k["delivered"]["attachment"]] == got
        assert k["delivered"]["messages"] == count - dropped["messages"]
        assert k["delivered"]["payload"] == payload - dropped["payload"]
        assert k["delivered"]["bytes"] == got[1] + got[2] + got[0] * (len(key) + 33)
        assert 0 < dropped["messages"] < count
    assert body["directions"]["uplink"]["queued"] == body["directions"]["uplink"]["in_flight"] == 0
    assert body["directions"]["uplink"]["timeline"]["rows"]


def test_ten_thousand_forged_tampered_replayed_refused_by_the_link(islands, tmp_path):
    """The link verifies before it queues: of 12 000 puts only the genuine 2 000 cross, every
    other one is refused under its cause, and what arrives verifies at the engine's end."""
    rng = np.random.default_rng(7)
    signer, attacker = Signer(TEST_KEY), Signer(b"attacker-guessing-the-key-xx")
    mid = "00112233445566ff"
    genuine, attacks, expected = 0, 0, {"bad_tag": 0, "replay": 0, "malformed": 0, "stale": 0}
    with running_link(islands, tmp_path, {"name": "lab", "uplink": {"queue_bytes": 1e8}}) as link:
        with open_session(islands.onshore) as on, open_session(islands.offshore) as off:
            _, inbox = subscribe(off, keys.OPERATOR_STATE)
            time.sleep(0.3)
            history = []
            for i in range(12_000):
                now = time.time()
                if i % 6 == 0:  # genuine
                    p = encode(OperatorState(seq=i, stamp=now, model_id=mid, pose=(0, 0, 0, 1, 0, 0, 0), h=(1.0,)))
                    a = signer.sign(keys.OPERATOR_STATE, p, now)
                    history.append((p, a))
                    genuine += 1
                else:
                    p, a = history[int(rng.integers(len(history)))]
                    kind = i % 6
                    if kind == 1:
                        a, cause = attacker.sign(keys.OPERATOR_STATE, p, now), "bad_tag"
                    elif kind == 2:
                        b = bytearray(p); b[int(rng.integers(len(b)))] ^= 0x40
                        p, cause = bytes(b), "bad_tag"
                    elif kind == 3:
                        b = bytearray(a); b[int(rng.integers(len(b)))] ^= 0x01
                        a, cause = bytes(b), ("bad_tag" if b[0] == 1 else "malformed")
                    elif kind == 4:
                        cause = "replay"
                    else:
                        a, cause = a[:20], "malformed"
                    expected[cause] += 1
                    attacks += 1
                on.put(keys.OPERATOR_STATE, p, attachment=a, congestion_control=zenoh.CongestionControl.BLOCK)
                if i % 200 == 0:
                    time.sleep(0.01)
            assert wait_until(lambda: inbox.queue.qsize() >= genuine, timeout=10.0)

            def refused():
                d = link.stats_now()["directions"]["uplink"]["keys"][keys.OPERATOR_STATE]["dropped"]
                return d, sum(d.get(f"auth_{c}", {}).get("messages", 0) for c in expected)

            # The last puts may still be in the link's verifier when the last genuine one lands
            # (a loaded CI machine): wait for every attack to be counted, not a fixed pause.
            assert wait_until(lambda: refused()[1] >= attacks, timeout=10.0)
            time.sleep(0.3)
            verifier = Verifier(TEST_KEY, max_age_s=30.0)
            for r in inbox.drain():
                verifier.check(r.key, r.payload, r.attachment, time.time())
            dropped = refused()[0]
    assert attacks >= 10_000
    assert verifier.counts["accepted"] == genuine and verifier.rejected == 0
    assert {c: dropped.get(f"auth_{c}", {}).get("messages", 0) for c in expected} == expected


def test_a_flood_beyond_the_backlog_is_counted_not_buffered(islands, tmp_path):
    with running_link(islands, tmp_path, {"name": "lab", "overhead_bytes": 5}) as link:
        with open_session(islands.onshore) as on, open_session(islands.offshore) as off:
            _, inbox = subscribe(off, keys.OPERATOR_STATE)
            time.sleep(0.3)
            link.max_backlog = -1  # as if the worker were hopelessly behind
            for _ in range(50):
                on.put(keys.OPERATOR_STATE, bytes(10), attachment=bytes(3),
                       congestion_control=zenoh.CongestionControl.BLOCK)
            time.sleep(0.3)
            link.max_backlog = 100_000
            put_signed(on, keys.OPERATOR_STATE, bytes(10))
            assert inbox.get(timeout=1.0) is not None and inbox.get(timeout=0.2) is None
            k = link.stats_now()["directions"]["uplink"]["keys"][keys.OPERATOR_STATE]
    assert k["offered"]["messages"] == 51 and k["delivered"]["messages"] == 1
    over = k["dropped"]["overload"]
    assert (over["messages"], over["payload"], over["attachment"]) == (50, 500, 150)
    assert over["key"] == 50 * len(keys.OPERATOR_STATE) and over["overhead"] == 250


def test_queries_whose_replies_are_lost_still_end(islands, tmp_path):
    # (a) The reply does not fit the uplink queue but the end-of-replies marker does: the asker
    # gets an empty answer as soon as the marker has crossed, not at its own timeout.
    profile = {"name": "tiny-queue", "uplink": {"latency_ms": 50, "bandwidth_kbps": 64, "queue_bytes": 500}}
    with running_link(islands, tmp_path, profile):
        with open_session(islands.onshore) as on, open_session(islands.offshore) as off:
            qa = on.declare_queryable(keys.REGISTRY_ALL, lambda q: q.reply(keys.REGISTRY_GET, bytes(5000)))
            time.sleep(0.3)
            t = time.monotonic()
            assert list(off.get(keys.REGISTRY_GET, timeout=3.0)) == []
            assert time.monotonic() - t < 0.5
            qa.undeclare()
    # (b) Everything uplink is lost, the end marker too: the asker's timeout ends the query and
    # the link forgets it after twice its query timeout.
    profile = {"name": "black-hole", "uplink": {"loss": {"model": "bernoulli", "p": 1.0}}}
    with running_link(islands, tmp_path, profile, query_timeout_s=0.5) as link:
        with open_session(islands.onshore) as on, open_session(islands.offshore) as off:
            qa = on.declare_queryable(keys.REGISTRY_ALL, lambda q: q.reply(keys.REGISTRY_GET, b"lost"))
            time.sleep(0.3)
            replies = list(off.get(keys.REGISTRY_GET, timeout=1.0))
            # the query ends in a timeout, never in the lost reply (on a loaded CI machine the
            # asker once got its timeout twice)
            assert replies and all(r.ok is None and r.err.payload.to_bytes() == b"Timeout" for r in replies), replies
            assert wait_until(lambda: link.stats_now()["pending_queries"] == 0, timeout=3.0)
            k = link.stats_now()["directions"]["uplink"]["keys"]
            assert k[keys.REGISTRY_GET]["dropped"]["loss"]["messages"] == 1
            qa.undeclare()


def test_finish_ends_the_accounting_and_stop_keeps_it(tmp_path):
    """The judge's "finish": the final accounting (timeline, profile) comes back and is written
    at once; a later stop keeps that file and is quick even with a router gone."""
    on, off = free_endpoint(), free_endpoint()
    with open_session(listen=[on], mode="router"):
        router_off = open_session(listen=[off], mode="router")
        link = LinkService(link_settings(Islands(on, off), tmp_path), parse_profile({"name": "lab", "uplink": {"latency_ms": 20}}),
                           TEST_KEY).start()
        try:
            time.sleep(0.3)
            with open_session(on) as s_on:
                for _ in range(30):
                    put_stamped(s_on)
                    time.sleep(0.01)
                time.sleep(0.2)
                final = request_link(s_on, "finish", key=TEST_KEY)["stats"]
                again = request_link(s_on, "finish", key=TEST_KEY)["stats"]
            assert again == final  # one end of the run, however often it is asked
            up = final["directions"]["uplink"]
            assert up["keys"][keys.OPERATOR_STATE]["delivered"]["messages"] == 30
            assert sum(row[1] for row in up["timeline"]["rows"]) == up["keys"][keys.OPERATOR_STATE]["delivered"]["bytes"] \
                + sum(k["delivered"]["bytes"] for name, k in up["keys"].items() if name != keys.OPERATOR_STATE)
            assert final["profile_config"]["name"] == "lab"
            written = json.loads((tmp_path / "link_stats.json").read_text())
            assert written == final
        finally:
            router_off.close()  # the offshore island goes away before the stop
            t0 = time.monotonic()
            stopped = link.stop()
            took = time.monotonic() - t0
    assert took < 5.0
    assert stopped == final and json.loads((tmp_path / "link_stats.json").read_text()) == final


def test_stop_writes_the_accounting_before_closing_sessions(islands, tmp_path):
    link = LinkService(link_settings(islands, tmp_path), parse_profile({"name": "lab"}), TEST_KEY).start()
    closed_with_file = []
    original = link._close_sessions
    link._close_sessions = lambda: (closed_with_file.append((tmp_path / "link_stats.json").exists()), original())
    stats = link.stop()
    assert closed_with_file == [True]
    assert all("timeline" in d for d in stats["directions"].values()) and "profile_config" in stats
