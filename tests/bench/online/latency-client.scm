;;; latency-client.scm — the peer of the online benchmark. Round trips: send (ping! k),
;;; time the arrival of (pong! k), ROUNDS times, pausing PAUSE s between rounds (0: back
;;; to back). Then a flood: FLOOD tick! actions as fast as the socket takes them, followed
;;; by one more ping, timed until its pong: how fast a run absorbs exogenous actions.
;;; Prints one markdown table row: rest, rounds, round trips a second, median, p99, max,
;;; exogenous actions absorbed a second.
;;; Usage: ergo -f latency-client.scm -m PORT ROUNDS PAUSE FLOOD REST-LABEL
(define (main port n pause flood label)
  (define rounds (string->number n))
  (define gap (string->number pause))
  (define ticks (string->number flood))
  (define-values (in out) (tcp-connect "127.0.0.1" (string->number port)))
  (define (send! act) (write act out) (newline out))
  (define (await k)
    (let loop ()
      (let ((reply (read in)))
        (cond ((eof-object? reply) (error "the robot went away"))
              ((equal? reply (list 'pong! k)) #t)
              (else (loop))))))
  (define (ms-since t0) (- (current-inexact-milliseconds) t0))
  (define start (current-inexact-milliseconds))
  (define times
    (for/list ((k rounds))
      (when (> gap 0) (sleep gap))
      (let ((t0 (current-inexact-milliseconds)))
        (send! (list 'ping! k))
        (flush-output out)
        (await k)
        (ms-since t0))))
  (define elapsed-s (/ (ms-since start) 1000.0))
  (define flood-start (current-inexact-milliseconds))
  (for ((i ticks)) (send! 'tick!))
  (send! (list 'ping! -1))
  (flush-output out)
  (await -1)
  (define flood-s (/ (ms-since flood-start) 1000.0))
  (displayln 'stop! out)
  (flush-output out)
  (let* ((sorted (list->vector (sort times <)))
         (pick (lambda (q) (vector-ref sorted (min (- rounds 1) (inexact->exact (floor (* q rounds)))))))
         (ms (lambda (x) (/ (round (* 1000 x)) 1000.0))))
    (printf "| ~a | ~a | ~a | ~a ms | ~a ms | ~a ms | ~a |\n" label rounds
            (inexact->exact (round (/ rounds elapsed-s)))
            (ms (pick 0.5)) (ms (pick 0.99)) (ms (vector-ref sorted (- rounds 1)))
            (if (> ticks 0) (inexact->exact (round (/ ticks flood-s))) "-"))))
