;;; fib.scm — doubly recursive Fibonacci: procedure calls and fixnum arithmetic.
(define (fib n)
  (if (< n 2)
      n
      (+ (fib (- n 1)) (fib (- n 2)))))

;; fib 35, twice: 2 * 9227465
(define (bench) (+ (fib 35) (fib 35)))
