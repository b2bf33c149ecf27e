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
