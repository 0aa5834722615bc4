;;; test-sampling.scm — the random generators and densities of Section 11.3.1, and sampling quality.
;;;
;;; The quality checks use a fixed seed and compare sample statistics with
;;; their exact values, within four standard errors for the sample size
;;; (the standard error of each check is worked out beside it), so a correct
;;; implementation fails with probability below 1e-4 for any seed.

(define (within? x exact tol) (< (abs (- x exact)) tol))

;; densities: exact values
(test "UNIFORM inside" 0.1 (UNIFORM 3.0 2.0 12.0))
(test "UNIFORM at the lower end" 0.0 (UNIFORM 2.0 2.0 12.0))
(test "UNIFORM outside" 0.0 (UNIFORM 13.0 2.0 12.0))
(test "GAUSSIAN at the mean" 0.3989422804014327 (GAUSSIAN 0 0 1))
(test "GAUSSIAN one deviation away" 0.16131381634609557 (GAUSSIAN 8.5 7.0 1.5))
(test "DISCRETE listed" 0.6 (DISCRETE 'cold 'hot .2 'cold .6 'tepid .2))
(test "DISCRETE equal? values" 0.5 (DISCRETE '(a) '(a) .5 '(b) .5))
(test "DISCRETE unlisted" 0.0 (DISCRETE 'warm 'hot .2 'cold .6))
(test "BINARY true" 0.3 (BINARY #t .3))
(test "BINARY false" 0.7 (BINARY #f .3))
(test-error "GAUSSIAN needs numbers" (GAUSSIAN 'a 0 1))
(test-error "DISCRETE-GEN needs pairs" (DISCRETE-GEN 'a))

;; the generators draw from random's generator: random-seed reproduces them
(define (draws) (list (UNIFORM-GEN 2.0 12.0) (GAUSSIAN-GEN 0.0 1.0) (DISCRETE-GEN 'a .5 'b .5) (BINARY-GEN .5)))
(random-seed 99)
(define first-draws (draws))
(random-seed 99)
(test "random-seed reproduces draws" first-draws (draws))
(random-seed 99)
(test "UNIFORM-GEN is one draw of random" (cadr first-draws) (begin (random) (GAUSSIAN-GEN 0.0 1.0)))
(test "UNIFORM-GEN in range" #t (let ((x (UNIFORM-GEN 2.0 12.0))) (and (>= x 2.0) (< x 12.0))))
(test "BINARY-GEN 0 and 1" '(#f #t) (list (BINARY-GEN 0) (BINARY-GEN 1)))

;; uniform on [2, 12]: mean 7, variance 100/12; n = 10^5
;;   se(mean) = sqrt(8.333/n) = 0.0091; se(variance) = sqrt((125 - 69.44)/n) = 0.0236
(random-seed 1234)
(define-states ((i 100000)) h (UNIFORM-GEN 2.0 12.0))
(test "uniform mean" #t (within? (sample-mean h) 7.0 0.037))
(test "uniform variance" #t (within? (sample-variance h) (/ 100.0 12) 0.095))
;; a probability p has se sqrt(p(1-p)/n) = 0.0013 for p = 0.2
(test "uniform interval" #t (within? (belief (and (> h 4) (< h 6))) 0.2 0.0052))
(test "uniform bounds known" #t (known? (and (>= h 2.0) (< h 12.0))))
(test "the same statistic by the loop" (sample-mean h) (sample-mean (+ h 0)))

;; Gaussian (7, 1.5): se(mean) = 1.5/sqrt(n) = 0.0047; se(variance) = sqrt(2 s^4/n) = 0.0101
(random-seed 4321)
(define-states ((i 100000))
  h    (GAUSSIAN-GEN 7.0 1.5)
  q    7
  temp (DISCRETE-GEN 'hot .2 'cold .6 'tepid .2))
(test "gaussian mean" #t (within? (sample-mean h) 7.0 0.019))
(test "gaussian variance" #t (within? (sample-variance h) 2.25 0.041))
;; P(|h - 7| < 3) = 0.9545, se 0.00066
(test "gaussian two deviations" #t (within? (belief (< (abs (- h 7.0)) 3.0)) 0.9545 0.0027))
(test "a constant fluent" '(7.0 0.0) (list (sample-mean q) (sample-variance q)))
;; DISCRETE-GEN frequencies: se 0.0013 (p = .2), 0.0015 (p = .6)
(test "discrete hot" #t (within? (belief (eq? temp 'hot)) 0.2 0.0052))
(test "discrete cold" #t (within? (belief (eq? temp 'cold)) 0.6 0.0062))
;; independence: h below its mean in half the cold states (n = 60000: se 0.002)
(test "independent fluents" #t (within? (belief (< h 7.0) (eq? temp 'cold)) 0.5 0.0082))
(test "possible values of a discrete fluent" '(cold hot tepid) (sort (possible-values temp) symbol<?))

;; the Bayesian network of Section 11.4; exact values by enumeration:
;;   P(family-out | light-on, not hear-bark) = 0.50055, P(light-on, not hear-bark) = 0.06624
;;   P(light-on) = 0.1325, P(dog-out) = 0.39583, P(hear-bark | family-out) = 0.63162
(random-seed 77)
(define-states ((i 100000))
  family-out    (BINARY-GEN .15)
  bowel-problem (BINARY-GEN .01)
  light-on      (if family-out (BINARY-GEN .6) (BINARY-GEN .05))
  dog-out       (if family-out
                    (if bowel-problem (BINARY-GEN .99) (BINARY-GEN .9))
                    (if bowel-problem (BINARY-GEN .97) (BINARY-GEN .3)))
  hear-bark     (if dog-out (BINARY-GEN .7) (BINARY-GEN .01)))
;; the condition holds in about 6600 states: se sqrt(.25/6600) = 0.0062
(test "bayes conditional" #t (within? (belief family-out (and light-on (not hear-bark))) 0.50055 0.025))
(test "bayes light-on" #t (within? (belief light-on) 0.1325 0.0043))
(test "bayes dog-out" #t (within? (belief dog-out) 0.39583 0.0062))
;; about 15000 states with family-out: se sqrt(.63 * .37 / 15000) = 0.0039
(test "bayes dependence through dog-out" #t (within? (belief hear-bark family-out) 0.63162 0.016))
(test "bayes independence" #t (within? (belief (and (not family-out) bowel-problem)) (* .85 .01) 0.0012))

;; weighted grid, no randomness: sum of weights is exact up to the grid
(define-states ((i 10000))
  h      (+ 2.0 (* 10.0 (/ i 10000)))
  weight (GAUSSIAN h 7.0 1.5))
(test "weighted grid mean" #t (within? (sample-mean h) 7.0 0.001))
(test "weighted grid one deviation" #t (within? (belief (and (> h 5.5) (< h 8.5))) 0.6827 0.001))

;; noisy actions and sensing (Section 11.3.2-3): a prior N(7, 1), a sonar
;; reading 6 with deviation .4: the posterior is N(6.1379, 0.1379); the
;; effective sample size of the reweighted states is about 10^5 * 0.6
(random-seed 2024)
(define-states ((i 100000)) h (GAUSSIAN-GEN 7.0 1.0))
(define-action (move! x) h (- h (* x (GAUSSIAN-GEN 1.0 .2))))
(define-action (sonar-response! z) weight (* weight (GAUSSIAN z h .4)))
(change-state (sonar-response! 6.0))
(test "posterior mean" #t (within? (sample-mean h) 6.1379 0.006))
(test "posterior variance" #t (within? (sample-variance h) 0.1379 0.004))
;; a move of 1 from the posterior: mean 5.1379, variance 0.1379 + 0.04 + ...
;; (h - x g with g ~ N(1, .2): variance var(h) + x^2 .04 = 0.1779)
(change-state (move! 1))
(test "noisy move mean" #t (within? (sample-mean h) 5.1379 0.008))
(test "noisy move variance" #t (within? (sample-variance h) 0.1779 0.006))
