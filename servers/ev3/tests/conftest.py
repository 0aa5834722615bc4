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
