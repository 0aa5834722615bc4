;;; reactive-elevator-offline.scm — an elevator that keeps serving calls while reacting to a fire alarm.
;;; Offline, the calls and the alarm are actions the program itself simulates.
;;; Run: build/ergo -f examples/reactive-elevator-offline.scm -m

(define-fluents
  floor 3
  calls '(5 1)
  alarm #f
  door-open #f)

(define-action go-up!   #:prereq (and (not alarm) (not door-open)) floor (+ floor 1))
(define-action go-down! #:prereq (not door-open) floor (- floor 1))
(define-action (answer! n) #:prereq (= floor n)
  calls (remove n calls))
(define-action sound-alarm! alarm #t)
(define-action open-door! #:prereq (= floor 1) door-open #t)

;; reaction: with the alarm on, go down to the ground floor and open the door
(define (evacuate)
  (:when alarm
    (:while (> floor 1) (:act go-down!))
    (:unless door-open (:act open-door!))))

;; normal service: visit the first call
(define (serve)
  (:while (and (pair? calls) (not alarm))
    (:let ((n (car calls)))
      (:while (< floor n) (:act go-up!))
      (:while (> floor n) (:act go-down!))
      (:act (answer! n)))
    ;; the alarm goes off after the first call is answered
    (:when (= (length calls) 1) (:act sound-alarm!))))

(define (main) (ergo-do (:monitor (evacuate) (serve))))
