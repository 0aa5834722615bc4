;;; delivery-bat.scm — the basic action theory of the LEGO delivery robot (the book's Section 8.3.2).
;;;
;;; Every action's first argument is a tag: the robot it is for (or comes from),
;;; or the user who asks for a delivery (see tag-bridge.scm). A package to move
;;; is an item (name from to).

(include "delivery-map.scm")

(define-fluents
  location 1          ; where the robot last arrived
  orientation 1       ; which slot of that location's neighbours it faces
  in-transit? #f      ; is it on a road between two locations?
  loading? #f         ; is it waiting for a customer to load and unload?
  onboard '()         ; items on the robot, oldest first
  pending '()         ; items waiting to be picked up, oldest first
  done '())           ; items delivered, latest first

;;; endogenous: the robot sets off, turns, calls the customer
(define-action (leave-location! r)     ; it arrives later: arrive-at-location!
  #:prereq (and (not in-transit?) (next-location location orientation))
  in-transit? #t)

(define-action (turn! r dir)           ; dir: left, right or around
  #:prereq (not in-transit?)
  orientation (shift-orientation orientation dir))

(define-action (req-customer-action! r)  ; done later: customer-action-done!
  #:prereq (not in-transit?)
  loading? #t)

;;; exogenous
(define-action (request-delivery! u pkg from to)
  pending (append pending (list (list pkg from to))))

(define-action (arrive-at-location! r)
  location (next-location location orientation)
  orientation (next-orientation location orientation)
  in-transit? #f)

;; the items to put on, and to take off, where the robot is
(define (pkgs-on) (filter (lambda (item) (= (cadr item) location)) pending))
(define (pkgs-off) (filter (lambda (item) (= (caddr item) location)) onboard))

(define-action (customer-action-done! r)
  loading? #f
  done (append (pkgs-off) done)
  onboard (append (remove* (pkgs-off) onboard) (pkgs-on))
  pending (remove* (pkgs-on) pending))
