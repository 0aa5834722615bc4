# test_sexp.py -- the s-expression reader and writer of the EV3 managers (sexp.py).
from fractions import Fraction
import math

import pytest

from sexp import Symbol, SexpError, read_datum, read_all, write_datum, MAX_DEPTH


@pytest.mark.parametrize('text, value', [
    ('req_sensor!', Symbol('req_sensor!')),
    ('(run_motor! 500)', [Symbol('run_motor!'), 500]),
    ('(turn! left)', [Symbol('turn!'), Symbol('left')]),
    ('(leave-location!)', [Symbol('leave-location!')]),
    ('(x -7 +3 2.5 -0.25 .5 1e3 2E-2 6.)', [Symbol('x'), -7, 3, 2.5, -0.25, 0.5, 1000.0, 0.02, 6.0]),
    ('(r 3/2 -4/6 6/3)', [Symbol('r'), Fraction(3, 2), Fraction(-2, 3), 2]),
    ('(b #t #f #true #false)', [Symbol('b'), True, False, True, False]),
    ('(s "two words" "q\\"uote" "back\\\\slash" "nl\\n" "\\x41\\u00e9")',
     [Symbol('s'), 'two words', 'q"uote', 'back\\slash', 'nl\n', 'A\u00e9']),
    ('(nest (a (b [c])) ())', [Symbol('nest'), [Symbol('a'), [Symbol('b'), [Symbol('c')]]], []]),
    ("(q 'x '(1 2))", [Symbol('q'), [Symbol('quote'), Symbol('x')],
                       [Symbol('quote'), [1, 2]]]),
    ('(sym - + ... 1+ a.b |two words| Caps)',
     [Symbol('sym'), Symbol('-'), Symbol('+'), Symbol('...'), Symbol('1+'), Symbol('a.b'),
      Symbol('two words'), Symbol('Caps')]),
    ('  (a ; a comment\n b)  ', [Symbol('a'), Symbol('b')]),
])
def test_reads_atoms_strings_and_nested_lists(text, value):
    datum = read_datum(text)
    assert datum == value
    assert type(datum) == type(value)


def test_symbols_compare_equal_to_strings_but_are_symbols():
    d = read_datum('(turn! left)')
    assert d[1] == 'left' and isinstance(d[1], Symbol)
    assert not isinstance(read_datum('"left"'), Symbol)


def test_special_floats():
    inf, ninf, nan = read_datum('(+inf.0 -inf.0 +nan.0)')
    assert inf == math.inf and ninf == -math.inf and math.isnan(nan)


@pytest.mark.parametrize('text, message, column', [
    ('(turn! left', 'missing ) for the list opened at column 1', 1),
    ('(a (b c)', 'missing ) for the list opened at column 1', 1),
    ('turn!)', 'unexpected )', 6),
    ('(a]', '] closes the list opened with ( at column 1', 3),
    ('"open', 'unterminated string', 1),
    ('(a "b\\q")', 'unknown escape \\q in string', 6),
    ('(a . b)', 'dotted pairs are not supported', 4),
    ('#\\a', 'unsupported #-syntax', 1),
    ('(a `b)', 'quasiquotation', 4),
    ("(a ')", "quote mark (') with no datum", 4),
    ('(x 4/0)', 'division by zero', 4),
    ('(a) (b)', 'more than one datum ((b) is extra)', 1),
    ('   ', 'no datum', 1),
    ('; only a comment', 'no datum', 1),
    ('(a \x01)', 'control character', 4),
    ('|open', 'unterminated |symbol|', 1),
])
def test_malformed_text_is_an_error_naming_the_column(text, message, column):
    with pytest.raises(SexpError) as e:
        read_datum(text)
    assert message in e.value.message
    assert e.value.column == column
    assert str(e.value).startswith('column %d: ' % column)


def test_nesting_is_bounded_without_recursion():
    deep_ok = '(' * MAX_DEPTH + ')' * MAX_DEPTH
    assert read_datum(deep_ok) is not None
    with pytest.raises(SexpError) as e:
        read_datum('(' * (MAX_DEPTH + 1) + ')' * (MAX_DEPTH + 1))
    assert 'nesting deeper than' in e.value.message
    with pytest.raises(SexpError):            # a million open brackets: an error, not a crash
        read_datum('(' * 10 ** 6)


def test_read_all_returns_every_datum():
    assert read_all('a (b 1) "c" ; done') == [Symbol('a'), [Symbol('b'), 1], 'c']
    assert read_all('') == []


@pytest.mark.parametrize('value, text', [
    ([Symbol('reply_sensor!'), 42], '(reply_sensor! 42)'),
    (Symbol('arrive-at-location!'), 'arrive-at-location!'),
    ([Symbol('a'), 'two words', 'q"\\', '\n\t\x01'], '(a "two words" "q\\"\\\\" "\\n\\t\\u0001")'),
    ([Symbol('n'), 2.5, -3, Fraction(3, 2), 1e-05, True, False],
     '(n 2.5 -3 3/2 1e-05 #t #f)'),
    ([Symbol('f'), math.inf, -math.inf, math.nan], '(f +inf.0 -inf.0 +nan.0)'),
    ([Symbol('l'), [], [1, [2, (3,)]]], '(l () (1 (2 (3))))'),
    ([Symbol('two words'), Symbol('42'), Symbol('')], '(|two words| |42| ||)'),
])
def test_writes_what_racket_reads(value, text):
    assert write_datum(value) == text


@pytest.mark.parametrize('text', [
    '(turn! around)', '(x "s p a c e" 1.5 -2 3/4 #t #f (n (m)) ())', '|odd sym|', '(a |b c| |1|)',
])
def test_write_then_read_gives_the_same_datum(text):
    datum = read_datum(text)
    assert read_datum(write_datum(datum)) == datum


def test_writing_what_is_not_data_is_a_type_error():
    with pytest.raises(TypeError):
        write_datum([Symbol('a'), None])
    with pytest.raises(TypeError):
        write_datum({'a': 1})


def test_the_writer_bounds_nesting_too():
    deep = []
    for _ in range(MAX_DEPTH + 5):
        deep = [deep]
    with pytest.raises(ValueError):
        write_datum(deep)
