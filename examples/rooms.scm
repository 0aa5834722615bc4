;;; rooms.scm — a robot pushing boxes between rooms joined by doors, planned with ergo-simplan.
;;; Run: build/ergo -f examples/rooms.scm -m

(define rooms '(hall study kitchen))
(define doors '((d1 hall study) (d2 hall kitchen)))
(define (door-between r1 r2)
  (for/or ((d doors))
    (and (or (equal? (cdr d) (list r1 r2)) (equal? (cdr d) (list r2 r1))) (car d))))

(define-fluents
  robot 'study
  boxes '((b1 . study) (b2 . kitchen))
  open '(d2))

(define (box-room b) (cdr (assq b boxes)))
(define (passable? r1 r2)
  (let ((d (door-between r1 r2))) (and d (memq d open) #t)))

(define-action (open! d) #:prereq (not (memq d open))
  open (cons d open))
(define-action (walk! r) #:prereq (passable? robot r)
  robot r)
(define-action (push! b r) #:prereq (and (eq? (box-room b) robot) (passable? robot r))
  robot r
  boxes (map (lambda (p) (if (eq? (car p) b) (cons b r) p)) boxes))

(define (goal?) (and (eq? (box-room 'b1) 'kitchen) (eq? (box-room 'b2) 'kitchen)))

(define all-actions
  (append (map (lambda (d) (open! (car d))) doors)
          (map walk! rooms)
          (for*/list ((b '(b1 b2)) (r rooms)) (push! b r))))

(define (show)
  (printf "Robot in ~a; boxes ~a; open doors ~a.\n" robot boxes open))

(define (main)
  (let ((plan (ergo-simplan goal? all-actions)))
    (display-execution show plan)
    plan))
