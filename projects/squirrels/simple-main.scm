;;; simple-main.scm — the simple squirrel (the book's Figure 7.3): it walks carefully up to
;;; the first wall ahead, then runs back and forth over that stretch at top speed, paying
;;; no attention to acorns or rivals, until it starves.
;;; Run (with a server listening): build/ergo -f projects/squirrels/simple-main.scm -m [PORT]
(include "sw-bridge.scm")

;;; The basic action theory
(define-fluents
  steps 0          ; forward steps taken
  seen 'nothing)   ; what the last look reported

(define-action left)
(define-action look)
(define-action forward
  steps (+ steps 1))
(define-action (set-view! x)   ; exogenous: the answer to a look
  seen x)

;;; The program
;; step and look, and wait for what was seen, until it is a wall
(define (walk-to-wall)
  (:until (eq? seen 'wall) (:act forward) (:act look) (:wait)))

;; turn around, then n steps without looking; for ever
(define (pace n)
  (:while #t (:act left) (:act left) (:for-all i n (:act forward))))

(define (main . args)
  (sw-connect! args)
  (ergo-do #:mode 'online
    (:begin (walk-to-wall) (:let ((n steps)) (pace n)))))
