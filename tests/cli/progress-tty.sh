#!/bin/bash
# progress-tty.sh — the progress line of long searches in a real terminal (tmux): ergo-do,
# ergo-simplan, ergo-genplan and ergo-gendo each draw "[who: N steps, depth D, ... steps/s, T s]"
# on standard error once they have run for a second, erase it when they end, and print exactly
# what they print without it when standard error is not a terminal.
#
#   tests/cli/progress-tty.sh path/to/ergo path/to/examples
set -u
ergo=$1
examples=$2
command -v tmux >/dev/null || { echo "FAIL: tmux is not installed (tests/setup.sh installs it)"; exit 1; }
tmp=$(mktemp -d)
tm() { tmux -S "$tmp/tmux.sock" "$@"; }
trap 'tm kill-server 2>/dev/null; rm -rf "$tmp"' EXIT
source "$(dirname "$0")/checks.sh"
cp "$(dirname "$0")/walk.scm" "$tmp/walk.scm"   # (docs/guide.md shows it)
cd "$tmp" || exit 1

cat > known-walk.scm <<'SCM'
(define-states ((start '(0))) x start)
(define-action inc! x (+ x 1))
(define-action dec! x (- x 1))
(define (walk n) (:begin (:star (:choose (:act dec!) (:act inc!))) (:test (known? (= x n)))))
SCM

# run_in_terminal NAME COMMAND: runs COMMAND in a terminal of its own, everything it writes
# to the terminal logged in NAME.log, the screen at its end in NAME.screen
run_in_terminal() {
  local name=$1 cmd=$2
  mkfifo "$name.gate"
  tm new-session -d -s "$name" -x 150 -y 20 "cat $name.gate >/dev/null; $cmd; echo EXIT=\$? >$name.status; sleep 600"
  tm pipe-pane -t "$name" -o "cat >$tmp/$name.log"
  echo go >"$name.gate"
  for _ in $(seq 600); do [ -s "$name.status" ] && break; sleep 0.1; done
  tm capture-pane -p -t "$name" >"$name.screen"
}

# progress NAME WHO COMMAND RESULT: the checks of one search
progress() {
  local name=$1 who=$2 cmd=$3 result=$4
  run_in_terminal "$name" "$ergo $cmd"
  check "$name: finished" "EXIT=0" "$(cat "$name.status" 2>/dev/null)"
  contains "$name: the progress line" "[$who: " "$(cat "$name.log")"
  local line
  line=$(tr '\033' '\n' <"$name.log" | grep -o "\[$who: [^]]*\]" | tail -1)
  if [[ "$line" =~ ^\[$who:\ [0-9,]+\ steps,\ depth\ [0-9]+,\ .*[0-9,]+\ steps/s,\ [0-9]+\ s\]$ ]]; then
    echo "ok   $name: steps, depth, rate and time ($line)"; count=$((count + 1))
  else
    check "$name: steps, depth, rate and time" "[$who: N steps, depth D, ..., R steps/s, T s]" "$line"
  fi
  if grep -qF "steps/s" "$name.screen"; then
    check "$name: the line erased at the end" "" "$(cat "$name.screen")"
  else
    echo "ok   $name: the line erased at the end"; count=$((count + 1))
  fi
  contains "$name: the result on the screen" "$result" "$(cat "$name.screen")"
  # not a terminal: not a byte more on standard error than without the line
  sh -c "$ergo $cmd" >"$name.out" 2>"$name.err"
  if grep -qF "steps/s" "$name.err"; then
    check "$name: nothing when standard error is a file" "" "$(cat "$name.err")"
  else
    echo "ok   $name: nothing when standard error is a file"; count=$((count + 1))
  fi
}

# (each search takes two seconds or so)
progress do ergo-do "-f walk.scm -e '(length (ergo-do (walk 24)))'" "24"
progress simplan ergo-simplan "-f walk.scm -e '(length (plan 24))'" "24"
progress gendo ergo-gendo "-f known-walk.scm -e '(length (ergo-gendo (walk 22) #:draw? #f))'" "22"
progress genplan ergo-genplan "-f $examples/striped.scm -e \"(ergo-genplan done? (list (take! 'A) (take! 'B)
  (put! 'A) (put! 'B) (put! 'C)) #:states 9 #:loop? #t #:loose? #f #:draw? #f)\"" "Considered"

# a short search draws nothing, on a terminal too
run_in_terminal short "$ergo -f walk.scm -e '(length (ergo-do (walk 3)))'"
check "a short search: the result" "3" "$(grep -v '^$' short.screen)"
if grep -qF "[ergo-do" short.log; then check "a short search draws no line" "" "$(cat short.log)"; fi

summary
