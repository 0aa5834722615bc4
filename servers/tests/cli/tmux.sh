# tmux.sh — helpers for the tests that run a program in a real terminal (tmux); sourced
# after lib.sh. The terminal's server lives in $TMP and is killed at the end.
SOCK="$TMP/tmux.0.sock"
TERMINALS=0
tm() { tmux -S "$SOCK" "$@"; }
trap 'tm kill-server 2>/dev/null; cleanup' EXIT

# new_terminal: ends the terminal's server and moves on to a new socket for the next one.
# (kill-server does not wait for the server to exit: a new session on the same socket may
# reach the old server while it goes, and fail with "server exited unexpectedly".)
new_terminal() {
  tm kill-server 2>/dev/null
  TERMINALS=$((TERMINALS + 1))
  SOCK="$TMP/tmux.$TERMINALS.sock"
}

# shows TEXT: the terminal shows TEXT now (the screen is kept in $TMP/screen).
shows() { tm capture-pane -p -t 0 >"$TMP/screen" 2>/dev/null && grep -qF -- "$1" "$TMP/screen"; }

# screen_has TEXT: waits (at most 15 s) until the terminal shows TEXT.
screen_has() {
  wait_until 15 shows "$1" && return 0
  echo "the screen never showed '$1'; it shows:"; cat "$TMP/screen"
  return 1
}

# wait_status SECONDS: waits (at most SECONDS) for $TMP/status (EXIT=N) to be written.
wait_status() { wait_until "$1" test -s "$TMP/status"; }

# shows_match REGEX, screen_matches REGEX: as shows and screen_has, for an
# extended regular expression.
shows_match() { tm capture-pane -p -t 0 >"$TMP/screen" 2>/dev/null && grep -qE -- "$1" "$TMP/screen"; }
screen_matches() {
  wait_until 15 shows_match "$1" && return 0
  echo "the screen never matched '$1'; it shows:"; cat "$TMP/screen"
  return 1
}
