;;; basic-elevator.scm — an elevator that serves every call button, then parks on floor 1.
;;; Run: build/ergo -f examples/basic-elevator.scm -m
;;; (its output, a list of actions, is what servers/elevator-server animates)

(define-fluents
  floor 7             ; where the car is
  on-buttons '(3 5))  ; call buttons that are lit

(define-action (up n)   #:prereq (< floor n) floor n)
(define-action (down n) #:prereq (> floor n) floor n)
(define-action (turnoff n) #:prereq (= floor n)
  on-buttons (filter (lambda (b) (not (= b n))) on-buttons))

;; be on floor n: go up, go down, or already there
(define (reach n)
  (:choose (:act (up n)) (:test (= floor n)) (:act (down n))))

;; serve the lit buttons in some order, then park
(define (serve-all)
  (:begin
    (:while (pair? on-buttons)
      (:for-some n on-buttons
        (reach n)
        (:act (turnoff n))))
    (reach 1)))

(define (main) (display (ergo-do (serve-all))) (newline))
