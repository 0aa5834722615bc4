;;; lists.scm — list procedures that call procedures: map, folds, filters, sort, and the book's mapping functions.
;;;
;;; Every loop here is iterative (results are accumulated, then reversed
;;; without mutation, so a continuation captured inside a callback may be
;;; re-entered safely), and the argument checks are done up front by the
;;; %check-... primitives of list_prims.cpp, which word errors as Racket does.

;; --- helpers for several lists ------------------------------------------------

(define (%cars ls) (if (null? ls) '() (cons (caar ls) (%cars (cdr ls)))))
(define (%cdrs ls) (if (null? ls) '() (cons (cdar ls) (%cdrs (cdr ls)))))

;; --- map and friends ------------------------------------------------------------

(define map
  (case-lambda
    ((f l)
     (%check-lists 'map f l)
     (let loop ((l l) (acc '()))
       (if (pair? l) (loop (cdr l) (cons (f (car l)) acc)) (reverse acc))))
    ;; several lists: as long as the shortest, which R7RS allows (Racket
    ;; requires equal lengths); the others may be circular
    ((f l1 l2)
     (let loop ((a l1) (b l2) (n (%check-lists/shortest 'map f l1 l2)) (acc '()))
       (if (> n 0) (loop (cdr a) (cdr b) (- n 1) (cons (f (car a) (car b)) acc)) (reverse acc))))
    ((f l . ls)
     (let loop ((ls (cons l ls)) (n (apply %check-lists/shortest 'map f l ls)) (acc '()))
       (if (> n 0)
           (loop (%cdrs ls) (- n 1) (cons (apply f (%cars ls)) acc))
           (reverse acc))))))

(define for-each
  (case-lambda
    ((f l)
     (%check-lists 'for-each f l)
     (let loop ((l l))
       (when (pair? l) (f (car l)) (loop (cdr l)))))
    ((f l . ls)
     (let loop ((ls (cons l ls)) (n (apply %check-lists/shortest 'for-each f l ls)))
       (when (> n 0)
         (apply f (%cars ls))
         (loop (%cdrs ls) (- n 1)))))))

;; andmap: #t for empty lists, else the value of the last call (a tail call)
(define andmap
  (case-lambda
    ((f l)
     (%check-lists 'andmap f l)
     (or (null? l)
         (let loop ((l l))
           (if (null? (cdr l))
               (f (car l))
               (and (f (car l)) (loop (cdr l)))))))
    ((f l . ls)
     (apply %check-lists 'andmap f l ls)
     (or (null? l)
         (let loop ((ls (cons l ls)))
           (if (null? (cdar ls))
               (apply f (%cars ls))
               (and (apply f (%cars ls)) (loop (%cdrs ls)))))))))

;; ormap: #f for empty lists, else the first true value
(define ormap
  (case-lambda
    ((f l)
     (%check-lists 'ormap f l)
     (and (pair? l)
          (let loop ((l l))
            (if (null? (cdr l))
                (f (car l))
                (or (f (car l)) (loop (cdr l)))))))
    ((f l . ls)
     (apply %check-lists 'ormap f l ls)
     (and (pair? l)
          (let loop ((ls (cons l ls)))
            (if (null? (cdar ls))
                (apply f (%cars ls))
                (or (apply f (%cars ls)) (loop (%cdrs ls)))))))))

;; The book's names for andmap and ormap.
(define and-map andmap)
(define or-map ormap)

(define (append-map f l . ls)
  (apply %check-lists 'map f l ls)
  (append* (apply map f l ls)))

;; (sum-map f l ...) and (product-map f l ...): the results of f added or
;; multiplied together, left to right (the book's System/misc.scm).
(define (sum-map f l . ls)
  (apply %check-lists 'map f l ls)
  (let loop ((xs (apply map f l ls)) (acc 0))
    (if (pair? xs) (loop (cdr xs) (+ acc (car xs))) acc)))
(define (product-map f l . ls)
  (apply %check-lists 'map f l ls)
  (let loop ((xs (apply map f l ls)) (acc 1))
    (if (pair? xs) (loop (cdr xs) (* acc (car xs))) acc)))

;; --- folds ------------------------------------------------------------------------

(define foldl
  (case-lambda
    ((f init l)
     (%check-fold 'foldl f init l)
     (let loop ((l l) (acc init))
       (if (pair? l) (loop (cdr l) (f (car l) acc)) acc)))
    ((f init l . ls)
     (apply %check-fold 'foldl f init l ls)
     (let loop ((ls (cons l ls)) (acc init))
       (if (pair? (car ls))
           (loop (%cdrs ls) (apply f (append (%cars ls) (list acc))))
           acc)))))

;; foldr walks reversed copies, so it needs no stack either.
(define foldr
  (case-lambda
    ((f init l)
     (%check-fold 'foldr f init l)
     (let loop ((l (reverse l)) (acc init))
       (if (pair? l) (loop (cdr l) (f (car l) acc)) acc)))
    ((f init l . ls)
     (apply %check-fold 'foldr f init l ls)
     (let loop ((ls (map reverse (cons l ls))) (acc init))
       (if (pair? (car ls))
           (loop (%cdrs ls) (apply f (append (%cars ls) (list acc))))
           acc)))))

;; --- filtering ----------------------------------------------------------------------

(define (filter f l)
  (%check-procedure 'filter f 1 "(any/c . -> . any/c)")
  (%check-list 'filter l)
  (let loop ((l l) (acc '()))
    (cond ((null? l) (reverse acc))
          ((f (car l)) (loop (cdr l) (cons (car l) acc)))
          (else (loop (cdr l) acc)))))

(define (filter-not f l)
  (%check-procedure 'filter-not f 1 "(any/c . -> . any/c)")
  (%check-list 'filter-not l)
  (let loop ((l l) (acc '()))
    (cond ((null? l) (reverse acc))
          ((f (car l)) (loop (cdr l) acc))
          (else (loop (cdr l) (cons (car l) acc))))))

;; (remf f l): l without its first element satisfying f
(define (remf f l)
  (%check-procedure 'remf f 1 "procedure?")
  (%check-list 'remf l)
  (let loop ((l l) (acc '()))
    (cond ((null? l) (reverse acc))
          ((f (car l)) (append (reverse acc) (cdr l)))
          (else (loop (cdr l) (cons (car l) acc))))))

(define (partition f l)
  (%check-procedure 'partition f 1 "(any/c . -> . any/c)" 0 f l)
  (%check-list 'partition l 1 f l)
  (let loop ((l l) (yes '()) (no '()))
    (cond ((null? l) (values (reverse yes) (reverse no)))
          ((f (car l)) (loop (cdr l) (cons (car l) yes) no))
          (else (loop (cdr l) yes (cons (car l) no))))))

(define (filter-map f l . ls)
  (apply %check-procedure 'filter-map f #f "procedure?" 0 f l ls)
  (apply %check-lists 'filter-map f l ls)
  (let loop ((ls (cons l ls)) (acc '()))
    (if (pair? (car ls))
        (let ((v (apply f (%cars ls))))
          (loop (%cdrs ls) (if v (cons v acc) acc)))
        (reverse acc))))

(define (count f l . ls)
  (apply %check-procedure 'count f #f "procedure?" 0 f l ls)
  (apply %check-list 'count l 1 f l ls)
  (apply %check-lists 'count f l ls)
  (let loop ((ls (cons l ls)) (n 0))
    (if (pair? (car ls))
        (loop (%cdrs ls) (if (apply f (%cars ls)) (+ n 1) n))
        n)))

;; --- searching with a predicate ---------------------------------------------------------

(define (%not-a-list who l) (%contract-error who "not a proper list: ~e" l))

(define (findf f l)
  (%check-procedure 'findf f 1 "(any/c . -> . any/c)")
  (let loop ((x l))
    (cond ((pair? x) (if (f (car x)) (car x) (loop (cdr x))))
          ((null? x) #f)
          (else (%not-a-list 'findf l)))))

(define (memf f l)
  (%check-procedure 'memf f 1 "(any/c . -> . any/c)")
  (let loop ((x l))
    (cond ((pair? x) (if (f (car x)) x (loop (cdr x))))
          ((null? x) #f)
          (else (%not-a-list 'memf l)))))

(define (assf f l)
  (%check-procedure 'assf f 1 "(any/c . -> . any/c)")
  (let loop ((x l))
    (cond ((pair? x) (if (f (caar x)) (car x) (loop (cdr x))))
          ((null? x) #f)
          (else (%not-a-list 'assf l)))))

(define (index-where l f)
  (%check-list 'index-where l 0 l f)
  (let loop ((l l) (i 0))
    (cond ((null? l) #f)
          ((f (car l)) i)
          (else (loop (cdr l) (+ i 1))))))

(define (indexes-where l f)
  (%check-list 'indexes-where l 0 l f)
  (let loop ((l l) (i 0) (acc '()))
    (cond ((null? l) (reverse acc))
          ((f (car l)) (loop (cdr l) (+ i 1) (cons i acc)))
          (else (loop (cdr l) (+ i 1) acc)))))

(define (takef l f)
  (let loop ((l l) (acc '()))
    (if (and (pair? l) (f (car l))) (loop (cdr l) (cons (car l) acc)) (reverse acc))))

(define (dropf l f)
  (let loop ((l l))
    (if (and (pair? l) (f (car l))) (loop (cdr l)) l)))

(define (splitf-at l f)
  (let loop ((l l) (acc '()))
    (if (and (pair? l) (f (car l)))
        (loop (cdr l) (cons (car l) acc))
        (values (reverse acc) l))))

(define (list-update l k f)
  (list-set l k (f (list-ref l k))))

;; --- building lists ------------------------------------------------------------------

(define (build-list n f)
  (unless (%index? n) (raise-argument-error 'build-list "exact-nonnegative-integer?" n))
  (%check-procedure 'build-list f 1 "(exact-nonnegative-integer? . -> . any/c)")
  (let loop ((i 0) (acc '()))
    (if (= i n) (reverse acc) (loop (+ i 1) (cons (f i) acc)))))

(define (%check-real who x) (unless (number? x) (raise-argument-error who "real?" x)))

(define (%range start end step inclusive?)
  (%check-real 'in-range start)
  (%check-real 'in-range end)
  (%check-real 'in-range step)
  (let ((more? (if (< step 0)
                   (if inclusive? >= >)
                   (if inclusive? <= <))))
    (let loop ((x start) (acc '()))
      (if (more? x end) (loop (+ x step) (cons x acc)) (reverse acc)))))

(define range
  (case-lambda
    ((end) (%range 0 end 1 #f))
    ((start end) (%range start end 1 #f))
    ((start end step) (%range start end step #f))))

(define (inclusive-range start end [step 1]) (%range start end step #t))

;; (iota count [start step]): the book's (iota 5) is '(0 1 2 3 4).
(define (iota n [start 0] [step 1])
  (unless (%index? n) (raise-argument-error 'iota "exact-nonnegative-integer?" n))
  (let loop ((i (- n 1)) (acc '()))
    (if (< i 0) acc (loop (- i 1) (cons (+ start (* i step)) acc)))))

;; --- sorting ------------------------------------------------------------------------

;; (sort l less? #:key key #:cache-keys? cache?): stable; the sorting itself
;; is %sort (list_prims.cpp).
(define (sort l less? #:key [key #f] #:cache-keys? [cache? #f])
  (%check-list 'sort l)
  (%check-procedure 'sort less? 2 "(any/c any/c . -> . any/c)")
  (when key (%check-procedure 'sort key 1 "(any/c . -> . any/c)"))
  (%sort l less? key cache?))

;; --- duplicates and extremes ---------------------------------------------------------

(define (%table-for same?)
  (cond ((eq? same? equal?) (make-hash))
        ((eq? same? eq?) (make-hasheq))
        ((eq? same? eqv?) (make-hasheqv))
        (else #f)))

(define (remove-duplicates l [same? equal?] #:key [key #f])
  (%check-list 'remove-duplicates l)
  (let ((seen (%table-for same?)))
    (let loop ((l l) (acc '()) (keys '()))
      (if (null? l)
          (reverse acc)
          (let ((k (if key (key (car l)) (car l))))
            (cond ((if seen (hash-ref seen k #f) (memf (lambda (k2) (same? k2 k)) keys))
                   (loop (cdr l) acc keys))
                  (seen (hash-set! seen k #t) (loop (cdr l) (cons (car l) acc) keys))
                  (else (loop (cdr l) (cons (car l) acc) (cons k keys)))))))))

;; (check-duplicates l [same?] #:key key): the first element that
;; duplicates an earlier one, or #f
(define (check-duplicates l [same? equal?] #:key [key (lambda (x) x)])
  (%check-list 'check-duplicates l)
  (let ((seen (%table-for same?)))
    (let loop ((l l) (keys '()))
      (if (null? l)
          #f
          (let ((k (key (car l))))
            (cond ((if seen (hash-ref seen k #f) (memf (lambda (k2) (same? k2 k)) keys)) (car l))
                  (seen (hash-set! seen k #t) (loop (cdr l) keys))
                  (else (loop (cdr l) (cons k keys)))))))))

(define (%extreme who better? f l)
  (%check-procedure who f 1 "(any/c . -> . real?)" 0 f l)
  (unless (and (pair? l) (list? l))
    (raise-argument-error who "(and/c list? (not/c empty?))" 1 f l))
  (define (score x)
    (let ((r (f x)))
      (unless (number? r) (%contract-error who "contract violation\n  expected: real?\n  result: ~e" r))
      r))
  (let loop ((best (car l)) (best-score (score (car l))) (l (cdr l)))
    (if (null? l)
        best
        (let ((s (score (car l))))
          (if (better? s best-score)
              (loop (car l) s (cdr l))
              (loop best best-score (cdr l)))))))

(define (argmin f l) (%extreme 'argmin < f l))
(define (argmax f l) (%extreme 'argmax > f l))
