;;; tag-bridge.scm — tagged actions over ERGO's interfaces (the book's Section 8.2.1).
;;;
;;; Inside the program every action's first argument is a tag naming where it
;;; goes or comes from: (turn! my-EV3 left) is sent to the robot tagged my-EV3
;;; as (turn! left), and (arrive-at-location!) from that robot becomes
;;; (arrive-at-location! my-EV3). Actions for other tags are not sent.

;; an 'in and an 'out interface for one tag, over a reader and a writer of untagged actions
(define (define-tagged-interfaces tag read-action write-action)
  (define (read-tagged)
    (let ((a (read-action)))
      (cond ((eof-object? a) a)           ; the peer has gone: ERGO says so
            ((symbol? a) (list a tag))
            (else (cons (car a) (cons tag (cdr a)))))))
  (define (write-untagged a)
    (and (pair? a) (pair? (cdr a)) (eq? (cadr a) tag)
         (write-action (cons (car a) (cddr a)))))
  (define-interface 'in read-tagged)
  (define-interface 'out write-untagged))

;; the robot `tag`, reached over TCP at host:port (its manager listens there)
(define (tag-tcp-setup tag port host)
  (eprintf "Setting up interfaces over TCP for ~a\n" tag)
  (let ((ports (open-tcp-client port host)))
    (define-tagged-interfaces tag
      (lambda () (read (car ports)))
      (lambda (a) (displayln a (cadr ports)))))
  (eprintf "~a is ready to go\n" tag))

;; the user, on the terminal: exogenous actions typed at the Act: prompt
(define (tag-stdio-setup)
  (eprintf "Setting up interfaces over stdin and stdout\n")
  (define-tagged-interfaces 'user read-exogenous write-endogenous))
