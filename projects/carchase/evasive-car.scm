;;; evasive-car.scm -- a JoyRide driver that keeps the Patrol car guessing.
;;;
;;; The book's car (u3d-car.scm) drives straight until something is ahead,
;;; then turns right, and stops when the thing is close: a straight line is
;;; the easiest thing to chase, and a stopped car is caught at once.  This
;;; driver uses what the Patrol car lacks: the JoyRide car turns half as
;;; fast again (0.6 degrees a frame against 0.4), so it never stops turning.
;;; When the way is clear it drives forward turning left, so it runs in
;;; circles too tight for the Patrol car to follow at speed; when something
;;; is close ahead (under 25) it backs away turning right, and goes on
;;; circling once the look-ahead sensor reports the way clear again.  What
;;; comes into the sensor further away needs nothing: the circle takes the
;;; car past it.  It talks to either game through the same bridge:
;;;     ergo -f evasive-car.scm -m [trace]

(include "u3d-bridge.scm")

(define-fluents
  distance 0          ; the look-ahead sensor's last report (0 = clear)
  motion 'stopped     ; forward, backward or stopped
  turn 'straight)     ; left, right or straight

(define-action go! motion 'forward)
(define-action reverse! motion 'backward)
(define-action left-turn! turn 'left)
(define-action right-turn! turn 'right)

;; the look-ahead sensor, an exogenous action
(define-action (object-detect! d) distance d)

(define close-range 25)

(define (driver)
  (:monitor
    (:when (and (> distance 0) (< distance close-range) (not (eq? motion 'backward)))
      (:act reverse!) (:act right-turn!))
    (:when (and (= distance 0) (not (eq? motion 'forward)))
      (:act go!))
    (:when (and (= distance 0) (not (eq? turn 'left)))
      (:act left-turn!))
    (:while #t (:wait))))

(define (main . args)
  (u3d-start-comm 8123 (not (null? args)))
  (ergo-do #:mode 'online (driver)))
