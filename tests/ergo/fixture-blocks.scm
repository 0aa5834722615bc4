;;; fixture-blocks.scm — the coloured blocks on stacks A, B, C (as the book's Figure 12.1), for planner tests.
;;; The including file first defines the states (fluents hand and stacks).
(define (stack s) (hash-ref stacks s))
(define-action (pick! s)
  #:prereq (eq? hand 'empty)
  #:sensing (if (null? (stack s)) 'fail (car (stack s)))
  hand (if (null? (stack s)) 'empty (car (stack s)))
  stacks (if (null? (stack s)) stacks (hash-set stacks s (cdr (stack s)))))
(define-action (put! s)
  #:prereq (not (eq? hand 'empty))
  hand 'empty
  stacks (hash-set stacks s (cons hand (stack s))))
(define (towers?)
  (and (eq? hand 'empty) (null? (stack 'A))
       (andmap (lambda (o) (eq? o 'red)) (stack 'B))
       (andmap (lambda (o) (eq? o 'blue)) (stack 'C))))
