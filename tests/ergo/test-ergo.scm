;;; test-ergo.scm — the ERGO engine: actions, sequencing, choice, loops, concurrency, errors.

(define-fluents n 0 log '() flag #f)
(define-action inc! n (+ n 1))
(define-action dec! #:prereq (> n 0) n (- n 1))
(define-action (note! x) log (cons x log))
(define-action set-flag! flag #t)
(define-action (swap! a b) #:sequential? #t n a log (list n))
(define-action (both! a) n a log (list n))   ; simultaneous: log sees the old n
(define-action a) (define-action b) (define-action c) (define-action d)

;; basic action theories
(test "legal without prereq" #t (legal-action? 'inc!))
(test "legal is the prereq's value" #f (legal-action? 'dec!))
(test "unknown action is legal" #t (legal-action? 'no-such-action))
(test "action procedure builds a list" '(note! 5) (note! 5))
(test "change-state persists" 1 (begin (change-state 'inc!) n))
(test "save-state-excursion restores" 1 (begin (save-state-excursion (change-state 'inc!) (change-state 'inc!)) n))
(test "simultaneous effects" '(1) (save-state-excursion (change-state (both! 9)) log))
(test "sequential effects" '(9) (save-state-excursion (change-state (swap! 9 0)) log))
(test-error "effect on an undefined fluent" (eval '(define-action bad! nope 1)))
(test-error "fluent defined twice" (eval '(define-fluents n 5)))

;; ergo-do modes
(test "first" '(inc! inc!) (ergo-do (:begin (:act inc!) (:act inc!))))
(test "ergo-do restores fluents" 1 (begin (ergo-do (:act inc!)) n))
(test "failure is #f" #f (ergo-do (:begin (:act dec!) (:act dec!))))
(test "count" 3 (ergo-do #:mode 'count (:choose (:act a) (:act b) (:act c))))
(test-error "unknown mode" (ergo-do #:mode 'sideways (:act a)))
(test-error "not a program" (ergo-do 'inc!))
(test-error "a non-program inside :begin" (ergo-do (:begin (note! 1) (:act a))))
(test "a non-program inside :begin is named" ":begin: contract violation\n  expected: ERGO program\n  given: '(note! 1)"
      (with-handlers ((exn? exn-message)) (ergo-do (:begin (note! 1) (:act a)))))

;; a :test of a constant (the engine reads a constant thunk without calling it)
(test ":test of true constants" '(inc!) (ergo-do (:begin (:test 7) (:test #t) (:test '()) (:test (void)) (:act inc!))))
(test ":test #f fails" #f (ergo-do (:begin (:act inc!) (:test #f))))
(define yes 'yes)
(test ":test of a global's value" '(inc!) (ergo-do (:begin (:test yes) (:act inc!))))
(test ":test of a false global" #f (ergo-do (:begin (:act inc!) (:test flag))))

;; choice and backtracking
(test "choose in source order" '(a) (ergo-do (:choose (:act a) (:act b))))
(test "backtracking restores fluents"
      '(inc! dec! note!-seen)
      (let ((r (ergo-do (:begin (:choose (:begin (:act inc!) (:act inc!) (:test (= n 9)))
                                          (:begin (:act inc!) (:act dec!)))
                                (:test (= n 1))))))
        (append r '(note!-seen))))
(test "for-some tries elements in order" '((note! 2)) (ergo-do (:for-some x '(1 2 3) (:test (even? x)) (:act (note! x)))))
(test "for-some over a count" '((note! 3)) (ergo-do (:for-some x 5 (:test (= x 3)) (:act (note! x)))))
(test "for-all" '((note! 0) (note! 1) (note! 2)) (ergo-do (:for-all x 3 (:act (note! x)))))
;; a for-some whose body is just (:act v): the machine takes each element as the action
(define-action (never! x) #:prereq #f)
(test "for-some of (:act v): the first legal element" '(a) (ergo-do (:for-some x (list (never! 1) 'a 'b) (:act x))))
(test "for-some of (:act v): backtracking takes the next" '((note! 2))
      (ergo-do (:begin (:for-some x (list (note! 1) (note! 2)) (:act x)) (:test (equal? (car log) 2)))))
(test "for-some of (:act v): count" 2 (ergo-do #:mode 'count (:for-some x (list 'a (never! 1) 'b) (:act x))))
(test "for-some of (:act v): none legal" #f (ergo-do (:for-some x (list (never! 1) (never! 2)) (:act x))))
(test-error "for-some of (:act v): a procedure is no action" (ergo-do (:for-some x (list note!) (:act x))))
;; and its failures are explained as those of any other body, where the (:act v) is
(define (why-without-places run)
  (run)
  (regexp-replace* #rx"[^ ]*:[0-9]+:[0-9]+: " (%ergo-why-text) ""))
(define (never-acts k) (for/list ((i k)) (never! i)))
(for-each
 (lambda (k)
   (test (format "for-some of (:act v): explained as any body, ~a failures" k)
         (why-without-places (lambda () (ergo-do (:for-some x (never-acts k) (:begin (:act x))))))
         (why-without-places (lambda () (ergo-do (:for-some x (never-acts k) (:act x)))))))
 '(3 12))
(test "star deepens" '(inc! inc! inc!) (ergo-do (:begin (:star (:act inc!)) (:test (= n 4)))))
(test "while" 6 (length (ergo-do (:while (< n 7) (:act inc!)))))
(test "until" 2 (length (ergo-do (:until (>= n 3) (:act inc!)))))
(test "if is lazy" '(b) (ergo-do (:if (> n 5) (:act a) (:act b))))
(test "let" '((note! 2)) (ergo-do (:let ((k (+ n 1))) (:act (note! k)))))
(test "named let" '((note! 3) (note! 2) (note! 1))
      (ergo-do (:let loop ((k 3)) (:when (> k 0) (:act (note! k)) (loop (- k 1))))))
(test ">> runs forward; << only when backtracking through it" '(f f)
      (let ((trace '()))
        (ergo-do (:begin (:<< (set! trace (cons 'b trace)))
                         (:>> (set! trace (cons 'f trace)))
                         (:choose :fail :nil)
                         (:>> (set! trace (cons 'f trace)))))
        (reverse trace)))

;; concurrency
(test "conc interleavings" 6 (ergo-do #:mode 'count (:conc (:begin (:act a) (:act b)) (:begin (:act c) (:act d)))))
(test "conc order" '(a b c d) (ergo-do (:conc (:begin (:act a) (:act b)) (:begin (:act c) (:act d)))))
(test "atomic is not interleaved" 3
      (ergo-do #:mode 'count (:conc (:begin (:act a) (:act b)) (:atomic (:act c) (:act d)))))
(test "monitor runs before each step and after the last" '(inc! (note! 2) inc! (note! 3) inc! (note! 4))
      (ergo-do (:monitor (:when (> n 1) (:act (note! n))) (:begin (:act inc!) (:act inc!) (:act inc!)))))

;; search programs built at run time: many steps, deep choice
(define (count-up k) (:when (> k 0) (:act inc!) (count-up (- k 1))))
(test "100000 steps" 100000 (length (ergo-do (count-up 100000))))
(define (tree k) (:when (> k 0) (:choose (:act a) (:act b)) (tree (- k 1))))
(test "2^14 leaves, last one passes" 14
      (length (ergo-do (:begin (tree 14) (:test (equal? (ergo-do :nil) '()))
                               (:test (= (length (filter (lambda (x) x) (list #t))) 1))))))

;; errors inside actions name the action
(define-action (crash! x) #:prereq (car x) n x)
(test "prerequisite error names the action" #t
      (with-handlers ((exn:fail? (lambda (e) (and (regexp-match? #rx"in action: \\(crash! 5\\)" (exn-message e)) #t))))
        (ergo-do (:act (crash! 5)))))

;; the planner
(test "simplan" '(inc! inc!) (ergo-simplan (lambda () (= n 3)) '(dec! inc!)))

;; A student mistake: (:act go!) when go! takes parameters is an error, not a plan holding a procedure.
(define-fluents act-mistake-pos 0)
(define-action (act-mistake-go! n) #:prereq #t act-mistake-pos (+ act-mistake-pos n))
(test ":act of an action with parameters, without them"
      '(exception ":act: expected an action, given a procedure: #<procedure:act-mistake-go!>\n  (an action with parameters is written (:act (name arg ...)))")
      (ergo-do (:act act-mistake-go!)))
(test ":act with the parameters" '((act-mistake-go! 2)) (ergo-do (:act (act-mistake-go! 2))))

;; bodies of several parts in :when, :unless, :while and :until (the machine
;; runs them without building their sequence): the same executions, order,
;; errors and names as (:begin p ...)
(define-fluents parts-w 0)
(define-action parts-w+ parts-w (+ parts-w 1))
(test "when, three parts" '(a b c) (ergo-do (:when #t (:act a) (:act b) (:act c))))
(test "unless, every combination" 4
      (ergo-do #:mode 'count (:unless #f (:choose (:act a) (:act b)) (:choose (:act c) (:act d)))))
(test "while, two parts" '(parts-w+ a parts-w+ a parts-w+ a) (ergo-do (:while (< parts-w 3) (:act parts-w+) (:act a))))
(test "until, three parts with a choice" '(parts-w+ b parts-w+ b)
      (ergo-do (:until (= parts-w 2) (:choose (:act parts-w+) (:act a)) (:act b) (:test (> parts-w 0)))))
(test "when inside conc" '(a b c) (ergo-do (:conc (:when #t (:act a) (:act b)) (:act c))))
(test "when inside conc, interleavings" 3 (ergo-do #:mode 'count (:conc (:when #t (:act a) (:act b)) (:act c))))
(test "a search inside a when's body" '((c d) a b)
      (let* ((inner #f)
             (outer (ergo-do (:when #t (:act a) (begin (set! inner (ergo-do (:when #t (:act c) (:act d)))) (:act b))))))
        (cons inner outer)))
(test "when, a later part not a program"
      '(exception ":begin: contract violation\n  expected: ERGO program\n  given: 'oops")
      (ergo-do (:when #t (:act a) 'oops)))
(test "when, the first part not a program"
      '(exception ":begin: contract violation\n  expected: ERGO program\n  given: 'oops")
      (ergo-do (:when #t 'oops (:act a))))
(test "while, a part not a program"
      '(exception ":begin: contract violation\n  expected: ERGO program\n  given: 'oops")
      (ergo-do (:while #t (:act a) 'oops)))
(define parts-p (:when (< parts-w 2) (:act parts-w+) (:choose (:act a) (:act b))))
(test "one when program run three times" 4 (ergo-do #:mode 'count (:begin parts-p parts-p parts-p)))
(test "one when program, backtracking" '(parts-w+ a parts-w+ a) (ergo-do (:begin parts-p parts-p (:test (= parts-w 2)))))
;; a :choose part naming a global program follows the global
(define choose-part (:act a))
(define choose-of-global (:choose choose-part (:act b)))
(set! choose-part (:act c))
(test "choose of a global program" '(c) (ergo-do choose-of-global))
(test "choose of constant parts, backtracking" '(parts-w+ b)
      (ergo-do (:begin (:choose (:act a) (:act parts-w+)) (:choose (:act b) (:act a)) (:test (= parts-w 1))
                       (:test (eq? (car (ergo-do (:choose (:act c) (:act d)))) 'c)) (:choose :fail :nil))))
(test "choose of constant parts, count" 6
      (ergo-do #:mode 'count (:begin (:choose (:act a) (:act b) (:act c)) (:choose (:act a) (:act b)))))

;; Tests, effects and loop conditions that are one fixnum operation are
;; computed without a call (Vm::leaf_value); they mean what the call means.
(define-fluents leaf-n 0 leaf-big (- (expt 2 61) 2) leaf-x 1.5)
(define-action leaf-inc! leaf-n (+ leaf-n 1))
(define-action (leaf-add! k) leaf-n (+ leaf-n k))
(define-action leaf-grow! leaf-big (+ leaf-big 1))
(define-action leaf-half! leaf-x (+ leaf-x 1))
(define-action leaf-bad! leaf-n (+ leaf-n 'one))
(test "a leaf effect" '(leaf-inc! leaf-inc!) (ergo-do (:begin (:act leaf-inc!) (:act leaf-inc!) (:test (= leaf-n 2)))))
(test "a leaf effect of a parameter" '((leaf-add! 5)) (ergo-do (:begin (:act (leaf-add! 5)) (:test (= leaf-n 5)))))
(test "a leaf effect past the fixnums" '(leaf-grow! leaf-grow! leaf-grow!)
      (ergo-do (:begin (:act leaf-grow!) (:act leaf-grow!) (:act leaf-grow!) (:test (= leaf-big (+ (expt 2 61) 1))))))
(test "a leaf effect of a flonum" '(leaf-half!) (ergo-do (:begin (:act leaf-half!) (:test (= leaf-x 2.5)))))
(test "a failing effect still names its action" #t
      (with-handlers ((exn:fail? (lambda (e) (regexp-match? #rx"in action: leaf-bad!" (exn-message e)))))
        (ergo-do (:act leaf-bad!))))
(test "a leaf :while condition" 3 (length (ergo-do (:while (< leaf-n 3) (:act leaf-inc!)))))
(test "a leaf :until condition of a free variable" 4
      (let ((k 4)) (length (ergo-do (:until (= leaf-n k) (:act leaf-inc!))))))
(test "a leaf test, backtracking" '((leaf-add! 2) (leaf-add! 2))
      (ergo-do (:begin (:choose (:act (leaf-add! 2)) (:act leaf-inc!)) (:choose (:act leaf-inc!) (:act (leaf-add! 2)))
                       (:test (> leaf-n 3)) (:test (<= leaf-n 4)))))
;; a leaf follows a redefined operator (as the call does)
(define leaf-saved+ +)
(set! + (lambda (a b) (leaf-saved+ a b 10)))
(test "a leaf effect with + redefined" '(leaf-inc!) (ergo-do (:begin (:act leaf-inc!) (:test (= leaf-n 11)))))
(set! + leaf-saved+)
(test "a leaf effect with + restored" '(leaf-inc!) (ergo-do (:begin (:act leaf-inc!) (:test (= leaf-n 1)))))
;; a planned effect (bat.cpp) given the wrong number of arguments is the
;; call's arity error, naming the action
(test "a leaf effect given too many arguments" #t
      (with-handlers ((exn:fail? (lambda (e) (regexp-match? #rx"arity mismatch.*in action: \\(leaf-add! 1 2\\)" (exn-message e)))))
        (ergo-do (:act '(leaf-add! 1 2)))))
(test "a leaf effect given too few arguments" #t
      (with-handlers ((exn:fail? (lambda (e) (regexp-match? #rx"arity mismatch.*in action: \\(leaf-add!\\)" (exn-message e)))))
        (ergo-do (:act '(leaf-add!)))))
;; a :choose of steps starting a sequence (one choice point, no success frame)
(test "choose of steps, the third alternative" '(leaf-inc! (leaf-add! 2) leaf-inc!)
      (ergo-do (:begin (:choose (:act (leaf-add! 5)) (:test (> leaf-n 0)) (:act leaf-inc!))
                       (:choose (:act (leaf-add! 7)) (:act (leaf-add! 2)))
                       (:choose (:test #f) (:act leaf-inc!))
                       (:test (= leaf-n 4)))))
(test "choose of steps, counted" 12
      (ergo-do #:mode 'count (:begin (:choose (:act a) (:act b) (:test #t)) (:choose (:act c) (:act d)) (:choose (:act a) (:act b)))))
(test "choose of steps in a loop, backtracking" '(leaf-inc! (leaf-add! 2) (leaf-add! 2))
      (ergo-do (:begin (let loop ((k 3)) (:when (> k 0) (:choose (:act leaf-inc!) (:act (leaf-add! 2))) (loop (- k 1))))
                       (:test (= leaf-n 5)))))
