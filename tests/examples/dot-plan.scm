;;; dot-plan.scm — a small planning problem whose plan dot-render.sh draws: two towers by colour.
(define-states ((start '(() (red) (blue) (red blue))))
  hand 'empty
  stacks (hasheq 'A start 'B '() 'C '()))
(include "../ergo/fixture-blocks.scm")
(define (plan) (ergo-genplan towers? (list (pick! 'A) (put! 'B) (put! 'C))))
