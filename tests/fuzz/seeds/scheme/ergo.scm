(define-fluents n 0) (define-action inc n (+ n 1))
(ergo-do (:begin (:act inc) (:test (= n 1))))
(ergo-do (:star (:act inc)) (:test (= n 3)))
(ergo-simplan (lambda () (= n 2)) (list inc))
