;;; ack-server.scm — a small action server for the Figure 6.6 test: it accepts one
;;; connection on 127.0.0.1:PORT, logs each action it reads, and answers ok.
;;; Usage: ergo -f ack-server.scm -m PORT
(define (main port)
  (let ((ports (open-tcp-server (string->number port) "127.0.0.1")))
    (let loop ((act (read (car ports))))
      (if (eof-object? act)
          (displayln "client closed the connection")
          (begin
            (displayln act)
            (flush-output)
            (displayln 'ok (cadr ports))
            (loop (read (car ports))))))))
