;;; test-errors.scm — wrong arguments to the ERGO primitives: ergo-do, ergo-simplan,
;;; ergo-genplan, ergo-gendo and the basic action theory forms. Keyword and arity
;;; errors are Racket's application errors (the original system's procedures take
;;; keyword arguments); the other messages are the original system's
;;; (../shared/spec/ergo-semantics.md).

(define (message thunk) (with-handlers ((exn? exn-message)) (thunk) 'no-error))
(define (arity? thunk) (with-handlers ((exn:fail:contract:arity? (lambda (e) #t))) (thunk) 'no-error))

(define-fluents n 0)
(define-action inc! n (+ n 1))
(define-action dec! #:prereq (> n 0) n (- n 1))
(define (two?) (= n 2))
(define prog (:act inc!))

;; ergo-do
(test "ergo-do: an unknown keyword"
      "application: procedure does not expect an argument with given keyword\n  procedure: ergo-do\n  given keyword: #:foo\n  arguments...:\n   'x\n   #:foo 1"
      (message (lambda () (ergo-do #:foo 1 'x))))
(test "ergo-do: two programs is an arity error (not the last one run)" #t
      (arity? (lambda () (ergo-do (:act inc!) (:act dec!)))))
(test "ergo-do: no program" #t (arity? (lambda () (ergo-do #:mode 'count))))
(test "ergo-do: the keyword and the program in either order" 1 (ergo-do (:act inc!) #:mode 'count))
(test "ergo-do: an unknown mode" "sideways is incorrect mode of execution"
      (message (lambda () (ergo-do #:mode 'sideways prog))))
(test "ergo-do: a non-program" "Argument to ergo-do is not an ERGO program"
      (message (lambda () (ergo-do 'inc!))))
(test "ergo-do: #:why #f changes nothing" '(inc!) (ergo-do #:why #f prog))
(test "ergo-do: fluents are restored after an error inside" 0
      (begin (with-handlers ((exn? void)) (ergo-do (:begin (:act inc!) (:test (car 5))))) n))

;; ergo-simplan
(test "ergo-simplan: an unknown keyword"
      "application: procedure does not expect an argument with given keyword\n  procedure: ergo-simplan\n  given keyword: #:depth\n  arguments...:\n   #<procedure:two?>\n   '(inc!)\n   #:depth 3"
      (message (lambda () (ergo-simplan two? '(inc!) #:depth 3))))
(test "ergo-simplan: the keyword before the arguments" '(inc! inc!) (ergo-simplan #:steps 5 two? '(inc!)))
(test "ergo-simplan: #:steps must be a count" "ergo-simplan: contract violation\n  expected: exact-nonnegative-integer?\n  given: -1"
      (message (lambda () (ergo-simplan two? '(inc!) #:steps -1))))
(test "ergo-simplan: #:steps 1 is too few" #f (ergo-simplan two? '(inc!) #:steps 1))
(test "ergo-simplan: one argument" #t (arity? (lambda () (ergo-simplan two?))))
(test "ergo-simplan: three arguments" #t (arity? (lambda () (ergo-simplan two? '(inc!) 3))))
(test "ergo-simplan: the goal" "Argument 1 to ergo-simplan must be a function of no arguments"
      (message (lambda () (ergo-simplan (lambda (x) x) '(inc!)))))
(test "ergo-simplan: the actions" "Argument 2 to ergo-simplan must be a list or nullary function"
      (message (lambda () (ergo-simplan two? 'inc!))))
(test "ergo-simplan: the prune" "Prune for ergo-simplan must be a function of no arguments"
      (message (lambda () (ergo-simplan two? '(inc!) #:prune 3))))
(test "ergo-simplan: the actions from a procedure" '(inc! inc!) (ergo-simplan two? (lambda () '(dec! inc!))))

;; ergo-genplan and ergo-gendo, before any define-states
(test "ergo-genplan: no states yet" "States have not been initialized"
      (message (lambda () (ergo-genplan two? '(inc!) #:draw? #f))))
(test "ergo-gendo: no states yet" "States have not been initialized"
      (message (lambda () (ergo-gendo prog #:draw? #f))))
(test "ergo-genplan: an unknown keyword"
      "application: procedure does not expect an argument with given keyword\n  procedure: ergo-genplan\n  given keyword: #:size\n  arguments...:\n   #<procedure:two?>\n   '(inc!)\n   #:size 3"
      (message (lambda () (ergo-genplan two? '(inc!) #:size 3))))
(test "ergo-genplan: a keyword without its value"
      "application: missing argument for keyword\n  procedure: ergo-genplan\n  keyword: #:steps\n  arguments...:\n   #<procedure:two?>\n   '(inc!)\n   '#:steps"
      (message (lambda () (apply ergo-genplan two? '(inc!) '(#:steps)))))
(test "ergo-genplan: one argument" #t (arity? (lambda () (ergo-genplan two?))))
(test "ergo-gendo: two programs" #t (arity? (lambda () (ergo-gendo prog prog))))
(test "ergo-gendo: a non-program" "Argument to ergo-gendo is not an ERGO program"
      (message (lambda () (ergo-gendo 5))))
(test "ergo-gendo: an unknown keyword names it" #t
      (regexp-match? #rx"^application: procedure does not expect an argument with given keyword\n  procedure: ergo-gendo\n  given keyword: #:steps"
                     (message (lambda () (ergo-gendo prog #:steps 3)))))

;; the basic action theory forms
(test "define-action: an unknown keyword" #t
      (regexp-match? #rx"bad syntax \\(unknown keyword #:pre\\)" (message (lambda () (eval '(define-action bad1! #:pre #t n 1))))))
(test "define-action: a keyword without a value" #t
      (regexp-match? #rx"bad syntax" (message (lambda () (eval '(define-action bad2! #:prereq))))))
(test "define-action: an improper pattern" "BAT-ERROR: Improper action pattern (bad3! . x)"
      (message (lambda () (eval '(define-action (bad3! . x) n 1)))))
(test "define-fluent: a reserved name" "BAT-ERROR: #:prereq is a reserved name"
      (message (lambda () (eval '(define-fluent #:prereq 1)))))
(test "define-fluents: a fluent without a value" #t
      (regexp-match? #rx"bad syntax \\(a fluent without a value\\)" (message (lambda () (eval '(define-fluents f1 1 f2))))))
(test "with-restore-to: the body's value, then the state back" '(2 0)
      (let ((v (with-restore-to (current-state) (change-state 'inc!) (change-state 'inc!) n)))
        (list v n)))
(test "restore-state: a state of the wrong size" #t
      (regexp-match? #rx"restore-state: contract violation" (message (lambda () (restore-state (vector 1 2 3))))))
(test "ergo-program?" '(#t #f #f) (list (ergo-program? prog) (ergo-program? 'inc!) (ergo-program? (lambda () 1))))
(test "legal-action? of an unknown action is #t" #t (legal-action? '(no-such-action 1)))
(test "change-state of an unknown action changes nothing" 0 (begin (change-state '(no-such-action 1)) n))
