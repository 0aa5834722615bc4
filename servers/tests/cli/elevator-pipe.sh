#!/bin/bash
# elevator-pipe.sh ERGO ELEVATOR-SERVER SOURCE-DIR — elevator-server without a terminal:
# the plans of the basic elevator, piped from ergo, give one line per completed action.
ERGO=$1 ELEV=$2 SRC=$3
. "$(dirname "$0")/lib.sh"

"$ERGO" -f "$SRC/examples/basic-elevator.scm" -m | "$ELEV" >"$TMP/out" 2>"$TMP/err"
status=$?
cat >"$TMP/want" <<'END'
(down 3): the car is at floor 3; buttons on: 3 5
(turnoff 3): button 3 is off; buttons on: 5
(up 5): the car is at floor 5; buttons on: 5
(turnoff 5): button 5 is off; buttons on: none
(down 1): the car is at floor 1; buttons on: none
END
check "ergo's plan for the basic elevator, piped: exit 0" [ "$status" = 0 ]
check "ergo's plan for the basic elevator, piped: the five completion lines" diff "$TMP/want" "$TMP/out"
check "the log names the start state" grep -q "the car is at floor 7; buttons on: 3 5" "$TMP/err"

# The book's own example of Section 6.1.
echo "((up 10) (down 2))" | "$ELEV" >"$TMP/out" 2>/dev/null
printf '%s\n' "(up 10): the car is at floor 10; buttons on: 3 5" \
  "(down 2): the car is at floor 2; buttons on: 3 5" >"$TMP/want"
check "the book's ((up 10) (down 2))" diff "$TMP/want" "$TMP/out"

# Actions one per line, and the options for the start.
printf '(down 1)\n(turnoff 1)\n(up 4)\n' | "$ELEV" --floors 4 --floor 2 --buttons 1,4 >"$TMP/out" 2>/dev/null
printf '%s\n' "(down 1): the car is at floor 1; buttons on: 1 4" \
  "(turnoff 1): button 1 is off; buttons on: 4" \
  "(up 4): the car is at floor 4; buttons on: 4" >"$TMP/want"
check "actions one per line, with --floors --floor --buttons" diff "$TMP/want" "$TMP/out"

# A list is read up to its closing parenthesis: what follows is not read.
printf '((up 9))\n(this is never read\n' | "$ELEV" >"$TMP/out" 2>"$TMP/err"
check "after a whole list, the rest of the input is not read" [ "$?" = 0 ]
check "... and the list's action is done" grep -qx "(up 9): the car is at floor 9; buttons on: 3 5" "$TMP/out"

# The other plans of the same program, through ergo-do's count of them: every
# plan ergo finds is legal for the server.
"$ERGO" -f "$SRC/examples/basic-elevator.scm" -e "(ergo-do #:mode 'first (:begin (:act (up 9)) (:act (down 4))))" \
  | "$ELEV" >"$TMP/out" 2>/dev/null
check "another plan printed by ergo -e" [ "$(wc -l <"$TMP/out")" = 2 ]

# No input at all: a warning, not an error.
"$ELEV" </dev/null >"$TMP/out" 2>"$TMP/err"
check "empty input: exit 0" [ "$?" = 0 ]
check "empty input: a warning" grep -q "no actions on standard input" "$TMP/err"
finish
