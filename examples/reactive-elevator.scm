;;; reactive-elevator.scm — the reactive elevator of the book (Figures 5.3-5.4) run online (Figures 6.5, 6.6).
;;;
;;;   build/ergo -f examples/reactive-elevator.scm -m tcp1 8234
;;;       Figure 6.5: actions are printed; exogenous actions arrive over TCP:
;;;       connect to port 8234 (telnet localhost 8234) and type smoke!,
;;;       reset!, (turnon! 8), heat!, cold! ... and finally stop!
;;;   build/ergo -f examples/reactive-elevator.scm -m tcp2 8123
;;;       Figure 6.6: exogenous actions are typed here (read-exogenous); the
;;;       actions go to an action server on port 8123 that answers ok.
;;; Online, the elevator keeps waiting for exogenous actions once it has
;;; nothing to do (Section 6.2.3), until stop! arrives.

(define-fluents
  floor 7                ; the floor the elevator is on
  temp  0                ; the temperature inside the elevator
  fan?  #f               ; is the fan on?
  alarm? #f              ; is the smoke alarm on?
  on-buttons '(3 5)      ; the floors that are being called
  stopped? #f)           ; has the elevator been told to stop?

;; the normal actions
(define-action up!       #:prereq (< floor 10) floor (+ floor 1))
(define-action down!     #:prereq (> floor 1) floor (- floor 1))
(define-action toggle-fan! fan? (not fan?))
(define-action turnoff!  on-buttons (remove floor on-buttons))
(define-action ring!)

;; the exogenous actions
(define-action (turnon! n)
  on-buttons (if (memq n on-buttons) on-buttons (cons n on-buttons)))
(define-action heat! temp (+ temp 1))
(define-action cold! temp (- temp 1))
(define-action smoke! alarm? #t)
(define-action reset! alarm? #f)
(define-action stop! stopped? #t)

(define (go_floor n)
  (:until (= floor n) (:if (< floor n) (:act up!) (:act down!))))

(define control
  (:monitor
    (:when (and (< temp -2) fan?) (:act toggle-fan!))
    (:when (and (> temp 2) (not fan?)) (:act toggle-fan!))
    (:while alarm? (:act ring!))
    (:until (null? on-buttons)
      (:for-some n on-buttons (go_floor n) (:act turnoff!)))
    (go_floor 1)
    (:until stopped? (:wait))))

(define (main how port)
  (define portnum (string->number port))
  (cond
    ((equal? how "tcp1")
     (define-interface 'out displayln)
     (define-interface 'in
       (let ((ports (open-tcp-server portnum "127.0.0.1")))
         (displayln "Ready to receive exogenous actions!" (cadr ports))
         (lambda () (display "Act: " (cadr ports)) (read (car ports))))))
    ((equal? how "tcp2")
     (define-interface 'in read-exogenous)
     (define-interface 'out
       (let ((ports (open-tcp-client portnum "127.0.0.1")))
         (lambda (act)
           (displayln act (cadr ports))
           (or (eq? (read (car ports)) 'ok) (error "bad read from server"))))))
    (else (error 'main "expected tcp1 or tcp2, given: ~a" how)))
  (ergo-do #:mode 'online control))
