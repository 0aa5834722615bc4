;;; test-macros.scm — define-macro, syntax-rules (patterns, templates, hygiene), macro scoping, errors.

(define (msg thunk) (with-handlers ((exn? exn-message)) (thunk) 'no-error))
;; eval of a form built at run time (so the error message carries no source location)
(define (eval-msg head . rest) (msg (lambda () (eval (cons head rest)))))

;; --- define-macro (the book, Section 4.6) ----------------------------------------------
(define-macro (dm-car x) `(car ,x))
(test "define-macro" 'a (dm-car '(a b c)))
(define-macro (swap-args f a b) `(,f ,b ,a))
(test "define-macro reorders" 9 (swap-args - 1 10))
(define-macro (my-unless c . body) `(if ,c #f (begin ,@body)))
(test "define-macro rest" 'done (my-unless #f 'ran 'done))
(test "define-macro rest 2" #f (my-unless #t (car '())))
(define-macro dm-plus (lambda (a b) `(+ ,a ,b)))
(test "define-macro with a procedure" 3 (dm-plus 1 2))
(define-macro (dm-quote-sym x) (if (symbol? x) `(quote ,x) x))
(test "define-macro inspects data" '(hello 3) (list (dm-quote-sym hello) (dm-quote-sym (+ 1 2))))
(define-macro (dm-count . xs) (length xs))
(test "define-macro gets unevaluated operands" 3 (dm-count a b (c d)))
(define-macro (dm-datum x) `(quote ,x))
(test "define-macro keyword and vector operands" '(#:foo (1 . 2) #(1 2))
      (list (dm-datum #:foo) (dm-datum (1 . 2)) (dm-datum #(1 2))))
(define-macro (dm-swap! a b) `(let ((tmp ,a)) (set! ,a ,b) (set! ,b tmp)))
(define tmp 1)
(define other 2)
(dm-swap! tmp other)
(test "define-macro is not hygienic" '(1 2) (list tmp other))
(test "define-macro local" 8 (let () (define-macro (lm x) `(* 2 ,x)) (lm 4)))
(define-macro (:if2 c p1 p2) `(lambda (hist) (if ,c (,p1 hist) (,p2 hist))))
(test "book :if shape" 'yes ((:if2 #t (lambda (h) 'yes) (lambda (h) 'no)) '()))
(define-macro (:begin2 p1 p2)
  `(lambda (hist fail succ)
     (,p1 hist fail (lambda (h f c) (,p2 h f succ)))))
(define (step a) (lambda (hist fail succ) (succ (cons a hist) fail #f)))
(test "book :begin2 shape" '(b a)
      ((:begin2 (step 'a) (step 'b)) '() (lambda () #f) (lambda (h f c) h)))
(define-macro (dm-nest . ps) (if (null? ps) ''end `(cons ,(car ps) (dm-nest ,@(cdr ps)))))
(test "define-macro expanding into itself" '(1 2 . end) (dm-nest 1 2))
(define-for-syntax (dm-helper x) (list (quote quote) x))
(define-macro (dm-uses-helper x) (dm-helper x))
(test "define-macro calls a global procedure" 'zz (dm-uses-helper zz))
(test "define-macro use inside syntax-rules" 'q
      (let-syntax ((w (syntax-rules () ((_ e) (dm-car e))))) (w '(q r))))
(test "define-macro arity" "dm-car: bad form\n  in: (dm-car 1 2)" (eval-msg 'dm-car 1 2))
(test "define-macro dotted use" "dm-car: bad form\n  in: (dm-car 1 . 2)" (msg (lambda () (eval (cons 'dm-car (cons 1 2))))))
(test "define-macro bare" "dm-car: bad form\n  in: dm-car" (msg (lambda () (eval 'dm-car))))
(test "define-macro no name" "define-macro: expected an identifier for the macro name\n  at: 5\n  in: (define-macro 5 1)"
      (eval-msg 'define-macro 5 1))
(test "define-macro bad" "define-macro: bad syntax\n  in: (define-macro foo)" (eval-msg 'define-macro 'foo))

;; --- syntax-rules: patterns ---------------------------------------------------------------
(define-syntax my-list-of-pairs
  (syntax-rules () ((_ (a b) ...) (list (cons a b) ...))))
(test "ellipsis over subpatterns" '((1 . 2) (3 . 4)) (my-list-of-pairs (1 2) (3 4)))
(test "ellipsis zero matches" '() (my-list-of-pairs))
(define-syntax ends
  (syntax-rules () ((_ first middle ... last) (list 'first first 'last last 'n (length '(middle ...))))))
(test "ellipsis followed by more patterns" '(1 1 5 5 n 3) (ends 1 2 3 4 5))
(test "ellipsis followed by more, minimum" '(1 1 2 2 n 0) (ends 1 2))
(define-syntax dotted
  (syntax-rules () ((_ a . rest) '(a rest))))
(test "dotted pattern" '(1 (2 3)) (dotted 1 2 3))
(test "dotted pattern empty" '(1 ()) (dotted 1))
(define-syntax ell-dot
  (syntax-rules () ((_ a ... . r) '((a ...) r))))
(test "ellipsis then dotted tail" '((1 2) ()) (ell-dot 1 2))
(define-syntax vec-pat
  (syntax-rules () ((_ #(a b ...)) (list a '(b ...)))))
(test "vector pattern" '(1 (2 3)) (vec-pat #(1 2 3)))
(define-syntax vec-tmpl
  (syntax-rules () ((_ a ...) #(a ... end))))
(test "vector template" #(1 2 end) (vec-tmpl 1 2))
(define-syntax nested
  (syntax-rules () ((_ (a b ...) ...) '((a ...) (b ... ...) ((b ...) ...)))))
(test "nested ellipses" '((1 4) (2 3 5) ((2 3) (5))) (nested (1 2 3) (4 5)))
(define-syntax cross
  (syntax-rules () ((_ (x ...) (y ...)) '((x y ...) ...))))
(test "ellipsis drives only deeper variables" '((1 a b) (2 a b)) (cross (1 2) (a b)))
(define-syntax const-in-ellipsis
  (syntax-rules () ((_ c x ...) '((c x) ...))))
(test "depth-0 variable under an ellipsis" '((k 1) (k 2)) (const-in-ellipsis k 1 2))
(define-syntax lit
  (syntax-rules (=>) ((_ a => b) (list a b)) ((_ a b) 'no-arrow)))
(test "literal matches" '(1 2) (lit 1 => 2))
(test "literal does not match other" 'no-arrow (lit 1 2))
(define-syntax under
  (syntax-rules () ((_ _ b) b)))
(test "underscore" 2 (under 1 2))
(define-syntax datum-pat
  (syntax-rules () ((_ 1 x) (list 'one x)) ((_ "s" x) (list 'str x)) ((_ #t x) (list 'true x)) ((_ y x) 'other)))
(test "datum patterns" '((one a) (str b) (true c) other)
      (list (datum-pat 1 'a) (datum-pat "s" 'b) (datum-pat #t 'c) (datum-pat 2 'd)))
(define-syntax first-rule-wins
  (syntax-rules () ((_ x) 'one) ((_ x y) 'two) ((_ . any) 'many)))
(test "rules in order" '(one two many many) (list (first-rule-wins 1) (first-rule-wins 1 2) (first-rule-wins) (first-rule-wins 1 2 3)))

;; --- syntax-rules: templates -------------------------------------------------------------
(define-syntax be-like-begin
  (syntax-rules ()
    ((_ name) (define-syntax name (syntax-rules () ((_ e (... ...)) (begin e (... ...))))))))
(be-like-begin my-seq)
(test "(... ...) escape" 3 (my-seq 1 2 3))
(define-syntax escaped-var
  (syntax-rules () ((_ x) '(... (x ...)))))
(test "(... template) substitutes variables" '(5 ...) (escaped-var 5))
(define-syntax custom-ellipsis
  (syntax-rules ::: () ((_ x :::) (list x ::: 'end))))
(test "custom ellipsis" '(1 2 end) (custom-ellipsis 1 2))
(define-syntax custom-keeps-dots
  (syntax-rules ::: () ((_ x :::) '((x ...) :::))))
(test "custom ellipsis leaves ... alone" '((1 ...) (2 ...)) (custom-keeps-dots 1 2))
(define-syntax tail-tmpl
  (syntax-rules () ((_ a b) '(a . b))))
(test "dotted template" '(1 . 2) (tail-tmpl 1 2))
(define-syntax flatten2
  (syntax-rules () ((_ (a ...) ...) '(a ... ...))))
(test "ellipsis ellipsis flattens" '(1 2 3) (flatten2 (1 2) () (3)))
(define-syntax qq-tmpl
  (syntax-rules () ((_ x) `(x ,x))))
(test "quasiquote in template" '(5 5) (qq-tmpl 5))

;; --- hygiene -----------------------------------------------------------------------------
(define-syntax my-or2
  (syntax-rules () ((_ a b) (let ((t a)) (if t t b)))))
(test "introduced binding does not capture" 5 (let ((t 5)) (my-or2 #f t)))
(test "user if does not change the template" 1 (let ((if (lambda (a b c) 'user))) (my-or2 1 2)))
(define-syntax my-list2
  (syntax-rules () ((_ a b) (list a b))))
(test "user list does not change the template" '(1 2) (let ((list vector)) (my-list2 1 2)))
(test "swap! with tmp" '(6 5)
      (let ()
        (define-syntax swap! (syntax-rules () ((_ a b) (let ((tmp a)) (set! a b) (set! b tmp)))))
        (let ((tmp 5) (y 6)) (swap! tmp y) (list tmp y))))
(define-syntax define-getter
  (syntax-rules () ((_ name v) (define (name) v))))
(define-getter get-seven 7)
(test "template defines the user's name" 7 (get-seven))
(define-syntax define-two
  (syntax-rules () ((_ a b) (begin (define a 1) (define b 2)))))
(define-two first-def second-def)
(test "template begin of definitions" '(1 2) (list first-def second-def))
(test "internal begin of definitions" 3 (let () (define-two p q) (+ p q)))
(define-syntax my-cond-else
  (syntax-rules () ((_ x) (cond (#f 1) (else x)))))
(test "template else" 4 (let ((else #f)) (my-cond-else 4)))
(test "user else is not the keyword" 'no
      (let ((else #f)) (cond (else 'yes) (#t 'no))))
(define-syntax while
  (syntax-rules () ((_ c body ...) (let lp () (when c body ... (lp))))))
(test "while macro" 10 (let ((i 0) (lp 'user)) (while (< i 10) (set! i (+ i 1))) i))
(define-syntax inc!
  (syntax-rules () ((_ v) (set! v (+ v 1))) ((_ v n) (set! v (+ v n)))))
(test "set! through a macro" 12 (let ((x 1)) (inc! x) (inc! x 10) x))
(define-syntax my-let*
  (syntax-rules ()
    ((_ () body ...) (let () body ...))
    ((_ ((x v) rest ...) body ...) (let ((x v)) (my-let* (rest ...) body ...)))))
(test "recursive macro" 3 (my-let* ((a 1) (b (+ a 1))) (+ a b)))
(define-syntax gen-macro
  (syntax-rules ()
    ((_ name val) (define-syntax name (syntax-rules () ((_) val))))))
(gen-macro forty-two 42)
(test "macro-defining macro" 42 (forty-two))
(define-syntax capture-test
  (syntax-rules () ((_ e) (let ((x 10)) (+ x e)))))
(test "user x in operand is the user's" 11 (let ((x 1)) (capture-test x)))

;; local macros see their definition's scope
(test "let-syntax template sees definition scope" 1
      (let ((x 1)) (let-syntax ((m (syntax-rules () ((_) x)))) (let ((x 2)) (m)))))
(test "internal define-syntax" 6
      (let () (define-syntax twice (syntax-rules () ((_ e) (* 2 e)))) (twice 3)))
(test "internal define-syntax sees later definitions" 1
      (let () (define-syntax call-helper (syntax-rules () ((_) (helper)))) (define (helper) 1) (call-helper)))
(test "internal define-syntax template variable" 1
      (let ((y 1)) (define-syntax gety (syntax-rules () ((_) y))) (let ((y 2)) (gety))))
(test "let-syntax is not recursive" 'outer
      (let-syntax ((m (syntax-rules () ((_) 'outer))))
        (let-syntax ((m (syntax-rules () ((_) (m)))))
          (m))))
(test "letrec-syntax is recursive" 'done
      (letrec-syntax ((count-down (syntax-rules () ((_) 'done) ((_ x . r) (count-down . r)))))
        (count-down 1 2 3)))
(test "let-syntax shadows a global" 'local
      (let-syntax ((dm-car (syntax-rules () ((_ x) 'local)))) (dm-car '(a))))
(test "local variable shadows a global macro" 5 (let ((my-list2 (lambda (a b) 5))) (my-list2 1 2)))
(define-syntax-rule (swap-rule! a b) (let ((tmp a)) (set! a b) (set! b tmp)))
(test "define-syntax-rule" '(2 1) (let ((x 1) (y 2)) (swap-rule! x y) (list x y)))
(test "define-syntax-rule local" 9 (let () (define-syntax-rule (sq x) (* x x)) (sq 3)))

;; --- errors ------------------------------------------------------------------------------
(test "no rule matches" "my-list2: bad syntax\n  in: (my-list2 1)" (eval-msg 'my-list2 1))
(test "macro as variable" "my-list2: bad syntax\n  in: my-list2" (msg (lambda () (eval 'my-list2))))
(test "set! of a macro" "set!: cannot mutate syntax identifier\n  at: my-list2\n  in: (set! my-list2 1)"
      (eval-msg 'set! 'my-list2 1))
(test "variable used twice" "syntax-rules: variable used twice in pattern\n  at: x\n  in: (_ x x)"
      (eval-msg 'define-syntax 'bad1 (list 'syntax-rules '() '((_ x x) x))))
(test "two ellipses" "syntax-rules: misplaced ellipsis in pattern (follows other ellipsis)\n  at: ...\n  in: (_ x ... y ...)"
      (eval-msg 'define-syntax 'bad2 (list 'syntax-rules '() '((_ x ... y ...) x))))
(test "missing ellipsis" "syntax-rules: missing ellipsis with pattern variable in template\n  at: x\n  in: x"
      (eval-msg 'define-syntax 'bad3 (list 'syntax-rules '() '((_ x ...) x))))
(test "too many ellipses" "syntax-rules: too many ellipses in template\n  at: ...\n  in: (x ...)"
      (eval-msg 'define-syntax 'bad4 (list 'syntax-rules '() '((_ x) (x ...)))))
(test "bad rule" "syntax-rules: bad syntax\n  in: (syntax-rules () (x))"
      (eval-msg 'define-syntax 'bad5 (list 'syntax-rules '() '(x))))
(test "bad literal" "syntax-rules: bad syntax\n  in: (syntax-rules (5) ((_ x) x))"
      (eval-msg 'define-syntax 'bad6 (list 'syntax-rules '(5) '((_ x) x))))
(test "define-syntax-rule pattern" "define-syntax-rule: invalid pattern\n  at: foo\n  in: (define-syntax-rule foo 1)"
      (eval-msg 'define-syntax-rule 'foo 1))
(test "define-syntax-rule no template" "define-syntax-rule: missing template\n  in: (define-syntax-rule (foo x))"
      (eval-msg 'define-syntax-rule '(foo x)))
(test "define-syntax-rule extra" "define-syntax-rule: too many forms\n  at: 2\n  in: (define-syntax-rule (foo x) 1 2)"
      (eval-msg 'define-syntax-rule '(foo x) 1 2))
(test "define-syntax missing" "define-syntax: bad syntax (missing expression after identifier)\n  in: (define-syntax foo)"
      (eval-msg 'define-syntax 'foo))
(test "define-syntax extra" "define-syntax: bad syntax (multiple expressions after identifier)\n  in: (define-syntax foo 1 2)"
      (eval-msg 'define-syntax 'foo 1 2))
(test "let-syntax bad" "let-syntax: bad syntax\n  in: (let-syntax (foo) 1)" (eval-msg 'let-syntax '(foo) 1))

;; --- expansion size and depth ----------------------------------------------------------------
(define-syntax my-list-macro (syntax-rules () ((_ x ...) (list x ...))))
(test "long ellipsis match" 5000
      (length (eval (cons 'my-list-macro (let loop ((i 0) (acc '())) (if (= i 5000) acc (loop (+ i 1) (cons i acc))))))))
