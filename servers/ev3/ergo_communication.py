# ergo_communication.py -- the two functions of the book's Section 8.2.2, on top of ergo_manager.
#
#   ergo_tcp_session(portnum, initialize, handle_endogenous, ...)
#       serves ERGO on the port: initialize() at the start of every session,
#       handle_endogenous(actName, args) for every action received. The
#       handler may be a function or a table {actName: function}.
#   signal_exogenous(actName, args)
#       sends (actName arg ...) to ERGO, from any thread; a str argument is
#       sent as a symbol, as in the book.
#
# Unlike the book's version, a session that ends (ERGO quits or the
# connection drops) does not end the manager: it waits for the next
# connection, unless once=True.
#
# Runs on the EV3 brick: Python 3.5, standard library only.

from ergo_manager import ManagerServer

__all__ = ['ergo_tcp_session', 'signal_exogenous', 'current_server']

# The server of the running session: signal_exogenous needs it, and the
# book's API passes no handle. Set by ergo_tcp_session, one per process.
_server = None


def current_server():
    return _server


def ergo_tcp_session(portnum, initialize, handle_endogenous, finalize=None, host='',
                     once=False, name='ergo-manager', server_ready=None, log_stream=None):
    """Serves ERGO on `portnum` until Ctrl-C (or, with once=True, until the
    first session ends). server_ready(server), if given, runs once the port
    is bound (tests use it to learn a port chosen with portnum=0); the log
    goes to log_stream (standard error by default)."""
    global _server
    server = ManagerServer(handle_endogenous, initialize=initialize, finalize=finalize,
                           port=portnum, host=host, name=name, once=once, log_stream=log_stream)
    _server = server
    server.listen()
    if server_ready is not None:
        server_ready(server)
    server.serve()


def signal_exogenous(actName, args):
    """Sends an exogenous action to ERGO; False (and a log line) if none is connected."""
    if _server is None:
        raise RuntimeError('signal_exogenous(%r): no ergo_tcp_session is running' % actName)
    return _server.signal(actName, args)
