;;; delivery-map.scm — the road map of the LEGO delivery robot (the book's Figure 8.9) and routes on it.
;;;
;;;   1 ------ 2 ------------- 7 ------ 8
;;;            |               |         \
;;;            |               |          `-.
;;;   3 ------ 4 ------ 5 ---- 6 ------------ 9
;;;            |               |
;;;            10              11
;;;
;;; Each location lists its four neighbours in clockwise order, (u0 u1 u2 u3),
;;; with #f where no road leaves. A robot at x with orientation i faces u_i;
;;; after arriving at x from u_i it faces u_(i+2): turning left, going
;;; straight on or turning right there lead to u_(i+3), u_(i+2), u_(i+1).

(define adjacency
  (hasheq  1 '(#f 2 #f #f)    2 '(#f 7 4 1)    3 '(#f 4 #f #f)    4 '(3 2 5 10)
           5 '(4 #f 6 #f)     6 '(5 7 9 11)    7 '(2 #f 8 6)      8 '(7 #f #f 9)
           9 '(6 8 #f #f)    10 '(#f 4 #f #f) 11 '(#f 6 #f #f)))

;; the neighbours of x, or #f if x is not on the map
(define (adjs x) (hash-ref adjacency x #f))

;; the slot (0..3) that y occupies among the neighbours of x, or #f
(define (slot-of x y)
  (let look ((slot 0) (others (adjs x)))
    (cond ((null? others) #f)
          ((eqv? (car others) y) slot)
          (else (look (+ slot 1) (cdr others))))))

;; where a robot at x with orientation ori gets to by going straight on
(define (next-location x ori) (list-ref (adjs x) ori))

;; its orientation once it gets there
(define (next-orientation x ori)
  (modulo (+ (slot-of (next-location x ori) x) 2) 4))

;; the orientation after turning dir (left, right or around) on the spot
(define (shift-orientation ori dir)
  (modulo (+ ori (case dir ((left) 3) ((right) 1) ((around) 2))) 4))

;; the turn that makes a robot at x with orientation ori face its neighbour y
;; (#f when it faces y already)
(define (get-direction x ori y)
  (case (modulo (- (slot-of x y) ori) 4)
    ((0) #f) ((1) 'right) ((2) 'around) ((3) 'left)))

;; a shortest list of neighbouring locations from start to end (breadth
;; first, neighbours in slot order), or #f if there is none
(define (find-path start end)
  (let search ((frontier (list (list start))) (reached (list start)))
    (cond ((null? frontier) #f)
          ((eqv? (caar frontier) end) (reverse (car frontier)))
          (else
           (let* ((path (car frontier))
                  (fresh (filter (lambda (y) (and y (not (memv y reached)))) (adjs (car path)))))
             (search (append (cdr frontier) (map (lambda (y) (cons y path)) fresh))
                     (append fresh reached)))))))
