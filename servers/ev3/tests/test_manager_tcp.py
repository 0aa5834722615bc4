# test_manager_tcp.py -- the manager library (ergo_manager.py) against an ERGO-like peer on loopback.
import socket
import threading
import time

import pytest

from conftest import ErgoPeer, WAIT_SECONDS
from ergo_manager import (ManagerServer, Dispatcher, UnknownAction, ActionError,
                          parse_action, format_action, command_line)
from sexp import Symbol, SexpError


class Recorder(object):
    """A manager's handlers that remember what they were asked to do."""

    def __init__(self):
        self.calls = []
        self.initialized = 0
        self.finalized = 0
        self.called = threading.Condition()

    def record(self, *call):
        with self.called:
            self.calls.append(call)
            self.called.notify_all()

    def wait_calls(self, n):
        deadline = time.monotonic() + WAIT_SECONDS
        with self.called:
            while len(self.calls) < n:
                left = deadline - time.monotonic()
                assert left > 0, 'only %r after %d s' % (self.calls, WAIT_SECONDS)
                self.called.wait(left)
        return list(self.calls)

    def initialize(self):
        self.initialized += 1

    def finalize(self):
        self.finalized += 1


def serving(log, table, **options):
    """A server (port 0, loopback) with these handlers, serving on a thread of its own."""
    server = ManagerServer(table, port=0, host='127.0.0.1', log_stream=log,
                           **dict({'name': 'test-manager'}, **options))
    server.listen()
    server.thread = threading.Thread(target=server.serve, daemon=True)
    server.thread.start()
    return server


def stopped(server):
    server.stop()
    server.thread.join(WAIT_SECONDS)
    assert not server.thread.is_alive(), 'the server did not stop'


@pytest.fixture
def manager(log):
    """A running server whose handlers record: run_motor!(t), req_sensor!(), turn!(d)."""
    rec = Recorder()
    table = {
        'run_motor!': lambda t: rec.record('run_motor!', t),
        'req_sensor!': lambda: (rec.record('req_sensor!'), server.signal('reply_sensor!', [42])),
        'turn!': lambda d: rec.record('turn!', d) if d in ('left', 'right', 'around')
        else (_ for _ in ()).throw(ValueError('turn! needs left, right or around, not %s' % d)),
    }
    server = serving(log, table, initialize=rec.initialize, finalize=rec.finalize)
    server.rec = rec
    yield server
    stopped(server)


def test_parse_and_format_actions():
    assert parse_action('(turn! left)') == ('turn!', ['left'])
    assert parse_action('req_sensor!') == ('req_sensor!', [])
    assert parse_action('(go! (1 2) "s")') == ('go!', [[1, 2], 's'])
    with pytest.raises(ActionError):
        parse_action('42')
    with pytest.raises(ActionError):
        parse_action('("go!" 1)')
    with pytest.raises(ActionError):
        parse_action('()')
    with pytest.raises(SexpError):
        parse_action('(turn! left')
    assert format_action('reply_sensor!', [42]) == '(reply_sensor! 42)'
    assert format_action('arrive-at-location!', []) == '(arrive-at-location!)'
    # as in the book, a str argument is sent as a symbol when it can be one
    assert format_action('saw!', ['red', 'two words', 2.5]) == '(saw! red "two words" 2.5)'


def test_dispatcher_checks_names_and_arities():
    seen = []
    d = Dispatcher({'a!': lambda: seen.append('a'), 'b!': lambda x, y=1: seen.append((x, y)),
                    'c!': lambda *xs: seen.append(xs)})
    d('a!', [])
    d('b!', [5])
    d('b!', [5, 6])
    d('c!', [1, 2, 3])
    assert seen == ['a', (5, 1), (5, 6), (1, 2, 3)]
    with pytest.raises(UnknownAction) as e:
        d('fly!', [])
    assert 'unknown action fly! (this manager knows a!, b!, c!)' in str(e.value)
    with pytest.raises(ActionError) as e:
        d('a!', [1])
    assert 'a! takes 0 arguments, not 1' in str(e.value)
    with pytest.raises(ActionError) as e:
        d('b!', [])
    assert 'b! takes 1 to 2 arguments, not 0' in str(e.value)


def test_actions_reach_the_handler_in_order_and_signals_come_back(manager, log):
    peer = ErgoPeer(manager.port)
    try:
        peer.send_line('(run_motor! 2000)')
        peer.send_line('req_sensor!')
        assert peer.read_line() == '(reply_sensor! 42)'
        peer.send_line('(turn! left)')
        assert manager.rec.wait_calls(3) == [('run_motor!', 2000), ('req_sensor!',), ('turn!', 'left')]
        assert isinstance(manager.rec.calls[2][1], Symbol)
        assert manager.rec.initialized == 1
        log.wait_for(r'session 1: received \(run_motor! 2000\)')
        log.wait_for(r'session 1: signalled \(reply_sensor! 42\)')
    finally:
        peer.close()
    log.wait_for(r'session 1: ERGO closed the connection')
    log.wait_for(r'session 1: ended after 3 actions received and 1 signalled')


def test_signals_from_other_threads_keep_their_order(manager, log):
    peer = ErgoPeer(manager.port)
    try:
        log.wait_for('ERGO connected')
        threads = [threading.Thread(target=lambda k=k: [manager.signal('tick!', [k, i]) for i in range(50)])
                   for k in range(4)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        got = [peer.read_line() for _ in range(200)]
        for k in range(4):
            mine = [line for line in got if line.startswith('(tick! %d ' % k)]
            assert mine == ['(tick! %d %d)' % (k, i) for i in range(50)]
    finally:
        peer.close()


def test_garbage_is_reported_and_the_session_goes_on(manager, log):
    peer = ErgoPeer(manager.port)
    try:
        peer.send_line('(turn! left')             # unbalanced
        peer.send_line('))) ;')                   # stray brackets
        peer.send_line('42')                      # a datum that is no action
        peer.send_line('(turn! left) (turn! right)')
        peer.send_bytes(b'(turn! \xff\xfe)\n')    # not UTF-8
        peer.send_line('')                        # blank lines are skipped quietly
        peer.send_line('(turn! right)')
        assert manager.rec.wait_calls(1) == [('turn!', 'right')]
    finally:
        peer.close()
    log.wait_for(r"malformed action '\(turn! left': column 1: missing \) for the list opened at column 1: ignored")
    log.wait_for(r"malformed action '\)\)\) ;': column 1: unexpected \)")
    log.wait_for(r'not an action: 42 \(an action is a symbol or a list that starts with one\): ignored')
    log.wait_for(r'more than one datum')
    log.wait_for(r'line is not UTF-8 text')
    log.wait_for(r'ended after 1 actions received')


def test_unknown_actions_wrong_arities_and_handler_errors_are_reported(manager, log):
    peer = ErgoPeer(manager.port)
    try:
        peer.send_line('(fly! 3)')
        peer.send_line('(run_motor!)')
        peer.send_line('(turn! up)')
        peer.send_line('req_sensor!')
        assert peer.read_line() == '(reply_sensor! 42)'   # still serving
    finally:
        peer.close()
    log.wait_for(r'session 1: unknown action fly! \(this manager knows req_sensor!, run_motor!, turn!\): ignored')
    log.wait_for(r'session 1: run_motor! takes 1 argument, not 0: ignored')
    log.wait_for(r'session 1: error while performing \(turn! up\): ValueError: turn! needs left, right or around, not up: ignored')


def test_an_overlong_line_is_skipped(log):
    rec = Recorder()
    server = serving(log, {'ok!': lambda: rec.record('ok!')}, max_line=1000)
    peer = ErgoPeer(server.port)
    try:
        peer.send_bytes(b'(ok! ' + b'x' * 5000)
        peer.send_bytes(b'x' * 5000 + b')\nok!\n')
        assert rec.wait_calls(1) == [('ok!',)]
        log.wait_for(r'line longer than 1000 bytes: ignored')
    finally:
        peer.close()
        stopped(server)


def test_a_dropped_connection_ends_the_session_and_the_next_one_is_served(manager, log):
    peer = ErgoPeer(manager.port)
    peer.send_line('(turn! left)')
    manager.rec.wait_calls(1)
    # drop the connection hard (a reset, not a polite close)
    peer.sock.setsockopt(socket.SOL_SOCKET, socket.SO_LINGER, b'\x01\x00\x00\x00\x00\x00\x00\x00')
    peer.close()
    log.wait_for(r'session 1: (connection lost|ERGO closed the connection)')
    log.wait_for(r'session 1: ended after')
    deadline = time.monotonic() + WAIT_SECONDS
    while manager.rec.finalized < 1 and time.monotonic() < deadline:
        time.sleep(0.01)
    assert manager.rec.finalized == 1
    # a signal with nobody connected is dropped, and said so
    assert manager.signal('arrive-at-location!', []) is False
    log.wait_for(r'no ERGO connected: \(arrive-at-location!\) dropped')
    log.wait_for('waiting for the next connection')
    second = ErgoPeer(manager.port)
    try:
        second.send_line('req_sensor!')
        assert second.read_line() == '(reply_sensor! 42)'
        assert manager.rec.initialized == 2
        log.wait_for(r'ERGO connected from 127.0.0.1:\d+ \(session 2\)')
    finally:
        second.close()


def test_a_second_client_is_refused_while_a_session_runs(manager, log):
    first = ErgoPeer(manager.port)
    try:
        log.wait_for('session 1')
        intruder = ErgoPeer(manager.port)
        assert intruder.at_eof()
        intruder.close()
        log.wait_for(r'refused a connection from 127.0.0.1:\d+: session 1 is in progress')
        first.send_line('req_sensor!')
        assert first.read_line() == '(reply_sensor! 42)'
    finally:
        first.close()


def test_once_stops_after_the_first_session(log):
    server = serving(log, {'a!': lambda: None}, once=True)
    peer = ErgoPeer(server.port)
    peer.send_line('a!')
    peer.close()
    server.thread.join(WAIT_SECONDS)
    assert not server.thread.is_alive()
    log.wait_for('stopped after 1 session$')


def test_a_taken_port_is_a_clear_error(log):
    holder = socket.socket()
    holder.bind(('127.0.0.1', 0))
    holder.listen(1)
    try:
        server = ManagerServer({}, port=holder.getsockname()[1], host='127.0.0.1', log_stream=log)
        with pytest.raises(OSError) as e:
            server.listen()
        assert 'cannot listen on 127.0.0.1:%d' % holder.getsockname()[1] in str(e.value)
    finally:
        holder.close()


def test_stop_while_a_peer_is_connected_closes_it(manager, log):
    peer = ErgoPeer(manager.port)
    log.wait_for('session 1')
    manager.stop()
    assert peer.at_eof()
    peer.close()


def test_command_line_defaults_and_options():
    o = command_line('m', [])
    assert (o.port, o.host, o.once) == (8123, '', False)
    o = command_line('m', ['--port', '0', '--host', '127.0.0.1', '--once'])
    assert (o.port, o.host, o.once) == (0, '127.0.0.1', True)
