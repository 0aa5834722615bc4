;;; sonar-robot.scm — the sonar robot of the book's Section 11.3 online: sonar-robot-server is the robot.
;;;
;;;   build/servers/sonar-robot-server 8123 &
;;;   build/ergo -f examples/sonar-robot.scm -m 8123
;;;
;;; The same beliefs and program as sonar-offline.scm, but the robot is
;;; real to ERGO: each action goes to the robot manager over TCP, and the
;;; sonar's answer, (sonar-response! d), comes back as an exogenous action
;;; that the program waits for (:wait).

(define-states ((i 100000))
  h (UNIFORM-GEN 2.0 12.0))               ; distance to the wall

(define-action (move! x)                  ; advance x units
  h (max 0 (- h (* x (GAUSSIAN-GEN 1.0 .2)))))
(define-action sonar-request!)            ; sonar, endogenous
(define-action (sonar-response! z)        ; sonar, exogenous
  weight (* weight (GAUSSIAN z h .4)))

(define (report)
  (printf "estimate ~a, standard deviation ~a\n"
          (/ (round (* 1000 (sample-mean h))) 1000.0)
          (/ (round (* 1000 (sqrt (sample-variance h)))) 1000.0)))

(define (get-close x)
  (:let loop ()
    (:while (> (sample-variance h) .02)   ; too much uncertainty?
      (:act sonar-request!)
      (:wait))                            ; for (sonar-response! d)
    (:>> (report))
    (:let ((d (- (sample-mean h) x)))     ; estimated distance to x
      (:when (> (abs d) .05)              ; still too far?
        (:act (move! d))
        (loop)))))

(define (main [port "8123"])
  (random-seed 2019)
  (define robot (open-tcp-client (string->number port)))
  (define-interface 'out (lambda (act) (displayln act (cadr robot))))
  (define-interface 'in (lambda () (read (car robot))))
  (ergo-do #:mode 'online (get-close 5)))
