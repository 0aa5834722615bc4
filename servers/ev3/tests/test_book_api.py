# test_book_api.py -- the book's two functions (ergo_communication.py) and what the brick needs of every file that runs on it.
import ast
import os
import threading

import pytest

from conftest import ErgoPeer, EV3_DIR, WAIT_SECONDS
import ergo_communication
from ergo_communication import ergo_tcp_session, signal_exogenous

# The files copied to the brick (see README.md); ev3dev's Python is 3.5.
BRICK_FILES = ['sexp.py', 'ergo_manager.py', 'ergo_communication.py', 'manager1.py',
               'delivery_manager.py']


@pytest.mark.parametrize('name', BRICK_FILES)
def test_brick_files_are_python_3_5(name):
    path = os.path.join(EV3_DIR, name)
    with open(path) as f:
        source = f.read()
    ast.parse(source, filename=name, feature_version=(3, 5))


@pytest.mark.parametrize('name', BRICK_FILES)
def test_brick_files_import_only_the_standard_library_and_ev3dev2(name):
    ours = {os.path.splitext(n)[0] for n in BRICK_FILES}
    allowed = ours | {'argparse', 'fractions', 'inspect', 'math', 're', 'queue', 'socket',
                      'sys', 'threading', 'time', 'ev3dev2'}
    with open(os.path.join(EV3_DIR, name)) as f:
        tree = ast.parse(f.read())
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            modules = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            modules = [node.module]
        else:
            continue
        for m in modules:
            assert m.split('.')[0] in allowed, '%s imports %s' % (name, m)


def test_the_book_api_serves_a_session(log):
    """A manager written as in the book's Figure 8.7: ini, dispatch, signal_exogenous."""
    done = []
    ready = threading.Event()
    holder = {}

    def ini():
        done.append('ini')

    def dispatch(actName, args):
        if actName == 'req_sensor!':
            signal_exogenous('reply_sensor!', [17])
        elif actName == 'run_motor!':
            done.append(('run_motor!', args[0]))
        else:
            print('No dice')

    def on_ready(server):
        server.log_stream = log
        holder['server'] = server
        ready.set()

    thread = threading.Thread(target=ergo_tcp_session, args=(0, ini, dispatch),
                              kwargs={'host': '127.0.0.1', 'once': True, 'server_ready': on_ready},
                              daemon=True)
    thread.start()
    assert ready.wait(WAIT_SECONDS)
    peer = ErgoPeer(holder['server'].port)
    peer.send_line('(run_motor! 2000)')
    peer.send_line('req_sensor!')
    assert peer.read_line() == '(reply_sensor! 17)'
    peer.close()
    thread.join(WAIT_SECONDS)
    assert not thread.is_alive(), 'once=True: the session function returns when ERGO leaves'
    assert done == ['ini', ('run_motor!', 2000)]
    assert ergo_communication.current_server() is holder['server']
