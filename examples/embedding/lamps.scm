;;; lamps.scm — three lamps in a row and a robot that walks along them switching each on.
(define-fluents
  position 0              ; the lamp the robot stands at
  lit '())                ; the lamps that are on

(define-action (walk! n) #:prereq (= (abs (- n position)) 1) position n)
(define-action switch-on! #:prereq (not (memv position lit)) lit (cons position lit))

;; visit lamps 0, 1 and 2 in turn and switch on each that is off
(define (light-all)
  (:for-all n '(0 1 2)
    (:unless (= n position) (:act (walk! n)))
    (:unless (memv n lit) (:act switch-on!))))
