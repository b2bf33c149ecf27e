"""The link's accounting keeps a long run's memory flat: recent delay samples in one ring per
key allocated at its first delivery, the per-second timeline as a dense array."""

from __future__ import annotations

import tracemalloc

import numpy as np

from fathom.services.link.accounting import _SAMPLES, Accounting

PARTS = (100, 37, 10, 20.5)


def _traced_growth(fn) -> int:
    tracemalloc.start()
    try:
        before = tracemalloc.get_traced_memory()[0]
        fn()
        return tracemalloc.get_traced_memory()[0] - before
    finally:
        tracemalloc.stop()


def test_delay_samples_do_not_grow_with_deliveries():
    """After a key's first delivery, 3000 more (all in one timeline bin) add nothing: a deque of
    Python floats added 2 x 32 B each (~190 kB here) until it held _SAMPLES."""
    acc = Accounting(0.0)
    acc.delivered("downlink", "fathom/arm/state", PARTS, 0.1, 0.1, 0.4)

    def more():
        for k in range(3000):
            t = 0.2 + k * 1e-4
            acc.delivered("downlink", "fathom/arm/state", PARTS, t, t, t + 0.3)

    grown = _traced_growth(more)
    assert grown < 4096, f"the accounting grew {grown} B over 3000 deliveries"
    ks = acc.keys["downlink"]["fathom/arm/state"]
    assert len(ks.latency) == 3001 and ks.delivered.messages == 3001
    d = ks.as_dict()["latency_ms"]
    assert d["n"] == 3001 and abs(d["p50"] - 300.0) < 1e-6 and abs(d["max"] - 300.0) < 1e-6


def test_delay_samples_keep_the_most_recent():
    acc = Accounting(0.0)
    for k in range(_SAMPLES + 100):  # the first 100 (1 s of queueing each) are pushed out
        acc.delivered("uplink", "k", PARTS, 0.0, 1.0 if k < 100 else 0.002, 1.5)
    ks = acc.keys["uplink"]["k"]
    assert len(ks.queue_delay) == _SAMPLES
    q = ks.as_dict()["queue_delay_ms"]
    assert q["n"] == _SAMPLES and abs(q["p99"] - 2.0) < 1e-9
    assert abs(q["max"] - 1000.0) < 1e-9  # max and mean stay exact over the whole run
    assert abs(q["mean"] - (100 * 1000.0 + _SAMPLES * 2.0) / (_SAMPLES + 100)) < 1e-6


def test_timeline_costs_tens_of_bytes_a_bin():
    """Ten minutes of 1 s bins in both directions: a dict of [bytes, msgs, drops] lists took
    ~250 B a bin (~300 kB); the dense array a few tens of kB."""
    acc = Accounting(0.0)
    acc.delivered("uplink", "k", PARTS, 0.0, 0.0, 0.5)
    acc.delivered("downlink", "k", PARTS, 0.0, 0.0, 0.5)

    def ten_minutes():
        for s in range(1, 600):
            for d in ("uplink", "downlink"):
                acc.delivered(d, "k", PARTS, s, s, s + 0.5)

    grown = _traced_growth(ten_minutes)
    assert grown < 64 * 1024, f"600 timeline bins x 2 directions took {grown} B"
    rows = acc.snapshot(timeline=True)["uplink"]["timeline"]["rows"]
    assert len(rows) == 600 and rows[0] == [0.0, float(sum(PARTS)), 1, 0] and rows[-1][0] == 599.0


def test_timeline_rows_match_what_was_counted():
    """Only bins something was counted in are rows, in time order, also for a drop counted in
    a bin before the first delivery's."""
    acc = Accounting(10.0)
    acc.delivered("uplink", "k", PARTS, 12.0, 12.0, 12.5)  # bin 2
    acc.delivered("uplink", "k", PARTS, 12.0, 12.0, 12.7)
    acc.dropped("uplink", "k", PARTS, "loss", 15.2)  # bin 5
    acc.refused("uplink", "k", 3, PARTS, "unsigned", 10.4)  # bin 0, before the first
    rows = acc.snapshot(timeline=True)["uplink"]["timeline"]["rows"]
    assert rows == [[0.0, 0.0, 0, 3], [2.0, 2 * float(sum(PARTS)), 2, 0], [5.0, 0.0, 0, 1]]
    assert acc.snapshot(timeline=True)["downlink"]["timeline"]["rows"] == []
    assert np.isclose(sum(r[1] for r in rows), acc.totals("uplink")["delivered"]["bytes"])


def test_a_time_far_off_the_clock_does_not_stretch_the_timeline():
    """A bin an epoch away (a time from another clock) is kept sparse, not as a gigabyte gap."""
    acc = Accounting(0.0)
    acc.delivered("uplink", "k", PARTS, 1.0, 1.0, 1.5)
    acc.dropped("uplink", "k", PARTS, "loss", 1.7e9)
    acc.dropped("uplink", "k", PARTS, "loss", -1.7e9)
    tl = acc.timeline["uplink"]
    assert len(tl._v) <= 64  # the dense part holds the one real bin
    rows = acc.snapshot(timeline=True)["uplink"]["timeline"]["rows"]
    assert [r[0] for r in rows] == [-1.7e9, 1.0, 1.7e9] and [r[3] for r in rows] == [1, 0, 1]
