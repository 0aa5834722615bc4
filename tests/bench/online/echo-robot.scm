;;; echo-robot.scm — the ERGO side of the latency benchmark: over one TCP connection
;;; (ERGO is the server), every exogenous (ping! k) makes the program perform (pong! k).
;;; Usage: ergo -f echo-robot.scm -m PORT
(define-fluents pending #f stopped? #f)
(define-action (ping! k) pending k)
(define-action (pong! k) pending #f)
(define-action stop! stopped? #t)

(define (main port)
  (define ports (open-tcp-server (string->number port) "127.0.0.1"))
  (define-interface 'in (lambda () (read (car ports))))
  (define-interface 'out (lambda (act) (displayln act (cadr ports))))
  (ergo-do #:mode 'online
    (:until stopped?
      (:wait)
      (:when pending (:act (pong! pending))))))
