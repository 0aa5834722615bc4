;;; test-for.scm — the for loop family: forms, clauses, sequences, errors, hygiene.

;; Tests of features that need procedures defined elsewhere run only when
;; those procedures exist.
(define-syntax-rule (when-defined (id ...) body ...)
  (when (and (with-handlers ((exn? (lambda (e) #f))) id #t) ...) body ...))
(define (msg thunk) (with-handlers ((exn? exn-message)) (thunk) 'no-error))
(define (my-odd? n) (= 1 (remainder n 2)))
(define (my-even? n) (= 0 (remainder n 2)))

;; --- the forms ------------------------------------------------------------------
(test "for/list parallel" '((1 a) (2 b) (3 c)) (for/list ((x '(1 2 3)) (y '(a b c))) (list x y)))
(test "for/list shortest" '((0 0) (1 1) (2 2)) (for/list ((i 3) (j 5)) (list i j)))
(test "for/list count" '(0 1 2 3) (for/list ((i 4)) i))
(test "for/list empty" '() (for/list ((x '())) x))
(test "for/list body defines" '(0 2 4) (for/list ((i 3)) (define j (* i 2)) j))
(test "for returns void" (void) (for ((i 2)) i))
(test "for effects" '(2 1 0) (let ((acc '())) (for ((i 3)) (set! acc (cons i acc))) acc))
(test "for/sum" 30 (for/sum ((x '(1 2 3 4))) (* x x)))
(test "for/sum empty" 0 (for/sum ((x '())) x))
(test "for/product" 24 (for/product ((x '(1 2 3 4))) x))
(test "for/product empty" 1 (for/product ((x '())) x))
(test "for/and true" #t (for/and ((x '(1 2 3))) (> x 0)))
(test "for/and last value" 3 (for/and ((x '(1 2 3))) (and (> x 0) x)))
(test "for/and false" #f (for/and ((x '(1 -2 3))) (> x 0)))
(test "for/and empty" #t (for/and ((x '())) #f))
(test "for/and stops" '(1 2) (let ((seen '())) (for/and ((x '(1 2 3))) (set! seen (cons x seen)) (< x 2)) (reverse seen)))
(test "for/or" 20 (for/or ((x '(1 2 3))) (and (> x 1) (* 10 x))))
(test "for/or none" #f (for/or ((x '(6 7 8 9))) (< x 5)))
(test "for/or stops" '(1 2) (let ((seen '())) (for/or ((x '(1 2 3))) (set! seen (cons x seen)) (> x 1)) (reverse seen)))
(test "for/first" 1 (for/first ((i 3) #:when (> i 0)) i))
(test "for/first none" #f (for/first ((i '())) i))
(test "for/first stops" 1 (let ((n 0)) (for/first ((i 10)) (set! n (+ n 1))) n))
(test "for/first value #f stops" '(0) (let ((seen '())) (for*/first ((i 3) (j 3)) (set! seen (cons j seen)) #f) seen))
(test "for/last" 2 (for/last ((i 3)) i))
(test "for/last none" #f (for/last ((i 0)) i))
(test "for/fold one" 6 (for/fold ((sum 0)) ((i 4)) (+ sum i)))
(test "for/fold two values" '(3 (2 1 0))
      (call-with-values (lambda () (for/fold ((a 0) (b '())) ((i 3)) (values (+ a i) (cons i b)))) list))
(test "for/fold #:result" 30 (for/fold ((a 0) #:result (* a 10)) ((i 3)) (+ a i)))
(test "for/fold #:result two" '(3 . 2) (for/fold ((a 0) (b 0) #:result (cons a b)) ((i 3)) (values (+ a i) i)))
(test "for/fold acc shadows outer" 3 (let ((x '(1 2))) (for/fold ((x 0)) ((i x)) (+ x i))))
(test "for/fold sequences before inits" '(2 1)
      (let ((log '()))
        (for/fold ((a (begin (set! log (cons 1 log)) 0))) ((i (begin (set! log (cons 2 log)) '(1)))) i)
        (reverse log)))
(test "for*/fold" '(6 64) (call-with-values (lambda () (for*/fold ((a 0) (b 1)) ((i 3) (j 2)) (values (+ a 1) (* b 2)))) list))
(test "for/foldr" '(0 1 2) (for/foldr ((a '())) ((i 3)) (cons i a)))
(test "for/foldr order" '(0 1 2) (let ((log '())) (for/foldr ((a 0)) ((i 3)) (set! log (cons i log)) a) log))
(test "for/lists" '((0 1 2) (0 1 4)) (call-with-values (lambda () (for/lists (a b) ((i 3)) (values i (* i i)))) list))
(test "for/lists sees accumulated" '(0 1 2) (for/lists (a) ((i 3)) (length a)))
(test "for/lists #:result" '((0 1 2) (0 1 4)) (for/lists (a b #:result (list a b)) ((i 3)) (values i (* i i))))
(test "for/vector" #(0 1 2) (for/vector ((i 3)) i))
(test "for*/vector" #(0 0 1) (for*/vector ((i 3) (j i)) j))
(when-defined (make-vector)
  (test "for/vector #:length" #(0 1 2 0 0) (for/vector #:length 5 ((i 3)) i))
  (test "for/vector #:length short" #(0 1) (for/vector #:length 2 ((i 3)) i))
  (test "for/vector #:fill" #(0 x) (for/vector #:length 2 #:fill 'x ((i 1)) i))
  (test "for/vector #:length 0" #() (for/vector #:length 0 ((i 3)) i)))
(when-defined (hash hash-set)
  (test "for/hash" #hash((0 . 0) (1 . 1) (2 . 4)) (for/hash ((i 3)) (values i (* i i)))))
(when-defined (hasheq hash-set)
  (test "for/hasheq" #hasheq((a . 1) (b . 2)) (for/hasheq ((k '(a b)) (v '(1 2))) (values k v))))

;; the book's forms
(test "for/append" '(1 1 2 2 3 3) (for/append ((x '(1 2 3))) (list x x)))
(test "for/append nested" '((1 0) (2 0) (2 1)) (for/append ((i 3)) (for/list ((j i)) (list i j))))
(test "for/append empty" '() (for/append ((i 0)) (list i)))
(test "for/append shares last" #t (let ((l '(9))) (eq? l (cdr (for/append ((x (list '(1) l))) x)))))
(test "for/only" '(2 4 6) (for/only ((x '(1 2 3 4 5 6))) (my-even? x)))
(test "for/only count" '(1 3 5 7 9) (for/only ((i 10)) (my-odd? i)))
(test "for/only nested" '(2 3) (for/only ((p2 (cdr (memq 1 '(0 1 2 3))))) (> p2 1)))

;; --- clauses --------------------------------------------------------------------
(test "#:when nests" '((1 0) (1 1)) (for/list ((i 3) #:when (my-odd? i) (j 2)) (list i j)))
(test "#:when filters" '(1 3) (for/list ((i 5) #:when (my-odd? i)) i))
(test "#:unless" '(0 2) (for/list ((i 3) #:unless (= i 1)) i))
(test "#:break clause" '(0 1 2) (for/list ((i 5) #:break (= i 3)) i))
(test "#:break in body" '(0 1 2) (for/list ((i 5)) #:break (= i 3) i))
(test "#:break body effects" '(0 1 1) (let ((log '())) (for/sum ((i 3)) #:break (= i 2) (set! log (cons i log)) i) (reverse (cons 1 log))))
(test "#:break nested stops all" '((1 a) (1 b)) (for/list ((x (in-list '(1 2))) #:break (= x 2) (y '(a b))) (list x y)))
(test "#:final clause" '(0 1 2 3) (for/list ((i 5) #:final (= i 3)) i))
(test "#:final in body" '(0 1) (for/list ((i 3)) #:final (= i 1) i))
(test "#:final nested" '((0 0) (0 1) (1 0)) (for*/list ((i 3) #:final (= i 1) (j 2)) (list i j)))
(test "#:do" 30 (for/sum ((x '(1 2)) #:do [(define y (* x 10))]) y))
(test "for* nests" '((1 0)) (for*/list ((i 2) (j i)) (list i j)))
(test "for* sees earlier" '(a b c) (for*/list ((l '((a b) (c))) (x l)) x))
(test "parallel does not see" '(1 2) (let ((x '(1 2))) (for/list ((x '(a b)) (y x)) y)))
(test "when then nested range" '((1 . 0) (3 . 0) (3 . 1) (3 . 2))
      (for/list ((i (in-range 5)) #:when (my-odd? i) (j (in-range i))) (cons i j)))
(test "no clauses" 1 (for/and () 1))
(test "no clauses or" 1 (for/or () 1))
(test "no clauses list" '(5) (for/list () 5))
(test "fresh binding per iteration" '(0 1 2) (map (lambda (f) (f)) (for/list ((i 3)) (lambda () i))))
(test "mutating the variable" '(10 11 12) (for/list ((i 3)) (set! i (+ i 10)) i))

;; --- sequences ------------------------------------------------------------------
(test "in-range 1" '(0 1 2) (for/list ((i (in-range 3))) i))
(test "in-range 2" '(2 3 4) (for/list ((i (in-range 2 5))) i))
(test "in-range 3" '(0 3 6 9) (for/list ((i (in-range 0 10 3))) i))
(test "in-range down" '(5 3 1) (for/list ((i (in-range 5 0 -2))) i))
(test "in-range empty" '() (for/list ((i (in-range 3 0))) i))
(test "in-range float" '(0 0.25 0.5 0.75) (for/list ((i (in-range 0 1 0.25))) i))
(test "in-range float end" '(0 1 2 3) (for/list ((i (in-range 3.5))) i))
(test "in-range fraction" (list 1 (/ 5 4)) (for/list ((x (in-range 1 (/ 3 2) (/ 1 4)))) x))
(test "in-range variable step" '(4 2) (let ((s -2)) (for/list ((i (in-range 4 0 s))) i)))
(test "in-range value" '(0 1) (let ((r (in-range 2))) (list (for/list ((x r)) x) (for/list ((x r)) x)) (for/list ((x r)) x)))
(test "in-range value step" '(1 4 7) (let ((r (in-range 1 10 3))) (for/list ((x r)) x)))
(test "in-range value float" '(0 0.5) (let ((r (in-range 0 1 0.5))) (for/list ((x r)) x)))
(test "in-naturals" '((1 a) (2 b)) (for/list ((i (in-naturals 1)) (x '(a b))) (list i x)))
(test "in-naturals 0" '(0 1 2) (for/list ((i (in-naturals)) (x '(a b c))) i))
(test "in-naturals value" '(5 6) (let ((n (in-naturals 5))) (for/list ((i n) (x '(a b))) i)))
(test "in-list" '(1 2) (for/list ((x (in-list '(1 2)))) x))
(test "in-list value" '(1 2) (let ((s (in-list '(1 2)))) (for/list ((x s)) x)))
(test "in-vector" '(1 2) (for/list ((x (in-vector (vector 1 2)))) x))
(test "in-vector range" '(2 3 4) (for/list ((x (in-vector (vector 1 2 3 4 5) 1 4))) x))
(test "bare vector" '(1 2) (for/list ((x #(1 2))) x))
(test "bare vector variable" '(a b) (let ((v (vector 'a 'b))) (for/list ((x v)) x)))
(test "bare list variable" '(2 3) (let ((l '(1 2))) (for/list ((x l)) (+ x 1))))
(test "bare count variable" '(0 1 2) (let ((n 3)) (for/list ((x n)) x)))
(test "bare zero" '() (let ((n 0)) (for/list ((x n)) x)))
(when-defined (string-ref)
  (test "in-string" '(#\a #\b) (for/list ((x (in-string "ab"))) x))
  (test "bare string" '(#\a #\b) (for/list ((x "ab")) x))
  (test "bare string variable" '(#\x) (let ((s "x")) (for/list ((c s)) c))))
(test "in-hash" '((a 1)) (for/list (((k v) (in-hash #hash((a . 1))))) (list k v)))
(test "bare hash" '((a . 1)) (for/list (((k v) #hash((a . 1)))) (cons k v)))
(test "bare hash variable" '((a . 1)) (let ((h #hash((a . 1)))) (for/list (((k v) h)) (cons k v))))
(test "in-hash-keys" '(a) (for/list ((k (in-hash-keys #hash((a . 1))))) k))
(test "in-hash-values" '(1) (for/list ((v (in-hash-values #hash((a . 1))))) v))
(test "in-hash-pairs" '((a . 1)) (for/list ((p (in-hash-pairs #hash((a . 1))))) p))
(test "in-hash sum" 6 (for/sum (((k v) #hash((a . 1) (b . 2) (c . 3)))) v))
(test "in-indexed" '((a 0) (b 1)) (for/list (((x i) (in-indexed '(a b)))) (list x i)))
(test "in-value" '(5) (for/list ((x (in-value 5))) x))
(test "sequence?" '(#t #t #f #f #t #t #f)
      (map sequence? (list 5 '(1) -1 '(1 . 2) #(1) (in-range 2) 'a)))
(test "sequence->list" '(0 1 2) (sequence->list (in-range 3)))
(test "sequence->list count" '(0 1 2 3 4) (sequence->list 5))
(test "sequence object prints" "#<stream>" (format "~a" (in-range 3)))
(test "sequence object prints 2" "#<sequence>" (format "~a" (in-vector (vector 1))))
(when-defined (list?)
  (test "in-list is not a list" #f (list? (in-list '(1)))))

;; --- errors ---------------------------------------------------------------------
(test "improper list" "for: expected a sequence for x, got something else: '(1 2 . 3)"
      (msg (lambda () (for/list ((x '(1 2 . 3))) x))))
(test "improper list variable" "for: expected a sequence for x, got something else: '(1 . 2)"
      (msg (lambda () (let ((l (cons 1 2))) (for/list ((x l)) x)))))
(test "not a sequence" "for: expected a sequence for x, got something else: 'a"
      (msg (lambda () (let ((s 'a)) (for/sum ((x s)) x)))))
(test "negative count" "for: expected a sequence for x, got something else: -1"
      (msg (lambda () (let ((n -1)) (for/list ((x n)) x)))))
(test "in-list improper" "in-list: contract violation\n  expected: list?\n  given: '(1 . 2)"
      (msg (lambda () (for/list ((x (in-list '(1 . 2)))) x))))
(test "in-list not list" "in-list: contract violation\n  expected: list?\n  given: 5"
      (msg (lambda () (for/list ((i (in-list 5))) i))))
(test "in-range bad" "in-range: contract violation\n  expected: real?\n  given: 'a"
      (msg (lambda () (for/list ((i (in-range 'a))) i))))
(test "in-range bad end" "in-range: contract violation\n  expected: real?\n  given: 'b"
      (msg (lambda () (for/list ((x (in-range 1 'b))) x))))
(test "in-vector bad" "in-vector: contract violation\n  expected: vector\n  given: '(1)"
      (msg (lambda () (for/list ((i (in-vector '(1)))) i))))
(test "in-naturals bad" "in-naturals: contract violation\n  expected: exact-nonnegative-integer?\n  given: -1"
      (msg (lambda () (for/list ((x (in-naturals -1))) x))))
(test "in-hash bad" "in-hash: contract violation\n  expected: hash?\n  given: 5"
      (msg (lambda () (for/list (((k v) (in-hash 5))) k))))
(test "hash one id" "result arity mismatch;\n expected number of values not received\n  expected: 1\n  received: 2"
      (msg (lambda () (for/list ((x #hash((a . 1)))) x))))
(test-error "two ids over list" (for/list (((k v) '(1 2))) k))
(test "for/sum non-number" #t (string? (msg (lambda () (for/sum ((x '(a))) x)))))
(test "syntax: bad clause" "for/list: bad sequence binding clause\n  at: x\n  in: (for/list (x) x)"
      (msg (lambda () (eval (cons 'for/list '((x) x))))))
(test "syntax: bad clause 2" "for/list: bad sequence binding clause\n  at: (x 1 2)\n  in: (for/list ((x 1 2)) x)"
      (msg (lambda () (eval (cons 'for/list '(((x 1 2)) x))))))
(test "syntax: no body" "for/and: missing body expression after sequence bindings\n  in: (for/and ((i 3)))"
      (msg (lambda () (eval (cons 'for/and '(((i 3))))))))
(test "syntax: bare" "for/list: bad syntax\n  in: (for/list)" (msg (lambda () (eval (cons 'for/list '())))))
(test "syntax: clauses not a list" "for/list: bad sequence binding clauses\n  at: 5\n  in: (for/list 5 1)"
      (msg (lambda () (eval (cons 'for/list '(5 1))))))
(test "syntax: accumulators" "for/fold: invalid accumulator binding clause(s)\n  at: (a)\n  in: (for/fold (a) ((i 2)) i)"
      (msg (lambda () (eval (cons 'for/fold '((a) ((i 2)) i))))))
(test "syntax: break without body" "for/list: missing body form after #:break clause\n  at: #:break\n  in: (for/list ((i 3)) #:break #t)"
      (msg (lambda () (eval (cons 'for/list '(((i 3)) #:break #t))))))

;; --- hygiene ----------------------------------------------------------------------
(define (min5 . xs) (car xs))
(test "user names like the expansion's" '((1 . 5) (2 . 5))
      (let ((acc 5) (pos 5) (seq 5) (lim 5) (cell 5))
        (for/list ((x '(1 2))) (cons x (min5 acc pos seq lim cell)))))
(test "local if and cons" '(1 2) (let ((if list) (cons list) (car cdr)) (for/list ((x '(1 2))) x)))
(test "local reverse" '(1 2) (let ((reverse (lambda (l) 'bad))) (for/list ((x '(1 2))) x)))
(test "global first/rest do not matter" '(1 2)
      (let () (define (first s) 'bad) (define (rest s) 'bad) (for/list ((x (in-list '(1 2)))) x)))
(test "for inside syntax-rules" '(2 4)
      (let-syntax ((dbl (syntax-rules () ((_ l) (for/list ((x l)) (* 2 x))))))
        (let ((x 100)) (dbl '(1 2)))))
(test "syntax-rules id as for variable" '(1 2)
      (let-syntax ((each (syntax-rules () ((_ v l body) (for/list ((v l)) body)))))
        (each y '(1 2) y)))

;; --- nesting and size --------------------------------------------------------------
(test "deep list" 500000500000 (for/sum ((x (let loop ((i 1000000) (acc '())) (if (= i 0) acc (loop (- i 1) (cons i acc)))))) x))
(test "long range" 49995000 (for/sum ((i (in-range 10000))) i))
(test "book all-moves shape" 12 (length (for/append ((dir '(n s e w))) (for/list ((k 3)) (list dir k)))))
(test "nested for/or for/and" #t (for/or ((ln '((1 2) (3 3)))) (for/and ((sq ln)) (= sq 3))))

;; --- more syntax errors ------------------------------------------------------------------
(define (eval-msg head . rest) (msg (lambda () (eval (cons head rest)))))
(test "syntax: dotted clauses" "for/list: bad sequence binding clauses\n  at: 5\n  in: (for/list ((x (quote (1))) . 5) 1)"
      (eval-msg 'for/list '((x '(1)) . 5) 1))
(test "syntax: dotted body" "for/list: bad syntax (illegal use of `.') after sequence bindings\n  in: (for/list ((x (quote (1)))) . 5)"
      (msg (lambda () (eval (cons 'for/list (cons '((x '(1))) 5))))))
(test "syntax: #:result" "for/fold: expected expression for #:result option\n  at: ()\n  in: (for/fold ((a 0) #:result) ((x (quote (1)))) 1)"
      (eval-msg 'for/fold '((a 0) #:result) '((x '(1))) 1))
(test "syntax: #:do" "for/list: expected parenthesized sequence after `#:do`\n  at: 5\n  in: (for/list (#:do 5) 1)"
      (eval-msg 'for/list '(#:do 5) 1))
(test "syntax: zero ids" "result arity mismatch;\n expected number of values not received\n  expected: 0\n  received: 1"
      (msg (lambda () (for/list ((() '(1))) 1))))
(test "in-vector start" "in-vector: starting index is out of range\n  starting index: 5\n  valid range: [0, 2]\n  vector: '#(1 2 3)"
      (msg (lambda () (for/list ((x (in-vector (vector 1 2 3) 5))) x))))
(test "in-vector backwards" '(3 2) (for/list ((x (in-vector (vector 1 2 3) 2 0 -1))) x))
