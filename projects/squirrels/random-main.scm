;;; random-main.scm — the random squirrel of the book's Figure 7.7: from its nest at (1,1) it
;;; takes 35 steps in random directions (mostly north and east, never into a wall it has
;;; seen), remembering its path, then goes back along it and starts again; it stashes and
;;; eats as the systematic squirrel does, whose theory and procedures it shares.
;;; Run (with a server listening): build/ergo -f projects/squirrels/random-main.scm -m [PORT]
(include "sw-bridge.scm")
(include "systematic-bat.scm")
(include "systematic-procs.scm")

(define-fluent path '())   ; the directions taken since the nest, the last first
(define-action push-path! path (cons direction path))
(define-action pop-path! path (cdr path))

(define (revdir dir)   ; the opposite direction
  (cadr (assq (cadr (assq dir dirL)) dirL)))

(define (do-at-nest prog)   ; back along the path, prog at the nest, and out again
  (:begin (:for-all d path (go-dir (revdir d)))
    prog
    (:for-all d (reverse path) (go-dir d))))

;; one step in the first direction of an order drawn by r that is not walled
(define (take-step r)
  (define (try-in-order dirs)
    (:begin (face-dir (car dirs)) (check look)
      (:if (eq? seen 'nothing)
        (:begin (:act push-path!) (:act forward) (check smell))
        (try-in-order (cdr dirs)))))
  (try-in-order
    (if (< r .48) '(north east west south)
      (if (< r .96) '(east north south west) '(south west north east)))))

(define (path-restart)   ; back to the nest, forgetting the path
  (:until (null? path) (go-dir (revdir (car path))) (:act pop-path!)))

(define (main . args)
  (sw-connect! args)
  (ergo-do #:mode 'online
    (:begin (go-dir 'north) (go-dir 'east)   ; to the nest at (1,1)
      (:monitor (low-energy) (acorns-present)
        (:while #t
          (path-restart)
          (:for-all i 35 (take-step (random)))
          (check feel) (status-report))))))
