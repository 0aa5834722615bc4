;;; walk.scm — searches that take long on purpose: x is 0, and only a plan of n moves makes it n.
(define-fluents x 0)
(define-action inc! x (+ x 1))
(define-action dec! x (- x 1))
(define (walk n) (:begin (:star (:choose (:act dec!) (:act inc!))) (:test (= x n))))
(define (plan n) (ergo-simplan (lambda () (= x n)) (list dec! inc!) #:steps n))
