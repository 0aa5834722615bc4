#!/bin/bash
# repl-tty.sh — the interactive REPL in a real terminal (tmux), with the keys docs/guide.md
# lists: values and errors; Enter with open parentheses; history (Up, Ctrl-P, Ctrl-R);
# moving and deleting in the line (Left, Right, Ctrl-A, Ctrl-E, Ctrl-K); Ctrl-C breaking a
# runaway loop, the REPL carrying on after each; Ctrl-D leaving.
#
#   tests/cli/repl-tty.sh path/to/ergo
set -u
ergo=$1
command -v tmux >/dev/null || { echo "FAIL: tmux is not installed (tests/setup.sh installs it)"; exit 1; }
sock=ergo-repl-$$
session=repl
tm() { tmux -L "$sock" "$@"; }
trap 'tm kill-server 2>/dev/null' EXIT
tm new-session -d -s "$session" -x 100 -y 40 "$ergo -i"

screen() { tm capture-pane -p -t "$session"; }
screen_has() {  # screen_has TEXT [COUNT]: wait up to 10 s until TEXT is on COUNT lines (default 1)
  local want=${2:-1}
  for _ in $(seq 100); do
    [ "$(screen | grep -cF -- "$1")" -ge "$want" ] && return 0
    sleep 0.1
  done
  echo "FAIL: never saw $(printf '%q' "$1") $want time(s) on the screen:"; screen
  exit 1
}
keys() { tm send-keys -t "$session" "$@"; }

screen_has ">"
keys '(+ 1 2)' Enter;                        screen_has "3"
keys '(car 1)' Enter;                        screen_has "; car: contract violation"
# Enter with the parentheses still open reads more lines
keys '(list 1' Enter;                        sleep 0.2
keys '2 3)' Enter;                           screen_has "'(1 2 3)"
# Up recalls the last line; Ctrl-A and Ctrl-E move to the ends; Ctrl-K deletes to the end
keys '(+ 40 2)' Enter;                       screen_has "42"
keys Up Enter;                               screen_has "42" 2
keys '(* 6 7) junk' C-a Right Right Right Right Right Right Right C-k Enter
                                             screen_has "42" 3
sleep 0.2; if screen | grep -q 'junk: undefined'; then echo "FAIL: Ctrl-K did not delete"; screen; exit 1; fi
keys 'list 1 2)' C-a '(' C-e Enter;          screen_has "'(1 2)"
# Ctrl-P is Up; Ctrl-R searches the history backwards
keys C-p Enter;                              screen_has "'(1 2)" 2
keys C-r '40'; sleep 0.3; keys Enter;        screen_has "42" 4
# Ctrl-C interrupts an evaluation and the REPL goes on
keys '(let loop () (loop))' Enter;           sleep 0.5
keys C-c;                                    screen_has "; user break"
keys '(string-append "o" "k")' Enter;        screen_has '"ok"'
# Ctrl-D at an empty prompt leaves
keys C-d
for _ in $(seq 50); do tm has-session -t "$session" 2>/dev/null || break; sleep 0.1; done
if tm has-session -t "$session" 2>/dev/null; then echo "FAIL: Ctrl-D did not end the REPL"; screen; exit 1; fi
echo "ok: the terminal REPL and its keys"
