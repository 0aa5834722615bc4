# sexp.py -- reads and writes Scheme data (the actions ERGO sends and receives), without evaluation.
#
# The data and their Python values:
#   symbols        left, turn!, |two words|   -> Symbol (a str subclass, so
#                                                Symbol('left') == 'left')
#   strings        "a \"quoted\" word\n"      -> str
#   numbers        42 -7 2.5 1e3 .5 3/2       -> int, float, fractions.Fraction
#                  +inf.0 -inf.0 +nan.0       -> float
#   booleans       #t #f #true #false         -> True, False
#   lists          (a 1 "s") [a b] ()         -> list
#   quotation      'x                         -> [Symbol('quote'), x]
#   comments       ; to the end of the line
# Anything else (` , #-syntax other than booleans, dotted pairs, unbalanced
# brackets, control characters) is a SexpError that names the column.
# Neither the reader nor the writer recurses: open lists live on an explicit
# stack, whose depth is bounded by MAX_DEPTH, so no input can exhaust
# Python's stack.
#
# Runs on the EV3 brick: Python 3.5, standard library only.

import math
import re
from fractions import Fraction

__all__ = ['Symbol', 'SexpError', 'read_datum', 'read_all', 'write_datum', 'MAX_DEPTH']

MAX_DEPTH = 64

DELIMITERS = set(' \t\r\n\f\v()[]";\'')
STRING_ESCAPES = {'\\': '\\', '"': '"', "'": "'", 'n': '\n', 't': '\t', 'r': '\r',
                  'a': '\a', 'b': '\b', 'v': '\v', 'f': '\f', 'e': '\x1b'}
CLOSERS = {'(': ')', '[': ']'}

INTEGER = re.compile(r'[+-]?[0-9]+\Z')
DECIMAL = re.compile(r'[+-]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][+-]?[0-9]+)?\Z')
RATIONAL = re.compile(r'[+-]?[0-9]+/[0-9]+\Z')
SPECIAL_FLOATS = {'+inf.0': float('inf'), '-inf.0': float('-inf'),
                  '+nan.0': float('nan'), '-nan.0': float('nan')}


class Symbol(str):
    """A Scheme symbol. It is a str, so comparisons with plain strings work."""
    __slots__ = ()

    def __repr__(self):
        return 'Symbol(%s)' % str.__repr__(self)


class SexpError(ValueError):
    """Malformed text. `column` is 1-based; `message` has no position."""

    def __init__(self, message, column):
        ValueError.__init__(self, 'column %d: %s' % (column, message))
        self.message = message
        self.column = column


def parse_atom(token, column):
    """The value of a bare token: a number, a boolean or a symbol."""
    if INTEGER.match(token):
        return int(token)
    if RATIONAL.match(token):
        numerator, denominator = token.split('/')
        if int(denominator) == 0:
            raise SexpError('division by zero in %s' % token, column)
        value = Fraction(int(numerator), int(denominator))
        return int(value) if value.denominator == 1 else value
    if DECIMAL.match(token) and token not in ('.', '+.', '-.'):
        return float(token)
    if token in SPECIAL_FLOATS:
        return SPECIAL_FLOATS[token]
    if token.startswith('#'):
        if token in ('#t', '#true'):
            return True
        if token in ('#f', '#false'):
            return False
        raise SexpError('unsupported #-syntax: %s' % token, column)
    if token == '.':
        raise SexpError('dotted pairs are not supported', column)
    return Symbol(token)


class Reader(object):
    """One pass over a text; collects the complete data it contains."""

    def __init__(self, text):
        self.text = text
        self.pos = 0
        self.data = []
        # each open list: [closing bracket, column of the opening one, items];
        # a pending quote mark: [None, its column, None]
        self.stack = []

    def fail(self, message, pos=None):
        raise SexpError(message, (self.pos if pos is None else pos) + 1)

    def complete(self, value):
        """Adds a finished datum to the innermost open list, or to the result."""
        while self.stack and self.stack[-1][0] is None:   # close pending quote marks
            self.stack.pop()
            value = [Symbol('quote'), value]
        if self.stack:
            self.stack[-1][2].append(value)
        else:
            self.data.append(value)

    def open(self, closer, kind_column, items):
        if len(self.stack) >= MAX_DEPTH:
            self.fail('nesting deeper than %d levels' % MAX_DEPTH)
        self.stack.append([closer, kind_column, items])

    def read_string(self):
        start = self.pos
        text = self.text
        pos = self.pos + 1
        out = []
        while True:
            if pos >= len(text):
                self.fail('unterminated string', start)
            c = text[pos]
            if c == '"':
                self.pos = pos + 1
                return ''.join(out)
            if c == '\\':
                pos += 1
                if pos >= len(text):
                    self.fail('unterminated string', start)
                e = text[pos]
                if e in STRING_ESCAPES:
                    out.append(STRING_ESCAPES[e])
                    pos += 1
                elif e in 'xuU':
                    width = {'x': 2, 'u': 4, 'U': 8}[e]
                    m = re.compile('[0-9a-fA-F]{1,%d}' % width).match(text, pos + 1)
                    if not m:
                        self.fail('\\%s must be followed by hexadecimal digits' % e, pos - 1)
                    code = int(m.group(0), 16)
                    if code > 0x10FFFF:
                        self.fail('character code out of range in string', pos - 1)
                    out.append(chr(code))
                    pos = m.end()
                elif e in '01234567':
                    m = re.compile('[0-7]{1,3}').match(text, pos)
                    out.append(chr(int(m.group(0), 8)))
                    pos = m.end()
                elif e == '\n':
                    pos += 1
                else:
                    self.fail('unknown escape \\%s in string' % e, pos - 1)
            else:
                out.append(c)
                pos += 1

    def read_token(self):
        """A bare token up to the next delimiter; |...| parts are verbatim."""
        text = self.text
        start = pos = self.pos
        parts = []
        verbatim = False
        while pos < len(text):
            c = text[pos]
            if c == '|':
                verbatim = True
                bar = pos
                end = text.find('|', pos + 1)
                if end < 0:
                    self.fail("unterminated |symbol|", bar)
                parts.append(text[pos + 1:end])
                pos = end + 1
            elif c in DELIMITERS:
                break
            elif c == '`' or c == ',':
                self.fail('unsupported syntax: %s (quasiquotation)' % c, pos)
            elif ord(c) < 32 or c == '\x7f':
                self.fail('control character %r in text' % c, pos)
            else:
                parts.append(c)
                pos += 1
        self.pos = pos
        token = ''.join(parts)
        if verbatim:
            return Symbol(token)
        return parse_atom(token, start + 1)

    def run(self):
        text = self.text
        while self.pos < len(text):
            c = text[self.pos]
            if c in ' \t\r\n\f\v':
                self.pos += 1
            elif c == ';':
                end = text.find('\n', self.pos)
                self.pos = len(text) if end < 0 else end + 1
            elif c in '([':
                self.open(CLOSERS[c], self.pos + 1, [])
                self.pos += 1
            elif c in ')]':
                if not self.stack or self.stack[-1][0] is None:
                    if self.stack:
                        self.fail("a quote mark (') with no datum after it", self.stack[-1][1] - 1)
                    self.fail('unexpected %s' % c)
                closer, column, items = self.stack[-1]
                if c != closer:
                    self.fail('%s closes the list opened with %s at column %d'
                              % (c, '(' if closer == ')' else '[', column))
                self.stack.pop()
                self.pos += 1
                self.complete(items)
            elif c == "'":
                self.open(None, self.pos + 1, None)
                self.pos += 1
            elif c == '"':
                self.complete(self.read_string())
            else:
                self.complete(self.read_token())
        if self.stack:
            closer, column, _ = self.stack[-1]
            if closer is None:
                self.fail("a quote mark (') with no datum after it", column - 1)
            self.fail('missing %s for the list opened at column %d' % (closer, column), column - 1)
        return self.data


def read_all(text):
    """Every datum in `text`, in order."""
    return Reader(text).run()


def read_datum(text):
    """The one datum in `text` (comments and blanks aside)."""
    data = read_all(text)
    if not data:
        raise SexpError('no datum', 1)
    if len(data) > 1:
        raise SexpError('more than one datum (%s is extra)' % write_datum(data[1]), 1)
    return data[0]


def needs_bars(name):
    """True when a symbol's name would not read back as that symbol."""
    if name == '' or any(c in DELIMITERS or c in '|`,' or ord(c) < 32 for c in name):
        return True
    try:
        return not isinstance(parse_atom(name, 1), Symbol)
    except SexpError:
        return True


def write_string(s):
    out = ['"']
    for c in s:
        if c == '"' or c == '\\':
            out.append('\\' + c)
        elif c == '\n':
            out.append('\\n')
        elif c == '\t':
            out.append('\\t')
        elif c == '\r':
            out.append('\\r')
        elif ord(c) < 32 or c == '\x7f':
            out.append('\\u%04x' % ord(c))
        else:
            out.append(c)
    out.append('"')
    return ''.join(out)


def write_atom(x):
    if isinstance(x, Symbol):
        if needs_bars(x):
            if '|' in x:
                raise ValueError('cannot write a symbol containing |: %r' % str(x))
            return '|%s|' % x
        return str(x)
    if isinstance(x, str):
        return write_string(x)
    if isinstance(x, bool):
        return '#t' if x else '#f'
    if isinstance(x, int):
        return str(x)
    if isinstance(x, float):
        if math.isnan(x):
            return '+nan.0'
        if math.isinf(x):
            return '+inf.0' if x > 0 else '-inf.0'
        return repr(x)
    if isinstance(x, Fraction):
        return str(x) if x.denominator != 1 else str(x.numerator)
    raise TypeError('cannot write %r as Scheme data' % (x,))


def write_datum(x):
    """The text of `x` as Racket's `write` would print it (lists and tuples as lists)."""
    out = []
    stack = [iter([x])]
    first = [True]
    while stack:
        try:
            item = next(stack[-1])
        except StopIteration:
            stack.pop()
            first.pop()
            if stack:
                out.append(')')
            continue
        if not first[-1]:
            out.append(' ')
        first[-1] = False
        if isinstance(item, (list, tuple)):
            if len(stack) > MAX_DEPTH:
                raise ValueError('data nested deeper than %d levels' % MAX_DEPTH)
            out.append('(')
            stack.append(iter(item))
            first.append(True)
        else:
            out.append(write_atom(item))
    return ''.join(out)
