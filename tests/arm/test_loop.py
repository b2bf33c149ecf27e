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


def test_late_steps_lateness_and_percentiles():
    st = LoopStats()
    for _ in range(985):
        st.add_step(50e-6, -0.9e-3)  # 50 us, well before the deadline
    for late in (0.2e-3, 1.5e-3):
        st.add_step(1.2e-3, late)
    for _ in range(13):
        st.add_step(400e-6, -0.5e-3)
    st.skipped = 3
    s = st.summary()
    assert s["steps"] == 1000 and s["overruns"] == 2 and s["late_steps"] == 5
    assert s["late_fraction"] == pytest.approx(5 / 1003)
    assert s["max_late_ms"] == pytest.approx(1.5)
    assert s["step_us_median"] == pytest.approx(52.5)  # the 5 us bin's middle
    assert s["step_us_p99"] == pytest.approx(402.5) and s["step_us_max"] == pytest.approx(1200.0)


def test_shared_arm_state_crosses_processes():
    import subprocess
    import sys

    import numpy as np

    from fathom.services.arm.camera import SharedArmState

    state = SharedArmState(7)
    try:
        assert state.read() is None  # nothing written yet
        state.write(np.arange(7.0), 12.5)
        code = ("import sys; from fathom.services.arm.camera import SharedArmState as S; "
                f"s = S(7, name={state.name!r}); seq, q, t = s.read(); print(seq, q.tolist(), t); s.close()")
        out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
        assert out.returncode == 0, out.stderr
        assert out.stdout.split(None, 1)[0] == "2.0"  # one whole write: the sequence went 0 -> 1 -> 2
        assert "[0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0] 12.5" in out.stdout
        assert "leaked" not in out.stderr  # the reader does not unlink the creator's block
    finally:
        state.close()
