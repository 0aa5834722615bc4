#!/usr/bin/python3
"""check-guide.py — run every command of a markdown guide and compare what it prints with the guide.

    check-guide.py --ergo build/ergo [--path DIR ...] [--root .] docs/guide.md [more.md ...]

The guide marks its blocks with HTML comments on the line before a fence
(invisible when the markdown is rendered):

  <!-- write: NAME -->          the block is a file: written to NAME in the scratch directory
  <!-- same-as: PATH -->        the block must be exactly the file PATH of the project
  <!-- excerpt-of: PATH -->     the block must appear, whole lines, in the file PATH
  <!-- repl: COMMAND -->        a ```repl block: "> " lines are typed into `COMMAND -i`,
                                the other lines are what it must print
  <!-- tested-by: PATH -->      a ```console block run by another test (PATH must exist)

A ```console block without a marker is run: each "$ " line (a trailing "\\"
continues it) is a command for bash, run in the scratch directory, and the
lines after it, up to the next command, are its standard output and error.
A line "..." matches any number of lines; "N ms" matches any number of
milliseconds. A command ending in "&" runs in the background until the end
of its block (its output is not checked); the next command starts once
every port number (1024 and up) on its line is being listened on.

Every console block must be run or marked tested-by; so every command the
guide shows is run by a test. The scratch directory holds links to the
project's examples/, projects/, servers/ and tests/, and PATH starts with
the directory of ergo and each --path.
"""
import argparse
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

MARKER = re.compile(r'^<!--\s*(write|same-as|excerpt-of|repl|tested-by):\s*(.*?)\s*-->\s*$')
FENCE = re.compile(r'^(\s*)```(\S*)\s*$')


def blocks(lines):
    """Yield (line number, info, marker, content lines) for each fenced block."""
    i = 0
    pending = None
    while i < len(lines):
        m = MARKER.match(lines[i])
        if m:
            pending = (m.group(1), m.group(2))
            i += 1
            continue
        f = FENCE.match(lines[i])
        if f:
            start = i + 1
            j = start
            while j < len(lines) and not re.match(r'^\s*```\s*$', lines[j]):
                j += 1
            indent = len(f.group(1))
            body = [l[indent:] if l[:indent].strip() == '' else l for l in lines[start:j]]
            yield start, f.group(2), pending, body
            pending = None
            i = j + 1
            continue
        if lines[i].strip():
            pending = None
        i += 1


def mask(text):
    return re.sub(r'\b\d+ ms\b', 'N ms', text)


def matches(expected, actual):
    """expected: lines, where '...' matches any lines; actual: lines."""
    memo = {}

    def go(i, j):
        key = (i, j)
        if key in memo:
            return memo[key]
        if i == len(expected):
            r = j == len(actual)
        elif expected[i] == '...':
            r = any(go(i + 1, k) for k in range(j, len(actual) + 1))
        else:
            r = j < len(actual) and mask(expected[i]) == mask(actual[j]) and go(i + 1, j + 1)
        memo[key] = r
        return r

    return go(0, 0)


def listening(port):
    hexport = ':%04X' % port
    for name in ('/proc/net/tcp', '/proc/net/tcp6'):
        try:
            with open(name) as f:
                for line in f.readlines()[1:]:
                    parts = line.split()
                    if parts[1].endswith(hexport) and parts[3] == '0A':
                        return True
        except OSError:
            pass
    return False


class Checker:
    def __init__(self, root, scratch, env):
        self.root, self.scratch, self.env = root, scratch, env
        self.failures = 0
        self.commands = 0

    def fail(self, where, msg):
        self.failures += 1
        print('FAIL %s: %s' % (where, msg))

    def run(self, cmd, stdin=None, timeout=120):
        p = subprocess.run(['bash', '-c', cmd], cwd=self.scratch, env=self.env, input=stdin,
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=timeout,
                           start_new_session=True)
        return p.stdout.decode('utf-8', 'replace')

    def console(self, where, body):
        steps = []  # (command, expected lines)
        lines = list(body)
        k = 0
        while k < len(lines):
            line = lines[k]
            if not line.startswith('$ '):
                if steps:
                    steps[-1][1].append(line)
                else:
                    self.fail(where, 'output before the first command: %r' % line)
                k += 1
                continue
            cmd = line[2:]
            while cmd.endswith('\\') and k + 1 < len(lines):
                k += 1
                cmd = cmd[:-1] + '\n' + lines[k]
            steps.append((cmd, []))
            k += 1
        background = []
        try:
            for cmd, expected in steps:
                self.commands += 1
                while expected and expected[-1] == '':
                    expected.pop()
                if cmd.rstrip().endswith('&'):
                    p = subprocess.Popen(['bash', '-c', cmd.rstrip()[:-1]], cwd=self.scratch, env=self.env,
                                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                         start_new_session=True)
                    background.append(p)
                    for port in [int(x) for x in re.findall(r'\b(\d{4,5})\b', cmd) if int(x) >= 1024]:
                        deadline = time.time() + 10
                        while not listening(port) and time.time() < deadline:
                            time.sleep(0.05)
                        if not listening(port):
                            self.fail(where, '%s: nothing listens on port %d' % (cmd, port))
                    continue
                try:
                    out = self.run(cmd)
                except subprocess.TimeoutExpired:
                    self.fail(where, '%s: timed out' % cmd)
                    continue
                actual = out.split('\n')
                if actual and actual[-1] == '':
                    actual.pop()
                if not matches(expected, actual):
                    self.fail(where, '$ %s\n--- expected\n%s\n--- actual\n%s' %
                              (cmd, '\n'.join(expected), '\n'.join(actual)))
        finally:
            for p in background:
                try:
                    os.killpg(p.pid, signal.SIGTERM)
                except ProcessLookupError:
                    pass
                try:
                    p.wait(timeout=5)
                except subprocess.TimeoutExpired:
                    os.killpg(p.pid, signal.SIGKILL)
                    p.wait()

    def repl(self, where, command, body):
        """Each entry: an input starting at '> ' (more lines while its parentheses are open), then output."""
        entries = []
        k = 0
        while k < len(body):
            line = body[k]
            if line.startswith('> ') or line == '>':
                text = line[2:]
                while not complete(text) and k + 1 < len(body):
                    k += 1
                    text += '\n' + body[k]
                entries.append([text, []])
            elif entries:
                entries[-1][1].append(line)
            else:
                self.fail(where, 'output before the first input: %r' % line)
            k += 1
        stdin = ''.join(text + '\n' for text, _ in entries)
        expected = ''.join('> ' + ''.join(l + '\n' for l in out) for _, out in entries) + '> \n'
        self.commands += 1
        try:
            out = self.run(command + ' -i', stdin=stdin.encode())
        except subprocess.TimeoutExpired:
            self.fail(where, '%s: timed out' % command)
            return
        if mask(out) != mask(expected):
            self.fail(where, '%s -i with the block as input\n--- expected\n%s--- actual\n%s' %
                      (command, expected, out))

    def check_file(self, path):
        with open(path, encoding='utf-8') as f:
            lines = f.read().split('\n')
        rel = os.path.relpath(path, self.root)
        for start, info, marker, body in blocks(lines):
            where = '%s:%d' % (rel, start)
            kind, arg = marker if marker else (None, None)
            text = '\n'.join(body) + '\n'
            if kind == 'write':
                target = os.path.join(self.scratch, arg)
                os.makedirs(os.path.dirname(target), exist_ok=True)
                with open(target, 'w', encoding='utf-8') as f:
                    f.write(text)
            elif kind in ('same-as', 'excerpt-of'):
                try:
                    with open(os.path.join(self.root, arg), encoding='utf-8') as f:
                        content = f.read()
                except OSError as e:
                    self.fail(where, str(e))
                    continue
                if kind == 'same-as' and content != text:
                    self.fail(where, 'the block differs from %s' % arg)
                if kind == 'excerpt-of' and ('\n' + text) not in ('\n' + content):
                    self.fail(where, 'the block is not a part of %s' % arg)
            elif kind == 'tested-by':
                if info != 'console':
                    self.fail(where, 'tested-by marks a console block')
                if not os.path.exists(os.path.join(self.root, arg)):
                    self.fail(where, 'no test %s' % arg)
            elif kind == 'repl':
                if info != 'repl':
                    self.fail(where, 'a repl marker before a ```%s block' % info)
                    continue
                self.repl(where, arg, body)
            elif info == 'console':
                self.console(where, body)
            elif info == 'repl':
                self.fail(where, 'a ```repl block without <!-- repl: COMMAND -->')


def complete(text):
    """Are the parentheses of this Scheme text balanced (outside strings and comments)?"""
    depth = 0
    i = 0
    in_string = False
    while i < len(text):
        c = text[i]
        if in_string:
            if c == '\\':
                i += 1
            elif c == '"':
                in_string = False
        elif c == '"':
            in_string = True
        elif c == ';':
            while i < len(text) and text[i] != '\n':
                i += 1
        elif c == '#' and text[i + 1:i + 2] == '\\':
            i += 2
        elif c in '([':
            depth += 1
        elif c in ')]':
            depth -= 1
        i += 1
    return depth <= 0 and not in_string


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--ergo', required=True)
    ap.add_argument('--path', action='append', default=[])
    ap.add_argument('--root', default='.')
    ap.add_argument('files', nargs='+')
    args = ap.parse_args()
    root = os.path.abspath(args.root)
    scratch = tempfile.mkdtemp(prefix='ergo-guide.')
    try:
        for d in ('examples', 'projects', 'servers', 'tests'):
            os.symlink(os.path.join(root, d), os.path.join(scratch, d))
        env = dict(os.environ)
        dirs = [os.path.dirname(os.path.abspath(args.ergo))] + [os.path.abspath(p) for p in args.path]
        env['PATH'] = ':'.join(dirs + [env.get('PATH', '/usr/bin:/bin')])
        env['HOME'] = scratch
        env.pop('ERGO_WHY', None)
        checker = Checker(root, scratch, env)
        for f in args.files:
            checker.check_file(os.path.abspath(f))
        print('%d commands, %d failed' % (checker.commands, checker.failures))
        return 1 if checker.failures or checker.commands == 0 else 0
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


if __name__ == '__main__':
    sys.exit(main())
