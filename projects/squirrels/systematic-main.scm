;;; systematic-main.scm — the systematic forager of the book's Section 7.3 (Figure 7.4): it
;;; strolls north along one column after another of its half of the world, smelling and
;;; looking at each step, runs back along the columns it knows, stashes acorns at its nest at
;;; (1,1) and eats when hungry, until it has four acorns in its nest.
;;; Run (with a server listening): build/ergo -f projects/squirrels/systematic-main.scm -m [PORT]
(include "sw-bridge.scm")
(include "systematic-bat.scm")
(include "systematic-procs.scm")

(define (run-to x y)   ; south to the x-axis, along it to column x, then north to row y
  (:begin
    (:for-all i yposition (go-dir 'south))
    (:if (< x xposition)
      (:for-all i (- xposition x) (go-dir 'west))
      (:for-all i (- x xposition) (go-dir 'east)))
    (:for-all i y (go-dir 'north))))

(define (do-at-nest prog)   ; to the nest, prog there, and back
  (:let ((x xposition) (y yposition)) (run-to 1 1) prog (run-to x y)))

(define (stroll-north)   ; north until a wall, or the middle of the world
  (:until (or (eq? seen 'wall) (> yposition (/ (ymax) 2)))
    (go-dir 'north)
    (check smell) (check look)))

(define (main . args)
  (sw-connect! args)
  (ergo-do #:mode 'online
    (:monitor (low-energy) (acorns-present)
      (:while #t
        (stroll-north)
        (run-to xposition 0)
        (go-dir 'east)
        (check feel) (check smell) (status-report)))))
