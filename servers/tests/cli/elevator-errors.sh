#!/bin/bash
# elevator-errors.sh ELEVATOR-SERVER — elevator-server refuses bad input and bad options
# clearly: a message on stderr naming the place, a nonzero exit, and no crash.
ELEV=$1
. "$(dirname "$0")/lib.sh"

# refuses INPUT STATUS MESSAGE [OPTIONS...]: the input gives the exit status and
# a message on stderr containing MESSAGE.
refuses() {
  local input=$1 want=$2 message=$3; shift 3
  printf '%s' "$input" | "$ELEV" "$@" >"$TMP/out" 2>"$TMP/err"
  local status=$?
  if [ "$status" = "$want" ] && grep -qF -- "$message" "$TMP/err"; then
    pass "refuses $(printf '%q' "$input") $*"
  else
    fail "refuses $(printf '%q' "$input") $*: status $status, stderr: $(cat "$TMP/err")"
  fi
}

refuses '(unbalanced' 1 'stdin:1:1: unbalanced parentheses: the list opened here is never closed'
refuses '((up 10) (down 2)' 1 'stdin:1:1: unbalanced parentheses'
refuses '42' 1 'stdin:1:1: 42 is not an action'
refuses '((up 3))' 1 'stdin:1:2: action 1, (up 3): the car is then at floor 7, and up needs a floor above it'
refuses '((down 3) (down 5))' 1 'stdin:1:11: action 2, (down 5): the car is then at floor 3'
refuses '((up 11))' 1 '(up 11): there is no floor 11 (the floors are 1 to 10)'
refuses '((fly 3))' 1 '(fly 3) is not an elevator action'
refuses '((up two))' 1 '(up two): the floor must be an integer, not two'
refuses '(up 8) )' 1 "stdin:1:8: unexpected ')' with no list open"
refuses '#f' 1 '#f is not a list of actions (did the ERGO program find no execution?)'
refuses '(up 8] ' 1 "']' closes the list opened at 1:1"
refuses '"never closed' 1 'a string that is never closed'
refuses $'(up \x01)' 1 'unexpected control character 0x01'

# Actions before the bad one are done and printed; the bad one stops the run.
printf '(up 8)\n(up 2)\n' | "$ELEV" >"$TMP/out" 2>"$TMP/err"
check "the actions before an illegal one are done" [ "$(cat "$TMP/out")" = "(up 8): the car is at floor 8; buttons on: 3 5" ]
check "... and the illegal one is refused on its line" grep -q 'stdin:2:1: action 2, (up 2)' "$TMP/err"

# A megabyte of one unfinished datum: refused with a bound, no hang.
{ printf '('; head -c 1100000 /dev/zero | tr '\0' 'x'; } | "$ELEV" >"$TMP/out" 2>"$TMP/err"
check "a datum of over a megabyte is refused" [ "$?" = 1 ]
check "... saying so" grep -q 'a datum longer than 1048576 bytes' "$TMP/err"

# Usage errors: status 2 and the usage line.
refuses '' 2 '--floors must be between 2 and 99, not 1' --floors 1
refuses '' 2 '--speed must be a number, not '"'"'fast'"'" --speed fast
refuses '' 2 'unknown option --bogus' --bogus
refuses '' 2 'usage: elevator-server [options]' --bogus
refuses '' 2 '--buttons lists 3 twice' --buttons 3,3
refuses '' 2 'the car cannot start on floor 7: the floors are 1 to 5' --floors 5
refuses '' 2 '--floor needs a value' --floor
refuses '' 2 "unexpected argument 'extra'" extra
"$ELEV" --help >"$TMP/out" 2>&1
check "--help prints the options and exits 0" grep -q -- '--exit-when-done' "$TMP/out"
finish
