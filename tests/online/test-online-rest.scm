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

;; The rests here are 0.2 s, so five actions with a rest after each take at
;; least 1 s; with none they take a few milliseconds (the bounds leave room
;; for a loaded machine).
(define book-rest %default-interface-rest)
(set! %default-interface-rest 0.2)
(only-out quiet)
(test "no rest after an action sent elsewhere" #t (< (elapsed-ms (lambda () (ergo-do #:mode 'online (five)))) 700))
(test "... and every action was written" "(go! 0)(go! 1)(go! 2)(go! 3)(go! 4)" (get-output-string sink))
(only-out loud)
(test "the default rest after an action printed on the console" #t
      (>= (elapsed-ms (lambda () (ergo-do #:mode 'online (five)))) 950))
(only-out loud 0)
(test "#:rest 0 on the interface turns it off" #t (< (elapsed-ms (lambda () (ergo-do #:mode 'online (five)))) 700))
(only-out quiet 0.2)
(test "#:rest on the interface" #t (>= (elapsed-ms (lambda () (ergo-do #:mode 'online (five)))) 950))
(only-out quiet)
(test "#:rest of the ergo-do" #t (>= (elapsed-ms (lambda () (ergo-do #:mode 'online #:rest 0.2 (five)))) 950))
(only-out loud 0)
(test "the interface's own rest before the ergo-do's" #t
      (< (elapsed-ms (lambda () (ergo-do #:mode 'online #:rest 0.2 (five)))) 700))
(test-error "a negative rest" (define-interface 'out quiet #:rest -1))
(test-error "a rest that is not a number" (ergo-do #:mode 'online #:rest 'slow (five)))
(set! %endo-interfaces '())
(set! %default-interface-rest book-rest)
(test "the default rest is the book's pace" 0.1 %default-interface-rest)
