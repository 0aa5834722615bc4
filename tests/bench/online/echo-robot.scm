;;; echo-robot.scm — the ERGO side of the online benchmark: over one TCP connection
;;; (ERGO is the server), every exogenous (ping! k) makes the program perform (pong! k);
;;; exogenous tick! actions are only counted.
;;; Usage: ergo -f echo-robot.scm -m PORT [REST]   (REST: the run's #:rest in seconds, or
;;; "default" for none given)
(define-fluents pending #f stopped? #f ticks 0)
(define-action (ping! k) pending k)
(define-action (pong! k) pending #f)
(define-action tick! ticks (+ ticks 1))
(define-action stop! stopped? #t)

(define (main port [rest "default"])
  (define ports (open-tcp-server (string->number port) "127.0.0.1"))
  (define-interface 'in (lambda () (read (car ports))))
  (define-interface 'out (lambda (act) (displayln act (cadr ports))))
  (ergo-do #:mode 'online #:rest (string->number rest)
    (:until stopped?
      (:wait)
      (:when pending (:act (pong! pending))))))
