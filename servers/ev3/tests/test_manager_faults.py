# test_manager_faults.py -- the delivery manager as a program on the simulated EV3: garbage, unknown actions and dropped connections are reported, and it stays up.
import os
import re
import subprocess
import sys
import threading
import time

import pytest

from conftest import ErgoPeer, EV3_DIR, LogCapture, WAIT_SECONDS


class ManagerProcess(object):
    """`simulate.py --show --speed SPEED MANAGER --port 0` (speed 0: as fast as the threads allow), its two outputs captured."""

    def __init__(self, manager, *manager_args, speed=0):
        command = [sys.executable, os.path.join(EV3_DIR, 'simulate.py'), '--show', '--speed', str(speed),
                   manager, '--port', '0'] + list(manager_args)
        env = dict(os.environ, PYTHONDONTWRITEBYTECODE='1', PYTHONUNBUFFERED='1')
        self.process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                        universal_newlines=True, env=env)
        self.log = LogCapture()        # standard error: the manager's log
        self.out = LogCapture()        # standard output: the robot's events and the manager's prints
        for stream, capture in ((self.process.stderr, self.log), (self.process.stdout, self.out)):
            threading.Thread(target=self.pump, args=(stream, capture), daemon=True).start()
        line = self.log.wait_for(r'listening on 127\.0\.0\.1:\d+$')
        self.port = int(line.rsplit(':', 1)[1])

    @staticmethod
    def pump(stream, capture):
        for line in stream:
            capture.write(line)

    def alive(self):
        return self.process.poll() is None

    def stop(self):
        self.process.terminate()
        try:
            self.process.wait(WAIT_SECONDS)
        except subprocess.TimeoutExpired:
            self.process.kill()


@pytest.fixture
def delivery_manager():
    m = ManagerProcess('delivery_manager.py')
    yield m
    m.stop()


def test_garbage_and_unknown_actions_are_reported_and_the_robot_still_obeys(delivery_manager):
    m = delivery_manager
    peer = ErgoPeer(m.port)
    try:
        peer.send_line('(turn! left')
        peer.send_bytes(b'\x00\x01\xff garbage )(\n')
        peer.send_line('"a string"')
        peer.send_line('(fly! 3)')
        peer.send_line('(turn! up)')
        peer.send_line('(turn!)')
        peer.send_line('(leave-location! now)')
        peer.send_line('leave-location!')
        assert peer.read_line() == '(arrive-at-location!)'
        assert m.alive()
    finally:
        peer.close()
    m.log.wait_for(r"malformed action '\(turn! left': column 1: missing \) for the list opened at column 1: ignored")
    m.log.wait_for(r'session 1: line is not UTF-8 text')
    m.log.wait_for(r'session 1: not an action: "a string"')
    m.log.wait_for(r'session 1: unknown action fly! \(this manager knows leave-location!, '
                   r'req-customer-action!, turn!\): ignored')
    m.log.wait_for(r'session 1: turn! takes left, right or around, not up: ignored')
    m.log.wait_for(r'session 1: turn! takes 1 argument, not 0: ignored')
    m.log.wait_for(r'session 1: leave-location! takes 0 arguments, not 1: ignored')
    m.out.wait_for(r'arrive 2 ')
    assert m.out.count(r'\bturn (left|right|around) at\b') == 0      # no bad action moved the robot


def test_a_connection_dropped_on_the_road_stops_the_robot_and_the_next_session_goes_on():
    # On the real clock: with time running as fast as the threads allow (speed 0), a loaded
    # machine can let the robot reach the next tag before the manager's reader sees the close.
    m = ManagerProcess('delivery_manager.py', speed=1)
    try:
        dropped_on_the_road(m)
    finally:
        m.stop()


def dropped_on_the_road(m):
    peer = ErgoPeer(m.port)
    peer.send_line('leave-location!')
    m.out.wait_for(r'leave 1$')
    peer.sock.close()                      # ERGO vanishes while the robot is on the road
    peer.file.close()
    m.log.wait_for(r'session 1: (ERGO closed the connection|connection lost)')
    m.out.wait_for(r'stopped: ERGO is not connected')
    m.out.wait_for(r'stop at \(\d+, \d+\), at no location')
    m.log.wait_for(r'waiting for the next connection')
    assert m.alive()
    second = ErgoPeer(m.port)
    try:
        second.send_line('leave-location!')        # on from where it stopped, to the next tag
        assert second.read_line() == '(arrive-at-location!)'
        m.out.wait_for(r'arrive 2 ')
        m.log.wait_for(r'ERGO connected from 127\.0\.0\.1:\d+ \(session 2\)')
    finally:
        second.close()


def test_a_customer_call_dropped_half_way_lowers_the_flag(delivery_manager):
    m = delivery_manager
    peer = ErgoPeer(m.port)
    peer.send_line('req-customer-action!')
    m.out.wait_for(r'motor outA turned 90 degrees')
    peer.close()
    m.out.wait_for(r'stopped: ERGO is not connected')
    assert m.out.count(r'motor outA turned 90 degrees') == 2           # up, then down again
    assert m.alive()


def test_the_test_manager_runs_on_the_simulator_too():
    m = ManagerProcess('manager1.py')
    try:
        peer = ErgoPeer(m.port)
        peer.send_line('(run_motor! 2000)')
        peer.send_line('req_sensor!')
        reply = peer.read_line()
        assert re.match(r'\(reply_sensor! \d+\)$', reply)
        assert int(reply[len('(reply_sensor! '):-1]) < 20    # it sees the dark road ahead of home
        peer.send_line('(run_motor! soon)')
        m.log.wait_for(r'run_motor! takes a time in milliseconds from 0 to 60000, not soon: ignored')
        m.out.wait_for(r'motor outA turned 1000 degrees')    # 2 s at 500 degrees a second
        peer.close()
    finally:
        m.stop()
