;;; striped.scm — build a striped tower (blue on top, then red, ...) from a stack of unknown colours.
;;; Run: build/ergo -f examples/striped.scm -m
;;; (a knowledge-based program, with ergo-gendo; `-m search` searches blindly
;;; with ergo-genplan instead, which takes a few seconds)
;;;
;;; Stack A holds as many red blocks as blue ones, in an unknown order. The
;;; robot can try to take the top block of A or B (told its colour, or fail
;;; when the stack is empty) and put what it holds on B or C. Either way an
;;; FSA plan is made for every stack of up to six blocks, and then run on
;;; every stack of eight.

(define (stacks-of n)                 ; every list of n colours
  (if (= n 0) '(())
      (let ((shorter (stacks-of (- n 1))))
        (append (map (lambda (s) (cons 'red s)) shorter)
                (map (lambda (s) (cons 'blue s)) shorter)))))
(define (count-of c s) (length (filter (lambda (x) (eq? x c)) s)))
(define (balanced n)                  ; n reds and n blues
  (filter (lambda (s) (= (count-of 'red s) n)) (stacks-of (* 2 n))))

(define-states ((start (append (balanced 0) (balanced 1) (balanced 2) (balanced 3))))
  hand 'empty
  stacks (hasheq 'A start 'B '() 'C '()))

(define (stack s) (hash-ref stacks s))

(define-action (take! s)
  #:prereq (eq? hand 'empty)
  #:sensing (if (null? (stack s)) 'fail (car (stack s)))
  hand (if (null? (stack s)) 'empty (car (stack s)))
  stacks (if (null? (stack s)) stacks (hash-set stacks s (cdr (stack s)))))

(define-action (put! s)
  #:prereq (not (eq? hand 'empty))
  hand 'empty
  stacks (hash-set stacks s (cons hand (stack s))))

(define (striped? s)
  (or (null? s) (and (pair? (cdr s)) (eq? (car s) 'blue) (eq? (cadr s) 'red) (striped? (cddr s)))))
(define (done?) (and (eq? hand 'empty) (null? (stack 'A)) (null? (stack 'B)) (striped? (stack 'C))))

;;; The program: C is built from the bottom, so it needs red, blue, red, ...
;;; Blocks of the wrong colour wait on B; when the block wanted is found, C
;;; takes it, and the next colour wanted may then be on top of B.
(define (other c) (if (eq? c 'red) 'blue 'red))
(define (holding? c) (known? (eq? hand c)))

(define (build wanted)                ; the next block for C must be `wanted`
  (:begin (:act (take! 'A))
    (:unless (holding? 'empty)
      (:if (holding? wanted)
        (:begin (:act (put! 'C)) (from-B (other wanted)))
        (:begin (:act (put! 'B)) (build wanted))))))

(define (from-B wanted)               ; B's top block, if any, is `wanted`
  (:begin (:act (take! 'B))
    (:if (holding? 'empty)
      (build wanted)
      (:begin (:act (put! 'C)) (build (other wanted))))))

;;; Running a plan in a world (hand A B C), as a robot manager would.
(define (world-stack w s) (case s ((A) (cadr w)) ((B) (caddr w)) (else (cadddr w))))
(define (world-with w hand s blocks)
  (list hand
        (if (eq? s 'A) blocks (cadr w))
        (if (eq? s 'B) blocks (caddr w))
        (if (eq? s 'C) blocks (cadddr w))))
(define (perform w act)                ; (new-world result)
  (let ((blocks (world-stack w (cadr act))))
    (if (eq? (car act) 'take!)
        (if (null? blocks) (list w 'fail)
            (list (world-with w (car blocks) (cadr act) (cdr blocks)) (car blocks)))
        (list (world-with w 'empty (cadr act) (cons (car w) blocks)) #t))))
(define (next-state plan q r)
  (let loop ((p plan))
    (cond ((null? p) #f)
          ((and (= (car (car p)) q) (eq? (cadddr (car p)) r)) (cadr (car p)))
          (else (loop (cdr p))))))
(define (action-of plan q)
  (let loop ((p plan)) (if (= (caar p) q) (caddr (car p)) (loop (cdr p)))))
(define (works? plan w)
  (let loop ((q 1) (w w) (steps 0))
    (cond ((= q 0) (and (eq? (car w) 'empty) (null? (world-stack w 'A)) (null? (world-stack w 'B))
                        (striped? (world-stack w 'C))))
          ((> steps 1000) #f)
          (else (let* ((res (perform w (action-of plan q))) (q2 (next-state plan q (cadr res))))
                  (and q2 (loop q2 (car res) (+ steps 1))))))))

(define (main [how "program"])
  (let ((plan (if (equal? how "search")
                  (ergo-genplan done? (append (map take! '(A B)) (map put! '(B C)))
                                #:states 10 #:loop? #t #:loose? #f #:draw? #f)
                  (ergo-gendo (build 'red) #:draw? #f))))
    (printf "A plan with ~a states and ~a transitions.\n" (apply max (map car plan)) (length plan))
    (let ((eight (balanced 4)))
      (printf "It builds the tower from all ~a stacks of eight blocks: ~a\n" (length eight)
              (andmap (lambda (s) (works? plan (list 'empty s '() '()))) eight)))))
