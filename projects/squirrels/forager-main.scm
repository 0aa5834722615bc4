;;; forager-main.scm — a squirrel of our own: it maps the world as it goes and plans its
;;; routes on the map, leaving no cell unsmelled near home, never walking into a wall it could
;;; have seen, and never walking the same way twice when a known one is shorter; it carries
;;; what it finds, eats only when it must, and piles four acorns on the richest cell it knows.
;;;
;;; Each step of the program is one short script of world actions (see sw-bridge.scm): the
;;; way to the next cell to explore, to an acorn, or to the pile, with a look before each
;;; unknown way and a smell on each new cell, and a feel when it is time to. The answers come
;;; back together, and the theory below replays them on the map.
;;; Run (with a server listening): build/ergo -f projects/squirrels/forager-main.scm -m [PORT]
(include "sw-bridge.scm")
(include "forager-map.scm")

;; the world, seen from this squirrel's corner
(define width 50)    ; cells to the east
(define height 30)   ; cells to the north
(define (set-frame!)
  (if (memq sw-name '(Edgy Wally)) (begin (set! width 30) (set! height 50)) (begin (set! width 50) (set! height 30))))

;;; The basic action theory
(define-fluents
  x 0 y 0 facing 'north
  carrying 0        ; acorns in its paws
  energy 100        ; percent, by the last feel
  unfelt 0          ; world actions since the last feel
  world #f          ; the map (forager-map.scm)
  acorns '()        ; ((cell . n) ...): the acorns it knows of, on the ground
  pile #f           ; the cell it piles acorns on, once it knows of four
  picked-fail #f)   ; the cell where a pick has just failed (a rival on it): not again at once

(define-action start-map!   ; the map before the first step: only the edge is known
  world (new-map width height))
(define-action (choose-pile! i)
  pile i)
(define-action (script! acts))   ; sent to the world by the bridge

;; The exogenous report of a script: every fluent is what the replay of its answers says.
(define-action (script-done! answers)
  x (replayed 'x answers) y (replayed 'y answers) facing (replayed 'facing answers)
  carrying (replayed 'carrying answers) energy (replayed 'energy answers)
  unfelt (replayed 'unfelt answers)
  world (replayed 'world answers) acorns (replayed 'acorns answers)
  picked-fail (replayed 'picked-fail answers))

;; The state after the answers of a script, replayed from the state before it (the fluents'
;; values now), as an association list; kept for the last report, so each effect above
;; replays the script once between them.
(define last-replay (cons #f #f))
(define (replayed what answers)
  (unless (eq? (car last-replay) answers)
    (set! last-replay (cons answers (replay answers))))
  (cdr (assq what (cdr last-replay))))

(define (set-count alist i n)   ; the acorns alist with n at cell i
  (let ((rest (filter (lambda (e) (not (= (car e) i))) alist)))
    (if (> n 0) (cons (cons i n) rest) rest)))
(define (count-at alist i) (let ((e (assv i alist))) (if e (cdr e) 0)))

;; the world actions after the script's last feel (all of them, and those before it, if none)
(define (actions-since-feel answers)
  (let loop ((answers answers) (n unfelt))
    (cond ((null? answers) n)
          ((eq? (car (car answers)) 'feel) (loop (cdr answers) 0))
          (else (loop (cdr answers) (+ n 1))))))

(define (replay answers)
  (let ((m (vector-copy world)) (unfelt-after (actions-since-feel answers)))
    (let loop ((answers answers) (x x) (y y) (facing facing) (carrying carrying) (energy energy)
               (acorns acorns) (failed #f))
      (if (null? answers)
          (list (cons 'x x) (cons 'y y) (cons 'facing facing) (cons 'carrying carrying)
                (cons 'energy energy) (cons 'world m) (cons 'acorns acorns) (cons 'picked-fail failed)
                (cons 'unfelt unfelt-after))
          (let* ((act (car (car answers))) (answer (cadr (car answers))) (ok? (eq? answer 'ok))
                 (i (cell-index width x y)) (more (cdr answers)))
            (case act
              ((left) (loop more x y (turn-left facing) carrying energy acorns failed))
              ((right) (loop more x y (turn-right facing) carrying energy acorns failed))
              ((look) (mark-way! m width height x y facing (eq? answer 'wall))
                      (loop more x y facing carrying energy acorns failed))
              ((forward)
               (mark-way! m width height x y facing (not ok?))
               (if ok?
                   (loop more (+ x (direction-dx facing)) (+ y (direction-dy facing)) facing carrying
                         energy acorns #f)
                   (loop more x y facing carrying energy acorns failed)))
              ((smell) (mark-visited! m width x y)
                       (loop more x y facing carrying energy (set-count acorns i (car answer)) failed))
              ((feel) (loop more x y facing carrying answer acorns failed))
              ((pick) (if ok?
                          (loop more x y facing (+ carrying 1) energy
                                (set-count acorns i (- (count-at acorns i) 1)) failed)
                          (loop more x y facing carrying energy acorns i)))
              ((drop) (if ok?
                          (loop more x y facing (- carrying 1) energy
                                (set-count acorns i (+ (count-at acorns i) 1)) failed)
                          (loop more x y facing carrying energy acorns failed)))
              ((eat) (loop more x y facing (if ok? (- carrying 1) carrying) energy acorns failed))
              (else (loop more x y facing carrying energy acorns failed))))))))

;;; Planning: what to do next, from the fluents' values now

(define (here) (cell-index width x y))
(define (known-total) (+ carrying (apply + (map cdr acorns))))

;; the script that walks a route (as found by `route`), then does `then`
(define (walk-then found then)
  (let ((steps (cdr found)))
    (append (walk-actions world facing steps (route-cells width (here) steps)) then)))

;; A script, with a feel at its end when the energy is low or has not been felt for a while
;; (a feel is cheap, but every action costs the time to decide the next).
(define (with-feel script)
  (if (or (<= energy 40) (>= (+ unfelt (length script)) 16)) (append script '(feel)) script))

;; the route to the nearest cell among `cells`, or #f
(define (route-to-any cells)
  (and (pair? cells) (route world width height (here) (lambda (i) (memv i cells)) (guess?))))

;; Exploring: to the nearest cell not yet smelled, then on straight ahead over new cells
;; (at most five more) while nothing is known to be in the way. Nearest first, with the
;; ways beside known ways cheap, makes it sweep the world in parallel lines, each one
;; beside the last, looking only along the first.
;; Risking a wall unlooked at (750 ticks) only with energy to spare.
(define (guess?) (> energy 50))
(define (explore-script)
  (let ((found (route world width height (here) (lambda (i) (not (visited? world i))) (guess?))))
    (cond
     ((not found) #f)
     ((null? (cdr found)) '(smell))   ; here is new
     (else
         (let* ((steps (cdr found))
                (d (if (null? steps) facing (car (car steps)))))
           (let extend ((steps steps) (end (car found)) (k 0))
             (let* ((ex (+ (modulo end width) (direction-dx d)))
                    (ey (+ (quotient end width) (direction-dy d)))
                    (next (cell-index width ex ey)))
               (if (and (< k 5) (inside? width height ex ey) (not (way-walled? world end d))
                        (not (visited? world next)) (pair? steps))
                   (extend (append steps (list (cons d (and (not (way-known? world end d))
                                                            (not (and (guess?) (open-beside? world width height end d)))))))
                           next (+ k 1))
                   (walk-then (cons end steps) '())))))))))

;; Piling: with four acorns known (in paws and on the ground), bring them to the pile p.
(define (pile-script p)
  (let ((elsewhere (filter (lambda (i) (not (= i p))) (map car acorns))))
    (cond ((and (= (here) p) (> carrying 0)) '(drop smell))
          ((and (< carrying 2) (pair? elsewhere))
           (let ((found (route-to-any elsewhere))) (and found (walk-then found '(pick smell)))))
          ((> carrying 0)
           (let ((found (route-to-any (list p)))) (and found (walk-then found '(drop smell)))))
          (else #f))))

;; The richest cell it knows of (ties: the nearest), for the pile; its own position if
;; it knows of none on the ground.
(define (richest-cell)
  (if (null? acorns)
      (here)
      (let ((most (apply max (map cdr acorns))))
        (car (route-to-any (map car (filter (lambda (e) (= (cdr e) most)) acorns)))))))

;; Hungry: at 20% or below with an acorn in its paws (eating at 10% would waste nothing, the
;; most being 3000; 20% leaves room for a long script); or, with none, low enough that the
;; nearest known acorn is only just within reach.
(define (food-route)
  (route-to-any (map car acorns)))
(define (hungry-for-far-food? found)
  (and found (<= (* 30 energy) (+ 600 (* 10 (length (cdr found)))))))

;; The next step: (pile-cell-or-#f . script)
(define (next-plan)
  (let ((plan (choose-plan)))
    (cons (car plan) (with-feel (cdr plan)))))

(define (choose-plan)
  (let ((i (here)))
    (cond
     ((and (> (count-at acorns i) 0) (< carrying 2) (not (eqv? i pile)) (not (eqv? i picked-fail)))
      (cons #f '(pick smell)))
     ((and (<= energy 20) (> carrying 0)) (cons #f '(eat feel)))
     ((>= (known-total) 4)
      (let* ((p (or pile (richest-cell))) (s (pile-script p)))
        (if s (cons (and (not pile) p) s) (cons #f (or (explore-script) '(listen))))))
     ((and (= carrying 0) (hungry-for-far-food? (food-route)))
      (cons #f (walk-then (food-route) '(pick smell))))
     (else (cons #f (or (explore-script) '(listen)))))))

(define (main . args)
  (sw-connect! args)
  (set-frame!)
  (ergo-do #:mode 'online
    (:begin
      (:act start-map!)
      (:while #t
        (:let ((plan (next-plan)))
          (:when (car plan) (:act (choose-pile! (car plan))))
          (:act (script! (cdr plan)))
          (:wait))))))
