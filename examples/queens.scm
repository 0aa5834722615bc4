;;; queens.scm — count the solutions of the n-queens puzzle (a plain Scheme example).
;;; Run: build/ergo -f examples/queens.scm -m 8

(define (safe? col placed)
  (let loop ((rest placed) (distance 1))
    (or (null? rest)
        (and (not (= (car rest) col))
             (not (= (abs (- (car rest) col)) distance))
             (loop (cdr rest) (+ distance 1))))))

(define (count-solutions n)
  (let place ((row 0) (placed '()))
    (if (= row n)
        1
        (let try ((col 0) (total 0))
          (if (= col n)
              total
              (try (+ col 1)
                   (if (safe? col placed)
                       (+ total (place (+ row 1) (cons col placed)))
                       total)))))))

(define (main [n "8"])
  (count-solutions (string->number n)))
