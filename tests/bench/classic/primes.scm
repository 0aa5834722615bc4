;;; primes.scm — the primes below a bound by sieving a list: allocation of short lists.
(define (numbers-from a b)
  (if (> a b) '() (cons a (numbers-from (+ a 1) b))))

(define (without-multiples p lst)
  (cond ((null? lst) '())
        ((= (remainder (car lst) p) 0) (without-multiples p (cdr lst)))
        (else (cons (car lst) (without-multiples p (cdr lst))))))

(define (sieve lst)
  (if (null? lst)
      '()
      (cons (car lst) (sieve (without-multiples (car lst) (cdr lst))))))

(define (primes-to n) (sieve (numbers-from 2 n)))

;; the primes to 1000 (168 of them), 1000 times
(define (bench)
  (let repeat ((i 0) (count 0))
    (if (= i 1000) count (repeat (+ i 1) (length (primes-to 1000))))))
