;;; states.scm — known?, possible-values, belief, sample-mean, sample-variance: loops over the possible states.
;;;
;;; Each form runs one loop over the states of the current set (see
;;; src/ergo/states.hpp and scan.cpp): (%ergo-scan s) starts a scan, loading
;;; the fluents that are the same in every state; (%ergo-next! sc) loads the
;;; next state into the fluent cells (#f when none is left). With a single
;;; state (s is #f) a scan visits that state once. The expression is
;;; evaluated inline in the loop, so a state costs no procedure call; the
;;; weighted sums are kept by the scan itself ((%ergo-acc-next! sc x) adds
;;; x for the state just visited, with its weight, and moves on).

;; (%ergo-each-domain d f): f on each element of the list d, or on 0..d-1
;; for a count d (the variables of define-states).
(define (%ergo-each-domain d f)
  (cond
    ((exact-nonnegative-integer? d)
     (let loop ((i 0))
       (when (< i d)
         (f i)
         (loop (+ i 1)))))
    ((list? d)
     (let loop ((l d))
       (when (pair? l)
         (f (car l))
         (loop (cdr l)))))
    (else (raise-argument-error 'define-states "(or/c list? exact-nonnegative-integer?)" d))))

;; (%ergo-each-state s body ...): body in each state of s, in order.
(define-syntax %ergo-each-state
  (syntax-rules ()
    ((_ s body ...)
     (let ((sc (%ergo-scan s)))
       (let loop ()
         (when (%ergo-next! sc)
           body ...
           (loop)))))))

;; The same, loading every fluent of each state (for bodies that change
;; fluent cells: sequential effects).
(define-syntax %ergo-each-state-all
  (syntax-rules ()
    ((_ s body ...)
     (let ((sc (%ergo-scan s)))
       (let loop ()
         (when (%ergo-next-all! sc)
           body ...
           (loop)))))))

;; (%ergo-known-in s e): e in every state of s; its value in the last
;; state, or #f.
(define-syntax %ergo-known-in
  (syntax-rules ()
    ((_ s e)
     (let ((sc (%ergo-scan s)))
       (let loop ((r #t))
         (if (%ergo-next! sc)
             (let ((v e))
               (if v (loop v) (begin (%ergo-hide-fluents!) #f)))
             r))))))

;; (known? e): known to be true: e in every possible state.
(define-syntax known?
  (syntax-rules ()
    ((_ e) (%ergo-known-in (%ergo-states-for 'known?) e))))

;; (possible-values e): the values of e in the states, without repetitions
;; (equal?), first occurrences first.
(define-syntax possible-values
  (syntax-rules ()
    ((_ e)
     (let ((sc (%ergo-scan (%ergo-states-for 'possible-values))) (seen (make-hash)))
       (let loop ((out '()))
         (if (%ergo-next! sc)
             (let ((v e))
               (if (hash-ref seen v #f)
                   (loop out)
                   (begin
                     (hash-set! seen v #t)
                     (loop (cons v out)))))
             (reverse out)))))))

;; (%ergo-weighted what finish who x): the weighted statistic of the number
;; x over the states. A bare fluent is read from its column directly.
(define-syntax %ergo-weighted
  (syntax-rules ()
    ((_ what finish who x)
     (let* ((s (%ergo-states-for 'who)) (k (%ergo-fluent-of (lambda () x))))
       (if k
           (%ergo-column-stat s k 'what 'who)
           (let ((sc (%ergo-scan s)))
             (when (%ergo-next! sc)
               (let loop ()
                 (when (%ergo-acc-next! sc x) (loop))))
             (finish sc 'who)))))))

(define-syntax sample-mean
  (syntax-rules ()
    ((_ e) (%ergo-weighted mean %ergo-scan-mean sample-mean e))))

(define-syntax sample-variance
  (syntax-rules ()
    ((_ e) (%ergo-weighted variance %ergo-scan-variance sample-variance e))))

;; (belief e): the weight of the states where e is true over the total;
;; (belief e c): the belief in (and e c) over the belief in c.
(define-syntax belief
  (syntax-rules ()
    ((_ e)
     (let* ((s (%ergo-states-for 'belief)) (k (%ergo-fluent-of (lambda () e))))
       (if k
           (%ergo-column-stat s k 'belief 'belief)
           (let ((sc (%ergo-scan s)))
             (when (%ergo-next! sc)
               (let loop ()
                 (when (%ergo-acc-next! sc (if e 1 0)) (loop))))
             (%ergo-scan-mean sc 'belief)))))
    ((_ e c)
     (let ((sc (%ergo-scan (%ergo-states-for 'belief))))
       (when (%ergo-next! sc)
         (let loop ()
           (when (%ergo-cond-next! sc e c) (loop))))
       (%ergo-scan-conditional sc 'belief)))))
