"""The link's pure core, on a virtual clock: latency, bandwidth, loss, outages, accounting."""

from __future__ import annotations

import glob

import numpy as np
import pytest

from fathom.services.link.core import LinkCore
from fathom.services.link.profile import ProfileError, load_profile, parse_profile


def core(profile: dict, seed: int = 0, t0: float = 0.0) -> LinkCore:
    return LinkCore(parse_profile({"name": "test", **profile}), t0, seed=seed)


def run(c: LinkCore, sends, direction="uplink", key="k/x", payload=100, until=None):
    """Offer at each time in ``sends``; return {send time: delivery} for delivered ones."""
    out = {}
    for t in sends:
        for d in c.advance(t):
            out[d.item] = d
        c.offer(t, direction, key, payload, 0, item=t)
    for d in c.advance(until if until is not None else (max(sends) + 1000.0)):
        out[d.item] = d
    return out


def test_fixed_latency_is_exact():
    c = core({"uplink": {"latency_ms": 300}, "downlink": {"latency_ms": 50}})
    got = run(c, np.arange(0, 5, 0.02))
    assert len(got) == 250
    assert all(abs(d.t_deliver - d.t_arrival - 0.300) < 1e-12 for d in got.values())
    down = run(c, [2000.0], direction="downlink")  # (run() advanced the clock to ~1005 s)
    assert down[2000.0].t_deliver == pytest.approx(2000.05)


def test_jitter_follows_its_distribution_and_never_reorders_unless_asked():
    sends = np.arange(0, 100, 0.05)  # 20 Hz: gaps much wider than the jitter
    c = core({"uplink": {"latency_ms": 300, "jitter": {"distribution": "normal", "ms": 10}}}, seed=4)
    delays = np.array([d.t_deliver - d.t_arrival for d in run(c, sends).values()])
    assert np.median(delays) == pytest.approx(0.300, abs=0.0015)
    assert np.std(delays) == pytest.approx(0.010, rel=0.1)
    fast = np.arange(0, 10, 0.001)  # 1 kHz: jitter would reorder; FIFO must hold
    for reorder in (False, True):
        c = core({"uplink": {"latency_ms": 300, "reorder": reorder,
                             "jitter": {"distribution": "uniform", "ms": 20}}}, seed=5)
        order = [d.item for d in sorted(run(c, fast).values(), key=lambda d: (d.t_deliver, d.item))]
        inversions = sum(1 for a, b in zip(order, order[1:]) if b < a)
        assert (inversions > 100) if reorder else (inversions == 0)


def test_exponential_jitter_is_one_sided():
    c = core({"uplink": {"latency_ms": 100, "reorder": True, "jitter": {"distribution": "exponential", "ms": 20}}})
    delays = np.array([d.t_deliver - d.t_arrival for d in run(c, np.arange(0, 200, 0.05)).values()])
    assert delays.min() >= 0.1 and np.mean(delays) == pytest.approx(0.120, abs=0.002)


def test_same_seed_same_schedule_other_seed_differs():
    profile = {"uplink": {"latency_ms": 30, "jitter": {"distribution": "normal", "ms": 5},
                          "loss": {"model": "bernoulli", "p": 0.1}}}
    sends = np.arange(0, 20, 0.01)
    a, b, c = (run(core(profile, seed=s), sends) for s in (1, 1, 2))
    assert [(k, d.t_deliver) for k, d in a.items()] == [(k, d.t_deliver) for k, d in b.items()]
    assert sorted(a) != sorted(c)


def test_token_bucket_caps_the_rate():
    # 64 kbit/s, 200 B payload + 40 B overhead + 3 B key, offered at 2x the rate for 20 s.
    c = core({"overhead_bytes": 40, "uplink": {"bandwidth_kbps": 64, "bucket_bytes": 2000}})
    size = 200 + 40 + 3
    sends = np.arange(0, 20, size / 16000)
    got = run(c, sends, payload=200, until=20.0)
    t = np.sort([d.t_deliver for d in got.values()])
    in_window = np.sum((t >= 5.0) & (t < 15.0)) * size * 8 / 10.0
    assert in_window == pytest.approx(64_000, rel=0.005)
    # burst: an idle link lets one bucket through at once
    c = core({"uplink": {"bandwidth_kbps": 64, "bucket_bytes": 2000, "queue_bytes": 1e6}})
    for i in range(30):
        c.offer(0.0, "uplink", "k/x", 197, item=i)  # 200 B each with the key
    times = sorted(d.t_deliver for d in c.advance(100.0))
    assert times[9] == 0.0 and times[10] > 0.0
    assert times[-1] == pytest.approx((30 * 200 - 2000) / 8000, rel=1e-9)


def test_bounded_queue_drops_by_priority():
    c = core({"uplink": {"bandwidth_kbps": 8, "bucket_bytes": 100, "queue_bytes": 900},
              "priorities": {"cmd": 0, "cam": 7}, "key_queue_share": 1.0})  # priorities alone
    # 200 B each: the first leaves at once (bucket), four wait (800 B queued)
    for i in range(5):
        assert c.offer(0.0, "uplink", "cam", 197, item=("cam", i))
    assert c.offer(0.0, "uplink", "cmd", 197, item=("cmd", 0))  # evicts the oldest waiting frame
    assert not c.offer(0.0, "uplink", "cam", 197, item=("cam", 9))  # nothing less important to evict
    got = [d.item for d in c.advance(100.0)]
    assert got == [("cam", 0), ("cam", 2), ("cam", 3), ("cam", 4), ("cmd", 0)]
    totals = c.stats(100.0)["directions"]["uplink"]["totals"]
    assert totals["dropped"]["queue_full"]["messages"] == 2
    assert totals["delivered"]["messages"] == 5


def test_bernoulli_loss_rate():
    c = core({"uplink": {"loss": {"model": "bernoulli", "p": 0.1}}}, seed=9)
    got = run(c, np.arange(20_000) * 0.001)
    assert 1 - len(got) / 20_000 == pytest.approx(0.1, abs=0.006)  # 3 sigma = 0.0064


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_gilbert_elliott_rate_and_burst_length(seed):
    # Over 10^4 messages, loss_rate 0.05 and mean burst 4: the stationary rate has a standard
    # error of ~0.006 (bursts correlate losses), the mean burst (~125 bursts, geometric with
    # std 3.5) ~0.3. Tolerances: rate +- 0.02, burst +- 1.0.
    c = core({"uplink": {"loss": {"model": "gilbert_elliott", "loss_rate": 0.05, "mean_burst": 4}}}, seed=seed)
    sends = np.arange(10_000) * 0.001
    got = run(c, sends)
    lost = np.array([t not in got for t in sends])
    bursts, n = [], 0
    for x in lost:
        if x:
            n += 1
        elif n:
            bursts.append(n)
            n = 0
    assert lost.mean() == pytest.approx(0.05, abs=0.02)
    assert np.mean(bursts) == pytest.approx(4.0, abs=1.0)
    drops = c.stats(100.0)["directions"]["uplink"]["totals"]["dropped"]["loss"]["messages"]
    assert drops == lost.sum()


def test_gilbert_elliott_given_by_transitions():
    profile = {"model": "gilbert_elliott", "p_good_bad": 0.01, "p_bad_good": 0.5, "loss_good": 0.0, "loss_bad": 0.5}
    c = core({"uplink": {"loss": profile}}, seed=3)
    got = run(c, np.arange(30_000) * 0.001)
    # stationary P(bad) = 0.01 / 0.51, loss there 0.5; standard error ~0.001
    assert 1 - len(got) / 30_000 == pytest.approx(0.5 * 0.01 / 0.51, abs=0.003)


def test_scheduled_outage_starts_and_ends_on_time():
    c = core({"uplink": {"latency_ms": 100}, "outages": {"scheduled": [{"start_s": 2.0, "duration_s": 1.5}]}}, t0=50.0)
    sends = 50.0 + np.arange(0, 5, 0.001)
    got = run(c, sends)
    lost = [t for t in sends if t not in got]
    assert min(lost) - 50.0 == pytest.approx(2.0, abs=0.001)
    assert max(lost) - 50.0 == pytest.approx(3.5, abs=0.001)
    assert len(lost) == pytest.approx(1500, abs=1)
    assert c.stats(60)["directions"]["uplink"]["totals"]["dropped"]["outage"]["messages"] == len(lost)


def test_random_outages_have_the_configured_means():
    c = core({"outages": {"random": {"mean_up_s": 10.0, "mean_down_s": 2.0}}}, seed=1)
    t = np.arange(0, 5000, 0.01)
    down = np.array([c.outages.cause(x) == "outage" for x in t])
    assert down.mean() == pytest.approx(2.0 / 12.0, abs=0.03)
    edges = np.flatnonzero(np.diff(down.astype(int)) == 1)
    assert len(edges) == pytest.approx(5000 / 12, rel=0.15)


def test_trace_outages(tmp_path):
    trace = tmp_path / "gaps.csv"
    trace.write_text("# recorded gaps\nstart_s,end_s\n1.0,2.0\n4,4.5\n")
    c = core({"outages": {"trace": str(trace)}})
    assert [c.outages.cause(x) for x in (0.5, 1.0, 1.99, 2.0, 4.2, 5)] == [None, "outage", "outage", None, "outage", None]
    trace.write_text("1.0,0.5\n")
    with pytest.raises(ProfileError, match="start_s < end_s"):
        core({"outages": {"trace": str(trace)}})


def test_cut_and_restore_with_a_deadline():
    c = core({"uplink": {"latency_ms": 10}})
    got = []
    c.offer(0.5, "uplink", "k", 10, item=0.5)
    c.cut(1.0)
    c.offer(1.2, "uplink", "k", 10, item=1.2)
    assert c.state(1.5) == "cut"
    c.restore(2.0)
    assert c.state(2.0) == "up"
    c.offer(2.5, "uplink", "k", 10, item=2.5)
    c.cut(3.0, duration_s=0.5)
    c.offer(3.2, "uplink", "k", 10, item=3.2)
    assert c.state(3.4) == "cut" and c.state(3.5) == "up"
    c.offer(3.6, "uplink", "k", 10, item=3.6)
    got = [d.item for d in c.advance(10.0)]
    assert got == [0.5, 2.5, 3.6]
    assert c.stats(10.0)["directions"]["uplink"]["totals"]["dropped"]["cut"]["messages"] == 2


def test_handover_spikes_latency_and_loses():
    c = core({"uplink": {"latency_ms": 20, "reorder": True},
              "handover": {"period_s": 15, "duration_s": 0.5, "extra_latency_ms": 80, "loss": 0.5}}, seed=2)
    got = run(c, np.arange(0, 60, 0.01))
    spiked = [d for d in got.values() if (d.t_arrival % 15) < 0.5]
    normal = [d for d in got.values() if (d.t_arrival % 15) >= 0.5]
    assert all(abs(d.t_deliver - d.t_arrival - 0.1) < 1e-9 for d in spiked)
    assert all(abs(d.t_deliver - d.t_arrival - 0.02) < 1e-9 for d in normal)
    assert len(spiked) == pytest.approx(4 * 50 * 0.5, abs=25)


def test_accounting_is_exact():
    c = core({"overhead_bytes": 28, "key_queue_share": 1.0, "uplink": {"bandwidth_kbps": 100, "queue_bytes": 5000,
                                                "loss": {"model": "bernoulli", "p": 0.2}},
              "outages": {"scheduled": [{"start_s": 3, "duration_s": 1}]}}, seed=6)
    rng = np.random.default_rng(0)
    sent = {"a/1": [0, 0], "b/22": [0, 0]}
    t = 0.0
    delivered = {"a/1": 0, "b/22": 0}
    for i in range(5000):
        key = "a/1" if i % 3 else "b/22"
        n, att = int(rng.integers(1, 300)), int(rng.integers(0, 40))
        c.offer(t, "uplink", key, n, att)
        sent[key][0] += 1
        sent[key][1] += n
        for d in c.advance(t):
            delivered[d.key] += 1
        t += 0.002
    mid = c.stats(t)["directions"]["uplink"]
    in_link = mid["queued"] + mid["in_flight"]
    for d in c.advance(t + 100):
        delivered[d.key] += 1
    body = c.stats(t + 100)["directions"]["uplink"]
    for key, (count, payload) in sent.items():
        k = body["keys"][key]
        dropped = sum(x["messages"] for x in k["dropped"].values())
        assert k["offered"]["messages"] == count and k["offered"]["payload"] == payload
        assert k["delivered"]["messages"] == delivered[key] == count - dropped
        for part in ("payload", "attachment", "key", "overhead", "bytes"):
            assert k["offered"][part] == k["delivered"][part] + sum(x[part] for x in k["dropped"].values())
        assert k["offered"]["key"] == count * len(key) and k["offered"]["overhead"] == count * 28
    causes = body["totals"]["dropped"]
    assert set(causes) == {"loss", "outage", "queue_full"}
    assert in_link > 0 and body["queued"] == body["in_flight"] == 0


def test_set_profile_at_runtime():
    c = core({"uplink": {"latency_ms": 100}})
    assert run(c, [0.0], until=1.0)[0.0].t_deliver == pytest.approx(0.1)
    c.set_profile(1.0, parse_profile({"name": "slow", "uplink": {"latency_ms": 500},
                                      "outages": {"scheduled": [{"start_s": 1, "duration_s": 1}]}}))
    got = run(c, [1.5, 2.5, 3.5])
    assert got[1.5].t_deliver == pytest.approx(2.0) and 2.5 not in got and 3.5 in got
    assert c.stats(10)["profile"] == "slow"


@pytest.mark.parametrize("path", sorted(glob.glob("netem/*.yaml")))
def test_shipped_profiles_are_valid(path):
    profile = load_profile(path)
    c = LinkCore(profile, 0.0)
    assert c.next_event() is None


def test_bad_profiles_name_the_problem(tmp_path):
    cases = [
        ({"name": "x", "uplink": {"latency_ms": -1}}, "uplink.latency_ms"),
        ({"name": "x", "uplink": {"loss": {"model": "bernoulli", "p": 2}}}, "p: Input should be less than or equal to 1"),
        ({"name": "x", "uplink": {"loss": {"model": "gilbert_elliott", "loss_rate": 0.1}}}, "give either"),
        ({"name": "x", "uplink": {"jitter": {"distribution": "cauchy"}}}, "distribution"),
        ({"name": "x", "uplink": {"latncy_ms": 3}}, "latncy_ms: Extra inputs"),
        ({"uplink": {}}, "name: Field required"),
    ]
    for data, fragment in cases:
        with pytest.raises(ProfileError, match=fragment):
            parse_profile(data)
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: [unclosed")
    with pytest.raises(ProfileError, match="not valid YAML"):
        load_profile(bad)
    with pytest.raises(ProfileError, match="not found"):
        load_profile(tmp_path / "nope.yaml")


def test_one_key_holds_at_most_its_share_of_the_queue():
    """The per-key budget: a burst on one key fills half the queue, the other key still fits
    (without it the burst takes the whole queue and the equal-priority newcomer is dropped)."""
    for share, op_dropped in ((0.5, 0), (1.0, 5)):
        c = core({"uplink": {"bandwidth_kbps": 8, "bucket_bytes": 100, "queue_bytes": 2000}, "key_queue_share": share})
        for i in range(20):
            c.offer(0.0, "uplink", "burst", 197, item=("burst", i))
        for i in range(5):
            c.offer(0.0, "uplink", "op", 197, item=("op", i))
        c.advance(0.0)  # drops on arrival are reported by advance
        keys_ = c.stats(0.0)["directions"]["uplink"]["keys"]
        assert keys_["op"]["dropped"].get("queue_full", {}).get("messages", 0) == op_dropped
        if share < 1.0:  # 5 x 200 B fit in 1000 B, the other 15 are over the key's budget
            assert keys_["burst"]["dropped"]["key_budget"]["messages"] == 15


def test_key_ids_charge_a_key_once_per_direction_and_again_after_a_cut():
    """``key_ids``: a key goes in full (and its 2-byte id) the first time it crosses a direction,
    then as the id alone, as Zenoh sends a declared key expression; a cut makes every key go in
    full once more. Without it every message pays its whole key."""
    key, other = "fathom/operator/state", "fathom/operator/frames"
    for ids in (False, True):
        c = core({"key_ids": ids, "overhead_bytes": 40, "uplink": {"latency_ms": 10}})
        for i in range(10):
            c.offer(i * 0.1, "uplink", key, 50, 27)
            c.offer(i * 0.1, "downlink", key, 50, 27)
        c.offer(1.0, "uplink", other, 50, 27)
        c.cut(1.05, 0.2)
        c.offer(1.1, "uplink", key, 50, 27)  # during the cut: dropped, and the ids are gone
        for i in range(3):
            c.offer(1.5 + i * 0.1, "uplink", key, 50, 27)
        c.advance(5.0)
        up = c.stats(5.0)["directions"]["uplink"]["keys"]
        down = c.stats(5.0)["directions"]["downlink"]["keys"]
        n = len(key)
        if not ids:
            assert up[key]["offered"]["key"] == 14 * n and down[key]["offered"]["key"] == 10 * n
            continue
        # uplink: declared at 0.0 (n + 2), then 9 ids; in the cut in full (dropped); after it
        # declared anew by the first message (n + 2), then 2 ids
        assert up[key]["offered"]["key"] == (n + 2) + 9 * 2 + (n + 2) + (n + 2) + 2 * 2
        assert up[key]["delivered"]["key"] == (n + 2) + 9 * 2 + (n + 2) + 2 * 2
        assert up[key]["delivered"]["bytes"] == 13 * (50 + 27 + 40) + 2 * (n + 2) + 11 * 2
        assert down[key]["offered"]["key"] == (n + 2) + 9 * 2  # each direction declares its own
        assert up[other]["offered"]["key"] == len(other) + 2


def test_the_satellite_profiles_carry_keys_as_ids():
    for f in ("geo-vsat", "geo-lossy", "degraded", "leo", "l-band", "trace-replay"):
        assert load_profile(f"netem/{f}.yaml").key_ids, f
    assert not load_profile("netem/lab.yaml").key_ids


def test_one_message_over_the_key_share_goes_when_its_key_has_nothing_queued():
    """A registry reply larger than its key's share of the queue (a 20 KB model file on the GEO
    uplink: 32 KB queue, 16 KB per key) crosses when its key has nothing waiting; one more
    behind it, while it waits, is over the key's budget, and another key's message still fits."""
    c = core({"uplink": {"bandwidth_kbps": 256, "bucket_bytes": 1500, "queue_bytes": 32_000}, "key_queue_share": 0.5})
    key = "fathom/registry/get"
    assert c.offer(0.0, "uplink", key, 20_000, item="model")  # on the wire at once
    assert c.offer(0.0, "uplink", key, 20_000, item="again")  # waits: the only one of its key
    c.offer(0.0, "uplink", key, 20_000, item="third")  # its key holds 20 KB already
    assert c.offer(0.0, "uplink", "fathom/operator/state", 200, item="state")
    delivered = c.advance(5.0)
    keys_ = c.stats(5.0)["directions"]["uplink"]["keys"]
    assert keys_[key]["dropped"]["key_budget"]["messages"] == 1
    assert sorted(d.item for d in delivered) == ["again", "model", "state"]
    # larger than the whole queue: still dropped
    c.offer(6.0, "uplink", key, 20_000, item="on the wire")
    c.offer(6.0, "uplink", key, 40_000, item="too big")
    c.advance(12.0)
    assert c.stats(12.0)["directions"]["uplink"]["keys"][key]["dropped"]["queue_full"]["messages"] == 1
