;;; guile-compat.scm — the Racket procedure names the benchmarks use, for Guile.
(define (make-hash) (make-hash-table))
