;;; delivery-main.scm — the LEGO delivery robot's program (the book's Section 8.3.3), run online against its robot manager.
;;;
;;; Start the robot's manager first (servers/ev3/delivery_manager.py on the
;;; brick, or simulated), then
;;;   ergo -f delivery-main.scm -m ADDRESS [PORT]
;;; with the manager's address (and port, 8123 unless given), and type
;;; requests at the Act: prompt, such as (request-delivery! pkg1 4 6).
;;; projects/delivery/deliver does all of this on one computer.

(include "tag-bridge.scm")
(include "delivery-bat.scm")

(define home-location location)
(define robo 'my-EV3)

(define (at-package-loc?) (or (pair? (pkgs-on)) (pair? (pkgs-off))))
(define (work-to-do?) (or (pair? onboard) (pair? pending)))

;; call the customer here, and wait until they are done
(define (load/unload)
  (:begin (:act (req-customer-action! robo))
          (:while loading? (:wait))))

;; where to go next: where the first item on board goes or where the first
;; waiting item is, whichever is further away
(define (next-work-loc)
  (let ((drop (and (pair? onboard) (caddr (car onboard))))
        (pick (and (pair? pending) (cadr (car pending)))))
    (cond ((not drop) pick)
          ((not pick) drop)
          ((> (length (find-path location drop)) (length (find-path location pick))) drop)
          (else pick))))

;; one step towards goal: face the first location of a shortest path there,
;; set off, and wait to arrive
(define (head-for loc goal)
  (:let ((dir (get-direction loc orientation (cadr (find-path loc goal)))))
    (:when dir (:act (turn! robo dir)))
    (:act (leave-location! robo))
    (:while in-transit? (:wait))))

;; most urgent first: serve customers here, then deliver, then go home, then wait
(define (delivery)
  (:monitor
    (:when (at-package-loc?) (load/unload))
    (:while (work-to-do?) (head-for location (next-work-loc)))
    (:until (eq? location home-location) (head-for location home-location))
    (:while #t (:wait))))

(define (main . args)
  (when (null? args) (error "Must supply an IP address for EV3"))
  (let ((address (car args))
        (port (if (null? (cdr args)) 8123 (string->number (cadr args)))))
    (unless (and (exact-integer? port) (< 0 port 65536))
      (error "Not a TCP port number:" (cadr args)))
    (tag-stdio-setup)                  ; the user's request-delivery! actions
    (tag-tcp-setup robo port address)  ; the robot
    (ergo-do #:mode 'online (delivery))))
