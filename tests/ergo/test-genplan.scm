;;; test-genplan.scm — ergo-genplan and ergo-gendo: plans found, their options, errors, and the state left behind.

(define (message thunk) (with-handlers ((exn? exn-message)) (thunk) 'no-error))

;; --- before any define-states -------------------------------------------------
(test "genplan without possible states" "States have not been initialized"
      (message (lambda () (ergo-genplan (lambda () #t) '() #:draw? #f))))
(test "gendo without possible states" "States have not been initialized"
      (message (lambda () (ergo-gendo :nil #:draw? #f))))

;; --- a world of coloured blocks on stacks A, B, C (as the book's Figure 12.1) ----
(define-states ((start '(() (red) (blue) (blue red red))))
  hand 'empty
  stacks (hasheq 'A start 'B '() 'C '()))
(include "fixture-blocks.scm")
(define acts (list (pick! 'A) (put! 'B) (put! 'C)))

;; Follow a plan from a world (hand A B C): #t when it stops with the towers built.
(define (w-stack w s) (case s ((A) (cadr w)) ((B) (caddr w)) (else (cadddr w))))
(define (w-with w hand s v)
  (list hand (if (eq? s 'A) v (cadr w)) (if (eq? s 'B) v (caddr w)) (if (eq? s 'C) v (cadddr w))))
(define (perform w a)
  (let ((l (w-stack w (cadr a))))
    (if (eq? (car a) 'pick!)
        (if (null? l) (list w 'fail) (list (w-with w (car l) (cadr a) (cdr l)) (car l)))
        (list (w-with w 'empty (cadr a) (cons (car w) l)) #t))))
(define (follow plan w)
  (let loop ((q 1) (w w) (n 0))
    (if (= q 0)
        (and (eq? (car w) 'empty) (null? (w-stack w 'A))
             (andmap (lambda (o) (eq? o 'red)) (w-stack w 'B))
             (andmap (lambda (o) (eq? o 'blue)) (w-stack w 'C)))
        (and (< n 100)
             (let* ((tr (assv q plan)) (res (perform w (caddr tr)))
                    (next (findf (lambda (t) (and (= (car t) q) (eq? (cadddr t) (cadr res)))) plan)))
               (and next (loop (cadr next) (car res) (+ n 1))))))))
(define (works? plan stacks) (andmap (lambda (s) (follow plan (list 'empty s '() '()))) stacks))
(define (size plan) (apply max (map car plan)))
(define longer '((red red red blue) (blue blue) (red blue red blue red) ()))

(define plan (ergo-genplan towers? acts #:draw? #f))
(test "two towers: three plan states" 3 (size plan))
(test "two towers: the plan works for the states given" #t (works? plan '(() (red) (blue) (blue red red))))
(test "two towers: and for longer stacks" #t (works? plan longer))
(test "the start state picks from A" '(pick! A) (caddr (assv 1 plan)))
(test "every transition is (q q' a r)" #t
      (andmap (lambda (t) (and (= (length t) 4) (exact-nonnegative-integer? (car t)) (exact-nonnegative-integer? (cadr t))))
              plan))
(test "the transitions of put! carry #t" #t
      (andmap (lambda (t) (or (eq? (car (caddr t)) 'pick!) (eq? (cadddr t) #t))) plan))
(test "the states and fluents are as they were"
      '((empty) ((blue red red) (blue) (red) ()))
      (list (possible-values hand) (possible-values (stack 'A))))

;; options
(test "too few plan states" #f (ergo-genplan towers? acts #:states 2 #:draw? #f))
(test "exactly the size given (#:deep? #f)" 3 (size (ergo-genplan towers? acts #:states 3 #:deep? #f #:draw? #f)))
(test "#:deep? #f with a size too small" #f (ergo-genplan towers? acts #:states 1 #:deep? #f #:draw? #f))
(test "too few steps for the stack of three" #f (ergo-genplan towers? acts #:steps 6 #:states 3 #:draw? #f))
(test "enough steps" 3 (size (ergo-genplan towers? acts #:steps 7 #:draw? #f)))
(define prune-calls 0)
(test "a prune that always holds" #f
      (ergo-genplan towers? acts #:draw? #f #:prune (lambda () (set! prune-calls (+ prune-calls 1)) #t)))
(test "prune is called" #t (> prune-calls 0))
(test "actions from a procedure: the same plan" plan (ergo-genplan towers? (lambda () acts) #:draw? #f))
(test "the procedure sees the possible states of the node" #t
      (let ((seen '()))
        (ergo-genplan towers? (lambda () (set! seen (cons (length (possible-values stacks)) seen)) acts) #:draw? #f)
        (and (memv 4 seen) (memv 1 seen) #t)))
(test "#:loop? and #:loose? #f find a plan too" #t
      (works? (ergo-genplan towers? acts #:loop? #t #:loose? #f #:draw? #f) longer))
(test "an action never legal" #f (ergo-genplan towers? (list (put! 'B)) #:draw? #f))

;; errors
(test "the goal must be a thunk" "ergo-genplan: goal must be a function of no arguments"
      (message (lambda () (ergo-genplan (lambda (x) x) acts))))
(test "the actions must be a list or a thunk" "ergo-genplan: actions must be a function of no arguments"
      (message (lambda () (ergo-genplan towers? 'pick!))))
(test-error "actions from a procedure must be a list" (ergo-genplan towers? (lambda () 'pick!) #:draw? #f))
(test-error "#:states must be positive" (ergo-genplan towers? acts #:states 0))
(test-error "an unknown keyword" (ergo-genplan towers? acts #:size 3))

;; --- ergo-gendo ---------------------------------------------------------------------
(define (holding? c) (known? (eq? hand c)))
(define (sort-blocks)
  (:begin (:act (pick! 'A))
          (:until (holding? 'empty)
            (:if (holding? 'red) (:act (put! 'B)) (:act (put! 'C)))
            (:act (pick! 'A)))))
(define gplan (ergo-gendo (sort-blocks) #:draw? #f))
(test "gendo: three plan states" 3 (size gplan))
(test "gendo: the plan works" #t (works? gplan (append '(() (red) (blue) (blue red red)) longer)))
(test "gendo: too few states" #f (ergo-gendo (sort-blocks) #:states 2 #:draw? #f))
(test "gendo: a program without actions gives the empty plan" '() (ergo-gendo (:test #t) #:draw? #f))
(test "gendo: a program that fails" #f (ergo-gendo :fail #:draw? #f))
(test "gendo: a group that fails fails the program" #f
      (ergo-gendo (:begin (:act (pick! 'A)) (:test (known? (not (eq? hand 'blue))))) #:draw? #f))
(test "gendo: alternatives are tried for each group" 2
      (size (ergo-gendo (:begin (:act (pick! 'A))
                                (:choose (:test (known? (eq? hand 'empty)))
                                         (:act (put! 'B))))
                        #:draw? #f)))
(test "gendo: the states are as they were" '((blue red red) (blue) (red) ()) (possible-values (stack 'A)))
(test "gendo: not a program" "Argument to ergo-gendo is not an ERGO program"
      (message (lambda () (ergo-gendo 'pick!))))
