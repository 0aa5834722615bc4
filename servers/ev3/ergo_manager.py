# ergo_manager.py -- the TCP server side of a robot manager: ERGO connects, sends one endogenous action a line, gets exogenous actions back.
#
# How a manager runs (the protocol of the book's Chapter 8):
#   * it listens on a port (8123 by default) and serves one ERGO connection
#     at a time; a second client is refused (closed at once, and logged);
#   * when ERGO connects, `initialize()` runs, then every line received is
#     read as one action (a symbol, or a list headed by a symbol; see
#     sexp.py) and handed to the handler as (name, args), in order, on the
#     session's thread;
#   * exogenous actions are sent with `signal(name, args)` from any thread:
#     a queue feeds the socket, so signals keep their order and a slow
#     socket never blocks the robot's threads;
#   * a malformed line, something that is not an action, an unknown action,
#     a wrong number of arguments, an overlong line or an error raised by
#     the handler is logged (what and why) and skipped: the session goes on;
#   * when ERGO closes the connection or it drops, the session ends:
#     `finalize()` runs (a manager stops its motors there), signals still
#     queued or sent later are dropped (and logged), and the manager waits
#     for the next connection (or stops, with once=True).
# Everything the manager does is logged on standard error, one line each,
# prefixed with the manager's name.
#
# Runs on the EV3 brick: Python 3.5, standard library only.

import argparse
import inspect
import queue
import socket
import sys
import threading

from sexp import Symbol, SexpError, read_datum, write_datum, needs_bars

__all__ = ['ManagerServer', 'Dispatcher', 'UnknownAction', 'ActionError',
           'parse_action', 'format_action', 'command_line', 'DEFAULT_PORT']

DEFAULT_PORT = 8123
MAX_LINE = 65536
ACCEPT_POLL_SECONDS = 0.2

# Called (when set) by a session's threads just before they wait for ERGO.
# Nothing sets it on a brick; the simulated EV3 sets it so that its clock
# knows these threads are not busy with the robot while they wait.
before_waiting_for_ergo = None


def waiting_for_ergo():
    if before_waiting_for_ergo is not None:
        before_waiting_for_ergo()


class ActionError(ValueError):
    """An action that cannot be performed as given (the message says why)."""


class UnknownAction(ActionError):
    """An action this manager does not know."""


def parse_action(line):
    """(name, args) of the action on one line; ActionError or SexpError if it is none."""
    datum = read_datum(line)
    if isinstance(datum, Symbol):
        return str(datum), []
    if isinstance(datum, list) and datum and isinstance(datum[0], Symbol):
        return str(datum[0]), datum[1:]
    raise ActionError('not an action: %s (an action is a symbol or a list that starts with one)'
                      % write_datum(datum))


def as_datum(arg):
    """An exogenous action's argument: as in the book, a str is sent as a symbol
    (when it can be written as one); numbers, booleans and lists as they are."""
    if isinstance(arg, str) and not isinstance(arg, Symbol) and not needs_bars(arg):
        return Symbol(arg)
    if isinstance(arg, (list, tuple)):
        return [as_datum(a) for a in arg]
    return arg


def format_action(name, args=()):
    """The line text of an action: (name arg ...)."""
    return write_datum([Symbol(name)] + [as_datum(a) for a in args])


def describe(name, args):
    return write_datum([Symbol(name)] + list(args)) if args else name


class Dispatcher(object):
    """A handler made from a table {action name: function}. Each function
    takes the action's arguments; a name not in the table raises
    UnknownAction, a wrong number of arguments raises ActionError."""

    def __init__(self, table):
        self.table = dict(table)
        self.arities = {}
        for name, function in self.table.items():
            self.arities[name] = arity(function)

    def names(self):
        return sorted(self.table)

    def __call__(self, name, args):
        if name not in self.table:
            raise UnknownAction('unknown action %s (this manager knows %s)'
                                % (name, ', '.join(self.names())))
        low, high = self.arities[name]
        if len(args) < low or (high is not None and len(args) > high):
            if high == low:
                wanted = '%d argument%s' % (low, '' if low == 1 else 's')
            elif high is None:
                wanted = 'at least %d arguments' % low
            else:
                wanted = '%d to %d arguments' % (low, high)
            raise ActionError('%s takes %s, not %d' % (name, wanted, len(args)))
        return self.table[name](*args)


def arity(function):
    """(least, most) positional arguments of a function; most is None if unbounded."""
    low, high = 0, 0
    for p in inspect.signature(function).parameters.values():
        if p.kind == p.VAR_POSITIONAL:
            high = None
        elif p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD):
            if high is not None:
                high += 1
            if p.default is p.empty:
                low += 1
    return low, high


class Session(object):
    """One ERGO connection: the socket, its writer thread and its queue."""

    def __init__(self, server, number, sock, peer):
        self.server = server
        self.number = number
        self.sock = sock
        self.peer = peer
        self.outgoing = queue.Queue()
        self.open = True
        self.lock = threading.Lock()
        self.received = 0
        self.signalled = 0
        self.writer = threading.Thread(target=self.write_loop, name='ergo-writer-%d' % number,
                                       daemon=True)

    def log(self, message):
        self.server.log('session %d: %s' % (self.number, message))

    def send(self, line):
        """Queues a line for ERGO; False if the session has ended."""
        with self.lock:
            if not self.open:
                return False
            self.outgoing.put(line)
            return True

    def write_loop(self):
        while True:
            waiting_for_ergo()
            line = self.outgoing.get()
            if line is None:
                return
            try:
                self.sock.sendall((line + '\n').encode('utf-8'))
                self.signalled += 1
                self.log('signalled %s' % line)
            except OSError as e:
                self.log('cannot send %s: %s' % (line, e))
                self.close()
                return

    def close(self):
        """Ends the session (from any thread); later sends are refused."""
        with self.lock:
            if not self.open:
                return
            self.open = False
            self.outgoing.put(None)
        try:
            self.sock.shutdown(socket.SHUT_RDWR)
        except OSError:
            pass

    def lines(self):
        """The lines ERGO sends, as text, until it closes or the connection drops.
        Overlong or undecodable lines are logged and skipped."""
        buffered = b''
        discarding = False
        max_line = self.server.max_line
        while True:
            waiting_for_ergo()
            try:
                chunk = self.sock.recv(4096)
            except OSError as e:
                if self.open:
                    self.log('connection lost: %s' % e)
                return
            if not chunk:
                self.log('ERGO closed the connection' if self.open else 'connection closed')
                return
            buffered += chunk
            while True:
                newline = buffered.find(b'\n')
                if newline < 0:
                    break
                raw, buffered = buffered[:newline], buffered[newline + 1:]
                if discarding:
                    discarding = False
                    continue
                text = self.decode(raw)
                if text is not None:
                    yield text
            if len(buffered) > max_line:
                if not discarding:
                    self.log('line longer than %d bytes: ignored' % max_line)
                discarding = True
                buffered = b''

    def decode(self, raw):
        try:
            return raw.decode('utf-8').rstrip('\r')
        except UnicodeDecodeError as e:
            self.log('line is not UTF-8 text (%s): ignored' % e.reason)
            return None

    def perform(self, line):
        """Parses one line and hands its action to the handler; every failure is logged."""
        if not line.strip():
            return
        try:
            name, args = parse_action(line)
        except SexpError as e:
            self.log('malformed action %s: %s: ignored' % (quote_line(line), e))
            return
        except ActionError as e:
            self.log('%s: ignored' % e)
            return
        self.received += 1
        text = describe(name, args)
        self.log('received %s' % text)
        try:
            self.server.handle(name, args)
        except ActionError as e:
            self.log('%s: ignored' % e)
        except Exception as e:
            self.log('error while performing %s: %s: %s: ignored' % (text, type(e).__name__, e))

    def run(self):
        self.writer.start()
        self.server.call_hook('initialize', self)
        for line in self.lines():
            self.perform(line)
        self.close()
        self.writer.join(5)
        self.log('ended after %d actions received and %d signalled' % (self.received, self.signalled))
        self.server.call_hook('finalize', self)


def quote_line(line, limit=80):
    shown = line if len(line) <= limit else line[:limit] + '...'
    return repr(shown)


class ManagerServer(object):
    """A robot manager's TCP server. `handle(name, args)` performs an
    endogenous action (a Dispatcher, or any function); `initialize()` and
    `finalize()` run at the start and end of every session."""

    def __init__(self, handle, initialize=None, finalize=None, port=DEFAULT_PORT, host='',
                 name='ergo-manager', once=False, max_line=MAX_LINE, log_stream=None):
        self.handle = handle if callable(handle) else Dispatcher(handle)
        self.hooks = {'initialize': initialize, 'finalize': finalize}
        self.port = port
        self.host = host
        self.name = name
        self.once = once
        self.max_line = max_line
        self.log_stream = log_stream
        self.listener = None
        self.session = None
        self.sessions = 0
        self.stopping = threading.Event()
        self.lock = threading.Lock()
        self.log_lock = threading.Lock()

    def log(self, message):
        stream = self.log_stream or sys.stderr
        with self.log_lock:
            stream.write('%s: %s\n' % (self.name, message))
            stream.flush()

    def call_hook(self, which, session):
        hook = self.hooks[which]
        if hook is None:
            return
        try:
            hook()
        except Exception as e:
            session.log('error in %s: %s: %s' % (which, type(e).__name__, e))

    def listen(self):
        """Binds the port (0: any free one) and returns the port number."""
        listener = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        listener.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            listener.bind((self.host, self.port))
        except OSError as e:
            listener.close()
            raise OSError('cannot listen on %s:%d: %s' % (self.host or '0.0.0.0', self.port, e.strerror or e))
        listener.listen(2)
        listener.settimeout(ACCEPT_POLL_SECONDS)
        self.listener = listener
        self.port = listener.getsockname()[1]
        self.log('listening on %s:%d' % (self.host or '0.0.0.0', self.port))
        return self.port

    def signal(self, name, args=()):
        """Sends an exogenous action to ERGO (from any thread). False, and a
        log line, when no ERGO is connected: the action is then dropped."""
        line = format_action(name, args)
        with self.lock:
            session = self.session
        if session is not None and session.send(line):
            return True
        self.log('no ERGO connected: %s dropped' % line)
        return False

    def connected(self):
        with self.lock:
            return self.session is not None and self.session.open

    def serve(self):
        """Serves sessions until stop(), Ctrl-C, or (once=True) the end of the first one."""
        if self.listener is None:
            self.listen()
        worker = None
        try:
            while not self.stopping.is_set():
                try:
                    sock, peer = self.listener.accept()
                except socket.timeout:
                    if worker is not None and not worker.is_alive():
                        worker = None
                        if self.once:
                            break
                        self.log('waiting for the next connection')
                    continue
                except OSError as e:
                    if self.stopping.is_set():
                        break
                    raise
                sock.settimeout(None)
                if worker is not None and worker.is_alive():
                    self.log('refused a connection from %s:%d: session %d is in progress'
                             % (peer[0], peer[1], self.sessions))
                    sock.close()
                    continue
                worker = self.start_session(sock, peer)
        except KeyboardInterrupt:
            self.log('interrupted')
        finally:
            self.shutdown(worker)

    def start_session(self, sock, peer):
        sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        with self.lock:
            self.sessions += 1
            session = Session(self, self.sessions, sock, peer)
            self.session = session
        self.log('ERGO connected from %s:%d (session %d)' % (peer[0], peer[1], session.number))
        worker = threading.Thread(target=self.run_session, args=(session,),
                                  name='ergo-session-%d' % session.number, daemon=True)
        worker.start()
        return worker

    def run_session(self, session):
        try:
            session.run()
        finally:
            session.sock.close()
            with self.lock:
                if self.session is session:
                    self.session = None

    def stop(self):
        """Ends the current session and the server (from any thread)."""
        self.stopping.set()
        with self.lock:
            session = self.session
        if session is not None:
            session.close()

    def shutdown(self, worker):
        self.stopping.set()
        with self.lock:
            session = self.session
        if session is not None:
            session.close()
        if worker is not None:
            worker.join(5)
        if self.listener is not None:
            self.listener.close()
            self.listener = None
        self.log('stopped after %d session%s' % (self.sessions, '' if self.sessions == 1 else 's'))


def command_line(description, argv=None):
    """The options every manager takes: --port, --host, --once."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument('--port', type=int, default=DEFAULT_PORT,
                        help='TCP port to listen on (default %d; 0 picks a free one)' % DEFAULT_PORT)
    parser.add_argument('--host', default='',
                        help='address to listen on (default: every interface of the brick)')
    parser.add_argument('--once', action='store_true',
                        help='stop when the first ERGO session ends (the book\'s managers do)')
    return parser.parse_args(argv)
