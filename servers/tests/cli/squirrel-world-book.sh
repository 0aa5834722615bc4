#!/bin/bash
# squirrel-world-book.sh ERGO SERVER SOURCE-DIR — the book's own systematic squirrel
# (Projects/Squirrels/systematic-main.scm of the conformance corpus, unchanged: its bridge
# uses port 8123) against the Squirrel World: it gathers and eats acorns, and it acts as
# projects/squirrels/systematic-main.scm does, action for action (the actions clock makes
# both games independent of timing). Fails, saying why, when the corpus is not there.
ERGO=$(realpath "$1") SERVER=$(realpath "$2") SRC=$(realpath "$3")
. "$(dirname "$0")/lib.sh"
CORPUS=$(corpus_dir "$SRC")
[ -n "$CORPUS" ] || cannot_run "the book's programs (the conformance corpus) are not there"
port_free 8123 || cannot_run "port 8123, which the book's bridge uses, is taken by another process"

# play NAME PROGRAM: one game of seed 87 on port 8123, each action traced in $TMP/NAME.log.
play() {
  start_server "$1" "$SERVER" 8123 --seed 87 --clock actions --idle 60 --pace 32 --time-limit 3300 --view none --trace ||
    return 1
  (cd "$TMP" && timeout 60 "$ERGO" -f "$2" -m >"$TMP/$1.ergo.out" 2>"$TMP/$1.ergo.err")
  if wait_until 20 gone "$PID"; then wait "$PID"; STATUS=$?; else STATUS=timeout; fi
}

play book "$CORPUS/book/Projects/Squirrels/systematic-main.scm" || exit 1
check "the game ends: status 0" [ "$STATUS" = 0 ]
check "the book's bridge stops the program when the world closes" \
  grep -q "No response from Squirrel World" "$TMP/book.ergo.err"
check "the book's squirrel picks the acorns on its way and eats one" \
  bash -c "grep -q 'Nutty picks an acorn at (0 28)' '$TMP/book.log' && grep -q 'Nutty eats an acorn' '$TMP/book.log'"
check "the result line has it playing at the time limit, one acorn eaten" \
  grep -qF '(squirrel-world (seed 87) (time 3300) (end time) (winner #f) (squirrels (Nutty playing (acorns 1) (eaten 1) (energy 2400) (actions 90))' "$TMP/book.out"

play ours "$SRC/projects/squirrels/systematic-main.scm" || exit 1
check "projects/squirrels' systematic squirrel: the same game" diff "$TMP/book.out" "$TMP/ours.out"
traced() { sed -n 's/^squirrel-world: \([0-9]* Nutty: .*\)/\1/p' "$TMP/$1.log"; }
check "... the same actions, at the same times, with the same answers ($(traced book | wc -l))" \
  diff <(traced book) <(traced ours)
finish
