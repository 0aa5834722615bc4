;;; dot-plan.scm — a small planning problem whose plan dot-render.sh draws: two towers by colour.
(define-states ((start '(() (red) (blue) (red blue))))
  hand 'empty
  stacks (hasheq 'A start 'B '() 'C '()))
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
(define (plan) (ergo-genplan towers? (list (pick! 'A) (put! 'B) (put! 'C))))
