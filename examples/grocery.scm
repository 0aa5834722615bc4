;;; grocery.scm — a shopping robot in a store of aisles and shelves, choosing the order of items.
;;; Run: build/ergo -f examples/grocery.scm -m

(define last-shelf 6)                 ; shelves 0..6 along each aisle
(define stock '((milk 2 5) (bread 0 3) (eggs 2 1) (apples 1 6)))
(define (place item) (cdr (assq item stock)))

(define-fluents
  at '(0 0)                            ; (aisle shelf)
  wanted '(eggs bread milk)
  basket '())

(define (aisle) (car at))
(define (shelf) (cadr at))
(define (at-end?) (or (= (shelf) 0) (= (shelf) last-shelf)))

(define-action (sideways! a) #:prereq (and (at-end?) (not (= a (aisle))))
  at (list a (shelf)))
(define-action (along! s) #:prereq (not (= s (shelf)))
  at (list (aisle) s))
(define-action (take! item) #:prereq (equal? at (place item))
  wanted (remove item wanted)
  basket (cons item basket))

;; go to a shelf of the current aisle (or stay)
(define (to-shelf s) (:choose (:test (= s (shelf))) (:act (along! s))))

;; go to a place: change aisle by an end of the aisle, then walk along it
(define (to-place p)
  (:let ((a (car p)) (s (cadr p)))
    (:unless (= a (aisle))
      (:choose (to-shelf 0) (to-shelf last-shelf))
      (:act (sideways! a)))
    (to-shelf s)))

(define (shop)
  (:begin
    (:until (null? wanted)
      (:for-some item wanted
        (to-place (place item))
        (:act (take! item))))
    (to-place '(0 0))))

(define (main) (ergo-do (shop)))
