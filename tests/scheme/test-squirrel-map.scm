;;; test-squirrel-map.scm — the forager's map and route planning (projects/squirrels/forager-map.scm).
(include "../../projects/squirrels/forager-map.scm")

;; a 5 by 4 world, in the squirrel's frame: (0,0) at the south-west corner
(define W 5)
(define H 4)
(define m0 (new-map W H))
(define (at x y) (cell-index W x y))

(test "the edge of the world is known to be walled" '(#t #t #f #f)
      (list (way-walled? m0 (at 0 0) 'south) (way-walled? m0 (at 0 0) 'west)
            (way-known? m0 (at 0 0) 'north) (way-known? m0 (at 0 0) 'east)))
(test "nothing is visited at first" #f (visited? m0 (at 2 2)))
(test "turns" '(() (right) (left) (right right))
      (list (turns 'north 'north) (turns 'north 'east) (turns 'north 'west) (turns 'north 'south)))

;; A route to the nearest unvisited cell: the start itself.
(test "the start cell is the nearest new cell" (list (at 0 0)) (route m0 W H (at 0 0) (lambda (i) (not (visited? m0 i)))))

;; Learning a wall marks both sides of it.
(define m1 (vector-copy m0))
(mark-way! m1 W H 1 1 'east #t)
(test "a wall seen from one side is known from the other" '(#t #t)
      (list (way-walled? m1 (at 1 1) 'east) (way-walled? m1 (at 2 1) 'west)))
(mark-visited! m1 W 1 1)
(test "visited" #t (visited? m1 (at 1 1)))
(test "maps are copied, not shared" #f (visited? m0 (at 1 1)))

;; Routes go round walls; unknown ways cost a look.
(define r (route m1 W H (at 1 1) (lambda (i) (= i (at 2 1)))))
(test "the route to the cell behind a wall goes round it" 3 (length (cdr r)))
(test "... and never through the wall" #f (equal? (cdr r) (list (cons 'east #t))))

;; A way beside a known open way is stepped without a look.
(define m2 (vector-copy m0))
(mark-way! m2 W H 0 0 'east #f)
(test "open beside: the way east of (0,1) is beside the open one east of (0,0)" #t (open-beside? m2 W H (at 0 1) 'east))
(test "not beside anything known" #f (open-beside? m2 W H (at 0 3) 'east))
(test "a route east from (0,1) steps without looking" (list (at 1 1) (cons 'east #f))
      (route m2 W H (at 0 1) (lambda (i) (= i (at 1 1)))))
(test "... unless told to look at every unknown way" (list (at 1 1) (cons 'east #t))
      (route m2 W H (at 0 1) (lambda (i) (= i (at 1 1))) #f))

;; The world actions of a walk.
(test "walk: turn, look at the unknown way, step, smell the new cell; then a known step"
      '(right look forward smell forward)
      (walk-actions m1 'north (list (cons 'east #t) (cons 'east #f)) (list (at 2 0) (at 1 1))))
(test "route cells" (list (at 1 0) (at 1 1)) (route-cells W (at 0 0) (list (cons 'east #t) (cons 'north #t))))

;; Nothing reachable: every way out walled.
(define m3 (vector-copy m0))
(mark-way! m3 W H 0 0 'east #t)
(mark-way! m3 W H 0 0 'north #t)
(test "no route out of a walled corner" #f (route m3 W H (at 0 0) (lambda (i) (= i (at 4 3)))))
