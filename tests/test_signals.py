"""The one signal helper (fathom.signals.StopOnSignal), with real signals sent to this process."""

import os
import signal
import threading

from fathom.signals import StopOnSignal


def test_sigterm_sets_the_event_calls_then_and_gives_143():
    called = []
    before = signal.getsignal(signal.SIGTERM)
    with StopOnSignal(then=lambda: called.append(True)) as stopper:
        assert stopper.installed and not stopper.event.is_set()
        os.kill(os.getpid(), signal.SIGTERM)
        assert stopper.event.wait(5.0)
        assert called == [True] and stopper.exit_code == 143
    assert signal.getsignal(signal.SIGTERM) is before  # put back at the end of `with`


def test_sigint_sets_a_given_event_and_gives_130():
    stop = threading.Event()
    before = signal.getsignal(signal.SIGINT)
    stopper = StopOnSignal(stop)
    try:
        os.kill(os.getpid(), signal.SIGINT)
        assert stop.wait(5.0) and stopper.event is stop and stopper.exit_code == 130
    finally:
        stopper.restore()
    assert signal.getsignal(signal.SIGINT) is before


def test_outside_the_main_thread_it_installs_nothing():
    before = signal.getsignal(signal.SIGTERM)
    got = []
    t = threading.Thread(target=lambda: got.append(StopOnSignal()))
    t.start()
    t.join()
    assert not got[0].installed and signal.getsignal(signal.SIGTERM) is before


_STUCK_ON_STOP = """
import sys, time
from fathom.signals import StopOnSignal
stopper = StopOnSignal(exit_within_s=0.5, name="fathom stuck")
print("ready", flush=True)
stopper.event.wait(30)
def close_that_never_returns():
    while True:
        time.sleep(0.05)
close_that_never_returns()
"""


def test_a_stop_that_hangs_exits_within_the_deadline_and_says_where_it_was():
    import subprocess
    import sys
    import time
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(root / "shared"), str(root)])}
    proc = subprocess.Popen([sys.executable, "-c", _STUCK_ON_STOP], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, env=env)
    try:
        assert proc.stdout.readline().strip() == "ready"
        t0 = time.monotonic()
        proc.send_signal(signal.SIGTERM)
        _, err = proc.communicate(timeout=20)
        took = time.monotonic() - t0
    finally:
        proc.kill()
    assert proc.returncode == 143
    assert 0.45 <= took < 10.0
    assert "fathom stuck: still running 0.5 s after SIGTERM" in err
    assert "close_that_never_returns" in err  # the main thread's stack: where the stop hung


def test_a_stop_within_the_deadline_is_not_cut_short():
    with StopOnSignal(exit_within_s=0.3) as stopper:
        os.kill(os.getpid(), signal.SIGTERM)
        assert stopper.event.wait(5.0)
    threading.Event().wait(0.6)  # past the deadline: `with` ended the stop in time, this process goes on
    assert stopper.exit_code == 143


def test_the_deadline_must_be_positive():
    import pytest

    with pytest.raises(ValueError, match="exit_within_s must be > 0"):
        StopOnSignal(exit_within_s=0.0)
