;;; test-printer.scm — display, write, print and pretty-print, with Racket's exact output.
;;; Every expected string here is what Racket 8.7 produces for the same expression.

(define (w v) (format "~s" v))
(define (d v) (format "~a" v))
(define (p v) (format "~v" v))

;; --- atoms -------------------------------------------------------------------
(test "write string escapes" "\"a\\\"b\\\\c\\nd\\te\"" (w "a\"b\\c\nd\te"))
(test "write control chars" "\"\\a\\b\\v\\f\\r\\e\\u0000\\u007F\\u0080\"" (w "\a\b\v\f\r\e\u0000\u007f\u0080"))
(test "write keeps graphic and blank" "\"λ \u00A0\u3000\"" (w "λ \u00A0\u3000"))
(test "write escapes format chars" "\"\\uFEFF\\u2028\\u00AD\"" (w "\uFEFF\u2028\u00AD"))
(test "display string" "a\"b" (d "a\"b"))
(test "print string" "\"x\"" (p "x"))
(test "char names" "(#\\nul #\\space #\\newline #\\tab #\\rubout #\\backspace #\\vtab #\\page #\\return)"
      (w (list #\nul #\space #\newline #\tab #\rubout #\backspace #\vtab #\page #\return)))
(test "char escapes" "(#\\u0007 #\\u0001 #\\u00A0 #\\λ #\\uFEFF #\\( #\\\\ #\\\")"
      (w (list #\u7 #\u1 #\uA0 #\λ #\uFEFF #\( #\\ #\")))
(test "display chars" "(a λ)" (d (list #\a #\λ)))
(test "booleans, void, eof" "(#t #f #<void>)" (w (list #t #f (void))))
(test "empty list" "()" (w '()))
(test "print empty list" "'()" (p '()))

;; --- symbols -----------------------------------------------------------------
(test "plain symbols" "(a foo-bar! ... + - 1+ a. .a #%app @x λ)" (w '(a foo-bar! ... + - 1+ a. .a #%app @x λ)))
(test "symbols that look like numbers"
      "(|1| |1.5| |-1| |1/2| |1e3| |+inf.0| |1#| |+i| |1+2i| |1@2| |.5| |1E3| |1t3|)"
      (w (map string->symbol '("1" "1.5" "-1" "1/2" "1e3" "+inf.0" "1#" "+i" "1+2i" "1@2" ".5" "1E3" "1t3"))))
(test "symbols that do not" "(1e 1.2.3 1/2/3 inf.0 1e+ +.e1 -. 1i 12a 1+2 1t3+2i)"
      (w (map string->symbol '("1e" "1.2.3" "1/2/3" "inf.0" "1e+" "+.e1" "-." "1i" "12a" "1+2" "1t3+2i"))))
(test "symbols with delimiters" "(|a b| |a;b| |a'b| |(| |#foo| |#| |.| || |a\\b|)"
      (w (map string->symbol '("a b" "a;b" "a'b" "(" "#foo" "#" "." "" "a\\b"))))
(test "symbols with bars" "(a\\|b \\| \\#a\\|b a\\ b\\|c #%\\|)"
      (w (map string->symbol '("a|b" "|" "#a|b" "a b|c" "#%|"))))
;; Inside bars a backslash is an ordinary character, as in Racket, so that what
;; write puts in bars reads back as the same symbol.
(define (reread s) (read (open-input-string s)))
(test "|a\\b| reads as three characters" "a\\b" (symbol->string (reread "|a\\b|")))
(test "|a\\| reads as two characters" "a\\" (symbol->string (reread "|a\\|")))
(test "a symbol with a backslash round-trips" '("a\\b" "a\\" "\\" "x\\|y" "a\\ b")
      (map (lambda (s) (symbol->string (reread (w (string->symbol s))))) '("a\\b" "a\\" "\\" "x\\|y" "a\\ b")))
(test "a backslash outside bars still escapes" "a|b" (symbol->string (reread "a\\|b")))
(test "display symbol" "a b" (d (string->symbol "a b")))
(test "print symbol" "'|a b|" (p (string->symbol "a b")))
(test "keywords" "(#:k #:|a b| #:1 #:|#a| #:|.|)" (w '(#:k #:|a b| #:1 #:|#a| #:|.|)))
(test "print keyword" "'#:k" (p '#:k))

;; --- compounds -----------------------------------------------------------------
(test "write list" "(1 (2 \"s\") #(3 #\\c) #&4 (5 . 6))" (w (list 1 (list 2 "s") (vector 3 #\c) (box 4) (cons 5 6))))
(test "display list" "(1 (2 s) #(3 c))" (d (list 1 (list 2 "s") (vector 3 #\c))))
(test "print list" "'(1 (2 \"s\") #(3 #\\c) #&4 (5 . 6))" (p (list 1 (list 2 "s") (vector 3 #\c) (box 4) (cons 5 6))))
(test "print vector" "'#(a 1)" (p (vector 'a 1)))
(test "print box" "'#&x" (p (box 'x)))
(test "print number, string stay bare" "(1 \"a\")" (format "(~v ~v)" 1 "a"))
(test "improper" "(1 2 . 3)" (w '(1 2 . 3)))
(test "hash literal sorted" "#hasheq((a . 1) (b . 2) (c . 3))" (w '#hasheq((c . 3) (a . 1) (b . 2))))
(test "print hash" "'#hash((1 . x) (2 . y))" (p '#hash((2 . y) (1 . x))))
(test "hash values print as dotted" "#hash((a . (1 2)))" (w '#hash((a . (1 2)))))

;; --- quote forms ---------------------------------------------------------------
(test "write spells quote out" "(quote x)" (w ''x))
(test "print abbreviates" "''x" (p ''x))
(test "print abbreviations" "'(a 'x `y ,z ,@w)" (p '(a 'x `y ,z ,@w)))
(test "print tail abbreviation" "'(a . ,x)" (p '(a unquote x)))
(test "print unquote of @" "', @x" (p '(unquote @x)))
(test "quote with two args" "'(quote x y)" (p '(quote x y)))
(test "pretty-write abbreviates" "'x" (pretty-format ''x #:mode 'write))
(test "pretty tail only for unquote" "(a quote x)" (pretty-format '(a quote x) #:mode 'write))
(test "pretty-print tail" "'(a unquote x)" (pretty-format '(a unquote x)))

;; --- procedures and other opaque values -----------------------------------------
(test "primitive" "#<procedure:car>" (w car))
(test "named lambda" "#<procedure:named>" (let () (define (named x) x) (w named)))
(test "let-bound lambda" "#<procedure:f>" (let ((f (lambda (x) x))) (w f)))
(test "parameter" "#<procedure:parameter-procedure>" (w (make-parameter 1)))
(test "exn" "(exn:fail:contract \"car: contract violation\\n  expected: pair?\\n  given: 5\" #<continuation-mark-set>)"
      (p (with-handlers ((exn? (lambda (e) e))) (car 5))))
(test "exn written" "#(struct:exn:fail \"boom 1 2\" #<continuation-mark-set>)"
      (w (with-handlers ((exn? (lambda (e) e))) (error "boom" 1 2))))
(test "exn in list" "(list (exn:fail \"boom\" #<continuation-mark-set>))"
      (p (list (with-handlers ((exn? (lambda (e) e))) (error "boom")))))
(test "marks" "#<continuation-mark-set>" (w (exn-continuation-marks (with-handlers ((exn? (lambda (e) e))) (car 5)))))
(test "forced promise" "#<promise!(1 2)>" (let ((pr (delay (list 1 2)))) (force pr) (w pr)))

;; --- cycles ----------------------------------------------------------------------
(test "cyclic vector" "#0=#(#0# 2 3)" (let ((v (vector 1 2 3))) (vector-set! v 0 v) (w v)))
(test "cyclic vector printed" "#0='#(#0# 2 3)" (let ((v (vector 1 2 3))) (vector-set! v 0 v) (p v)))
(test "cyclic box" "#0=#&#0#" (let ((b (box 1))) (set-box! b b) (w b)))
(test "shared parts labelled with a cycle" "#1=#(#0=(1 2) #0# #1#)"
      (let* ((s (list 1 2)) (v (vector s s 0))) (vector-set! v 2 v) (w v)))
(test "shared parts without a cycle" "#((1 2) (1 2))" (let ((s (list 1 2))) (w (vector s s))))
(test "pretty cycle numbering" "#0='#(#1=(1 2) #1# #0#)"
      (let* ((s (list 1 2)) (v (vector s s 0))) (vector-set! v 2 v) (pretty-format v)))

;; --- deep nesting --------------------------------------------------------------------
(define (nest n) (let loop ((i 0) (acc '())) (if (= i n) acc (loop (+ i 1) (list acc)))))
(test "deep nesting written" 200002 (string-length (w (nest 100000))))
(test "deep nesting pretty" #t (> (string-length (pretty-format (nest 20000))) 20000))

;; --- the pretty-printer ----------------------------------------------------------------
(define (numbers n) (let loop ((i (- n 1)) (acc '())) (if (< i 0) acc (loop (- i 1) (cons i acc)))))
(test "fits on a line" "'(0 1 2 3 4 5 6 7 8 9)" (pretty-format (numbers 10)))
(test "breaks one per line" "'(0\n  1\n  2\n  3\n  4\n  5\n  6\n  7\n  8\n  9\n  10\n  11\n  12\n  13\n  14\n  15\n  16\n  17\n  18\n  19\n  20\n  21\n  22\n  23\n  24\n  25\n  26\n  27\n  28\n  29)"
      (pretty-format (numbers 30)))
(test "width 79 exactly" "'(abcdef abcd abcd abcd abcd abcd abcd abcd abcd abcd abcd abcd abcd abcd abcd)"
      (pretty-format '(abcdef abcd abcd abcd abcd abcd abcd abcd abcd abcd abcd abcd abcd abcd abcd)))
(test "width 80 breaks" "'(abcdefg\n  abcd\n  abcd\n  abcd\n  abcd\n  abcd\n  abcd\n  abcd\n  abcd\n  abcd\n  abcd\n  abcd\n  abcd\n  abcd\n  abcd)"
      (pretty-format '(abcdefg abcd abcd abcd abcd abcd abcd abcd abcd abcd abcd abcd abcd abcd abcd)))
(test "narrow width" "'((a b)\n  (c d))" (pretty-format '((a b) (c d)) 10))
(test "parameter width" "'(1\n  2\n  3)" (parameterize ((pretty-print-columns 5)) (pretty-format '(1 2 3))))
(test "define style"
      "'(define (f x)\n   (let loop ((i 0))\n     (if (< i 10)\n       (loop (+ i 1))\n       (list 'a 'b 'c 'd 'e 'f 'g 'h 'i 'j 'k 'l 'm 'n 'o 'p 'q 'r))))"
      (pretty-format '(define (f x) (let loop ((i 0)) (if (< i 10) (loop (+ i 1)) (list 'a 'b 'c 'd 'e 'f 'g 'h 'i 'j 'k 'l 'm 'n 'o 'p 'q 'r))))))
(test "cond style"
      "'(a\n  (cond\n   ((null? x) 'aaaaaaaaaaaaaaaaaaaaaaaaa)\n   (else (begin (display x) (newline) 'bbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbb))))"
      (pretty-format '(a (cond ((null? x) (quote aaaaaaaaaaaaaaaaaaaaaaaaa)) (else (begin (display x) (newline) (quote bbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbb)))))))
(test "and style"
      "'(and (aaaaaaaaaaaaaaaaaaaaaaa bbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbb)\n      (cccccccccccccccccccccccc ddddddddddddddddd)\n      e)"
      (pretty-format '(and (aaaaaaaaaaaaaaaaaaaaaaa bbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbb) (cccccccccccccccccccccccc ddddddddddddddddd) e)))
(test "do style"
      "(let* ((x 1) (y 2))\n  (do ((i 0 (+ i 1)))\n      ((= i 10) 'done)\n    (set! x (+ x yyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyy))))"
      (pretty-format '(let* ((x 1) (y 2)) (do ((i 0 (+ i 1))) ((= i 10) 'done) (set! x (+ x yyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyy)))) #:mode 'write))
(test "quote stays abbreviated" "''(0\n   1\n   2\n   3\n   4)" (pretty-format (list 'quote (numbers 5)) 8))
(test "vector breaks" "'#((0 1 2 3 4)\n   x)" (pretty-format (vector (numbers 5) 'x) 16))
(test "hash breaks" "'#hasheq((a . 1)\n         (b . (1 2 3 4 5 6)))" (pretty-format '#hasheq((a . 1) (b . (1 2 3 4 5 6))) 30))
(test "exn breaks"
      "(exn:fail:contract\n \"car: contract violation\\n  expected: pair?\\n  given: 5\"\n #<continuation-mark-set>)"
      (pretty-format (with-handlers ((exn? (lambda (e) e))) (car 5))))
(test "pretty-display" "(a\n b\n c)" (pretty-format '("a" #\b c) 4 #:mode 'display))
(test "infinite width" "'(0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29)"
      (pretty-format (numbers 30) 'infinity))
(test-error "bad width" (pretty-format 1 "x"))
(test-error "pretty-print needs an output port" (pretty-print 1 5))
