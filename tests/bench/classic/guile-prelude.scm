;;; guile-prelude.scm — (time expr) for Guile, printing cpu time as Racket's time does.
(define-syntax time
  (syntax-rules ()
    ((_ e)
     (let* ((t0 (get-internal-run-time))
            (v e)
            (t1 (get-internal-run-time)))
       (display "cpu time: ")
       (display (quotient (* 1000 (- t1 t0)) internal-time-units-per-second))
       (newline)
       v))))
