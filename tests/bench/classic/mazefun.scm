;;; mazefun.scm — a maze carved and solved without mutation: lists, closures, copying updates.
;; The grid is a list of rows, a row a list of cells, a cell (visited? . open
;; directions). Every update copies the path to the changed cell.
(define (build-list n f)
  (let loop ((i (- n 1)) (acc '()))
    (if (< i 0) acc (loop (- i 1) (cons (f i) acc)))))

(define (list-update lst i f)
  (if (= i 0)
      (cons (f (car lst)) (cdr lst))
      (cons (car lst) (list-update (cdr lst) (- i 1) f))))

(define (grid-ref grid r c) (list-ref (list-ref grid r) c))
(define (grid-update grid r c f) (list-update grid r (lambda (row) (list-update row c f))))
(define (new-grid n) (build-list n (lambda (r) (build-list n (lambda (c) (list #f))))))

(define (visit cell) (cons #t (cdr cell)))
(define (open-wall dir) (lambda (cell) (cons (car cell) (cons dir (cdr cell)))))

;; (row step, column step, the wall opened here, the wall opened there)
(define directions '((0 1 east west) (1 0 south north) (0 -1 west east) (-1 0 north south)))

(define (next-random x) (modulo (+ (* x 75) 74) 65537))

(define (rotate lst k)
  (if (= k 0) lst (rotate (append (cdr lst) (list (car lst))) (- k 1))))
(define (shuffle lst seed)
  (let ((r (rotate lst (modulo seed 4))))
    (if (even? (quotient seed 4)) r (reverse r))))

(define (inside? r c n) (and (>= r 0) (< r n) (>= c 0) (< c n)))

;; Depth-first carving from (r, c): the new grid and the generator's state.
(define (carve grid r c seed n)
  (let loop ((dirs (shuffle directions seed))
             (grid (grid-update grid r c visit))
             (seed (next-random seed)))
    (if (null? dirs)
        (cons grid seed)
        (let* ((d (car dirs))
               (r2 (+ r (car d)))
               (c2 (+ c (cadr d))))
          (if (and (inside? r2 c2 n) (not (car (grid-ref grid r2 c2))))
              (let* ((g (grid-update grid r c (open-wall (caddr d))))
                     (g (grid-update g r2 c2 (open-wall (cadddr d))))
                     (carved (carve g r2 c2 seed n)))
                (loop (cdr dirs) (car carved) (cdr carved)))
              (loop (cdr dirs) grid seed))))))

;; Breadth-first search from the top-left corner: the length of the path to
;; the bottom-right one.
(define (solve grid n)
  (let loop ((frontier (list (list 0 0 0))) (next '()) (seen (list 0)))
    (cond ((null? frontier)
           (if (null? next) #f (loop (reverse next) '() seen)))
          (else
           (let* ((p (car frontier)) (r (car p)) (c (cadr p)) (d (caddr p)))
             (if (and (= r (- n 1)) (= c (- n 1)))
                 d
                 (let scan ((dirs directions) (next next) (seen seen))
                   (if (null? dirs)
                       (loop (cdr frontier) next seen)
                       (let* ((dir (car dirs))
                              (r2 (+ r (car dir)))
                              (c2 (+ c (cadr dir)))
                              (k (+ (* r2 n) c2)))
                         (if (and (memq (caddr dir) (cdr (grid-ref grid r c))) (not (memv k seen)))
                             (scan (cdr dirs) (cons (list r2 c2 (+ d 1)) next) (cons k seen))
                             (scan (cdr dirs) next seen)))))))))))

(define (maze-path-length n seed)
  (solve (car (carve (new-grid n) 0 0 seed n)) n))

;; 500 mazes of 11x11, the sum of their path lengths
(define (bench)
  (let repeat ((i 0) (sum 0))
    (if (= i 500) sum (repeat (+ i 1) (+ sum (maze-path-length 11 i))))))
