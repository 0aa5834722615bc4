;;; lifting.scm — two robots raise the ends of a beam together, never letting it tilt too far.
;;; Run: build/ergo -f examples/lifting.scm -m

(define target 4)       ; both ends must reach this height
(define max-tilt 1)     ; the ends may differ by at most this much

(define-fluents
  height '((left . 0) (right . 0))
  holding '((ann . #f) (bob . #f)))

(define (end-height e) (cdr (assq e height)))
(define (end-of r) (cdr (assq r holding)))
(define (other e) (if (eq? e 'left) 'right 'left))
(define (replace alist k v) (map (lambda (p) (if (eq? (car p) k) (cons k v) p)) alist))

(define-action (hold! r e)
  #:prereq (and (not (end-of r)) (not (memq e (map cdr holding))))
  holding (replace holding r e))
(define-action (raise! r)
  #:prereq (let ((e (end-of r)))
             (and e (<= (+ (end-height e) 1) (+ (end-height (other e)) max-tilt))))
  height (let ((e (end-of r))) (replace height e (+ (end-height e) 1))))

(define (up?) (and (>= (end-height 'left) target) (>= (end-height 'right) target)))

;; one robot: take an end, then keep raising it until the beam is up
(define (worker r)
  (:begin
    (:for-some e '(left right) (:act (hold! r e)))
    (:until (up?) (:act (raise! r)))))

(define (main) (ergo-do (:conc (worker 'ann) (worker 'bob))))
