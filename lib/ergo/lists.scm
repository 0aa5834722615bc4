;;; lists.scm — list procedures that call procedures (map, for-each, folds, filters).

(define (list-tail l k)
  (if (= k 0) l (list-tail (cdr l) (- k 1))))

(define map
  (case-lambda
    ((f l)
     (let loop ((l l) (acc '()))
       (if (pair? l) (loop (cdr l) (cons (f (car l)) acc)) (reverse acc))))
    ((f l1 l2)
     (let loop ((a l1) (b l2) (acc '()))
       (if (and (pair? a) (pair? b)) (loop (cdr a) (cdr b) (cons (f (car a) (car b)) acc)) (reverse acc))))
    ((f l . ls)
     (let loop ((ls (cons l ls)) (acc '()))
       (if (andmap pair? ls)
           (loop (map cdr ls) (cons (apply f (map car ls)) acc))
           (reverse acc))))))

(define for-each
  (case-lambda
    ((f l)
     (let loop ((l l))
       (when (pair? l) (f (car l)) (loop (cdr l)))))
    ((f l . ls)
     (let loop ((ls (cons l ls)))
       (when (andmap pair? ls)
         (apply f (map car ls))
         (loop (map cdr ls)))))))

(define (andmap f l . ls)
  (if (null? ls)
      (let loop ((l l))
        (cond ((null? l) #t)
              ((null? (cdr l)) (f (car l)))
              ((f (car l)) (loop (cdr l)))
              (else #f)))
      (let loop ((ls (cons l ls)))
        (cond ((not (andmap pair? ls)) #t)
              ((not (andmap pair? (map cdr ls))) (apply f (map car ls)))
              ((apply f (map car ls)) (loop (map cdr ls)))
              (else #f)))))

(define (assq x l) (cond ((null? l) #f) ((eq? x (caar l)) (car l)) (else (assq x (cdr l)))))
(define (memq x l) (cond ((null? l) #f) ((eq? x (car l)) l) (else (memq x (cdr l)))))
