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

if [ $failures -ne 0 ]; then echo "$failures failed"; exit 1; fi
echo "all passed"
