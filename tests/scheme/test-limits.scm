;;; test-limits.scm — runaway macro expansion and deep code give errors, not hangs or crashes.

(define-syntax-rule (grow x) (grow (x x)))   ; doubles its argument (as a tree) forever
(define-syntax-rule (spin) (spin))           ; expands into itself
(define-syntax-rule (wrap x) (list (wrap x)))  ; nests deeper at every step
(define-syntax my-or
  (syntax-rules ()
    ((_) #f)
    ((_ e) e)
    ((_ e r ...) (let ((t e)) (if t t (my-or r ...))))))

(define too-deep
  "macro expansion too deep: more than 100000 nested expansions (does the macro expand into a use of itself without end?)")

(test "a macro that doubles its argument forever stops"
      (list 'exception (string-append "grow: " too-deep))
      (eval (list 'grow 1)))  ; forms built, so without a source location
(test "a macro that expands into itself stops"
      (list 'exception (string-append "spin: " too-deep))
      (eval (list 'spin)))
(test "a macro that nests deeper at every step stops"
      (list 'exception (string-append "wrap: " too-deep))
      (eval (list 'wrap 1)))
(test "inside a body, too"
      (list 'exception (string-append "spin: " too-deep))
      (eval (list 'let '() (list 'define 'x 1) (list 'spin))))
(test "the error is a syntax error" #t
      (with-handlers ((exn:fail:syntax? (lambda (e) #t))) (eval '(spin))))

;; legitimate recursive macros are far from the limit
(define (my-or-of n)
  (let loop ((i 0) (acc '()))
    (if (= i n) (cons 'my-or (reverse (cons 'done acc))) (loop (+ i 1) (cons #f acc)))))
(define done 'reached)
(test "2000 nested my-or expansions" 'reached (eval (my-or-of 2000)))

;; code that contains itself (found by tests/fuzz/fuzz_eval: it was expanded for ever)
(define (cyclic-code-message text)
  (with-handlers ((exn:fail:syntax? exn-message)) (eval (read (open-input-string text))) 'no-error))
(test "a cyclic application is a syntax error"
      #t (regexp-match? #rx"cyclic code: a datum label" (cyclic-code-message "#0=(list 1 . #0#)")))
(test "a cyclic operator position too"
      #t (regexp-match? #rx"cyclic code" (cyclic-code-message "(#0=(lambda (x) #0#) 1)")))
(test "quoted cyclic data is fine" 1 (car (eval (read (open-input-string "'#0=(1 . #0#)")))))
(test "shared, not cyclic, code is fine" '(2 2) (eval (read (open-input-string "(list #0=(+ 1 1) #0#)"))))
