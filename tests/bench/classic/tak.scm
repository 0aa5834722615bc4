;;; tak.scm — the Takeuchi function: deep non-tail recursion with three arguments.
(define (tak x y z)
  (if (< y x)
      (tak (tak (- x 1) y z)
           (tak (- y 1) z x)
           (tak (- z 1) x y))
      z))

;; tak 32 16 8, twice
(define (bench) (list (tak 32 16 8) (tak 32 16 8)))
