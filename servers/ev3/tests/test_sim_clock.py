# test_sim_clock.py -- the simulation's virtual clock: order, pacing, and time standing still while a thread works.
import threading
import time

import pytest

from ev3sim.clock import VirtualClock, REAL_MONOTONIC, REAL_SLEEP


@pytest.fixture
def clocks():
    made = []

    def make(**kw):
        c = VirtualClock(**kw)
        made.append(c)
        return c
    yield make
    for c in made:
        c.stop()


def run_threads(*targets):
    threads = [threading.Thread(target=t) for t in targets]
    for t in threads:
        t.start()
    for t in threads:
        t.join(10)
        assert not t.is_alive()


def test_sleepers_wake_in_time_order(clocks):
    c = clocks(speed=0)
    log = []

    def sleeper(name, step):
        def run():
            for _ in range(4):
                c.sleep(step)
                log.append((round(c.now(), 6), name))
        return run
    run_threads(sleeper('a', 0.03), sleeper('b', 0.05))
    assert [t for t, _ in log] == sorted(t for t, _ in log)
    for name, step in (('a', 0.03), ('b', 0.05)):
        mine = [t for t, n in log if n == name]
        assert [round(b - a, 6) for a, b in zip(mine, mine[1:])] == [step] * 3


def test_the_speed_factor_paces_simulated_time(clocks):
    c = clocks(speed=10)
    start = REAL_MONOTONIC()
    run_threads(lambda: [c.sleep(0.05) for _ in range(10)])
    wall = REAL_MONOTONIC() - start
    assert c.now() == pytest.approx(0.5)
    assert 0.045 <= wall < 1.0                    # half a simulated second in about 0.05 s


def test_time_stands_still_while_a_woken_thread_works(clocks):
    c = clocks(speed=0, busy_timeout=5)
    seen = {}

    def worker():
        c.sleep(0.1)
        seen['before'] = c.now()
        REAL_SLEEP(0.2)                           # computing (not sleeping in simulated time)
        seen['after'] = c.now()
        c.sleep(0.1)

    def ticker():
        for _ in range(100):
            c.sleep(0.01)
    run_threads(worker, ticker)
    assert seen['before'] == seen['after'] == pytest.approx(0.1)


def test_a_thread_that_stops_sleeping_stops_holding_time_back(clocks):
    c = clocks(speed=0, busy_timeout=0.05)
    done = threading.Event()

    def leaves():
        c.sleep(0.01)
        done.wait(10)                             # waits on something else from now on
    t = threading.Thread(target=leaves, daemon=True)
    t.start()
    run_threads(lambda: [c.sleep(0.01) for _ in range(20)])
    done.set()
    assert c.now() >= 0.2


def test_timers_run_at_their_time_even_with_no_sleeper(clocks):
    c = clocks(speed=0)
    fired = threading.Event()
    at = []
    c.call_at(1.5, lambda: (at.append(c.now()), fired.set()))
    assert fired.wait(5)
    assert at == [1.5]


def test_negative_sleeps_and_speeds_are_errors(clocks):
    with pytest.raises(ValueError):
        VirtualClock(speed=-1)
    with pytest.raises(ValueError):
        clocks(speed=0).sleep(-1)


def test_holding_a_thread_that_is_asleep_does_not_stop_time(clocks):
    c = clocks(speed=0, busy_timeout=5)
    asleep = threading.Event()

    def sleeper():
        asleep.set()
        for _ in range(10):
            c.sleep(0.01)
    t = threading.Thread(target=sleeper)
    t.start()
    asleep.wait(5)
    REAL_SLEEP(0.01)
    c.hold(t)                                     # as a thread's start does, but too late
    start = REAL_MONOTONIC()
    t.join(10)
    assert REAL_MONOTONIC() - start < 2.0
    assert c.now() == pytest.approx(0.1)


def test_a_released_thread_stops_holding_time_at_once(clocks):
    c = clocks(speed=0, busy_timeout=5)
    released = threading.Event()

    def worker():
        c.sleep(0.01)
        c.release()                               # about to wait for something else
        released.wait(10)
    t = threading.Thread(target=worker, daemon=True)
    t.start()
    start = REAL_MONOTONIC()
    run_threads(lambda: [c.sleep(0.01) for _ in range(20)])
    released.set()
    assert REAL_MONOTONIC() - start < 2.0
