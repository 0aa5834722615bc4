# checks.sh — the check helpers of the shell tests (sourced): each prints "ok NAME" or "FAIL NAME"
# and counts; end a test with `summary`.
failures=0 count=0

check() {  # check NAME EXPECTED ACTUAL
  count=$((count + 1))
  if [ "$2" == "$3" ]; then
    echo "ok   $1"
  else
    echo "FAIL $1"
    if [[ "$2$3" == *$'\n'* ]]; then  # several lines: what differs
      diff <(printf '%s\n' "$2") <(printf '%s\n' "$3") | sed 's/^/  /'
    else
      echo "  expected: $(printf '%q' "$2")"
      echo "  actual:   $(printf '%q' "$3")"
    fi
    failures=$((failures + 1))
  fi
}

contains() {  # contains NAME NEEDLE HAYSTACK
  count=$((count + 1))
  if [[ "$3" == *"$2"* ]]; then
    echo "ok   $1"
  else
    echo "FAIL $1: $(printf '%q' "$2") not in $(printf '%q' "$3")"
    failures=$((failures + 1))
  fi
}

summary() {  # the last line of a test, and its status
  echo "$((count - failures)) passed, $failures failed"
  [ "$failures" -eq 0 ]
}
