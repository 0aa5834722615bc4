;;; delivery.scm — a courier on a grid fetches parcels and drops them at their addresses;
;;; a monitor drops any parcel it is carrying as soon as it reaches that parcel's address.
;;; Run: build/ergo -f examples/delivery.scm -m

(define parcels '((p1 (0 2) (3 2)) (p2 (2 0) (2 3))))   ; name, pick-up, address
(define (pickup-of p) (cadr (assq p parcels)))
(define (address-of p) (caddr (assq p parcels)))

(define-fluents
  here '(0 0)
  carrying '()
  delivered '())

(define (step-toward from to)
  (let ((dx (- (car to) (car from))) (dy (- (cadr to) (cadr from))))
    (cond ((> dx 0) (list (+ (car from) 1) (cadr from)))
          ((< dx 0) (list (- (car from) 1) (cadr from)))
          ((> dy 0) (list (car from) (+ (cadr from) 1)))
          (else (list (car from) (- (cadr from) 1))))))

(define-action (move-to! cell) here cell)
(define-action (pick! p) #:prereq (equal? here (pickup-of p))
  carrying (cons p carrying))
(define-action (drop! p) #:prereq (and (memq p carrying) (equal? here (address-of p)))
  carrying (remove p carrying)
  delivered (cons p delivered))

(define (go-to cell)
  (:until (equal? here cell) (:act (move-to! (step-toward here cell)))))

;; the monitor: drop what has arrived
(define (drop-arrived)
  (:for-all p carrying
    (:when (equal? here (address-of p)) (:act (drop! p)))))

(define (rounds)
  (:begin
    (:for-all p (map car parcels)
      (go-to (pickup-of p))
      (:act (pick! p)))
    (:for-all p (map car parcels)
      (go-to (address-of p)))))

(define (main) (ergo-do (:monitor (drop-arrived) (rounds))))
