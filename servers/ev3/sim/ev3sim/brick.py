# brick.py -- which simulated world the ev3dev2 stand-in talks to, and the switch of time.sleep to simulated time.
#
# A real ev3dev2 finds its devices in the brick's /sys/class; the stand-in
# finds them in the world attached here (one a process, as one program
# runs on one brick).

import sys
import threading
import time

from ev3sim.clock import REAL_SLEEP

REAL_THREAD_START = threading.Thread.start

_world = None


class NoSimulatedBrick(RuntimeError):
    pass


def attach(world):
    """Makes `world` the brick every ev3dev2 device of this process uses."""
    global _world
    _world = world


def detach():
    global _world
    _world = None
    time.sleep = REAL_SLEEP
    threading.Thread.start = REAL_THREAD_START
    if 'ergo_manager' in sys.modules:
        sys.modules['ergo_manager'].before_waiting_for_ergo = None


def current():
    if _world is None:
        raise NoSimulatedBrick('no simulated EV3 is running in this process: '
                               'start the manager with servers/ev3/simulate.py')
    return _world


def use_simulated_time(clock):
    """time.sleep now sleeps in simulated time, so a manager's own pauses
    (between two sensor readings, say) keep step with the simulation; and
    simulated time waits for a thread just started (until it first sleeps,
    or the clock's busy timeout), so a manager's new thread never finds
    that time has run on without it; and a manager's session threads,
    waiting for ERGO, let time run on."""
    time.sleep = clock.sleep
    try:
        import ergo_manager
        ergo_manager.before_waiting_for_ergo = clock.release
    except ImportError:
        pass

    def start(thread):
        REAL_THREAD_START(thread)
        clock.hold(thread)
    threading.Thread.start = start
