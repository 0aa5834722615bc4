# test_deliver.py -- end to end: ergo runs the delivery program against the delivery manager on the simulated EV3, serving two requests typed on standard input.
#
# ERGO: the ergo binary (ctest sets it; otherwise build/ergo of this checkout).
# ERGO_LEGO_BOOK: the book's Projects/LEGO directory (the conformance corpus);
# ctest sets it and runs the tests named *book* (-k book); without the corpus they fail.
import os
import re
import subprocess
import sys
import threading

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DELIVER = os.path.join(ROOT, 'projects', 'delivery', 'deliver')
SIMULATE = os.path.join(ROOT, 'servers', 'ev3', 'simulate.py')
WAIT_SECONDS = 120

REQUESTS = '(request-delivery! pkg1 4 6)\n(request-delivery! pkg2 9 3)\n'
# what the book's program makes of these two requests (its choices: serve
# where the robot is, then go to the further of the first drop-off and the
# first pick-up, then home), and what the customers do on the way
ROUTE = [2, 4, 5, 6, 9, 6, 5, 4, 3, 4, 2, 1]
TURNS = ['turn right at 2', 'turn left at 4', 'turn around at 9', 'turn around at 3',
         'turn left at 4', 'turn left at 2']
MOVES = ['load pkg1 at 4', 'unload pkg1 at 6', 'load pkg2 at 9', 'unload pkg2 at 3']


def ergo_binary():
    path = os.environ.get('ERGO') or os.path.join(ROOT, 'build', 'ergo')
    assert os.access(path, os.X_OK), 'no ergo at %s: build it, or set ERGO' % path
    return path


def book(name):
    directory = os.environ.get('ERGO_LEGO_BOOK')
    assert directory, 'ERGO_LEGO_BOOK names the book\'s Projects/LEGO directory'
    path = os.path.join(directory, name)
    assert os.path.exists(path), 'the book\'s %s is not at %s (the conformance corpus)' % (name, directory)
    return path


def deliver(tmp_path, program, port, stdin=REQUESTS):
    trace = tmp_path / 'trace.txt'
    command = [sys.executable, DELIVER, '--ergo', ergo_binary(), '--program', program,
               '--port', str(port), '--speed', '0', '--timeout', '60', '--trace', str(trace)]
    env = dict(os.environ, PYTHONDONTWRITEBYTECODE='1')
    run = subprocess.run(command, input=stdin, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         universal_newlines=True, timeout=WAIT_SECONDS, env=env)
    events = [line.split(' ', 1)[1] for line in trace.read_text().splitlines()] if trace.exists() else []
    return run, events


def check_the_two_deliveries(run, events):
    report = 'stdout:\n%s\nstderr:\n%s\ntrace:\n%s' % (run.stdout, run.stderr, '\n'.join(events))
    assert run.returncode == 0, report
    # ERGO took both requests in
    assert 'Act: <<< Exogenous act: (request-delivery! pkg1 4 6)' in run.stdout, report
    assert 'Act: <<< Exogenous act: (request-delivery! pkg2 9 3)' in run.stdout, report
    # the robot's trace: where it stopped, how it turned, what the customers moved
    arrivals = [int(re.match(r'arrive (\d+) ', e).group(1)) for e in events if e.startswith('arrive')]
    assert arrivals == ROUTE, report
    assert [e for e in events if e.startswith('turn ')] == TURNS, report
    assert [e for e in events if e.startswith(('load', 'unload'))] == MOVES, report
    assert not [e for e in events if e.startswith(('off the road', 'stop at', 'customer at'))], report
    # and it is home, with both packages delivered
    assert 'The robot went 1 %s.' % ' '.join(map(str, ROUTE)) in run.stdout, report
    assert '  pkg1: from 4 to 6, delivered' in run.stdout, report
    assert '  pkg2: from 9 to 3, delivered' in run.stdout, report


def test_the_projects_program_serves_two_requests_and_goes_home(tmp_path):
    run, events = deliver(tmp_path, os.path.join(ROOT, 'projects', 'delivery', 'delivery-main.scm'),
                          port=0, stdin='(hello)\n(request-delivery! pkg3 4 12)\n' + REQUESTS)
    check_the_two_deliveries(run, events)
    # what is not a request is not sent to ERGO, and the user is told why
    assert 'deliver: not sent: not a request: type one like (request-delivery! pkg1 4 6)' in run.stderr
    assert 'deliver: not sent: 12 is not a location on the map (1 to 11)' in run.stderr


def test_the_books_program_serves_two_requests_and_goes_home(tmp_path):
    run, events = deliver(tmp_path, book('delivery-main.scm'), port=8123)
    check_the_two_deliveries(run, events)


def test_the_books_test_manager_program_against_manager1():
    """Figures 8.5-8.7: the motor runs 2 s, and ERGO prints the light the sensor saw."""
    env = dict(os.environ, PYTHONDONTWRITEBYTECODE='1', PYTHONUNBUFFERED='1')
    manager = subprocess.Popen([sys.executable, SIMULATE, '--show', '--speed', '4', 'manager1.py',
                                '--port', '8123'], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               universal_newlines=True, env=env)
    try:
        lines = {'out': [], 'err': []}
        listening = threading.Event()
        moved = threading.Event()

        def pump(stream, key, event, pattern):
            for line in stream:
                lines[key].append(line)
                if re.search(pattern, line):
                    event.set()
        threading.Thread(target=pump, args=(manager.stderr, 'err', listening, 'listening on'), daemon=True).start()
        threading.Thread(target=pump, args=(manager.stdout, 'out', moved, r'motor outA turned 1000 degrees'),
                         daemon=True).start()
        assert listening.wait(30), ''.join(lines['err'])
        run = subprocess.run([ergo_binary(), '-f', book('test-manager1.scm'), '-m', '127.0.0.1'],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True,
                             timeout=WAIT_SECONDS)
        assert run.returncode == 0, run.stderr
        match = re.match(r'The light had value (\d+)\n$', run.stdout)
        assert match, run.stdout + run.stderr
        assert moved.wait(30), ''.join(lines['out'])      # the 2 s run at 500 degrees a second
        assert any('signalled (reply_sensor! %s)' % match.group(1) in l for l in lines['err'])
    finally:
        manager.terminate()
        manager.wait(10)
