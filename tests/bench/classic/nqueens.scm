;;; nqueens.scm — the solutions of the n-queens puzzle: lists, recursion, small fixnums.
;; A partial solution is the list of the columns of the queens placed so far,
;; the most recent first; a queen in column c is safe when no earlier queen
;; shares its column or one of its diagonals.
(define (safe? c placed)
  (let check ((rest placed) (distance 1))
    (cond ((null? rest) #t)
          ((let ((q (car rest)))
             (or (= q c) (= q (+ c distance)) (= q (- c distance))))
           #f)
          (else (check (cdr rest) (+ distance 1))))))

(define (count-solutions n)
  (let place ((row 0) (placed '()))
    (if (= row n)
        1
        (let try ((c 0) (total 0))
          (if (= c n)
              total
              (try (+ c 1)
                   (if (safe? c placed)
                       (+ total (place (+ row 1) (cons c placed)))
                       total)))))))

;; 10 queens (724 solutions), 20 times
(define (bench)
  (let repeat ((i 0) (sum 0))
    (if (= i 20) sum (repeat (+ i 1) (+ sum (count-solutions 10))))))
