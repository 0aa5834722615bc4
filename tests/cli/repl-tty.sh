#!/bin/bash
# repl-tty.sh — the interactive REPL in a real terminal (tmux): the banner, values, errors,
# Ctrl-C at the prompt (harmless) and breaking a runaway loop, ,help, the REPL carrying on
# after each; and the keys docs/guide.md lists: Enter with open parentheses, history (Up,
# Ctrl-P, Ctrl-R), moving and deleting in the line (Right, Ctrl-A, Ctrl-E, Ctrl-K), Ctrl-D.
#
#   tests/cli/repl-tty.sh path/to/ergo
set -u
ergo=$1
command -v tmux >/dev/null || { echo "FAIL: tmux is not installed (tests/setup.sh installs it)"; exit 1; }
sock=ergo-repl-$$
session=repl
tm() { tmux -L "$sock" "$@"; }
trap 'tm kill-server 2>/dev/null' EXIT
tm new-session -d -s "$session" -x 100 -y 30 "$ergo -i"

screen() { tm capture-pane -p -S - -t "$session"; }   # the scrollback too
count_of() { screen | grep -cF -- "$1"; }
screen_has() {  # screen_has TEXT [COUNT]: wait up to 10 s until TEXT is on COUNT lines (default 1)
  local want=${2:-1}
  for _ in $(seq 100); do
    [ "$(count_of "$1")" -ge "$want" ] && return 0
    sleep 0.1
  done
  echo "FAIL: never saw $(printf '%q' "$1") $want time(s) on the screen:"; screen
  exit 1
}
keys() { tm send-keys -t "$session" "$@"; }
shows() {  # shows TEXT KEYS...: type the keys, then wait for TEXT on one more line than before
  local text=$1 before
  shift
  before=$(count_of "$text")
  keys "$@"
  screen_has "$text" $((before + 1))
}

screen_has "Welcome to ERGO"
screen_has ">"
# Ctrl-C at an empty prompt breaks nothing: the next line is evaluated
keys C-c;                                      sleep 0.3
shows "42" '(+ 40 2)' Enter
if screen | grep -qF "user break"; then
  echo "FAIL: Ctrl-C at the prompt broke the next evaluation:"; screen; exit 1
fi
shows ",enter FILE" ',help' Enter
shows "3" '(+ 1 2)' Enter
# Ctrl-C interrupts an evaluation and the REPL goes on
keys '(let loop () (loop))' Enter;             sleep 0.5
shows "; user break" C-c
shows "; car: contract violation" '(car 1)' Enter
shows '"ok"' '(string-append "o" "k")' Enter
# Enter with the parentheses still open reads more lines
keys '(list 1' Enter;                          sleep 0.2
shows "'(1 2 3)" '2 3)' Enter
# Up recalls the last line; Ctrl-A and Ctrl-E move to the ends; Ctrl-K deletes to the end
shows "42" '(+ 40 2)' Enter
shows "42" Up Enter
shows "42" '(* 6 7) junk' C-a Right Right Right Right Right Right Right C-k Enter
sleep 0.2; if screen | grep -q 'junk: undefined'; then echo "FAIL: Ctrl-K did not delete"; screen; exit 1; fi
shows "'(1 2)" 'list 1 2)' C-a '(' C-e Enter
# Ctrl-P is Up; Ctrl-R searches the history backwards
shows "'(1 2)" C-p Enter
keys C-r '40';                                 sleep 0.3
shows "42" Enter
# Ctrl-D at an empty prompt leaves
keys C-d
for _ in $(seq 50); do tm has-session -t "$session" 2>/dev/null || break; sleep 0.1; done
if tm has-session -t "$session" 2>/dev/null; then echo "FAIL: Ctrl-D did not end the REPL"; screen; exit 1; fi
echo "ok: the terminal REPL and its keys"
