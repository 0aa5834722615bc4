# conftest.py -- shared fixtures of the EV3 managers' tests: import paths, a log that tests can wait on, an ERGO-like TCP peer.
import os
import re
import socket
import sys
import threading
import time

import pytest

EV3_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SIM_DIR = os.path.join(EV3_DIR, 'sim')
for path in (EV3_DIR, SIM_DIR):
    if path not in sys.path:
        sys.path.insert(0, path)

WAIT_SECONDS = 10


class LogCapture(object):
    """A stream for a server's log: keeps the lines and lets a test wait for one."""

    def __init__(self):
        self.lines = []
        self.partial = ''
        self.changed = threading.Condition()

    def write(self, text):
        with self.changed:
            self.partial += text
            *complete, self.partial = self.partial.split('\n')
            self.lines.extend(complete)
            self.changed.notify_all()

    def flush(self):
        pass

    def text(self):
        with self.changed:
            return '\n'.join(self.lines)

    def wait_for(self, pattern, timeout=WAIT_SECONDS):
        """The first line matching the regex; fails the test after `timeout` seconds."""
        regex = re.compile(pattern)
        deadline = time.monotonic() + timeout
        with self.changed:
            while True:
                for line in self.lines:
                    if regex.search(line):
                        return line
                left = deadline - time.monotonic()
                if left <= 0:
                    pytest.fail('no log line matching %r; the log:\n%s' % (pattern, '\n'.join(self.lines)))
                self.changed.wait(left)

    def count(self, pattern):
        regex = re.compile(pattern)
        with self.changed:
            return sum(1 for line in self.lines if regex.search(line))


class ErgoPeer(object):
    """The ERGO side of a session: sends action lines, reads exogenous ones."""

    def __init__(self, port, host='127.0.0.1'):
        self.sock = socket.create_connection((host, port), timeout=WAIT_SECONDS)
        self.file = self.sock.makefile('rb')

    def send_line(self, text):
        self.sock.sendall(text.encode('utf-8') + b'\n')

    def send_bytes(self, data):
        self.sock.sendall(data)

    def read_line(self):
        line = self.file.readline()
        if not line:
            raise EOFError('the manager closed the connection')
        return line.decode('utf-8').rstrip('\n')

    def at_eof(self):
        """True if the manager has closed the connection (waits up to the timeout)."""
        return self.file.readline() == b''

    def close(self):
        self.file.close()
        self.sock.close()


@pytest.fixture
def log():
    return LogCapture()


class Simulation(object):
    """A simulated world attached as this process's brick, on a clock that runs
    as fast as it can (speed 0), with time.sleep on that clock."""

    def __init__(self, **world_options):
        from ev3sim import brick
        from ev3sim.clock import VirtualClock
        from ev3sim.world import World
        self.brick = brick
        self.clock = VirtualClock(speed=world_options.pop('speed', 0))
        self.world = World(self.clock, **world_options)
        brick.attach(self.world)
        brick.use_simulated_time(self.clock)

    def load(self, module_name):
        """Imports (afresh) a manager module, so its devices belong to this world."""
        import importlib
        if module_name in sys.modules:
            return importlib.reload(sys.modules[module_name])
        return importlib.import_module(module_name)

    def close(self):
        self.clock.stop()
        self.brick.detach()


@pytest.fixture
def simulation():
    """simulation(**world options) -> a Simulation; all are closed after the test."""
    made = []

    def make(**options):
        s = Simulation(**options)
        made.append(s)
        return s
    yield make
    for s in made:
        s.close()


class Signals(object):
    """Stands in for signal_exogenous: keeps the actions a manager signals."""

    def __init__(self):
        self.actions = []
        self.changed = threading.Condition()

    def __call__(self, name, args):
        with self.changed:
            self.actions.append((name, list(args)))
            self.changed.notify_all()
        return True

    def wait(self, count, timeout=WAIT_SECONDS):
        deadline = time.monotonic() + timeout
        with self.changed:
            while len(self.actions) < count:
                left = deadline - time.monotonic()
                if left <= 0:
                    pytest.fail('only %r signalled after %d s' % (self.actions, timeout))
                self.changed.wait(left)
            return self.actions[count - 1]
