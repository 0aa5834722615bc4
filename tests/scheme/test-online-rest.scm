;;; test-online-rest.scm — the rest of 'out interfaces in online runs: the book's 0.1 s after an action printed on the console, none after one sent elsewhere, #:rest on an interface or an ergo-do.

(define-action (go! k))
(define sink (open-output-string))
(define (five) (:for-all k 5 (:act (go! k))))

;; the only 'out interface of the next run is writer (with its #:rest, if given)
(define (only-out writer . rest)
  (set! %endo-interfaces '())
  (set! %exog-interfaces '())
  (if (null? rest)
      (define-interface 'out writer)
      (define-interface 'out writer #:rest (car rest))))
(define (elapsed-ms thunk)
  (let ((t0 (current-inexact-milliseconds)))
    (thunk)
    (- (current-inexact-milliseconds) t0)))
(define (quiet act) (write act sink))             ; sends the action elsewhere
(define (loud act) (printf "; ~a\n" act))          ; prints it on the console

;; five actions with a rest of 0.1 s after each take at least 0.5 s; with
;; none they take a few milliseconds (the bounds leave room for a loaded machine)
(only-out quiet)
(test "no rest after an action sent elsewhere" #t (< (elapsed-ms (lambda () (ergo-do #:mode 'online (five)))) 400))
(test "... and every action was written" "(go! 0)(go! 1)(go! 2)(go! 3)(go! 4)" (get-output-string sink))
(only-out loud)
(test "the book's rest after an action printed on the console" #t
      (>= (elapsed-ms (lambda () (ergo-do #:mode 'online (five)))) 450))
(only-out loud 0)
(test "#:rest 0 on the interface turns it off" #t (< (elapsed-ms (lambda () (ergo-do #:mode 'online (five)))) 400))
(only-out quiet 0.1)
(test "#:rest on the interface" #t (>= (elapsed-ms (lambda () (ergo-do #:mode 'online (five)))) 450))
(only-out quiet)
(test "#:rest of the ergo-do" #t (>= (elapsed-ms (lambda () (ergo-do #:mode 'online #:rest 0.1 (five)))) 450))
(only-out loud 0)
(test "the interface's own rest before the ergo-do's" #t
      (< (elapsed-ms (lambda () (ergo-do #:mode 'online #:rest 0.1 (five)))) 400))
(test-error "a negative rest" (define-interface 'out quiet #:rest -1))
(test-error "a rest that is not a number" (ergo-do #:mode 'online #:rest 'slow (five)))
(set! %endo-interfaces '())
