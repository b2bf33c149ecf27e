"""Loop schedules of the arm shell: absolute timeline, overrun and skip accounting."""

import time

import pytest

from fathom.services.arm.loop import LoopStats, RealtimeSchedule, VirtualSchedule


def test_virtual_schedule_ticks_exactly():
    st = LoopStats()
    s = VirtualSchedule(0.001, st, t0=10.0)
    ticks = []
    for _ in range(1000):
        ticks.append(s.wait())
        s.done(time.monotonic())
    assert ticks[0] == 10.0 and ticks[-1] == pytest.approx(10.999, abs=1e-12)
    assert st.steps == 1000 and st.overruns == 0


def test_realtime_schedule_counts_overruns_and_skips_when_far_behind():
    st = LoopStats()
    s = RealtimeSchedule(0.001, max_catchup_steps=5, stats=st)
    first = s.wait()
    t0 = time.monotonic()
    time.sleep(0.02)  # one step that takes 20 periods
    s.done(t0)
    assert st.overruns == 1
    second = s.wait()  # 19 ticks behind > 5: they are dropped, not replayed in a burst
    assert st.skipped >= 15
    assert second - first == pytest.approx((1 + st.skipped) * 0.001, abs=1e-9)
    assert st.max_late_s >= 0.015
    summary = st.summary()
    assert summary["overruns"] == 1 and summary["step_us_max"] >= 15000


def test_realtime_schedule_has_no_drift():
    st = LoopStats()
    s = RealtimeSchedule(0.001, max_catchup_steps=50, stats=st)
    start = s.wait()
    for _ in range(200):
        t = s.wait()
        s.done(time.monotonic())
    # the timeline is absolute: tick 200 is exactly 200 periods after the first, however the
    # individual sleeps overshot
    assert t - start == pytest.approx(0.199 + 0.001 * st.skipped, abs=1e-9)
    assert time.monotonic() - start >= 0.199
