;;; states.scm — known?, possible-values, belief, sample-mean, sample-variance: loops over the possible states.
;;;
;;; Each form runs one loop over the states of the current set (see
;;; src/ergo/states.hpp): %ergo-scan-start loads the columns that are the
;;; same in every state into the fluent cells and returns the number of
;;; states (1 while there is a single state, whose fluents are already in
;;; their cells); %ergo-load-state! loads the other columns of state i. The
;;; expression is then evaluated inline, so a state costs no procedure call.
;;; Sums are kept by an accumulator object in C++ (%ergo-acc), which reads
;;; the weight of state i itself.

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
     (let ((n (%ergo-scan-start s)))
       (let loop ((i 0))
         (when (< i n)
           (%ergo-load-state! s i)
           body ...
           (loop (+ i 1))))))))

;; The same, loading every fluent of each state (for bodies that change
;; fluent cells: sequential effects).
(define-syntax %ergo-each-state-all
  (syntax-rules ()
    ((_ s body ...)
     (let ((n (%ergo-scan-start s)))
       (let loop ((i 0))
         (when (< i n)
           (%ergo-load-state-all! s i)
           body ...
           (loop (+ i 1))))))))

;; (%ergo-known-in s e): e in every state of s; its value in the last
;; state, or #f.
(define-syntax %ergo-known-in
  (syntax-rules ()
    ((_ s0 e)
     (let* ((s s0) (n (%ergo-scan-start s)))
       (let loop ((i 0) (r #t))
         (if (< i n)
             (begin
               (%ergo-load-state! s i)
               (let ((v e))
                 (if v (loop (+ i 1) v) #f)))
             r))))))

;; (known? e): known to be true: e in every possible state.
(define-syntax known?
  (syntax-rules ()
    ((_ e) (%ergo-known-in (%ergo-states) e))))

;; (possible-values e): the values of e in the states, without repetitions
;; (equal?), first occurrences first.
(define-syntax possible-values
  (syntax-rules ()
    ((_ e)
     (let* ((s (%ergo-states)) (n (%ergo-scan-start s)) (seen (make-hash)))
       (let loop ((i 0) (out '()))
         (if (< i n)
             (begin
               (%ergo-load-state! s i)
               (let ((v e))
                 (if (hash-ref seen v #f)
                     (loop (+ i 1) out)
                     (begin
                       (hash-set! seen v #t)
                       (loop (+ i 1) (cons v out))))))
             (reverse out)))))))

;; The weighted statistics: (%ergo-acc-add! acc i x) adds the number x of
;; state i; (%ergo-acc-cond! acc i e c) adds the truth of e and c.
(define-syntax %ergo-weighted
  (syntax-rules ()
    ((_ finish who e)
     (let* ((s (%ergo-states)) (n (%ergo-scan-start s)) (acc (%ergo-acc s)))
       (let loop ((i 0))
         (when (< i n)
           (%ergo-load-state! s i)
           (%ergo-acc-add! acc i e)
           (loop (+ i 1))))
       (finish acc 'who)))))

(define-syntax sample-mean
  (syntax-rules ()
    ((_ e) (%ergo-weighted %ergo-acc-mean sample-mean e))))

(define-syntax sample-variance
  (syntax-rules ()
    ((_ e) (%ergo-weighted %ergo-acc-variance sample-variance e))))

;; (belief e): the weight of the states where e is true over the total;
;; (belief e c): the belief in (and e c) over the belief in c.
(define-syntax belief
  (syntax-rules ()
    ((_ e) (%ergo-weighted %ergo-acc-mean belief (if e 1 0)))
    ((_ e c)
     (let* ((s (%ergo-states)) (n (%ergo-scan-start s)) (acc (%ergo-acc s)))
       (let loop ((i 0))
         (when (< i n)
           (%ergo-load-state! s i)
           (%ergo-acc-cond! acc i (and e #t) (and c #t))
           (loop (+ i 1))))
       (%ergo-acc-conditional acc 'belief)))))
