#!/bin/bash
# why.sh — "why did ergo-do return #f?": #:why #t, ERGO_WHY and the REPL's ,why on programs whose
# failure point is known (a prerequisite, a :test, a :for-some with no value, a :search, a goal,
# an online run that fails or stops), and the normal output unchanged when it is off.
#
#   tests/cli/why.sh path/to/ergo
set -u
ergo=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/checks.sh"
cd "$tmp" || exit 1

cat > robot.scm <<'SCM'
(define-fluents
  here 'hall
  door-open? #f
  carrying '())
(define-action open-door! #:prereq (not door-open?) door-open? #t)
(define-action (go! room)
  #:prereq (and door-open? (not (eq? room here)))
  here room)
(define-action (pick! x) #:prereq (null? carrying) carrying (list x))
(define (deliver)               ; the door is closed
  (:begin (:act (go! 'study))
          (:act (pick! 'box))))
(define (check)                 ; the robot can never be in the kitchen
  (:begin (:act open-door!)
          (:act (go! 'study))
          (:test (eq? here 'kitchen))))
(define (choose-none)           ; nothing is carried
  (:for-some x carrying (:act (pick! x))))
(define (search-twice)          ; the door cannot be opened twice
  (:begin (:act open-door!)
          (:search (:choose (:act open-door!) :fail))))
(define (in-kitchen?) (eq? here 'kitchen))
SCM
why() { "$ergo" -f robot.scm -e "$1" 2>&1; }

check "a prerequisite" "ergo-do found nothing (0 steps, 0 backtracks).
  The deepest point reached: the start, before any action.
  What failed there:
    robot.scm:11:10: (:act (go! 'study)): the prerequisite of (go! study) is false
      robot.scm:7:11: (and door-open? (not (eq? room here)))
      where door-open? = #f, here = 'hall
#f" "$(why '(ergo-do #:why #t (deliver))')"

check "a :test" "ergo-do found nothing (2 steps, 0 backtracks).
  The deepest point reached: after 2 actions, open-door! (go! study).
  What failed there:
    robot.scm:16:10: (:test (eq? here 'kitchen)) is false
      where here = 'study
#f" "$(why '(ergo-do #:why #t (check))')"

check "a :for-some with no value" "ergo-do found nothing (0 steps, 0 backtracks).
  The deepest point reached: the start, before any action.
  What failed there:
    robot.scm:18:2: (:for-some x carrying (:act (pick! x))) has no element to try
      where carrying = '()
#f" "$(why '(ergo-do #:why #t (choose-none))')"

check "a :search, and the failures inside it" "ergo-do found nothing (1 step, 0 backtracks).
  The deepest point reached: after 1 action, open-door!.
  What failed there:
    robot.scm:21:10: (:search (:choose (:act open-door!) :fail)) found nothing
      Inside it (0 steps, 1 backtrack):
        The deepest point reached: its start, before any action of its own.
        What failed there:
          robot.scm:21:28: (:act open-door!): the prerequisite of open-door! is false
            robot.scm:5:35: (not door-open?)
            where door-open? = #t
          :fail
#f" "$(why '(ergo-do #:why #t (search-twice))')"

check "backtracking: the deepest failures, counted" "ergo-do found nothing (4 steps, 2 backtracks).
  The deepest point reached: after 2 actions, open-door! (go! study).
  What failed there:
    robot.scm:16:10: (:test (eq? here 'kitchen)) is false (2 times)
      where here = 'study
#f" "$(why '(ergo-do #:why #t (:choose (check) (check) (deliver)))')"

check "#:mode 'count" "ergo-do found nothing (2 steps, 0 backtracks).
  The deepest point reached: after 2 actions, open-door! (go! study).
  What failed there:
    robot.scm:16:10: (:test (eq? here 'kitchen)) is false
      where here = 'study
0" "$(why "(ergo-do #:mode 'count #:why #t (check))")"

check "ergo-simplan: the goal" "ergo-simplan found nothing (3 steps, 3 backtracks).
  The deepest point reached: after 2 actions, open-door! (go! study).
  What failed there:
    robot.scm:22:0: the goal (define (in-kitchen?) (eq? here 'kitchen)) is false
      where here = 'study
#f" "$(why "(ergo-simplan in-kitchen? (list open-door! '(go! study)) #:steps 2 #:why #t)")"

# off: the output is what it always was, and nothing on standard error
check "ergo-simplan: a #:prune that is always true" "ergo-simplan found nothing (0 steps, 0 backtracks).
  The deepest point reached: the start, before any action.
  What failed there:
    robot.scm:22:0: the goal (define (in-kitchen?) (eq? here 'kitchen)) is false
      where here = 'hall
    #:prune is true (2 times)
#f" "$(why "(ergo-simplan in-kitchen? (list open-door! (go! 'study)) #:prune (lambda () #t) #:why #t #:steps 2)")"

check "a :fail" "ergo-do found nothing (1 step, 0 backtracks).
  The deepest point reached: after 1 action, open-door!.
  What failed there:
    :fail
#f" "$(why '(ergo-do #:why #t (:begin (:act open-door!) :fail))')"

check "stopped by an error: said, then the error" "ergo-do was stopped by an error (1 step, 0 backtracks).
car: contract violation" "$(why '(ergo-do #:why #t (:begin (:act open-door!) (:test (car 5))))' | head -2)"

check "off: only the value" "#f" "$("$ergo" -f robot.scm -e '(ergo-do (check))' 2>&1)"
check "off in ergo-simplan: only the value" "#f" \
  "$("$ergo" -f robot.scm -e "(ergo-simplan in-kitchen? (list open-door!) #:steps 2)" 2>&1)"
check "#:why #t and success: nothing more" "'(open-door!)" "$(why '(ergo-do #:why #t (:act open-door!))')"

# ERGO_WHY for a whole run: the same explanation, on standard error, for every search that fails
ERGO_WHY=1 "$ergo" -f robot.scm -e '(ergo-do (check))' -e '(ergo-do (deliver))' >out 2>err
check "ERGO_WHY: the values on standard output" "$(printf '#f\n#f')" "$(cat out)"
check "ERGO_WHY: each search explained on standard error" "2" "$(grep -c 'ergo-do found nothing' err)"
contains "ERGO_WHY: the :test" "robot.scm:16:10: (:test (eq? here 'kitchen)) is false" "$(cat err)"
check "ERGO_WHY=0 is off" "#f" "$(ERGO_WHY=0 "$ergo" -f robot.scm -e '(ergo-do (check))' 2>&1)"

# ,why in the REPL: the last search, whether it failed or not
repl=$(printf ',why\n(ergo-do (check))\n,why\n(ergo-do (:act open-door!))\n,why\n' | "$ergo" -f robot.scm -i 2>&1)
check "REPL ,why" "> No search has run yet (ergo-do, ergo-simplan, ergo-gendo).
> #f
> ergo-do found nothing (2 steps, 0 backtracks).
  The deepest point reached: after 2 actions, open-door! (go! study).
  What failed there:
    robot.scm:16:10: (:test (eq? here 'kitchen)) is false
      where here = 'study
> '(open-door!)
> ergo-do succeeded (1 step, 0 backtracks).
> " "$repl"
contains "REPL ,help lists ,why" ",why" "$(printf ',help\n' | "$ergo" -i 2>&1)"

# online: a run that fails (a prerequisite once actions are done) and one that stops (an interface fails)
cat > online.scm <<'SCM'
(define-fluents n 0)
(define-action inc! #:prereq (< n 2) n (+ n 1))
(define-interface 'out (lambda (a) (printf "did ~a\n" a)))
(define (main) (ergo-do #:mode 'online #:why #t (:begin (:act inc!) (:act inc!) (:act inc!))))
SCM
check "an online run that fails" "did inc!
did inc!
Starting monitors for 0 exogenous and 1 endogenous interfaces.
WARNING: Online program failure
ergo-do: the online run failed after 2 actions (2 steps, 0 backtracks).
  The deepest point reached: after 2 actions, inc! inc!.
  What failed there:
    online.scm:4:80: (:act inc!): the prerequisite of inc! is false
      online.scm:2:29: (< n 2)
      where n = 2
Stopping all interface monitors." "$("$ergo" -f online.scm -m 2>err; cat err)"
cat > stops.scm <<'SCM'
(define-fluents n 0)
(define-action inc! n (+ n 1))
(define-interface 'out (lambda (a) (if (= n 2) (error "the robot is gone") (printf "did ~a\n" a))))
(define (main) (ergo-do #:mode 'online (:begin (:act inc!) (:act inc!) (:act inc!) (:act inc!))))
SCM
ERGO_WHY=1 "$ergo" -f stops.scm -m >out 2>err; rc=$?
check "an online run that stops: status" "1" "$rc"
contains "an online run that stops: explained" "ergo-do: the online run stopped after" "$(cat err)"
contains "an online run that stops: the actions done" "  The last actions performed: inc! inc!" "$(cat err)"
contains "an online run that stops: the error after it" "failed: the robot is gone" "$(cat err)"

summary
