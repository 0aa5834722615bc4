;;; colour-blocks.scm — stacks of coloured blocks whose colours are unknown: knowledge, belief and conformant plans.
;;; Run: build/ergo -f examples/colour-blocks.scm -m
;;;
;;; The three stacks world of the book's Figure 11.2. Stack A holds four
;;; blocks; only some of their colours are known, so the robot reasons over
;;; the set of states it considers possible (define-states). A conformant
;;; plan (Section 12.1) is a sequence of actions that is legal and reaches
;;; the goal in every one of those states.

(define (stack st) (hash-ref stacks st))

(define (show-knowledge)
  (printf "  possible stacks A: ~a\n" (possible-values (stack 'A)))
  (printf "  the top block is known to be red: ~a\n" (known? (eq? (car (stack 'A)) 'red)))
  (printf "  the second block is known to be red: ~a\n" (known? (eq? (cadr (stack 'A)) 'red)))
  (printf "  belief that the second block is red: ~a\n" (belief (eq? (cadr (stack 'A)) 'red)))
  (printf "  belief that blocks 2 and 3 have the same colour: ~a\n"
          (belief (eq? (cadr (stack 'A)) (caddr (stack 'A))))))

(define (all-on-C?) (and (eq? hand 'empty) (null? (stack 'A)) (null? (stack 'B))))
(define (two-towers?)
  (and (eq? hand 'empty) (null? (stack 'A))
       (andmap (lambda (o) (eq? o 'red)) (stack 'B))
       (andmap (lambda (o) (eq? o 'blue)) (stack 'C))))

(define (main)
  ;; weighted states: the second and third colours are unknown, red more likely
  (define-states ((x '((4 red red) (3 red blue) (2 blue red) (1 blue blue))))
    hand   'empty
    stacks (hasheq 'A `(red ,@(cdr x) red) 'B '() 'C '())
    weight (car x))
  (displayln "Four weighted states:")
  (show-knowledge)
  (printf "  belief that block 3 is blue given that block 2 is blue: ~a\n"
          (belief (eq? (caddr (stack 'A)) 'blue) (eq? (cadr (stack 'A)) 'blue)))

  ;; sixteen states: no colour is known
  (define cols '(red blue))
  (define-states ((p cols) (q cols) (r cols) (s cols))
    hand   'empty
    stacks (hasheq 'A `(,p ,q ,r ,s) 'B '() 'C '()))
  (define actions (append (map pick! '(A B C)) (map put! '(A B C))))
  (printf "\nSixteen states; picking up a block is legal in all of them: ~a\n" (legal-action? (pick! 'A)))
  (printf "  after (pick! A) the hand holds one of ~a\n"
          (save-state-excursion (change-state (pick! 'A)) (possible-values hand)))
  (define-states ((p cols) (q cols) (r cols) (s cols))
    hand   'empty
    stacks (hasheq 'A `(,p ,q ,r ,s) 'B '() 'C '()))
  (define plan (parameterize ((current-output-port (open-output-string))) (ergo-simplan all-on-C? actions)))
  (printf "  a conformant plan to move every block to C: ~a\n" plan)
  (define towers (parameterize ((current-output-port (open-output-string)))
                   (ergo-simplan two-towers? actions #:steps 4)))
  (printf "  a conformant plan for a red tower and a blue tower (up to 4 steps): ~a\n" towers))

(define-action (pick! st)
  #:prereq (and (eq? hand 'empty) (not (null? (stack st))))
  hand     (car (stack st))
  stacks   (hash-set stacks st (cdr (stack st))))

(define-action (put! st)
  #:prereq (not (eq? hand 'empty))
  hand     'empty
  stacks   (hash-set stacks st (cons hand (stack st))))
