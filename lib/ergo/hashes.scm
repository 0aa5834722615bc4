;;; hashes.scm — hash-table procedures that call procedures: hash-map, hash-for-each, hash-update ...

;; A unique value that no table holds: what %hash-ref/default returns for
;; a missing key.
(define %absent (box 'absent))

(define (%check-mutable-hash who h . args)
  (unless (and (hash? h) (not (immutable? h)))
    (if (null? args)
        (raise-argument-error who "(and/c hash? (not/c immutable?))" h)
        (apply raise-argument-error who "(and/c hash? (not/c immutable?))" 0 h args))))
(define (%check-immutable-hash who h)
  (unless (and (hash? h) (immutable? h))
    (raise-argument-error who "(and/c hash? immutable?)" h)))

(define (%failure-value who key fail)
  (cond ((eq? fail %absent) (%contract-error who "no value found for key: ~e" key))
        ((procedure? fail) (fail))
        (else fail)))

;; (hash-ref! h k v): the value of k, storing v (or the result of calling
;; it) first when k is absent
(define (hash-ref! h k v)
  (%check-mutable-hash 'hash-ref! h k v)
  (let ((x (%hash-ref/default h k %absent)))
    (if (eq? x %absent)
        (let ((x (if (procedure? v) (v) v)))
          (hash-set! h k x)
          x)
        x)))

(define (hash-update! h k f [fail %absent])
  (%check-mutable-hash 'hash-update! h)
  (%check-procedure 'hash-update! f 1 "(any/c . -> . any/c)")
  (let ((x (%hash-ref/default h k %absent)))
    (hash-set! h k (f (if (eq? x %absent) (%failure-value 'hash-update! k fail) x)))))

(define (hash-update h k f [fail %absent])
  (%check-immutable-hash 'hash-update h)
  (%check-procedure 'hash-update f 1 "(any/c . -> . any/c)")
  (let ((x (%hash-ref/default h k %absent)))
    (hash-set h k (f (if (eq? x %absent) (%failure-value 'hash-update k fail) x)))))

;; (hash-map h f [try-order?]): the results of (f key value), in the
;; table's order or, with try-order?, in printing order
(define (hash-map h f [try-order? #f])
  (unless (hash? h) (raise-argument-error 'hash-map "hash?" h))
  (%check-procedure 'hash-map f 2 "(procedure-arity-includes/c 2)")
  (let loop ((l (hash->list h try-order?)) (acc '()))
    (if (pair? l)
        (loop (cdr l) (cons (f (caar l) (cdar l)) acc))
        (reverse acc))))

(define (hash-for-each h f [try-order? #f])
  (unless (hash? h) (raise-argument-error 'hash-for-each "hash?" h))
  (%check-procedure 'hash-for-each f 2 "(procedure-arity-includes/c 2)")
  (let loop ((l (hash->list h try-order?)))
    (when (pair? l)
      (f (caar l) (cdar l))
      (loop (cdr l)))))

(define (hash-keys-subset? a b)
  (unless (hash? a) (raise-argument-error 'hash-keys-subset? "hash?" 0 a b))
  (unless (hash? b) (raise-argument-error 'hash-keys-subset? "hash?" 1 a b))
  (and (<= (hash-count a) (hash-count b))
       (andmap (lambda (k) (hash-has-key? b k)) (hash-keys a))))
