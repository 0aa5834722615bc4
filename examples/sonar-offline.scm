;;; sonar-offline.scm — the sonar robot of the book's Figure 11.4, run offline against a simulated robot.
;;; Run: build/ergo -f examples/sonar-offline.scm -m
;;;
;;; The robot is somewhere between 2 and 12 units from a wall and wants to
;;; be 5 units away. Its beliefs are 100000 weighted sample states of its
;;; distance h; a noisy sonar reweighs them, a noisy motor moves them. The
;;; knowledge-based program uses the fluent only through sample-mean and
;;; sample-variance. Here the robot manager is simulated in the program: a
;;; sonar request is answered at once by (sonar-response! d) with d the true
;;; distance plus noise, and a move changes the true distance with noise.

(random-seed 2019)

(define-states ((i 100000))
  h (UNIFORM-GEN 2.0 12.0))               ; distance to the wall

(define-action (move! x)                  ; advance x units
  h (max 0 (- h (* x (GAUSSIAN-GEN 1.0 .2)))))
(define-action sonar-request!)            ; sonar, endogenous
(define-action (sonar-response! z)        ; sonar, exogenous
  weight (* weight (GAUSSIAN z h .4)))

;; the simulated world
(define true-h 7.26)
(define (sonar-reading) (GAUSSIAN-GEN true-h (max .01 (/ true-h 100))))
(define (move-robot! x) (set! true-h (- true-h (GAUSSIAN-GEN x (/ (abs x) 10)))))

(define (report)
  (printf "estimate ~a, standard deviation ~a\n"
          (/ (round (* 1000 (sample-mean h))) 1000.0)
          (/ (round (* 1000 (sqrt (sample-variance h)))) 1000.0)))

(define (get-close x)
  (:let loop ()
    (:while (> (sample-variance h) .02)   ; too much uncertainty?
      (:act sonar-request!)
      (:act (sonar-response! (sonar-reading))))
    (:>> (report))
    (:let ((d (- (sample-mean h) x)))     ; estimated distance to x
      (:when (> (abs d) .05)              ; still too far?
        (:act (move! d))
        (:>> (move-robot! d))
        (loop)))))

(define (main)
  (report)
  (define acts (ergo-do (get-close 5)))
  (printf "sonar readings: ~a, moves: ~a\n"
          (length (filter (lambda (a) (eq? a 'sonar-request!)) acts))
          (length (filter (lambda (a) (and (pair? a) (eq? (car a) 'move!))) acts)))
  (printf "the robot ended within 0.15 of 5: ~a\n" (< (abs (- true-h 5)) 0.15)))
