#!/bin/bash
# run-cli-tests.sh — end-to-end tests of the ergo command line and the piped REPL.
#
#   tests/cli/run-cli-tests.sh path/to/ergo
#
# Each check runs the binary as a user would and compares what it prints and
# its exit status with what is expected. Prints one line per check and fails
# if any check fails.
set -u
ergo=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/checks.sh"

cd "$tmp" || exit 1

# -f FILE -m ARGS: main is called with the arguments; its value is printed unless void
cat > main.scm <<'SCM'
(define (main . args) (length args))
SCM
check "main value printed" "2" "$("$ergo" -f main.scm -m a b)"
cat > void-main.scm <<'SCM'
(define (main) (display "hi") (newline))
SCM
check "void main value not printed" "hi" "$("$ergo" -f void-main.scm -m)"
check "-l ergo is accepted" "hi" "$("$ergo" -l ergo -f void-main.scm -m)"
check "-e prints the value" "3/2" "$("$ergo" -e '(/ 6 4)')"
check "-e after -f sees the file" "2" "$("$ergo" -f main.scm -e '(main 1 2)')"
check "several -e values" "$(printf '1\n"a"')" "$("$ergo" -e '1' -e '"a"')"

# errors name the file and line, go to stderr, and give a nonzero status
printf '(define x 1)\n(display x)\n(car 5)\n' > err.scm
out=$("$ergo" -f err.scm 2>"$tmp/stderr"); rc=$?
check "output before the error" "1" "$out"
check "error exit status" "1" "$rc"
check "error names file and line" "err.scm:3:0: car: contract violation" "$(head -1 "$tmp/stderr")"
printf '(define x 1)\n(display (+ x\n' > bad.scm
"$ergo" -f bad.scm 2>"$tmp/stderr"; rc=$?
check "malformed datum status" "1" "$rc"
contains "malformed datum names file and line" "bad.scm:2:9: read: expected a \`)\` to close \`(\`" "$(cat "$tmp/stderr")"
"$ergo" -f no-such-file.scm 2>"$tmp/stderr"; rc=$?
check "missing file status" "1" "$rc"
contains "missing file named" "no-such-file.scm" "$(cat "$tmp/stderr")"
"$ergo" --frobnicate 2>"$tmp/stderr"; rc=$?
check "unknown option status (usage error)" "2" "$rc"
contains "unknown option named" "--frobnicate" "$(cat "$tmp/stderr")"
printf '(define-fluents n 0)\n(define-action inc! n (+ n 1))\n' > bat.scm
"$ergo" -f bat.scm -e '(ergo-do (:act frob!))' 2>"$tmp/stderr"; rc=$?
check "unknown action status" "1" "$rc"
contains "unknown action named" "frob!" "$(cat "$tmp/stderr")"

# deep non-tail recursion does not crash; a runaway one stops with an error
check "10^6-deep recursion" "1000000" \
  "$("$ergo" -e '(define (f n) (if (= n 0) 0 (+ 1 (f (- n 1)))))' -e '(f 1000000)')"
"$ergo" -e '(define (f n) (if (= n 0) (car 0) (+ 1 (f (- n 1)))))' -e '(f 1000000)' 2>"$tmp/stderr"; rc=$?
check "error at the bottom of a deep recursion: status" "1" "$rc"
check "error at the bottom of a deep recursion: message" "car: contract violation" "$(head -1 "$tmp/stderr")"
check "10^8-round tail loop" "100000000" \
  "$("$ergo" -e '(let loop ((i 0)) (if (< i 100000000) (loop (+ i 1)) i))')"
"$ergo" -e '(let loop ((i 0)) (if (< i 100000000) (loop (+ i 1)) (car i)))' 2>"$tmp/stderr"; rc=$?
check "error at the end of a tail loop" "1 car: contract violation" "$rc $(head -1 "$tmp/stderr")"
ERGO_STACK_MB=64 "$ergo" -e '(define (g n) (+ 1 (g n)))' -e '(g 1)' 2>"$tmp/stderr"; rc=$?
check "runaway recursion status" "1" "$rc"
check "stack overflows caught one after another" "'(0 1 2)" \
  "$(ERGO_STACK_MB=32 "$ergo" -e '(define (g n) (+ 1 (g n)))' \
      -e '(for/list ([i 3]) (with-handlers ([exn:fail:out-of-memory? (lambda (e) i)]) (g 1)))' 2>&1)"
contains "runaway recursion message" "out of memory" "$(cat "$tmp/stderr")"
check "2^22-step ERGO program" "4194304" \
  "$("$ergo" -f bat.scm -e '(length (ergo-do (:while (< n 4194304) (:act inc!))))' 2>&1 | tail -1)"

# big numbers print quickly and completely
check "2^2^20 digits" "315654" "$("$ergo" -e '(expt 2 (expt 2 20))' | wc -c | tr -d ' ')"

# the REPL on a pipe: prompts, values, errors on stderr, survives errors
repl_out=$(printf '(+ 1 2)\n(car 5)\n(define y 7)\n(* y 6)\n' | "$ergo" -i 2>"$tmp/stderr")
check "piped REPL output" "$(printf '> 3\n> > > 42\n> ')" "$repl_out"
contains "piped REPL error on stderr" "car: contract violation" "$(cat "$tmp/stderr")"
repl_out=$(printf '(main 1 2 3)\n' | "$ergo" -f main.scm -i 2>&1)
check "REPL after -f" "$(printf '> 3\n> ')" "$repl_out"
repl_out=$(printf '(display (+ 1\n' | "$ergo" -i 2>&1; echo "rc=$?")
contains "REPL ends on an unfinished datum" "rc=" "$repl_out"

# the arguments after -m, or after the options, are current-command-line-arguments while the file loads
cat > args.scm <<'SCM'
(display (current-command-line-arguments)) (newline)
(define (main . a) (length a))
SCM
check "arguments seen while loading, with -m" "$(printf '#(x y)\n2')" "$("$ergo" -f args.scm -m x y)"
check "trailing arguments after -e" "$(printf '#(a b)\n3')" "$("$ergo" -f args.scm -e '(+ 1 2)' a b)"
check "ergo FILE ARG ..." "#(p q)" "$("$ergo" args.scm p q)"
check "no arguments" "#()" "$("$ergo" -f args.scm)"

# what a program printed before SIGTERM or SIGHUP ended it is on its standard
# output. The signal is sent once the program has made the file `ready` (its
# output is still unflushed then), however long a loaded machine takes to start it.
cat > loop.scm <<'SCM'
(displayln "started")
(with-output-to-file "ready" void)
(let loop ((i 0)) (loop (+ i 1)))
SCM
signal_when_ready() {  # SIGNAL OUTFILE ARG...: status in $rc
  local sig=$1 out=$2
  shift 2
  rm -f ready
  "$ergo" "$@" > "$out" & local pid=$!
  for _ in $(seq 600); do [ -e ready ] && break; sleep 0.1; done
  kill -"$sig" $pid
  wait $pid; rc=$?
}
signal_when_ready TERM term.out -f loop.scm
check "output flushed on SIGTERM" "started" "$(cat term.out)"
check "status after SIGTERM" "143" "$rc"
signal_when_ready HUP hup.out -f loop.scm
check "output flushed on SIGHUP" "started" "$(cat hup.out)"
signal_when_ready TERM sleep.out -e '(displayln "waiting")' -e '(with-output-to-file "ready" void)' -e '(sleep 30)'
check "output flushed on SIGTERM during a wait" "waiting" "$(cat sleep.out)"
rm -f ready
"$ergo" -f loop.scm > direct.out & pid=$!; sleep 0.5; kill -TERM $pid; wait $pid; rc=$?
check "exit status 128+15 on SIGTERM" "143" "$rc"

# REPL commands: ,help ,enter FILE ,exit CODE
repl_out=$(printf ',help\n,enter args.scm\n(main 1 2)\n,exit 3\n(+ 5 5)\n' | "$ergo" -i 2>&1); rc=$?
contains "REPL ,help" ",enter FILE" "$repl_out"
contains "REPL ,enter loads the file" "$(printf '> #()\n> 2')" "$repl_out"
check "REPL ,exit 3 ends with status 3" "3" "$rc"
contains "REPL ,exit stops reading" "" "$repl_out"
if [[ "$repl_out" == *10* ]]; then echo "FAIL REPL evaluated a form after ,exit"; failures=$((failures + 1)); fi
contains "unknown REPL command" "unknown REPL command ,frob" "$(printf ',frob\n' | "$ergo" -i 2>&1)"

# student mistakes: the knowledge forms without define-states are errors, not answers
for form in "(known? (= x 1))" "(possible-values x)" "(belief (= x 1))" "(sample-mean x)"; do
  out=$("$ergo" -e "(define-fluents x 1)" -e "$form" 2>&1); rc=$?
  contains "$form without define-states" "there are no possible states; define them with define-states first" "$out"
  check "$form without define-states: status" "1" "$rc"
done
check "known? after define-states" "#t" "$("$ergo" -e "(define-states ((v '(1 2))) x v)" -e "(known? (> x 0))")"

# raising a value that is not an exn: Racket's "uncaught exception: " and the value as print shows it
out=$("$ergo" -e '(raise 42)' 2>&1); rc=$?
check "uncaught raise of a number" "uncaught exception: 42" "$out"
check "uncaught raise: status" "1" "$rc"
check "uncaught raise of a list" "uncaught exception: '(1 \"a\")" "$("$ergo" -e '(raise (list 1 "a"))' 2>&1)"
printf '(display 1)\n(raise (quote boom))\n(display 2)\n' > raise.scm
check "uncaught raise in a file stops it" "1uncaught exception: 'boom" "$("$ergo" -f raise.scm 2>&1)"
contains "the REPL survives an uncaught raise" "$(printf "uncaught exception: 'x\n> 3")" "$(printf "(raise 'x)\n(+ 1 2)\n" | "$ergo" -i 2>&1)"

# ergo-do's arguments on the command line: an unknown option is Racket's application error
out=$("$ergo" -e '(define-action a)' -e '(ergo-do #:moed (quote count) (:act a))' 2>&1); rc=$?
contains "ergo-do with a misspelt keyword" "$(printf 'application: procedure does not expect an argument with given keyword\n  procedure: ergo-do\n  given keyword: #:moed')" "$out"
check "ergo-do with a misspelt keyword: status" "1" "$rc"
contains "ergo-do with an unknown mode" "fast is incorrect mode of execution" \
  "$("$ergo" -e '(define-action a)' -e "(ergo-do #:mode 'fast (:act a))" 2>&1)"

summary
