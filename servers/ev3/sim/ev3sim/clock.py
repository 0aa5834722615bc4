# clock.py -- the simulated EV3's virtual clock: simulated time advances in step with the manager's sleeps, paced against the wall clock.
#
# Simulated time stands still while the manager's threads compute and
# advances only when every thread that takes part is asleep: then it jumps
# to the earliest wake-up (a sleeper or a timer), after waiting on the wall
# clock for that stretch divided by the speed factor (speed 0: no waiting).
# So a line-following loop that senses every 10 ms of simulated time senses
# every 10 ms however loaded the machine is and whatever the speed factor:
# the simulation gives the same run at any speed.
#
# A thread takes part from its first sleep() or hold() (the simulated
# devices call hold() for the thread that uses them, and so does a thread's
# start under simulated time, see brick.py). When woken, or on
# hold(), it counts as busy until it sleeps again, calls release() (before
# waiting for something else, such as ERGO on a socket), ends, or
# `busy_timeout` wall seconds pass. A manager must therefore wait with
# time.sleep (as it should on a brick too, to share its processor): a loop
# that polls a sensor without sleeping would see time stand still.
#
# Invariants: `now` never decreases; waiters wake in (time, arrival) order;
# timers run on the clock's own thread, outside the lock.

import heapq
import itertools
import threading
import time

REAL_SLEEP = time.sleep
REAL_MONOTONIC = time.monotonic
POLL_SECONDS = 0.002      # how often a busy thread is checked for having ended
MAX_LAG_SECONDS = 0.1     # further behind the wall clock than this, pacing restarts


class VirtualClock(object):
    def __init__(self, speed=1.0, busy_timeout=0.5):
        if speed < 0:
            raise ValueError('the speed factor must be 0 (as fast as possible) or more')
        self.speed = float(speed)
        self.busy_timeout = busy_timeout
        self._now = 0.0
        self._cond = threading.Condition()
        self._queue = []                  # heap of (time, seq, entry)
        self._seq = itertools.count()
        self._busy = {}                   # thread -> wall time it was woken
        self._sleeping = set()            # threads in sleep(), not yet woken
        self._anchor = None               # (wall, simulated) pacing reference
        self._pacing_towards = None       # the wake-up the clock is waiting for, if any
        self._running = True
        self._driver = threading.Thread(target=self._drive, name='virtual-clock', daemon=True)
        self._driver.start()

    def now(self):
        """Simulated seconds since the clock started."""
        with self._cond:
            return self._current()

    def _current(self):
        """While the clock waits on the wall clock for the next wake-up (every
        taking part thread asleep), simulated time runs on smoothly towards it:
        whoever looks meanwhile sees the time the wall clock says."""
        if self._pacing_towards is not None and self._anchor is not None:
            anchor_wall, anchor_sim = self._anchor
            t = anchor_sim + (REAL_MONOTONIC() - anchor_wall) * self.speed
            self._now = max(self._now, min(self._pacing_towards, t))
        return self._now

    def sleep(self, seconds):
        """Blocks the calling thread for `seconds` of simulated time."""
        if seconds < 0:
            raise ValueError('sleep length must be non-negative')
        entry = {'thread': threading.current_thread(), 'woken': False}
        with self._cond:
            self._busy.pop(entry['thread'], None)
            self._sleeping.add(entry['thread'])
            heapq.heappush(self._queue, (self._current() + seconds, next(self._seq), entry))
            self._cond.notify_all()
            while not entry['woken']:
                self._cond.wait()
            self._sleeping.discard(entry['thread'])

    def hold(self, thread=None):
        """The thread (by default, the calling one) is working with the
        simulation: it touched a device, or has just been started. Time waits
        for it until it sleeps, as for a woken thread."""
        thread = thread or threading.current_thread()
        if thread is self._driver:
            return
        with self._cond:
            if thread not in self._busy and thread not in self._sleeping:
                self._busy[thread] = REAL_MONOTONIC()

    def release(self):
        """The calling thread is about to wait for something outside the
        simulation (a socket, say): time need not wait for it any more."""
        with self._cond:
            if self._busy.pop(threading.current_thread(), None) is not None:
                self._cond.notify_all()

    def call_at(self, when, function):
        """Runs function() on the clock's thread when simulated time reaches `when`."""
        with self._cond:
            heapq.heappush(self._queue, (max(when, self._current()), next(self._seq), {'call': function}))
            self._cond.notify_all()

    def stop(self):
        with self._cond:
            self._running = False
            for _, _, entry in self._queue:
                entry['woken'] = True
            self._queue = []
            self._cond.notify_all()

    # --- the clock's thread ------------------------------------------------

    def _prune_busy(self):
        wall = REAL_MONOTONIC()
        for thread, woken_at in list(self._busy.items()):
            if not thread.is_alive() or wall - woken_at > self.busy_timeout:
                del self._busy[thread]

    def _wall_deadline(self, target):
        """The wall time at which simulated time may reach `target` (None: now)."""
        if self.speed == 0:
            return None
        wall = REAL_MONOTONIC()
        if self._anchor is None:
            self._anchor = (wall, self._now)
        anchor_wall, anchor_sim = self._anchor
        deadline = anchor_wall + (target - anchor_sim) / self.speed
        if wall - deadline > MAX_LAG_SECONDS:    # fell behind (a loaded machine): restart pacing
            self._anchor = (wall, self._now)
            deadline = wall + (target - self._now) / self.speed
        return deadline

    def _drive(self):
        while True:
            calls = []
            with self._cond:
                while True:
                    if not self._running:
                        return
                    self._prune_busy()
                    if not self._queue:
                        self._anchor = None          # idle: pacing restarts with the next sleeper
                        self._cond.wait()
                        continue
                    if self._busy:
                        self._cond.wait(POLL_SECONDS)
                        continue
                    target = self._queue[0][0]
                    deadline = self._wall_deadline(target)
                    if deadline is not None:
                        left = deadline - REAL_MONOTONIC()
                        if left > 0:
                            self._pacing_towards = target
                            self._cond.wait(left)
                            self._current()
                            self._pacing_towards = None
                            continue                 # something may have changed: look again
                    break
                self._now = max(self._now, target)
                wall = REAL_MONOTONIC()
                while self._queue and self._queue[0][0] <= self._now:
                    _, _, entry = heapq.heappop(self._queue)
                    if 'call' in entry:
                        calls.append(entry['call'])
                    else:
                        entry['woken'] = True
                        self._busy[entry['thread']] = wall
                self._cond.notify_all()
            for call in calls:
                call()
