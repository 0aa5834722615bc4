;;; sets.scm — racket/set (hash sets, and lists as sets), racket/dict on hashes and association lists,
;;; and racket/list's shuffle, cartesian-product, permutations, combinations and group-by.

;; --- sets -------------------------------------------------------------------------
;; A hash set is a %set struct around a hash table whose keys are the elements:
;; immutable for set, seteqv and seteq, mutable for mutable-set and the others;
;; equal?-, eqv?- or eq?-based. equal? compares sets by their elements. The
;; struct type is marked as racket/set's (%struct-type-is-set!), so the printer
;; shows (set 1 2) or #<set: 1 2> and `for` iterates over the elements, in the
;; table's order (hash-keys). As in Racket, set->list and set-map give the
;; reverse of that order.
;;
;; The generic operations also take lists as sets (Racket's fast path for
;; lists): membership by equal?, and results in the order Racket builds them.
(struct %set (table) #:transparent)
(%struct-type-is-set! struct:%set)

(define (set? v) (%set? v))
(define (generic-set? v) (or (%set? v) (list? v)))
(define (%set-mutable? s) (not (immutable? (%set-table s))))
(define (set-mutable? s) (and (%set? s) (%set-mutable? s)))
(define (set-equal? s) (and (%set? s) (hash-equal? (%set-table s))))
(define (set-eqv? s) (and (%set? s) (hash-eqv? (%set-table s))))
(define (set-eq? s) (and (%set? s) (hash-eq? (%set-table s))))

;; Racket's message for an argument that is no set at all.
;; `detail`, when given, is the label and value of the other argument Racket shows.
(define (%set-not-a-set who v . detail)
  (raise (make-exn:fail:contract
          (string-append
           (format "~a: contract violation:\n  expected: set?\n  given: ~e\n  argument position: 1st" who v)
           (if (null? detail) "" (format "\n  ~a: ~e" (car detail) (cadr detail))))
          (current-continuation-marks))))
(define (%check-set who s . detail)
  (unless (or (%set? s) (list? s)) (apply %set-not-a-set who s detail)))
(define (%set-check-immutable who s)
  (when (%set-mutable? s)
    (raise (make-exn:fail:contract
            (format "~a:\nexpected: (not/c (or/c set-mutable? set-weak?))\ngiven mutable set: ~e\nargument position: 1st" who s)
            (current-continuation-marks)))))
(define (%set-check-mutable who s . detail)
  (unless (and (%set? s) (%set-mutable? s))
    (if (%set? s)
        (raise (make-exn:fail:contract
                (format "~a:\nexpected: (or/c set-mutable? set-weak?)\ngiven immutable set: ~e\nargument position: 1st" who s)
                (current-continuation-marks)))
        (apply %set-not-a-set who s detail))))
;; The other set arguments of a binary operation on hash sets: hash sets of the
;; same equivalence (and, for the functional operations, not lists).
(define (%set-check-compatible who s others)
  (for ([o (in-list others)] [i (in-naturals 1)])
    (unless (or (%set? o) (list? o))
      (apply raise-argument-error who "generic-set?" i s others))
    (unless (and (%set? o) (%set-same-equivalence? s o))
      (raise (make-exn:fail:contract
              (format "~a: set arguments have incompatible equivalence predicates\n  first set: ~e\n  incompatible set: ~e" who s o)
              (current-continuation-marks))))))
(define (%set-same-equivalence? a b)
  (let ([ta (%set-table a)] [tb (%set-table b)])
    (cond [(hash-equal? ta) (hash-equal? tb)]
          [(hash-eqv? ta) (hash-eqv? tb)]
          [else (hash-eq? tb)])))
(define (%set-check-lists who s others)
  (for ([o (in-list others)] [i (in-naturals 1)])
    (unless (list? o) (apply raise-argument-error who "list?" i s others))))

;; --- construction
(define (%table-add table xs) (foldl (lambda (x t) (hash-set t x #t)) table xs))
(define (%set-fill! table xs) (for-each (lambda (x) (hash-set! table x #t)) xs) table)
(define (set . xs) (%set (%table-add (hash) xs)))
(define (seteqv . xs) (%set (%table-add (hasheqv) xs)))
(define (seteq . xs) (%set (%table-add (hasheq) xs)))
(define (mutable-set . xs) (%set (%set-fill! (make-hash) xs)))
(define (mutable-seteqv . xs) (%set (%set-fill! (make-hasheqv) xs)))
(define (mutable-seteq . xs) (%set (%set-fill! (make-hasheq) xs)))
(define (list->set l) (apply set l))
(define (list->seteq l) (apply seteq l))
(define (list->seteqv l) (apply seteqv l))
(define (list->mutable-set l) (apply mutable-set l))
(define (list->mutable-seteq l) (apply mutable-seteq l))
(define (list->mutable-seteqv l) (apply mutable-seteqv l))
(define-syntax-rule (for/set clauses body ...) (list->set (for/list clauses body ...)))
(define-syntax-rule (for*/set clauses body ...) (list->set (for*/list clauses body ...)))
(define-syntax-rule (for/seteq clauses body ...) (list->seteq (for/list clauses body ...)))
(define-syntax-rule (for*/seteq clauses body ...) (list->seteq (for*/list clauses body ...)))
(define-syntax-rule (for/seteqv clauses body ...) (list->seteqv (for/list clauses body ...)))
(define-syntax-rule (for*/seteqv clauses body ...) (list->seteqv (for*/list clauses body ...)))
(define-syntax-rule (for/mutable-set clauses body ...) (list->mutable-set (for/list clauses body ...)))
;; An empty set like s (same equivalence, same mutability).
(define (%set-empty-like s)
  (let ([t (%set-table s)])
    (%set (if (%set-mutable? s)
              (cond [(hash-equal? t) (make-hash)] [(hash-eqv? t) (make-hasheqv)] [else (make-hasheq)])
              (hash-clear t)))))

;; --- queries
(define (set-member? s x)
  (cond [(%set? s) (hash-has-key? (%set-table s) x)]
        [(list? s) (pair? (member x s))]
        [else (%set-not-a-set 'set-member? s "x argument..." x)]))
(define (set-count s)
  (cond [(%set? s) (hash-count (%set-table s))]
        [(list? s) (length s)]
        [else (%set-not-a-set 'set-count s)]))
(define (set-empty? s) (%check-set 'set-empty? s) (zero? (set-count s)))
;; The elements in iteration order.
(define (%set-elements s) (if (%set? s) (hash-keys (%set-table s)) s))
(define (set->list s) (%check-set 'set->list s) (if (%set? s) (reverse (%set-elements s)) s))
(define (in-set s) (%check-set 'in-set s) s)
(define (set-first s)
  (%check-set 'set-first s)
  (cond [(list? s) (car s)]
        [(set-empty? s) (raise-argument-error 'set-first "(and/c generic-set? (not/c set-empty?))" s)]
        [else (car (%set-elements s))]))
(define (set-rest s)
  (%check-set 'set-rest s)
  (cond [(list? s) (cdr s)]
        [else (%set-check-immutable 'set-rest s)
              (when (set-empty? s) (raise-argument-error 'set-rest "(and/c generic-set? (not/c set-empty?))" s))
              (set-remove s (set-first s))]))
(define (set-map s f) (%check-set 'set-map s "f argument..." f) (map f (set->list s)))
(define (set-for-each s f) (%check-set 'set-for-each s "f argument..." f) (for-each f (%set-elements s)))
(define (set-copy s)
  (unless (%set? s) (raise (make-exn:fail (format "set-copy: not implemented for ~e" s) (current-continuation-marks))))
  (let ([t (%set-table s)])
    (%set (%set-fill! (cond [(hash-equal? t) (make-hash)] [(hash-eqv? t) (make-hasheqv)] [else (make-hasheq)])
                  (%set-elements s)))))
(define (set-clear s)
  (cond [(list? s) '()]
        [else (%check-set 'set-clear s) (%set-check-immutable 'set-clear s) (%set-empty-like s)]))

;; --- functional updates
(define (%set-list-add l x) (if (member x l) l (cons x l)))
(define (set-add s x)
  (cond [(list? s) (%set-list-add s x)]
        [else (%check-set 'set-add s "x argument..." x) (%set-check-immutable 'set-add s) (%set (hash-set (%set-table s) x #t))]))
(define (set-remove s x)
  (cond [(list? s) (remove* (list x) s)]
        [else (%check-set 'set-remove s "x argument..." x) (%set-check-immutable 'set-remove s) (%set (hash-remove (%set-table s) x))]))
(define (set-union s . ss)
  (cond [(list? s)
         (%set-check-lists 'set-union s ss)
         (for*/fold ([acc s]) ([o (in-list ss)] [x (in-list o)]) (%set-list-add acc x))]
        [else
         (%check-set 'set-union s "rest args" ss) (%set-check-immutable 'set-union s) (%set-check-compatible 'set-union s ss)
         (%set (for/fold ([t (%set-table s)]) ([o (in-list ss)]) (%table-add t (%set-elements o))))]))
;; The elements of s that (keep? x) accepts: a list as Racket builds it, or a set.
(define (%set-select who s ss keep?)
  (cond [(list? s)
         (%set-check-lists who s ss)
         (for/fold ([acc '()]) ([x (in-list s)] #:when (keep? x)) (%set-list-add acc x))]
        [else
         (%check-set who s "rest args" ss) (%set-check-immutable who s) (%set-check-compatible who s ss)
         (%set (for/fold ([t (%set-table s)]) ([x (in-list (%set-elements s))] #:unless (keep? x))
                 (hash-remove t x)))]))
(define (set-intersect s . ss)
  (%set-select 'set-intersect s ss (lambda (x) (andmap (lambda (o) (set-member? o x)) ss))))
(define (set-subtract s . ss)
  (%set-select 'set-subtract s ss (lambda (x) (not (ormap (lambda (o) (set-member? o x)) ss)))))
(define (set-symmetric-difference s . ss)
  (cond [(list? s)
         (%set-check-lists 'set-symmetric-difference s ss)
         (for*/fold ([acc s]) ([o (in-list ss)] [x (in-list o)])
           (if (member x acc) (remove* (list x) acc) (%set-list-add acc x)))]
        [else
         (%check-set 'set-symmetric-difference s "rest args" ss) (%set-check-immutable 'set-symmetric-difference s)
         (%set-check-compatible 'set-symmetric-difference s ss)
         (%set (for*/fold ([t (%set-table s)]) ([o (in-list ss)] [x (in-list (%set-elements o))])
                 (if (hash-has-key? t x) (hash-remove t x) (hash-set t x #t))))]))

;; --- comparisons
(define (%set-check-pair who a b)
  (%check-set who a "set2 argument..." b)
  (if (list? a)
      (unless (list? b) (raise-argument-error who "list?" b))
      (%set-check-compatible who a (list b))))
(define (subset? a b)
  (%set-check-pair 'subset? a b)
  (andmap (lambda (x) (set-member? b x)) (%set-elements a)))
(define (proper-subset? a b)
  (%set-check-pair 'proper-subset? a b)
  (and (subset? a b) (not (subset? b a))))
(define (set=? a b)
  (%set-check-pair 'set=? a b)
  (and (subset? a b) (subset? b a)))

;; --- mutable sets
(define (set-add! s x) (%set-check-mutable 'set-add! s "x argument..." x) (hash-set! (%set-table s) x #t))
(define (set-remove! s x) (%set-check-mutable 'set-remove! s "x argument..." x) (hash-remove! (%set-table s) x))
(define (set-clear! s) (%set-check-mutable 'set-clear! s) (hash-clear! (%set-table s)))
(define (%set-check-mutable-others who s ss)
  (%set-check-mutable who s)
  (%set-check-compatible who s ss))
(define (set-union! s . ss)
  (%set-check-mutable-others 'set-union! s ss)
  (for* ([o (in-list ss)] [x (in-list (%set-elements o))]) (hash-set! (%set-table s) x #t)))
(define (set-intersect! s . ss)
  (%set-check-mutable-others 'set-intersect! s ss)
  (for ([x (in-list (%set-elements s))] #:unless (andmap (lambda (o) (set-member? o x)) ss))
    (hash-remove! (%set-table s) x)))
(define (set-subtract! s . ss)
  (%set-check-mutable-others 'set-subtract! s ss)
  (for ([x (in-list (%set-elements s))] #:when (ormap (lambda (o) (set-member? o x)) ss))
    (hash-remove! (%set-table s) x)))
(define (set-symmetric-difference! s . ss)
  (%set-check-mutable-others 'set-symmetric-difference! s ss)
  (for* ([o (in-list ss)] [x (in-list (%set-elements o))])
    (if (hash-has-key? (%set-table s) x) (hash-remove! (%set-table s) x) (hash-set! (%set-table s) x #t))))

;; --- dictionaries: hash tables and association lists -------------------------------------
(define (%dict-alist? d) (and (list? d) (andmap pair? d)))
(define (%check-dict who d) (unless (or (hash? d) (%dict-alist? d) (vector? d)) (raise-argument-error who "dict?" d)))
(define (dict? d) (or (hash? d) (vector? d) (%dict-alist? d)))
(define %no-default (string->uninterned-symbol "no-default"))
(define (dict-ref d k [default %no-default])
  (%check-dict 'dict-ref d)
  (cond ((hash? d) (if (eq? default %no-default) (hash-ref d k) (hash-ref d k default)))
        ((vector? d) (vector-ref d k))
        (else (let ((p (assoc k d)))
                (cond (p (cdr p))
                      ((eq? default %no-default) (error 'dict-ref "no value for key: ~e in: ~e" k d))
                      ((procedure? default) (default))
                      (else default))))))
(define (dict-set d k v)
  (%check-dict 'dict-set d)
  (if (hash? d)
      (hash-set d k v)
      (let loop ((l d) (acc '()))
        (cond ((null? l) (reverse (cons (cons k v) acc)))
              ((equal? (caar l) k) (append (reverse acc) (cons (cons k v) (cdr l))))
              (else (loop (cdr l) (cons (car l) acc)))))))
(define (dict-set! d k v) (hash-set! d k v))
(define (dict-remove d k)
  (%check-dict 'dict-remove d)
  (if (hash? d) (hash-remove d k) (filter (lambda (p) (not (equal? (car p) k))) d)))
(define (dict-has-key? d k)
  (%check-dict 'dict-has-key? d)
  (if (hash? d) (hash-has-key? d k) (and (assoc k d) #t)))
(define (dict-keys d) (%check-dict 'dict-keys d) (if (hash? d) (hash-keys d) (map car d)))
(define (dict-values d) (%check-dict 'dict-values d) (if (hash? d) (hash-values d) (map cdr d)))
(define (dict->list d) (%check-dict 'dict->list d) (if (hash? d) (hash->list d) d))
(define (dict-count d) (%check-dict 'dict-count d) (if (hash? d) (hash-count d) (length d)))
(define (dict-map d f) (map (lambda (p) (f (car p) (cdr p))) (dict->list d)))
(define (dict-for-each d f) (for-each (lambda (p) (f (car p) (cdr p))) (dict->list d)))
(define (dict-update d k f [default %no-default])
  (dict-set d k (f (dict-ref d k default))))

;; --- racket/list extras ------------------------------------------------------------
(define (shuffle l)
  (let ((v (list->vector l)))
    (let loop ((i (- (vector-length v) 1)))
      (when (> i 0)
        (let* ((j (random (+ i 1))) (t (vector-ref v i)))
          (vector-set! v i (vector-ref v j))
          (vector-set! v j t)
          (loop (- i 1)))))
    (vector->list v)))
(define (cartesian-product . ls)
  (if (null? ls) '(()) (let ((rest (apply cartesian-product (cdr ls))))
                         (append-map (lambda (x) (map (lambda (r) (cons x r)) rest)) (car ls)))))
;; Permutations in Racket's order: the first is l itself, the last its
;; reverse, and reversing each permutation of (reverse l) gives them in
;; lexicographic order (of positions, so equal elements are not merged).
(define (%next-permutation! p)  ; p: a vector of indices; #f after the last
  (let ([n (vector-length p)])
    (let find ([i (- n 2)])
      (cond [(< i 0) #f]
            [(>= (vector-ref p i) (vector-ref p (+ i 1))) (find (- i 1))]
            [else
             (let pick ([j (- n 1)])
               (if (> (vector-ref p j) (vector-ref p i))
                   (let ([t (vector-ref p i)])
                     (vector-set! p i (vector-ref p j))
                     (vector-set! p j t))
                   (pick (- j 1))))
             (let flip ([a (+ i 1)] [b (- n 1)])
               (when (< a b)
                 (let ([t (vector-ref p a)])
                   (vector-set! p a (vector-ref p b))
                   (vector-set! p b t)
                   (flip (+ a 1) (- b 1)))))
             #t]))))
(define (%permutations who l)
  (unless (list? l) (raise-argument-error who "list?" l))
  (let* ([v (list->vector (reverse l))]
         [p (build-vector (vector-length v) values)])
    (define (current) (for/fold ([acc '()]) ([i (in-vector p)]) (cons (vector-ref v i) acc)))
    (let loop ([acc (list (current))])
      (if (%next-permutation! p) (loop (cons (current) acc)) (reverse acc)))))
(define (permutations l) (%permutations 'permutations l))
;; A list, so built in full (Racket's is lazy).
(define (in-permutations l) (%permutations 'in-permutations l))

;; Combinations in Racket's order: all of them as binary counting over the
;; positions (the first element is the lowest bit); k of them in
;; lexicographic order of positions.
(define (%combinations l k)
  (unless (list? l) (raise-argument-error 'in-combinations "list?" l))
  (when (and k (not (exact-nonnegative-integer? k)))
    (raise-argument-error 'in-combinations "exact-nonnegative-integer?" 1 l k))
  (define (choose l k)
    (cond [(= k 0) '(())]
          [(null? l) '()]
          [else (append (map (lambda (c) (cons (car l) c)) (choose (cdr l) (- k 1)))
                        (choose (cdr l) k))]))
  (if k
      (choose l k)
      (for/fold ([subsets '(())]) ([x (in-list l)])
        (append subsets (map (lambda (s) (append s (list x))) subsets)))))
(define (combinations l [k #f]) (%combinations l k))
(define (in-combinations l [k #f]) (%combinations l k))

;; The elements grouped by (key x), groups in order of first appearance.
(define (group-by key l [same? equal?])
  (let loop ((l l) (groups '()))
    (if (null? l)
        (reverse (map reverse groups))
        (let* ((k (key (car l)))
               (g (findf (lambda (g) (same? (key (car g)) k)) groups)))
          (if g
              (loop (cdr l) (map (lambda (h) (if (eq? h g) (cons (car l) h) h)) groups))
              (loop (cdr l) (cons (list (car l)) groups)))))))
