;;; systematic-bat.scm — the basic action theory of the systematic squirrel (the book's
;;; Figure 7.5). Positions are in the squirrel's own frame: it starts at (0,0) facing
;;; "north"; "east" is to its right. Its nest, where it stashes acorns, is at (1,1).
(define-fluents
  seen 'nothing   ; what the last look reported (wall or nothing); forgotten on a move or turn
  smelled 0       ; acorns on this cell, by the last smell; forgotten on a move
  energy 100      ; percent, by the last feel
  carrying 0      ; acorns in its paws
  stashed 0       ; acorns in the nest
  xposition 0 yposition 0 direction 'north)

;; moving
(define-action quit)
(define-action forward
  xposition (+ xposition (case direction ((east) 1) ((west) -1) (else 0)))
  yposition (+ yposition (case direction ((north) 1) ((south) -1) (else 0)))
  smelled 0
  seen 'nothing)
(define-action left
  direction (cadr (assq direction dirL))
  seen 'nothing)
(define-action right
  direction (cadr (assq direction dirR))
  seen 'nothing)

;; acorns: only ever dropped at the nest; picked there or where they were found
(define-action eat
  carrying (- carrying 1))
(define-action drop
  carrying (- carrying 1)
  stashed (+ stashed 1))
(define-action pick
  carrying (+ carrying 1)
  stashed (if (and (= xposition 1) (= yposition 1)) (- stashed 1) stashed))

;; sensing, and the exogenous reports that answer it
(define-action feel)
(define-action look)
(define-action smell)
(define-action (set-energy! x) energy x)
(define-action (set-view! x) seen x)
(define-action (set-aroma! x) smelled (car x))   ; (acorns squirrels): the squirrels are ignored
