#!/bin/bash
# hostile-inputs.sh — what the command line does with hostile and careless input (docs/reliability.md).
#
#   tests/cli/hostile-inputs.sh path/to/ergo
#
# Each check runs ergo on one such input and asserts what it gets: an error
# with a message and status 1, never a signal, a hang or silence.
set -u
ergo=$(realpath "$1")
tmp=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null; rm -rf "$tmp"' EXIT
failures=0
cd "$tmp" || exit 1

check() {  # check NAME EXPECTED ACTUAL
  if [ "$2" == "$3" ]; then echo "ok   $1"; else
    echo "FAIL $1"; echo "  expected: $(printf '%q' "$2")"; echo "  actual:   $(printf '%q' "$3")"
    failures=$((failures + 1)); fi
}
contains() {  # contains NAME NEEDLE HAYSTACK
  if [[ "$3" == *"$2"* ]]; then echo "ok   $1"; else
    echo "FAIL $1: $(printf '%q' "$2") not in $(printf '%q' "${3:0:400}")"; failures=$((failures + 1)); fi
}

# --- NUL bytes ------------------------------------------------------------------
# As in Racket, a NUL byte is a symbol constituent; the error names it.
printf '(display 1)\0(display 2)\n' > nul.scm
out=$(timeout 20 "$ergo" -f nul.scm 2>err); rc=$?
check "NUL between forms: the output before it" "1" "$out"
check "NUL between forms: status 1" "1" "$rc"
check "NUL between forms: the message says the NUL symbol is undefined" \
  "@: undefined;" "$(tr '\0' '@' < err | head -1)"
timeout 20 "$ergo" -e '(error (string->symbol "a\u0000b") "x\u0000y")' 2>err
check "a message with NUL characters is written whole" "a@b: x@y" "$(tr '\0' '@' < err | head -1)"

# --- UTF-8 in source text -------------------------------------------------------------
# Overlong forms and encoded surrogates are not characters: each byte is U+FFFD (racket -e agrees).
printf '(write (map char->integer (string->list (symbol->string (quote a\xc0\xafb)))))' > overlong.scm
check "an overlong / in a symbol is two U+FFFD" "(97 65533 65533 98)" "$(timeout 20 "$ergo" -f overlong.scm)"
printf '(write (map char->integer (string->list "\xed\xa0\x80")))' > surrogate.scm
check "an encoded surrogate in a string is three U+FFFD" "(65533 65533 65533)" "$(timeout 20 "$ergo" -f surrogate.scm)"

# --- exit statuses: Racket's ------------------------------------------------------
for pair in "-1 0" "0 0" "5 5" "255 255" "256 0" "#f 0" "#t 0" "'a 0" "2.0 0" "(void) 0"; do
  set -- $pair
  timeout 20 "$ergo" -e "(exit $1)"; check "(exit $1) gives status $2" "$2" "$?"
done
timeout 20 "$ergo" -e '(exit)'; check "(exit) gives status 0" "0" "$?"

# --- runaway macros ---------------------------------------------------------------------
out=$(timeout 60 "$ergo" -e '(define-syntax-rule (m x) (m (x x))) (m 1)' 2>&1); rc=$?
check "a doubling macro: status 1" "1" "$rc"
contains "a doubling macro: the depth error" "m: macro expansion too deep" "$out"
printf '(define-syntax-rule (spin) (spin))\n\n(spin)\n' > spin.scm
out=$(timeout 60 "$ergo" -f spin.scm 2>&1)
contains "a self-looping macro: the error names the file and line" "spin.scm:3:0: spin: macro expansion too deep" "$out"
# An expansion whose every step doubles real work is broken by Ctrl-C.
timeout --preserve-status -s INT 2 "$ergo" -e '(define-syntax-rule (m x ...) (m x ... x ...)) (m 1)' 2>err; rc=$?
check "Ctrl-C breaks a long expansion: status 1" "1" "$rc"
contains "Ctrl-C breaks a long expansion: user break" "user break" "$(cat err)"
# An ERGO loop that never enters the VM (a leaf condition, no steps) is broken by Ctrl-C.
timeout --preserve-status -s INT 2 "$ergo" -e '(ergo-do (:while #t :nil))' 2>err; rc=$?
check "Ctrl-C breaks an ERGO loop: status 1" "1" "$rc"
contains "Ctrl-C breaks an ERGO loop: user break" "user break" "$(cat err)"

# --- errors name where they happen ------------------------------------------------------------
printf '(define (main)\n  (ergo-do 5))\n' > not-program.scm
check "ergo-do given a non-program: the error names the call" \
  "not-program.scm:2:2: Argument to ergo-do is not an ERGO program" "$(timeout 20 "$ergo" -f not-program.scm -m 2>&1)"
printf '(define k #f)\n(sort (list 3 2 1) (lambda (a b) (call/cc (lambda (c) (set! k c))) (< a b)))\n(k 1)\n' > barrier.scm
check "a continuation barrier: the error names the call" \
  "barrier.scm:3:0: continuation application: attempt to cross a continuation barrier" \
  "$(timeout 20 "$ergo" -f barrier.scm 2>&1)"

# --- cyclic code ------------------------------------------------------------------------
printf '(display 1)\n#0=(display . #0#)\n' > cyclic.scm
out=$(timeout 20 "$ergo" -f cyclic.scm 2>&1); rc=$?
check "code that contains itself: status 1, not a hang" "1" "$rc"
contains "... a syntax error naming the file and line" "cyclic.scm:2:3: display: cyclic code" "$out"

# --- deep nesting ----------------------------------------------------------------------
python3 -c "import sys; sys.stdout.write('(' * 10**7)" > open.scm
out=$(timeout 120 "$ergo" -f open.scm 2>&1); rc=$?
check "10^7 unclosed ( from a file: status 1, not a signal" "1" "$rc"
contains "10^7 unclosed ( from a file: a read error naming the file" "open.scm:1:9999999: read: expected a \`)\` to close \`(\`" "$out"
python3 -c "import sys; sys.stdout.write('(' * 10**7 + ')' * 10**7)" > balanced.scm
out=$(timeout 120 "$ergo" -f balanced.scm 2>&1); rc=$?
check "10^7 nested () from a file: status 1, not a signal" "1" "$rc"
contains "10^7 nested () from a file: an error naming the file" "balanced.scm:1:4095: compile: expression nested too deeply" "$out"
python3 -c "import sys; n = 10**6; sys.stdout.write('(' * n + 'car' + ')' * n)" > app.scm
out=$(timeout 120 "$ergo" -f app.scm 2>&1); rc=$?
check "a 10^6-deep application: status 1" "1" "$rc"
contains "a 10^6-deep application: the error has a location" "app.scm:1:" "$out"
printf "(define x '%s%s)\n(display (length x))\n" "$(python3 -c "print('(' * 10**6, end='')")" \
  "$(python3 -c "print(')' * 10**6, end='')")" > data.scm
check "10^6-deep quoted data is fine" "1" "$(timeout 120 "$ergo" -f data.scm 2>&1)"

python3 -c "import sys; sys.stdout.write(\"'\" * (10**7 + 1))" > quotes.scm
out=$(timeout 120 "$ergo" -f quotes.scm 2>&1); rc=$?
check "10^7 + 1 quote marks in a file: status 1" "1" "$rc"
contains "... a read error at the mark too deep" "quotes.scm:1:10000000: read: nesting too deep: more than 10000000 levels" "$out"

# --- 10^7 ( from a TCP peer, to an online interface --------------------------------------
cat > peer.scm <<'SCM'
(define-fluents n 0)
(define-action (tick! k) n k)
(define (main port)
  (define in (car (open-tcp-client (string->number port) "127.0.0.1")))
  (define-interface 'in (lambda () (read in)))
  (ergo-do #:mode 'online (:while (= n 0) (:wait))))
SCM
python3 - > peer.port 2>peer.log <<'PY' &
import socket, sys
s = socket.socket()
s.bind(("127.0.0.1", 0)); s.listen(1)
print(s.getsockname()[1], flush=True)
c, _ = s.accept()
try:
    c.sendall(b"(" * 10**7)
    c.recv(1)
except OSError:
    pass
PY
for i in $(seq 200); do [ -s peer.port ] && break; sleep 0.05; done
out=$(timeout 120 "$ergo" -f peer.scm -m "$(cat peer.port)" 2>&1); rc=$?
check "10^7 ( from a TCP peer: status 1, not a signal" "1" "$rc"
contains "... the interface fails with the peer's read bound" "read: nesting too deep: more than 1000 levels" "$out"
kill %% 2>/dev/null

if [ $failures -ne 0 ]; then echo "$failures failed"; exit 1; fi
echo "all passed"
