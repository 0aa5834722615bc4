;;; odd-bar.scm — twelve bars, one heavier or lighter than the rest, a balance used three times: an FSA plan.
;;; Run: build/ergo -f examples/odd-bar.scm -m
;;;
;;; Blind search over weighings is hopeless here, so a knowledge-based
;;; program chooses them: bars that the robot knows the same things about
;;; are interchangeable, so only one weighing per way of drawing bars from
;;; each class is tried. ergo-gendo runs the program for every outcome of
;;; every weighing and makes the results into one FSA plan, which is then
;;; checked on all 24 possible worlds.

(define bars 12)
(define weighings 3)

(define-states ((b bars) (w '(heavy light)))
  odd b
  kind w
  uses weighings
  said? #f)

(define-action (weigh! left right)
  #:prereq (and (> uses 0) (= (length left) (length right)))
  #:sensing (cond ((memv odd left) (if (eq? kind 'heavy) 'left 'right))
                  ((memv odd right) (if (eq? kind 'heavy) 'right 'left))
                  (else 'even))
  uses (- uses 1))

(define-action (say! b w)
  #:prereq (and (eqv? b odd) (eq? w kind))
  said? #t)

;; The bars by what may still be true of them: either heavy or light,
;; only heavy, only light, neither (genuine).
(define (classes)
  (let ((possible (possible-values (list odd kind))))
    (define (may b w) (member (list b w) possible))
    (let loop ((b (- bars 1)) (either '()) (heavy '()) (light '()) (genuine '()))
      (cond ((< b 0) (list either heavy light genuine))
            ((and (may b 'heavy) (may b 'light)) (loop (- b 1) (cons b either) heavy light genuine))
            ((may b 'heavy) (loop (- b 1) either (cons b heavy) light genuine))
            ((may b 'light) (loop (- b 1) either heavy (cons b light) genuine))
            (else (loop (- b 1) either heavy light (cons b genuine)))))))

;; Every way of drawing i bars of a class for the left pan and j others for
;; the right, over all classes, as (left right count-left count-right).
(define (draws cls)
  (if (null? cls) '((() () 0 0))
      (let ((c (car cls)) (rest (draws (cdr cls))))
        (for*/list ((i (in-range (+ (length c) 1)))
                    (j (in-range (+ (- (length c) i) 1)))
                    (d rest))
          (list (append (take c i) (car d))
                (append (take (drop c i) j) (cadr d))
                (+ i (caddr d)) (+ j (cadddr d)))))))

;; The weighings worth trying: pans of equal size, and of each pair that
;; only swaps the pans, one.
(define (weighings-now)
  (let ((cls (classes)))
    (define (signature pan) (map (lambda (c) (length (filter (lambda (x) (memv x pan)) c))) cls))
    (define (before? s t) (or (null? s) (> (car s) (car t)) (and (= (car s) (car t)) (before? (cdr s) (cdr t)))))
    (for/list ((d (draws cls))
               #:when (and (> (caddr d) 0) (= (caddr d) (cadddr d))
                           (let ((l (signature (car d))) (r (signature (cadr d))))
                             (or (equal? l r) (before? l r)))))
      (weigh! (car d) (cadr d)))))

(define (solve)
  (:begin (:for-all i weighings (:for-some a (weighings-now) (:act a)))
          (:for-some a (for*/list ((b bars) (w '(heavy light))) (say! b w)) (:act a))))

;;; Checking the plan in each world (odd kind), as a robot manager would.
(define (outcome bar kind act)
  (let ((l (cadr act)) (r (caddr act)))
    (cond ((memv bar l) (if (eq? kind 'heavy) 'left 'right))
          ((memv bar r) (if (eq? kind 'heavy) 'right 'left))
          (else 'even))))
(define (follow plan bar kind)          ; the number of weighings, or #f
  (let loop ((q 1) (n 0))
    (let ((tr (findf (lambda (t) (= (car t) q)) plan)))
      (if (eq? (car (caddr tr)) 'say!)
          (and (equal? (caddr tr) (list 'say! bar kind)) n)
          (let* ((r (outcome bar kind (caddr tr)))
                 (next (findf (lambda (t) (and (= (car t) q) (eq? (cadddr t) r))) plan)))
            (and next (loop (cadr next) (+ n 1))))))))

(define (main)
  (let ((plan (ergo-gendo (solve) #:draw? #f)))
    (printf "A plan with ~a states and ~a transitions; the first weighing is ~a.\n"
            (apply max (map car plan)) (length plan) (caddr (findf (lambda (t) (= (car t) 1)) plan)))
    (printf "Weighings needed in each of the 24 worlds: ~a\n"
            (for*/list ((bar bars) (kind '(heavy light))) (follow plan bar kind)))))
