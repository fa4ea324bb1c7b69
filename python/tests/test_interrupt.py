"""Long calls stop on a signal (Ctrl-C is SIGINT; SIGALRM with a handler raising
KeyboardInterrupt stands in for it here) and leave the interpreter usable."""

import signal
import time

import pytest

import catcheck
from catcheck import Category


def discrete(k):
    """The discrete category on k objects: k^k functors to itself."""
    return Category.from_table([[i if i == j else k for j in range(k)] for i in range(k)])


@pytest.fixture
def alarm():
    def raise_interrupt(signum, frame):
        raise KeyboardInterrupt

    old = signal.signal(signal.SIGALRM, raise_interrupt)

    def arm(seconds):
        signal.setitimer(signal.ITIMER_REAL, seconds)

    yield arm
    signal.setitimer(signal.ITIMER_REAL, 0)
    signal.signal(signal.SIGALRM, old)


def stopped_within(call, alarm, seconds=0.3, limit=2.0):
    alarm(seconds)
    t = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        call()
    took = time.monotonic() - t
    assert took < limit, took
    return took


def test_counting_functors_is_interrupted(alarm):
    d = discrete(12)  # 12^12 ≈ 8.9e12 functors: hours of search
    stopped_within(lambda: catcheck.count_functors(d, d), alarm)
    # The interpreter and the package still work.
    assert catcheck.count_functors(discrete(3), discrete(3)) == 27


def test_isomorphism_search_is_interrupted_or_fast(alarm):
    # Not every search is long: a decided answer before the alarm is fine too.
    a = discrete(12)
    alarm(0.3)
    try:
        assert catcheck.is_isomorphic(a, a) is True
    except KeyboardInterrupt:
        pass
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)


def test_simulate_is_interrupted(alarm):
    stopped_within(lambda: catcheck.simulate(runs=100000, cycles=3000, threads=2), alarm)
    assert catcheck.simulate(runs=1, cycles=3)["runs"] == 1
