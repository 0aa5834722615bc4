;;; forager-map.scm — the forager's map of the world, and the routes it plans on it.
;;;
;;; The map is in the squirrel's own frame, as in the book's programs: it starts at (0,0)
;;; facing north, east is to its right; the world is `width` cells east by `height` north.
;;; A map is a vector of one small integer per cell (index y * width + x):
;;;   bit 0        the cell has been smelled (visited)
;;;   bits 1-8     per direction d (north 0, east 1, south 2, west 3): 2 << 2d says the way
;;;                out towards d is known, 4 << 2d that it is a wall.
;;; Maps are never changed in place once made: map-learn returns a new one.

(define directions '(north east south west))
(define (direction-index d) (case d ((north) 0) ((east) 1) ((south) 2) (else 3)))
(define (direction-dx d) (case d ((east) 1) ((west) -1) (else 0)))
(define (direction-dy d) (case d ((north) 1) ((south) -1) (else 0)))
(define (opposite d) (case d ((north) 'south) ((south) 'north) ((east) 'west) (else 'east)))
(define (turn-right d) (case d ((north) 'east) ((east) 'south) ((south) 'west) (else 'north)))
(define (turn-left d) (case d ((north) 'west) ((west) 'south) ((south) 'east) (else 'north)))

;; the turns that make a squirrel facing `from` face `to`
(define (turns from to)
  (cond ((eq? from to) '())
        ((eq? (turn-right from) to) '(right))
        ((eq? (turn-left from) to) '(left))
        (else '(right right))))

(define (known-bit d) (arithmetic-shift 2 (* 2 (direction-index d))))
(define (wall-bit d) (arithmetic-shift 4 (* 2 (direction-index d))))

(define (cell-index width x y) (+ (* y width) x))
(define (inside? width height x y) (and (>= x 0) (>= y 0) (< x width) (< y height)))

;; a map of a world of width by height where only the edge of the world is known
(define (new-map width height)
  (let ((m (make-vector (* width height) 0)))
    (for-each
     (lambda (d)
       (do ((y 0 (+ y 1))) ((= y height))
         (do ((x 0 (+ x 1))) ((= x width))
           (unless (inside? width height (+ x (direction-dx d)) (+ y (direction-dy d)))
             (let ((i (cell-index width x y)))
               (vector-set! m i (bitwise-ior (vector-ref m i) (known-bit d) (wall-bit d))))))))
     directions)
    m))

(define (visited? m i) (odd? (vector-ref m i)))
(define (way-known? m i d) (not (zero? (bitwise-and (vector-ref m i) (known-bit d)))))
(define (way-walled? m i d) (not (zero? (bitwise-and (vector-ref m i) (wall-bit d)))))

;; In place, on a map being made (see map-learn): the way from (x,y) towards d is a wall or
;; open, seen from both of its sides; (x,y) has been smelled.
(define (mark-way! m width height x y d wall?)
  (define (mark! i d)
    (vector-set! m i (bitwise-ior (bitwise-and (vector-ref m i) (bitwise-not (wall-bit d)))
                                  (known-bit d) (if wall? (wall-bit d) 0))))
  (mark! (cell-index width x y) d)
  (let ((nx (+ x (direction-dx d))) (ny (+ y (direction-dy d))))
    (when (inside? width height nx ny) (mark! (cell-index width nx ny) (opposite d)))))
(define (mark-visited! m width x y)
  (let ((i (cell-index width x y))) (vector-set! m i (bitwise-ior (vector-ref m i) 1))))

;; Whether the unknown way from cell i towards d is almost surely open: the way towards d from
;; a neighbour beside it (to its left or right) is known to be open. Walls are long straight
;; segments, so a wall across this way would most likely run across that one too; a wall that
;; ends just between them is rare (about one way in a thousand, against one in thirty for a
;; way about which nothing is known), so the look that would cost 10 ticks is not worth it.
(define (open-beside? m width height i d)
  (let ((x (modulo i width)) (y (quotient i width)))
    (let beside ((sides (list (turn-left d) (turn-right d))))
      (and (pair? sides)
           (let ((bx (+ x (direction-dx (car sides)))) (by (+ y (direction-dy (car sides)))))
             (or (and (inside? width height bx by)
                      (let ((j (cell-index width bx by))) (and (way-known? m j d) (not (way-walled? m j d)))))
                 (beside (cdr sides))))))))

;; The cheapest route from cell `from` to a cell for which (goal? i) holds, through ways not
;; known to be walls: a way known to be open costs 1 tick, one open beside it 2 (the step,
;; and the small risk), another unknown one 11 (a look, then the step). Returns (i . steps),
;; the goal reached and the list of (direction . look?) steps to it, or #f when no goal is
;; reachable. With guess? false, every unknown way is looked at. Dijkstra's algorithm with
;; Dial's buckets (costs are at most 11, so 12 buckets in a ring suffice).
(define (route m width height from goal? [guess? #t])
  (let* ((n (* width height))
         (cost (make-vector n #f))
         (came (make-vector n #f))      ; (previous-cell . (direction . unknown?))
         (buckets (make-vector 12 '())))
    (define (push! i c) (let ((b (modulo c 12))) (vector-set! buckets b (cons i (vector-ref buckets b)))))
    (define (steps-to i)
      (let loop ((i i) (acc '()))
        (let ((c (vector-ref came i)))
          (if c (loop (car c) (cons (cdr c) acc)) acc))))
    (vector-set! cost from 0)
    (push! from 0)
    (let loop ((c 0) (empty-run 0))
      (if (= empty-run 12)
          #f                              ; every bucket empty: nothing reachable is a goal
          (let ((b (modulo c 12)))
            (let ((here (vector-ref buckets b)))
              (if (null? here)
                  (loop (+ c 1) (+ empty-run 1))
                  (let ((i (car here)))
                    (vector-set! buckets b (cdr here))
                    (cond ((not (= (vector-ref cost i) c)) (loop c 0))   ; a stale entry
                          ((goal? i) (cons i (steps-to i)))
                          (else
                           (let ((x (modulo i width)) (y (quotient i width)))
                             (for-each
                              (lambda (d)
                                (let ((nx (+ x (direction-dx d))) (ny (+ y (direction-dy d))))
                                  (when (and (inside? width height nx ny) (not (way-walled? m i d)))
                                    (let* ((known? (way-known? m i d))
                                           (look? (and (not known?) (not (and guess? (open-beside? m width height i d)))))
                                           (nc (+ c (cond (known? 1) (look? 11) (else 2))))
                                           (j (cell-index width nx ny))
                                           (old (vector-ref cost j)))
                                      (when (or (not old) (< nc old))
                                        (vector-set! cost j nc)
                                        (vector-set! came j (cons i (cons d look?)))
                                        (push! j nc))))))
                              directions)
                             (loop c 0))))))))))))

;; The world actions that walk `steps` from a squirrel facing `facing`: turns, a look where
;; the step says so, the step, and a smell on arriving at a cell not yet smelled. `cells`
;; lists the cells the steps arrive at, to tell which are new.
(define (walk-actions m facing steps cells)
  (let loop ((facing facing) (steps steps) (cells cells) (acc '()))
    (if (null? steps)
        (reverse acc)
        (let* ((d (car (car steps))) (look? (cdr (car steps))) (i (car cells))
               (acc (append (reverse (turns facing d)) acc))
               (acc (if look? (cons 'look acc) acc))
               (acc (cons 'forward acc))
               (acc (if (visited? m i) acc (cons 'smell acc))))
          (loop d (cdr steps) (cdr cells) acc)))))

;; The cells that `steps` arrive at, from cell `from`.
(define (route-cells width from steps)
  (let loop ((i from) (steps steps) (acc '()))
    (if (null? steps)
        (reverse acc)
        (let* ((d (car (car steps)))
               (j (+ i (direction-dx d) (* width (direction-dy d)))))
          (loop j (cdr steps) (cons j acc))))))
