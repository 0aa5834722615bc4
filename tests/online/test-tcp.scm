;;; test-tcp.scm — TCP over loopback with threads: tcp-listen/accept/connect, ports, eof, errors.
;;; The expected values are Racket's (this file also runs under racket -f).

(define (message thunk) (with-handlers ((exn? exn-message)) (thunk) 'no-error))
(define (first-line s) (car (regexp-split #rx"\n" s)))

;; a listener on an ephemeral port of 127.0.0.1
(define listener (tcp-listen 0 4 #t "127.0.0.1"))
(define port-no (let-values (((a p b q) (tcp-addresses listener #t))) p))
(test "tcp-listener?" '(#t #f) (list (tcp-listener? listener) (tcp-listener? 5)))
(test "ephemeral port" #t (and (exact-integer? port-no) (> port-no 0)))

;; an echo server on its own thread: one connection, each datum comes back as (echo datum)
(define served '())
(define server
  (thread (lambda ()
            (let-values (((in out) (tcp-accept listener)))
              (let loop ()
                (let ((x (read in)))
                  (unless (eof-object? x)
                    (set! served (cons x served))
                    (write (list 'echo x) out)
                    (newline out)
                    (flush-output out)
                    (loop))))
              (display "bye\n" out)
              (close-output-port out)
              (close-input-port in)))))

(define-values (cin cout) (tcp-connect "127.0.0.1" port-no))
(test "tcp-port?" '(#t #t #f) (list (tcp-port? cin) (tcp-port? cout) (tcp-port? (current-output-port))))
(test "ports" '(#t #t) (list (input-port? cin) (output-port? cout)))

;; while the main thread waits for the server, another thread keeps running
(define ticks 0)
(define ticker (thread (lambda () (let loop () (set! ticks (+ ticks 1)) (sleep 0.01) (loop)))))

(write '(hello "world" 42) cout)
(newline cout)
(flush-output cout)
(test "round trip read" '(echo (hello "world" 42)) (read cin))
(test "rest of the line" "" (read-line cin))
(display "sym\n" cout)
(flush-output cout)
(test "read-line" "(echo sym)" (read-line cin))
(write 'x cout)
(display " " cout)
(flush-output cout)
(test "read-char" #\( (read-char cin))
(test "read after read-char" 'echo (read cin))
(test "rest" 'x (read cin))
(test "rest of the reply" ")" (read-line cin))

;; closing our output side: the server sees eof, says bye and closes its side
(close-output-port cout)
(test "server's last line" "bye" (read-line cin))
(test "eof on a closed peer" #t (eof-object? (read cin)))
(test "eof again" #t (eof-object? (read-char cin)))
(thread-wait server)
(test "server saw" '(x sym (hello "world" 42)) served)
(test "other threads ran" #t (> ticks 0))
(kill-thread ticker)
(close-input-port cin)

;; errors, in Racket's words
(test "port taken" "tcp-listen: listen failed"
      (first-line (message (lambda () (tcp-listen port-no 4 #f "127.0.0.1")))))
(test "network exn" #t
      (with-handlers ((exn:fail:network? (lambda (e) #t))) (tcp-listen port-no 4 #f "127.0.0.1") #f))
(tcp-close listener)
(test "connection refused"
      (format "tcp-connect: connection failed\n  hostname: 127.0.0.1\n  port number: ~a" port-no)
      (let ((lines (regexp-split #rx"\n" (message (lambda () (tcp-connect "127.0.0.1" port-no))))))
        (string-append (car lines) "\n" (cadr lines) "\n" (caddr lines))))
(test "closed listener" "tcp-accept: listener is closed\n  listener: #<tcp-listener>"
      (message (lambda () (tcp-accept listener))))
(test "tcp-close twice" "tcp-close: listener is closed\n  listener: #<tcp-listener>"
      (message (lambda () (tcp-close listener))))
(test "bad port" "tcp-connect: contract violation\n  expected: port-number?\n  given: 0"
      (message (lambda () (tcp-connect "localhost" 0))))
(test "bad listen port" "tcp-listen: contract violation\n  expected: listen-port-number?\n  given: 70000"
      (message (lambda () (tcp-listen 70000))))
(test "bad host" "tcp-connect: contract violation\n  expected: string?\n  given: 5"
      (message (lambda () (tcp-connect 5 80))))
(test "bad listener" "tcp-accept: contract violation\n  expected: tcp-listener?\n  given: 5"
      (message (lambda () (tcp-accept 5))))

;; writing to a peer that has gone is an error of the write (never SIGPIPE)
(define l2 (tcp-listen 0 4 #t "127.0.0.1"))
(define p2 (let-values (((a p b q) (tcp-addresses l2 #t))) p))
(define-values (i2 o2) (tcp-connect "127.0.0.1" p2))
(define-values (si2 so2) (tcp-accept l2))
(close-input-port i2)
(close-output-port o2)
(sleep 0.1)
(test "read from a peer that left" #t (eof-object? (read si2)))
(test "write to a peer that left" "error writing to stream port"
      (first-line (message (lambda ()
                             (for ((k 200000)) (write-string "xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx\n" so2))
                             (flush-output so2)))))
(tcp-close l2)

;; a thread blocked in tcp-accept or in a read is killed promptly
(define l3 (tcp-listen 0 4 #t "127.0.0.1"))
(define acceptor (thread (lambda () (tcp-accept l3))))
(sleep 0.05)
(kill-thread acceptor)
(test "killed in accept" #t (thread-dead? (begin (sync/timeout 2 acceptor) acceptor)))
(tcp-close l3)

;; several connections served by several threads
(define l4 (tcp-listen 0 8 #t "127.0.0.1"))
(define p4 (let-values (((a p b q) (tcp-addresses l4 #t))) p))
(define server4
  (thread (lambda ()
            (for ((k 3))
              (let-values (((in out) (tcp-accept l4)))
                (thread (lambda ()
                          (let ((x (read in)))
                            (write (* x x) out)
                            (close-output-port out)))))))))
(define results
  (map (lambda (n)
         (let-values (((in out) (tcp-connect "localhost" p4)))
           (write n out)
           (newline out)
           (flush-output out)
           (let ((r (read in))) (close-output-port out) r)))
       '(3 4 5)))
(test "three clients" '(9 16 25) results)
(tcp-close l4)
