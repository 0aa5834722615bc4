;;; bayes-net.scm — the Bayesian network of the book's Section 11.4, estimated from sampled states.
;;; Run: build/ergo -f examples/bayes-net.scm -m
;;;
;;; Five binary fluents, each sampled given the ones it depends on (the
;;; fluents of define-states are evaluated in order). Degrees of belief
;;; estimated from 200000 states are shown beside their exact values,
;;; computed by enumerating the 32 combinations; then an action whose
;;; effects are sequential keeps the dependence of light-on on family-out.

(random-seed 1995)

(define-states ((i 200000))
  family-out    (BINARY-GEN .15)
  bowel-problem (BINARY-GEN .01)
  light-on      (if family-out (BINARY-GEN .6) (BINARY-GEN .05))
  dog-out       (if family-out
                    (if bowel-problem (BINARY-GEN .99) (BINARY-GEN .9))
                    (if bowel-problem (BINARY-GEN .97) (BINARY-GEN .3)))
  hear-bark     (if dog-out (BINARY-GEN .7) (BINARY-GEN .01)))

;; the family goes out with probability .8; the light is then turned on
;; with probability .6 (otherwise it stays as it was)
(define-action maybe-go-out! #:sequential? #t
  family-out (or family-out (BINARY-GEN .8))
  light-on   (if family-out (or light-on (BINARY-GEN .6)) light-on))

(define (round3 x) (/ (round (* 1000 x)) 1000.0))
(define (show what estimate exact)
  (printf "~a: ~a (exact ~a)\n" what (round3 estimate) exact))

(define (main)
  (show "family out given light on and no barking" (belief family-out (and light-on (not hear-bark))) 0.501)
  (show "not out and bowel problem" (belief (and (not family-out) bowel-problem)) 0.009)
  (show "light on" (belief light-on) 0.133)
  (show "light on given not out" (belief light-on (not family-out)) 0.05)
  (show "not out and light on" (belief (and (not family-out) light-on)) 0.043)
  (show "dog out" (belief dog-out) 0.396)
  (printf "the dog is known to be in or out: ~a\n" (and (known? (boolean? dog-out)) #t))
  (change-state 'maybe-go-out!)
  ;; out: .15 + .85 * .8 = .83
  ;; light: .85 * .2 * .05 + .15 * (1 - .4 * .4) + .85 * .8 * (1 - .95 * .4) = .5561
  (show "after maybe-go-out!, family out" (belief family-out) 0.83)
  (show "after maybe-go-out!, light on" (belief light-on) 0.556)
  (show "light on given family out" (belief light-on family-out) 0.660))
