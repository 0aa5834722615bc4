;;; test-calls.scm — the VM's call protocol: keyword and arity errors, parameters,
;;; applicable structs, apply, multiple values, continuations and raise.
;;; Expected values and messages are Racket's.

(define (message thunk) (with-handlers ((exn? exn-message)) (thunk)))

;; keyword arguments
(define (kw-opt p #:mode [m 'first]) (list p m))
(define (kw-req p #:mode m) (list p m))
(test "an optional keyword" '(1 count) (kw-opt 1 #:mode 'count))
(test "an optional keyword left out" '(1 first) (kw-opt 1))
(test "a keyword before the positional argument" '(1 count) (kw-opt #:mode 'count 1))
(test "an unknown keyword, the arguments listed as given (positional first)"
      "application: procedure does not expect an argument with given keyword\n  procedure: kw-opt\n  given keyword: #:foo\n  arguments...:\n   1\n   #:foo 2"
      (message (lambda () (kw-opt #:foo 2 1))))
(test "a required keyword left out"
      "application: required keyword argument not supplied\n  procedure: kw-req\n  required keyword: #:mode\n  arguments...:\n   1"
      (message (lambda () (kw-req 1))))
(test "a required keyword given" '(1 2) (kw-req #:mode 2 1))
(test "a keyword procedure given too many arguments raises exn:fail:contract:arity" #t
      (with-handlers ((exn:fail:contract:arity? (lambda (e) #t))) (kw-opt 1 2)))

;; arity errors of keyword procedures name the keywords (sorted), as Racket's do
(define (kw-two a #:b b #:a [x 1] #:c [z 1] #:d [w 1]) a)
(define (kw-rest a #:k [k 1] . r) a)
(define (kw-optpos a [b 1] #:k [k 1]) a)
(test "a keyword procedure given too few arguments"
      "kw-two: arity mismatch;\n the expected number of arguments does not match the given number\n  expected: 1 plus an argument with keyword #:b plus optional arguments with keywords #:a, #:c, and #:d\n  given: 0"
      (message (lambda () (kw-two))))
(test "with a rest argument"
      "kw-rest: arity mismatch;\n the expected number of arguments does not match the given number\n  expected: at least 1 plus an optional argument with keyword #:k\n  given: 0"
      (message (lambda () (kw-rest))))
(test "with optional positional arguments, the arguments listed"
      "kw-optpos: arity mismatch;\n the expected number of arguments does not match the given number\n  expected: a different number plus an optional argument with keyword #:k\n  given: 3\n  arguments...:\n   1\n   2\n   3"
      (message (lambda () (kw-optpos 1 2 3))))
(test "the positional count is checked before the required keywords"
      "kw-req: arity mismatch;\n the expected number of arguments does not match the given number\n  expected: 1 plus an argument with keyword #:mode\n  given: 2\n  arguments...:\n   1\n   2"
      (message (lambda () (kw-req 1 2))))
(test "a wrong positional count beside a keyword"
      "application: no case matching 2 non-keyword arguments\n  procedure: kw-opt\n  arguments...:\n   1\n   2\n   #:mode 3"
      (message (lambda () (kw-opt 1 2 #:mode 3))))

(define (no-kw a b) (list a b))
(test "a keyword argument to a procedure that takes none"
      "application: procedure does not accept keyword arguments\n  procedure: no-kw\n  arguments...:\n   1\n   #:x 2"
      (message (lambda () (no-kw 1 #:x 2))))
(test "a quoted keyword is an ordinary argument" '(#:x 2) (no-kw '#:x 2))
(test "a keyword argument through a local operator" "application: procedure does not accept keyword arguments\n  procedure: loc\n  arguments...:\n   #:x 2"
      (message (lambda () (let ((loc (lambda args args))) (loc #:x 2)))))

;; case-lambda
(define cl (case-lambda ((x) (list 'one x)) ((x y) (list 'two x y)) ((x . r) (list 'many x r))))
(test "case-lambda picks the first clause that fits" '((one 1) (two 1 2) (many 1 (2 3)))
      (list (cl 1) (cl 1 2) (cl 1 2 3)))
(define cl2 (case-lambda ((x) 1) ((x y) 2)))
(test "case-lambda with no clause that fits" #t
      (with-handlers ((exn:fail:contract:arity? (lambda (e) #t))) (cl2 1 2 3)))
(test "case-lambda through apply" '(two a b) (apply cl '(a b)))

;; parameters
(define par (make-parameter 1 (lambda (x) (if (number? x) (* x 10) (raise-argument-error 'par "number?" x)))))
(test "the guard is not applied to the initial value" 1 (par))
(test "the guard converts a new value" 20 (begin (par 2) (par)))
(test "parameterize goes through the guard" 50 (parameterize ((par 5)) (par)))
(test "the guard's error" "par: contract violation\n  expected: number?\n  given: 'a"
      (message (lambda () (par 'a))))
(test "a parameter given two arguments" #t
      (with-handlers ((exn:fail:contract:arity? (lambda (e) #t))) (par 1 2)))

;; applicable structs
(struct by-field (f) #:property prop:procedure 0)
(struct by-proc (v) #:property prop:procedure (lambda (self x) (+ (by-proc-v self) x)))
(test "a struct applied through its procedure field" 42 ((by-field (lambda (x) (* x 2))) 21))
(test "a struct applied through prop:procedure" 42 ((by-proc 1) 41))
(test "an applicable struct through apply and map" '(2 3) (map (by-proc 1) '(1 2)))

;; apply and not-a-procedure
(test "apply spreads the last list" 10 (apply + 1 2 '(3 4)))
(test "apply of an improper list" "apply: contract violation\n  expected: list?\n  given: '(2 . 3)"
      (message (lambda () (apply + 1 '(2 . 3)))))
(test "apply of a long list" 100000 (apply + (make-list 100000 1)))
(test "not a procedure"
      "application: not a procedure;\n expected a procedure that can be applied to arguments\n  given: 5"
      (message (lambda () (5 1))))

;; multiple values
(test "call-with-values of several values" '(1 2 3) (call-with-values (lambda () (values 1 2 3)) list))
(test "call-with-values of one value" '(7) (call-with-values (lambda () 7) list))
(test "call-with-values of no values" '() (call-with-values (lambda () (values)) list))
(test "a continuation given two values" '(1 2)
      (call-with-values (lambda () (call-with-current-continuation (lambda (k) (k 1 2)))) list))

;; continuations
(test "escape from for-each" 11
      (+ 1 (call/cc (lambda (k) (for-each (lambda (x) (when (= x 2) (k 10))) '(1 2 3)) 0))))
(test "escape from a primitive's callback (sort)" 101
      (+ 1 (call/cc (lambda (k) (sort '(3 1 2) (lambda (a b) (k 100)))))))
(test "escape from hash-for-each" 'found
      (call/cc (lambda (k) (hash-for-each (hash 'a 1) (lambda (key v) (k 'found))) 'none)))
(test "re-entering a continuation" '(3 2 1 0)
      (let ((k #f) (n 0) (seen '()))
        (call/cc (lambda (c) (set! k c)))
        (set! seen (cons n seen))
        (set! n (+ n 1))
        (when (< n 4) (k #f))
        seen))
(test "dynamic-wind: an escape runs the after thunk" '(out in)
      (let ((r '()))
        (dynamic-wind (lambda () (set! r (cons 'in r)))
                      (lambda () (call/cc (lambda (k) (k 1))))
                      (lambda () (set! r (cons 'out r))))
        r))
(test "dynamic-wind: escaping out of the body" '(after 5)
      (let ((r '()))
        (let ((v (call/cc (lambda (k)
                            (dynamic-wind void (lambda () (k 5)) (lambda () (set! r (cons 'after r))))))))
          (cons (car r) (list v)))))

;; raise
(test "raise of a non-exn value" '(caught oops)
      (with-handlers ((symbol? (lambda (e) (list 'caught e)))) (raise 'oops)))
(test "a handler of call-with-exception-handler returns to a continuable raise" 42
      (call-with-exception-handler (lambda (e) 41) (lambda () (+ 1 (raise-continuable (quote c))))))
(test "with-handlers: the first matching handler" 'second
      (with-handlers ((string? (lambda (e) 'first)) (symbol? (lambda (e) 'second))) (raise 'x)))
(test "a handler's raise goes to the outer handler" 'outer
      (with-handlers ((symbol? (lambda (e) 'outer)))
        (with-handlers ((string? (lambda (e) (raise 'again)))) (raise "x"))))
(test "an error in a deep non-tail recursion is caught" "car: contract violation\n  expected: pair?\n  given: 5"
      (message (lambda () (let loop ((n 10000)) (if (= n 0) (car 5) (+ 1 (loop (- n 1))))))))
(test "an error inside a primitive's callback is caught outside" "boom"
      (message (lambda () (sort '(3 1 2) (lambda (a b) (error "boom"))))))
(test "raise inside a callback, caught inside" '(1 2 3)
      (sort '(3 1 2) (lambda (a b) (with-handlers ((symbol? (lambda (e) (< a b)))) (raise 'x)))))

;; a continuation captured in a primitive's callback (here sort's) can be
;; called only while that call runs; after it, calling it is a continuation
;; barrier error that the handlers around the call see (Racket's message)
(define saved-k #f)
(sort '(2 1) (lambda (a b) (call/cc (lambda (k) (set! saved-k k))) (< a b)))
(test "a continuation of a finished callback, called in a handler's body"
      "continuation application: attempt to cross a continuation barrier"
      (message (lambda () (saved-k #t))))
(test "... and not in tail position"
      "continuation application: attempt to cross a continuation barrier"
      (message (lambda () (+ 1 (saved-k #t)))))
(test "... and from a callback of another primitive"
      '(caught "continuation application: attempt to cross a continuation barrier")
      (with-handlers ((exn? (lambda (e) (list 'caught (exn-message e)))))
        (map (lambda (x) (hash-ref (hash) x (lambda () (saved-k x)))) '(1))))

;; calls of small global procedures are expanded in line (front/codegen.cpp),
;; guarded by the procedure the global held when the caller was compiled
(define (inl-small x) (+ x 1))
(define (inl-user y) (* 2 (inl-small y)))
(test "an inlined call" 8 (inl-user 3))
(set! inl-small (lambda (x) (- x 1)))
(test "... after set! of the callee, the new procedure is called" 4 (inl-user 3))
(define (inl-small x) (* x 10))
(test "... and after it is defined again" 60 (inl-user 3))
(define (inl-even? n) (if (= n 0) #t (inl-odd? (- n 1))))
(define (inl-odd? n) (if (= n 0) #f (inl-even? (- n 1))))
(test "mutual tail calls through an inlined body stay tail calls" #t (inl-odd? 10000001))
(define (inl-sum l) (let loop ((l l) (s 0)) (if (null? l) s (loop (cdr l) (+ s (car l))))))
(define (inl-sum+1 l) (+ 1 (inl-sum l)))
(test "an inlined body that makes a closure and loops" 7 (inl-sum+1 '(1 2 3)))
(define (inl-first l) (car l))
(define (inl-first-or-none l) (if (pair? l) (inl-first l) 'none))
(test "an inlined body in one branch" '(a none) (list (inl-first-or-none '(a)) (inl-first-or-none '())))
(test "an error inside an inlined body" "car: contract violation\n  expected: pair?\n  given: 5"
      (message (lambda () (+ 1 (inl-first 5)))))
(define (inl-escape k v) (k v))
(define (inl-escaper) (+ 1 (call/cc (lambda (k) (* 2 (inl-escape k 20))))))
(test "a continuation called from an inlined body" 21 (inl-escaper))
(define (inl-args a b c) (list c b a))
(define (inl-nested x) (inl-args (inl-small x) (inl-args x x x) (inl-small (inl-small x))))
(test "inlined calls in the arguments of an inlined call" '(200 (2 2 2) 20) (inl-nested 2))
(test "... in conditions" '(yes no)
      (map (lambda (l) (if (and (pair? l) (or (eq? (inl-first l) 'x) (eq? (inl-first l) 'y))) 'yes 'no)) '((y) (z))))

;; a named let only called in tail position of its own body runs in the
;; frame of the procedure around it (front/codegen.cpp)
(define (loop-value n) (+ 1 (let loop ((i 0)) (if (< i n) (loop (+ i 1)) i))))
(test "a loop's value in an argument position" 11 (loop-value 10))
(define (loop-nested n)
  (let outer ((i 0) (acc '()))
    (if (= i n)
        (reverse acc)
        (let inner ((j 0) (acc acc))
          (if (< j i) (inner (+ j 1) (cons (list i j) acc)) (outer (+ i 1) acc))))))
(test "an inner loop that goes on with the outer one" '((1 0) (2 0) (2 1)) (loop-nested 3))
(define (loop-closures)
  (let loop ((i 0) (fs '()))
    (if (< i 3) (loop (+ i 1) (cons (lambda () i) fs)) (map (lambda (f) (f)) fs))))
(test "closures made in a loop see their own round's variables" '(2 1 0) (loop-closures))
(define (loop-boxes)
  (let loop ((i 0) (fs '()))
    (if (< i 3)
        (loop (+ i 1) (cons (lambda () (set! i (* i 10)) i) fs))
        (map (lambda (f) (f)) fs))))
(test "... also when they assign them" '(20 10 0) (loop-boxes))
(define (loop-as-value) (let loop ((i 0)) (if (< i 3) (loop (+ i 1)) loop)))
(test "a loop used as a value is a procedure" #t (procedure? (loop-as-value)))
(define (loop-not-tail n) (let loop ((n n)) (if (= n 0) 0 (+ 1 (loop (- n 1))))))
(test "a loop that calls itself not in tail position" 5 (loop-not-tail 5))
(define (loop-effect)
  (define count 0)
  (let loop ((i 0)) (when (< i 3) (set! count (+ count 1)) (loop (+ i 1))))
  (list 'done count))
(test "a loop whose value is dropped" '(done 3) (loop-effect))
(define (loop-long n) (let loop ((i 0) (s 0)) (if (= i n) s (loop (+ i 1) (+ s 1)))))
(test "a long loop" 3000000 (loop-long 3000000))
(define (loop-reenter)
  (define saved #f)
  (define results '())
  (let ((r (let loop ((i 0) (acc '()))
             (if (< i 3)
                 (loop (+ i 1) (cons (call/cc (lambda (k) (when (= i 1) (set! saved k)) i)) acc))
                 acc))))
    (set! results (cons r results))
    (if (= (length results) 1) (saved 'x) (reverse results))))
(test "a continuation captured in a loop, entered again" '((2 1 0) (2 x 0)) (loop-reenter))

;; min and max of two are inline primitives with a fixnum fast path
(define (min-max a b) (list (min a b) (max a b)))
(test "min and max of fixnums, flonums, mixed and exact fractions"
      '((1 2) (1.0 2.0) (2.5 3.0) (1/3 1/2))
      (list (min-max 2 1) (min-max 1.0 2) (min-max 3 2.5) (min-max 1/2 1/3)))
(test "min of a non-number" "min: contract violation\n  expected: real?\n  given: 'x"
      (message (lambda () (min-max 1 'x))))
