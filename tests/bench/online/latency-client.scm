;;; latency-client.scm — the peer of the latency benchmark: sends (ping! k), times the
;;; arrival of (pong! k), N times, pausing PAUSE s between rounds (the output interface
;;; of an online run rests 0.1 s after each action), then prints median and 99th percentile.
;;; Usage: ergo -f latency-client.scm -m PORT N PAUSE
(define (main port n pause)
  (define rounds (string->number n))
  (define rest (string->number pause))
  (define-values (in out) (tcp-connect "127.0.0.1" (string->number port)))
  (define times
    (for/list ((k rounds))
      (sleep rest)
      (let ((t0 (current-inexact-milliseconds)))
        (write (list 'ping! k) out)
        (newline out)
        (flush-output out)
        (let loop ()
          (let ((reply (read in)))
            (cond ((eof-object? reply) (error "the robot went away"))
                  ((equal? reply (list 'pong! k)) (- (current-inexact-milliseconds) t0))
                  (else (loop))))))))
  (displayln 'stop! out)
  (flush-output out)
  (let* ((sorted (list->vector (sort times <)))
         (pick (lambda (q) (vector-ref sorted (min (- rounds 1) (inexact->exact (floor (* q rounds))))))))
    (printf "rounds: ~a\nmedian: ~a ms\np99: ~a ms\nmax: ~a ms\n" rounds
            (/ (round (* 1000 (pick 0.5))) 1000.0) (/ (round (* 1000 (pick 0.99))) 1000.0)
            (/ (round (* 1000 (vector-ref sorted (- rounds 1)))) 1000.0))))
