;;; sw-bridge.scm — connects an ERGO squirrel to a Squirrel World server (the bridge of the
;;; book's Figure 7.2), with the server's port taken from the command line or the environment.
;;;
;;; (sw-connect! args) opens the connection. The port is the first of args (what follows -m
;;; on the command line) if there is one, else $SW_PORT, else 8123, the book's; the host is
;;; $SW_HOST, else localhost. It sets sw-name to the squirrel the server gives us, and
;;; defines the two interfaces of the run:
;;;   'out  the world's twelve actions go to the server, one line each, and the answer is
;;;         read at once; the program's other actions stay in the program;
;;;   'in   the answers to feel, look, smell and listen come back as the exogenous actions
;;;         (set-energy! x), (set-view! x), (set-aroma! x) and (set-sound! x).
;;; Beyond the book: the action (script! (a1 a2 ...)) sends the world actions a1 a2 ... one
;;; after another, in one step of the program, and is answered by one exogenous action
;;; (script-done! ((a1 answer1) (a2 answer2) ...)). A script stops early: after an action
;;; that fails, before a forward when the look just before it saw a wall, and after a smell
;;; that found acorns (unless a pick comes next).
;;; When the server closes the connection (the game is over, or our squirrel is out of it),
;;; the program ends. With $SW_TRACE set, every action and its answer go to stderr.

(define sw-name #f)
(define sw-actions '(feel look smell listen left right forward pick drop eat build quit))
(define sw-reports
  (hasheq 'feel 'set-energy! 'look 'set-view! 'smell 'set-aroma! 'listen 'set-sound!))

(define (sw-port args)
  (let ((given (if (pair? args) (car args) (getenv "SW_PORT"))))
    (cond ((not given) 8123)
          ((string->number given))
          (else (error 'sw-connect! "not a port number: ~a" given)))))

;; The answers to a script's actions, as far as it goes (see above); `ask` sends one action.
(define (sw-run-script acts ask)
  (let loop ((acts acts) (done '()))
    (if (null? acts)
        (reverse done)
        (let* ((act (car acts)) (answer (ask act)) (done (cons (list act answer) done))
               (next (and (pair? (cdr acts)) (cadr acts))))
          (if (or (eq? answer 'fail)
                  (and (eq? answer 'wall) (eq? next 'forward))
                  (and (eq? act 'smell) (pair? answer) (> (car answer) 0) next (not (eq? next 'pick))))
              (reverse done)
              (loop (cdr acts) done))))))

;; The server has closed the connection: nothing more for this squirrel to do.
(define (sw-gone)
  (eprintf "The Squirrel World closed the connection: ~a is out of the game.\n" sw-name)
  (exit 0))

(define (sw-connect! args)
  (let* ((port (sw-port args))
         (host (or (getenv "SW_HOST") "localhost"))
         (trace? (getenv "SW_TRACE"))
         (ports (begin (eprintf "Connecting to the Squirrel World at ~a:~a\n" host port)
                       (open-tcp-client port host)))
         (from-world (car ports))
         (to-world (cadr ports))
         (reports (make-channel)))
    (set! sw-name (read from-world))
    (when (eof-object? sw-name)
      (eprintf "The Squirrel World has no squirrel left to give.\n")
      (exit 1))
    (eprintf "Squirrel ~a ready to go\n" sw-name)
    ;; the reader waits for what the writer hears
    (define-interface 'in (lambda () (channel-get reports)))
    (define (ask act)   ; one action to the world, and its answer
      (displayln act to-world)
      (let ((answer (read from-world)))
        (when (eof-object? answer) (sw-gone))
        (when trace? (eprintf "~a: ~a -> ~a\n" sw-name act answer))
        answer))
    (define-interface 'out
      (lambda (act)
        (cond ((memq act sw-actions)
               (let ((answer (ask act)) (report (hash-ref sw-reports act #f)))
                 (when (eq? answer 'fail) (eprintf "Warning: Action ~a failed\n" act))
                 (when report (channel-put reports (list report answer)))))
              ((and (pair? act) (eq? (car act) 'script!))
               (channel-put reports (list 'script-done! (sw-run-script (cadr act) ask)))))))))
