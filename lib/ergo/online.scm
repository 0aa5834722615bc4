;;; online.scm — online execution: define-interface, read-exogenous, write-endogenous,
;;; open-tcp-client/open-tcp-server, and ergo-do #:mode 'online.
;;;
;;; A run starts one thread per interface: the 'out threads first, then the
;;; 'in threads, each in the order of the interface lists (newest definition
;;; first). Each thread evaluates its interface expression, then loops:
;;;   'in : call the reader; hand the action to the run over exog-chan (a
;;;         rendezvous: the next action is read only after the run took this
;;;         one); #f is skipped; eof, a value that is not an action, or an
;;;         error stops the run.
;;;   'out: take the next action from its own channel, call the writer on
;;;         it, rest (see below); an error stops the run.
;;; The run (the machine's hooks, see src/online/online_run.cpp) takes every
;;; action waiting on exog-chan before each step, hands each endogenous
;;; action to every 'out thread in turn, and at (:wait) blocks on exog-chan.
;;; A failing interface records the failure and wakes the run, which stops
;;; with an exn:fail naming the interface; the threads are killed at the end
;;; of every run.

(define %exog-interfaces '())  ; (thunk expression rest), newest first
(define %endo-interfaces '())

;; The rest: after writing an action, an 'out interface pauses before it
;; takes the next one. The original system rests 0.1 s after every action,
;; which caps a robot at 10 endogenous actions a second and adds up to 0.1 s
;; to every reaction. The book's transcripts need that pace where the robot
;; is simulated on the console: a writer that prints its actions (displayln,
;; write-endogenous) shows them at that pace, and how its actions interleave
;; with the exogenous actions arriving meanwhile depends on it. A writer that
;; sends its actions elsewhere (to a robot manager over TCP, which takes the
;; time an action takes) has no reason to wait. So the rest of an interface
;; is, in order: its own (define-interface 'out expr #:rest seconds), the
;; #:rest of the ergo-do that runs it, and by default
;; %default-interface-rest after an action whose writing printed on the
;; standard output (%console-output-count moved), none after one that did not.
(define %default-interface-rest 0.1)

(define (%check-rest who secs)
  (unless (or (not secs) (and (real? secs) (>= secs 0)))
    (raise-argument-error who "(>=/c 0)" secs))
  secs)

(define (%add-interface! dir thunk expr rest)
  (%check-rest 'define-interface rest)
  (case dir
    ((in) (set! %exog-interfaces (cons (list thunk expr rest) %exog-interfaces)))
    ((out) (set! %endo-interfaces (cons (list thunk expr rest) %endo-interfaces)))
    (else (error 'define-interface "expected 'in or 'out, given: ~e" dir))))

(define-syntax define-interface
  (syntax-rules ()
    ((_ dir expr) (%add-interface! dir (lambda () expr) 'expr #f))
    ((_ dir expr #:rest secs) (%add-interface! dir (lambda () expr) 'expr secs))))

(define (read-exogenous)
  (display "Act: ")
  (flush-output)
  (let ((act (read)))
    (printf "<<< Exogenous act: ~a\n" act)
    act))

(define (write-endogenous act)
  (printf ">>> Executing act ~a\n" act)
  (sleep 1.5))

(define (open-tcp-client portnum [host "localhost"])
  (let-values (((in out) (tcp-connect host portnum)))
    (file-stream-buffer-mode out 'none)
    (list in out)))

(define (open-tcp-server portnum [host "localhost"])
  (let ((listener (tcp-listen portnum 1 #t host)))
    (let-values (((in out) (dynamic-wind void
                                         (lambda () (tcp-accept listener))
                                         (lambda () (tcp-close listener)))))
      (file-stream-buffer-mode out 'none)
      (list in out))))

;; An exogenous action: a symbol, or a list headed by a symbol, of a
;; reasonable printed size.
(define %max-action-chars 65536)
(define (%action? a)
  (and (or (symbol? a) (and (pair? a) (symbol? (car a)) (list? a)))
       (<= (string-length (format "~s" a)) %max-action-chars)))

(define (%describe-value v)
  (let ((s (format "~s" v)))
    (if (> (string-length s) 60) (string-append (substring s 0 57) "...") s)))

(define (%ergo-do-online program [run-rest #f])
  (define exog %exog-interfaces)
  (define endo %endo-interfaces)
  (define exog-chan (make-channel))
  (define endo-chans (map (lambda (e) (make-channel)) endo))
  (define failure #f)                     ; the message of the first failure
  (define wake (string->uninterned-symbol "wake"))
  (define threads '())
  (define (describe dir entries entry)
    ;; interfaces are numbered in the order of their definitions, from 1
    (format "'~a interface ~a, (define-interface '~a ~a)," dir (length (memq entry entries)) dir
            (%describe-value (cadr entry))))
  (define (fail! what)
    (unless failure (set! failure what)))
  (define (check-failure)
    (when failure (error 'ergo-do "online run stopped: ~a" failure)))
  (define (error-text e)
    (if (exn? e) (exn-message e) (format "raised ~s" e)))
  (define (exog-loop entry)
    (define name (describe 'in exog entry))
    (with-handlers ((exn:fail? (lambda (e) (fail! (format "~a failed: ~a" name (error-text e)))
                                 (channel-put exog-chan wake)))
                    ((lambda (e) (not (exn:break? e)))
                     (lambda (e) (fail! (format "~a failed: ~a" name (error-text e)))
                       (channel-put exog-chan wake))))
      (let ((reader ((car entry))))
        (unless (and (procedure? reader) (procedure-arity-includes? reader 0))
          (error (format "the expression gave ~a, not a procedure of no arguments" (%describe-value reader))))
        (let loop ()
          (let ((a (reader)))
            (cond ((eof-object? a)
                   (error "end of file: the source of exogenous actions has closed"))
                  ((not a) (loop))
                  ((not (%action? a))
                   (error (format "~a is not an action" (%describe-value a))))
                  (else (channel-put exog-chan a) (loop))))))))
  (define (endo-loop entry chan)
    (define name (describe 'out endo entry))
    (define rest (or (caddr entry) run-rest))  ; #f: the default (see above)
    (define (stopped e)
      (fail! (format "~a failed: ~a" name (error-text e)))
      (sync/timeout 0 (channel-put-evt exog-chan wake))
      (let drain () (channel-get chan) (drain)))
    (with-handlers ((exn:fail? stopped)
                    ((lambda (e) (not (exn:break? e))) stopped))
      (let ((writer ((car entry))))
        (unless (and (procedure? writer) (procedure-arity-includes? writer 1))
          (error (format "the expression gave ~a, not a procedure of one argument" (%describe-value writer))))
        (let loop ()
          (let ((a (channel-get chan)))
            (when a
              (let ((printed (%console-output-count)))
                (writer a)
                (let ((r (or rest (if (= printed (%console-output-count)) 0 %default-interface-rest))))
                  (when (> r 0) (sleep r)))))
            (loop))))))
  (define (apply-exogenous)
    (check-failure)
    (let loop ()
      (let ((a (channel-try-get exog-chan)))
        (when a
          (check-failure)
          (unless (eq? a wake) (change-state a))
          (loop)))))
  (define (send-endogenous a)
    (for-each (lambda (chan) (channel-put chan a) (check-failure)) endo-chans)
    (sleep 0)
    (check-failure))
  (define (wait-for-exogenous secs)
    (check-failure)
    (let ((a (if secs (sync/timeout secs exog-chan) (channel-get exog-chan))))
      (check-failure)
      (when (and a (not (eq? a wake))) (change-state a))))
  (define (stop-threads)
    (for-each kill-thread threads)
    (eprintf "Stopping all interface monitors.\n"))
  (%check-rest 'ergo-do run-rest)
  ;; the handler is in place before the first monitor starts, so that a break
  ;; arriving while they start still stops the ones already running; the
  ;; message is printed inside it, so that a break arriving once it is out
  ;; always ends with "Stopping all interface monitors."
  (with-handlers (((lambda (e) #t) (lambda (e) (stop-threads) (raise e))))
    (eprintf "Starting monitors for ~a exogenous and ~a endogenous interfaces.\n" (length exog) (length endo))
    (for-each (lambda (entry chan) (set! threads (cons (thread (lambda () (endo-loop entry chan))) threads)))
              endo endo-chans)
    (for-each (lambda (entry) (set! threads (cons (thread (lambda () (exog-loop entry))) threads)))
              exog)
    (%ergo-run-online program apply-exogenous send-endogenous wait-for-exogenous)
    ;; let every writer finish (each takes #f once it is done with the last action)
    (for-each (lambda (chan) (channel-put chan #f) (check-failure)) endo-chans))
  (stop-threads)
  (void))
