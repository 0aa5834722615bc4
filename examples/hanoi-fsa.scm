;;; hanoi-fsa.scm — the towers of Hanoi for a robot that cannot see how many disks there are: an FSA plan.
;;; Run: build/ergo -f examples/hanoi-fsa.scm -m
;;;
;;; The robot can only try to grab the top disk of a peg (told ok, or fail
;;; when the peg is empty) and try to drop the disk it holds on a peg (told
;;; ok, or fail when the top disk there is smaller). ergo-genplan finds a
;;; plan for towers of one to four disks; the plan is then run, outside
;;; ERGO, on towers of up to eight disks.

(define-states ((tower '((1) (1 2) (1 2 3) (1 2 3 4))))   ; smallest disk first
  hand 'empty
  pegs (hasheq 'A tower 'B '() 'C '()))

(define (peg p) (hash-ref pegs p))
(define (too-big? p) (and (pair? (peg p)) (> hand (car (peg p)))))

(define-action (grab! p)
  #:prereq (eq? hand 'empty)
  #:sensing (if (null? (peg p)) 'fail 'ok)
  hand (if (null? (peg p)) 'empty (car (peg p)))
  pegs (if (null? (peg p)) pegs (hash-set pegs p (cdr (peg p)))))

(define-action (drop! p)
  #:prereq (not (eq? hand 'empty))
  #:sensing (if (too-big? p) 'fail 'ok)
  hand (if (too-big? p) hand 'empty)
  pegs (if (too-big? p) pegs (hash-set pegs p (cons hand (peg p)))))

(define (all-on-C?) (and (eq? hand 'empty) (null? (peg 'A)) (null? (peg 'B))))

(define moves (append (map grab! '(A B C)) (map drop! '(A B C))))

;;; Running a plan in a world (hand A B C), as a robot manager would.
(define (world-peg w p) (case p ((A) (cadr w)) ((B) (caddr w)) (else (cadddr w))))
(define (world-with w hand p disks)
  (list hand
        (if (eq? p 'A) disks (cadr w))
        (if (eq? p 'B) disks (caddr w))
        (if (eq? p 'C) disks (cadddr w))))
(define (perform w act)        ; (new-world result)
  (let ((hand (car w)) (disks (world-peg w (cadr act))))
    (if (eq? (car act) 'grab!)
        (if (null? disks) (list w 'fail)
            (list (world-with w (car disks) (cadr act) (cdr disks)) 'ok))
        (if (and (pair? disks) (> hand (car disks))) (list w 'fail)
            (list (world-with w 'empty (cadr act) (cons hand disks)) 'ok)))))
(define (transition plan q r)
  (let loop ((p plan))
    (cond ((null? p) #f)
          ((and (= (car (car p)) q) (eq? (cadddr (car p)) r)) (car p))
          (else (loop (cdr p))))))
(define (action-of plan q)
  (let loop ((p plan)) (if (= (caar p) q) (caddr (car p)) (loop (cdr p)))))
;; the number of actions the plan takes from world w, or #f if it fails
(define (run plan w limit)
  (let loop ((q 1) (w w) (steps 0))
    (cond ((= q 0) (and (null? (world-peg w 'A)) (null? (world-peg w 'B)) steps))
          ((= steps limit) #f)
          (else (let* ((res (perform w (action-of plan q)))
                       (tr (transition plan q (cadr res))))
                  (and tr (loop (cadr tr) (car res) (+ steps 1))))))))
(define (tower-of n) (let loop ((k n) (l '())) (if (= k 0) l (loop (- k 1) (cons k l)))))

(define (main)
  (let ((plan (ergo-genplan all-on-C? moves #:steps 60 #:draw? #f)))
    (printf "A plan with ~a states:\n" (apply max (map car plan)))
    (for-each (lambda (tr) (printf "  ~a\n" tr)) (reverse plan))
    (for ((n (in-range 1 9)))
      (printf "~a disks: ~a actions\n" n (run plan (list 'empty (tower-of n) '() '()) 100000)))))
