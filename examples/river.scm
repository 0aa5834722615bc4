;;; river.scm — three missionaries and three cannibals cross a river in a two-seat boat.
;;; Run: build/ergo -f examples/river.scm -m

;; people on the left bank, and the side the boat is on
(define-fluents
  left-m 3
  left-c 3
  boat 'left)

(define (safe? m c)  ; missionaries are never outnumbered on either bank
  (and (or (= m 0) (>= m c))
       (or (= (- 3 m) 0) (>= (- 3 m) (- 3 c)))))

;; carry m missionaries and c cannibals across
(define-action (cross! m c)
  #:prereq (let* ((dir (if (eq? boat 'left) -1 1))
                  (m* (+ left-m (* dir m))) (c* (+ left-c (* dir c))))
             (and (<= 1 (+ m c) 2) (<= 0 m* 3) (<= 0 c* 3) (safe? m* c*)))
  left-m (+ left-m (* (if (eq? boat 'left) -1 1) m))
  left-c (+ left-c (* (if (eq? boat 'left) -1 1) c))
  boat (if (eq? boat 'left) 'right 'left))

(define loads (list (cross! 1 0) (cross! 0 1) (cross! 1 1) (cross! 2 0) (cross! 0 2)))
(define (all-across?) (and (= left-m 0) (= left-c 0)))

(define (main) (ergo-simplan all-across? loads #:loop? #t))
