#!/bin/bash
# repl-tty.sh — the interactive REPL in a real terminal (tmux): the banner, values,
# errors, Ctrl-C at the prompt (harmless) and breaking a runaway loop, ,help,
# and the REPL carrying on after each.
#
#   tests/cli/repl-tty.sh path/to/ergo      (exit 77 = skipped: no tmux)
set -u
ergo=$1
command -v tmux >/dev/null || { echo "tmux not installed: skipped"; exit 77; }
sock=ergo-repl-$$
session=repl
tm() { tmux -L "$sock" "$@"; }
trap 'tm kill-server 2>/dev/null' EXIT
tm new-session -d -s "$session" -x 100 -y 30 "$ergo -i"

screen_has() {  # screen_has TEXT: wait up to 10 s for TEXT on the screen
  for _ in $(seq 100); do
    tm capture-pane -p -t "$session" | grep -qF -- "$1" && return 0
    sleep 0.1
  done
  echo "FAIL: never saw $(printf '%q' "$1") on the screen:"; tm capture-pane -p -t "$session"
  exit 1
}

screen_has "Welcome to ERGO"
screen_has ">"
# Ctrl-C at an empty prompt breaks nothing: the next line is evaluated
tm send-keys -t "$session" C-c;                             sleep 0.3
tm send-keys -t "$session" '(+ 40 2)' Enter;                screen_has "42"
if tm capture-pane -p -t "$session" | grep -qF "user break"; then
  echo "FAIL: Ctrl-C at the prompt broke the next evaluation:"; tm capture-pane -p -t "$session"; exit 1
fi
tm send-keys -t "$session" ',help' Enter;                   screen_has ",enter FILE"
tm send-keys -t "$session" '(+ 1 2)' Enter;                 screen_has "3"
tm send-keys -t "$session" '(let loop () (loop))' Enter;    sleep 0.5
tm send-keys -t "$session" C-c;                             screen_has "; user break"
tm send-keys -t "$session" '(car 1)' Enter;                 screen_has "; car: contract violation"
tm send-keys -t "$session" '(string-append "o" "k")' Enter; screen_has '"ok"'
tm send-keys -t "$session" C-d
for _ in $(seq 50); do tm has-session -t "$session" 2>/dev/null || break; sleep 0.1; done
if tm has-session -t "$session" 2>/dev/null; then echo "FAIL: the REPL did not end at end of file"; exit 1; fi
echo "ok: the terminal REPL"
