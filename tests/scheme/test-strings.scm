;;; test-strings.scm — strings, characters, symbols, keywords, racket/string, format and racket/format.
;;; The expected values are Racket's (this file also runs under racket -f).

(define (message thunk) (with-handlers ((exn? exn-message)) (thunk) 'no-error))

;; --- construction and access ---------------------------------------------------
(test "make-string" "aaa" (make-string 3 #\a))
(test "make-string nul" "\u0000\u0000" (make-string 2))
(test "string" "ab" (string #\a #\b))
(test "string empty" "" (string))
(test "string-length" 5 (string-length "héllo"))
(test "string-ref" #\λ (string-ref "aλb" 1))
(test "substring" "el" (substring "hello" 1 3))
(test "substring to end" "lo" (substring "hello" 3))
(test "string-append" "abcd" (string-append "ab" "" "cd"))
(test "string-append none" "" (string-append))
(test "string-append*" "abc" (string-append* "a" '("b" "c")))
(test "string-copy fresh" #t (let* ((s "abc") (c (string-copy s))) (and (equal? s c) (not (eq? s c)))))
(test "string-set!" "xbc" (let ((s (string-copy "abc"))) (string-set! s 0 #\x) s))
(test "string-fill!" "zzz" (let ((s (make-string 3 #\a))) (string-fill! s #\z) s))
(test "string-copy!" "-bc--" (let ((s (make-string 5 #\-))) (string-copy! s 1 "abc" 1) s))
(test "string->list" '(#\a #\b) (string->list "ab"))
(test "list->string" "ab" (list->string '(#\a #\b)))
(test "build-string" "ABC" (build-string 3 (lambda (i) (integer->char (+ 65 i)))))
(test "string->immutable-string" "aa" (string->immutable-string (make-string 2 #\a)))
(test "string?" '(#t #f) (list (string? "a") (string? #\a)))

;; --- errors ---------------------------------------------------------------------------
(test "string-ref range" "string-ref: index is out of range\n  index: 3\n  valid range: [0, 2]\n  string: \"abc\""
      (message (lambda () (string-ref "abc" 3))))
(test "string-ref empty" "string-ref: index is out of range for empty string\n  index: 0\n  string: \"\""
      (message (lambda () (string-ref "" 0))))
(test "string-ref negative"
      "string-ref: contract violation\n  expected: exact-nonnegative-integer?\n  given: -1\n  argument position: 2nd\n  first argument...:\n   \"abc\""
      (message (lambda () (string-ref "abc" -1))))
(test "string-ref type" "string-ref: contract violation\n  expected: string?\n  given: 'abc"
      (message (lambda () (string-ref 'abc 1))))
(test "string-set! literal" "string-set!: contract violation\n  expected: mutable-string?\n  given: \"abc\""
      (message (lambda () (string-set! "abc" 0 #\x))))
(test "string-set! char" "string-set!: contract violation\n  expected: char?\n  given: 1"
      (message (lambda () (string-set! (make-string 3) 0 1))))
(test "substring order"
      "substring: ending index is smaller than starting index\n  ending index: 2\n  starting index: 3\n  valid range: [0, 5]\n  string: \"hello\""
      (message (lambda () (substring "hello" 3 2))))
(test "substring start" "substring: starting index is out of range\n  starting index: 6\n  valid range: [0, 5]\n  string: \"hello\""
      (message (lambda () (substring "hello" 6))))
(test "substring end" "substring: ending index is out of range\n  ending index: 9\n  valid range: [0, 5]\n  string: \"hello\""
      (message (lambda () (substring "hello" 1 9))))
(test "string-append type" "string-append: contract violation\n  expected: string?\n  given: 'b"
      (message (lambda () (string-append "a" 'b))))
(test "make-string length" "make-string: contract violation\n  expected: valid-string-length?\n  given: -1"
      (message (lambda () (make-string -1))))
(test "list->string improper" "list->string: contract violation\n  expected: list?\n  given: '(#\\a . #\\b)"
      (message (lambda () (list->string '(#\a . #\b)))))
(test "list->string char" "list->string: contract violation\n  expected: char?\n  given: 1"
      (message (lambda () (list->string '(#\a 1)))))
(test "string-copy! room" "string-copy!: not enough room in target string\n  target length: 3\n  needed length: 7"
      (message (lambda () (string-copy! (make-string 3) 1 "abcdef"))))
(test "string-length type" "string-length: contract violation\n  expected: string?\n  given: 5"
      (message (lambda () (string-length 5))))
(test "string=? type" "string=?: contract violation\n  expected: string?\n  given: 1"
      (message (lambda () (string=? "a" 1 "b"))))

;; --- comparison and case ----------------------------------------------------------------
(test "string=?" '(#t #f #t) (list (string=? "a" "a" "a") (string=? "a" "b") (string=? "a")))
(test "string<?" '(#t #f #t) (list (string<? "abc" "abd" "abe") (string<? "a" "B") (string<? "" "a")))
(test "string<=? >=?" '(#t #t #f) (list (string<=? "a" "a" "b") (string>=? "b" "b" "a") (string>? "a" "b")))
(test "string-ci" '(#t #t #t) (list (string-ci=? "Straße" "STRASSE") (string-ci<? "a" "B") (string-ci>=? "b" "A")))
(test "string-upcase" "STRASSE" (string-upcase "straße"))
(test "string-downcase sigma" "σας ας" (string-downcase "ΣΑΣ ΑΣ"))
(test "string-downcase dotted I" "i\u0307" (string-downcase "İ"))
(test "string-titlecase" "Hello World It's 3Rd-Time" (string-titlecase "hello wORLD it's 3rd-time"))
(test "string-titlecase digraph" "ǅemal" (string-titlecase "ǆemal"))
(test "string-titlecase sigma" "Σας" (string-titlecase "ΣΑΣ"))
(test "string-foldcase" '("strasse" "σασ") (list (string-foldcase "Straße") (string-foldcase "ΣΑΣ")))

;; --- characters ---------------------------------------------------------------------------
(test "char->integer" 955 (char->integer #\λ))
(test "integer->char" #\A (integer->char 65))
(test "integer->char surrogate" "integer->char: contract violation\n  expected: valid-unicode-scalar-value?\n  given: 55296"
      (message (lambda () (integer->char 55296))))
(test "char comparisons" '(#t #f #t #t #t) (list (char<? #\a #\b #\c) (char<? #\a #\a) (char<=? #\a #\a) (char>? #\b #\a) (char=? #\a)))
(test "char-ci" '(#t #t #f) (list (char-ci=? #\a #\A) (char-ci=? #\σ #\ς) (char-ci<? #\b #\A)))
(test "char-upcase" '(#\A #\Ǆ #\ß #\Σ) (list (char-upcase #\a) (char-upcase #\ǆ) (char-upcase #\ß) (char-upcase #\σ)))
(test "char-downcase titlecase foldcase" '(#\a #\ǅ #\σ) (list (char-downcase #\A) (char-titlecase #\ǆ) (char-foldcase #\Σ)))
(test "char classes" '(#t #f #t #t #f #t #t)
      (list (char-alphabetic? #\é) (char-alphabetic? #\1) (char-numeric? #\½) (char-whitespace? #\u00A0)
            (char-whitespace? #\a) (char-upper-case? #\A) (char-lower-case? #\a)))
(test "char classes 2" '(#t #t #t #t #t #f #t)
      (list (char-alphabetic? #\u0345) (char-symbolic? #\+) (char-punctuation? #\!) (char-graphic? #\a)
            (char-blank? #\tab) (char-blank? #\newline) (char-iso-control? #\nul)))
(test "char-title-case?" '(#t #f) (list (char-title-case? #\ǅ) (char-title-case? #\A)))
(test "char-general-category" '(ll lu nd zs po cc cn lo)
      (map char-general-category (list #\a #\A #\1 #\space #\! #\nul #\u0378 #\中)))
(test "char type error" "char-upcase: contract violation\n  expected: char?\n  given: \"a\""
      (message (lambda () (char-upcase "a"))))
(test "char<? type error" "char<?: contract violation\n  expected: char?\n  given: 1"
      (message (lambda () (char<? #\a 1))))

;; --- symbols and keywords ------------------------------------------------------------------
(test "symbol->string" "abc" (symbol->string 'abc))
(test "string->symbol" 'hello (string->symbol "hello"))
(test "string->symbol odd" "a b" (symbol->string (string->symbol "a b")))
(test "uninterned" '(#f #t #f) (let ((u (string->uninterned-symbol "q")))
                                 (list (symbol-interned? u) (symbol-interned? 'q) (eq? u 'q))))
(test "symbol<?" '(#t #f) (list (symbol<? 'a 'b 'c) (symbol<? 'b 'a)))
(test "keywords" '(#t "ab" #t) (list (keyword? (string->keyword "ab")) (keyword->string '#:ab) (keyword<? '#:a '#:b)))
(test "keyword eq" #t (eq? (string->keyword "k") '#:k))
(test "symbol->string type" "symbol->string: contract violation\n  expected: symbol?\n  given: \"a\""
      (message (lambda () (symbol->string "a"))))

;; --- racket/string ------------------------------------------------------------------------------
(test "split whitespace" '("a" "b" "c") (string-split "  a b  c "))
(test "split ascii only" '("a" "b" "c\u00A0d") (string-split "a\tb\nc\u00A0d"))
(test "split sep" '("a" "b" "" "c") (string-split "a,b,,c" ","))
(test "split no trim" '("" "a" "b" "" "c" "") (string-split ",a,b,,c," "," #:trim? #f))
(test "split repeat" '("a" "b") (string-split "a,,b" "," #:repeat? #t))
(test "split empties" '(() () ("" "") ()) (list (string-split "" ",") (string-split "," ",") (string-split ",,," ",") (string-split "   ")))
(test "split empty sep" '("" "a" "b" "c" "") (string-split "abc" ""))
(test "split regexp" '("a" "b" "c") (string-split "a1b22c" #rx"[0-9]+"))
(test "join" "a b c" (string-join '("a" "b" "c")))
(test "join options" "[a, b and c]" (string-join '("a" "b" "c") ", " #:before-first "[" #:after-last "]" #:before-last " and "))
(test "join empty" "" (string-join '() ","))
(test "join type" "string-join: contract violation\n  expected: (listof string?)\n  given: '(\"a\" 1)"
      (message (lambda () (string-join '("a" 1)))))
(test "trim" "abc" (string-trim "  abc  "))
(test "trim sep" '("xabcx" "abc" "a" "" "") (list (string-trim "xxabcxx" "x") (string-trim "xxabcxx" "x" #:repeat? #t)
                                              (string-trim "aaa" "a") (string-trim "aaaa" "aa") (string-trim "a" "a")))
(test "trim sides" '("  abc" "abc  ") (list (string-trim "  abc  " #:left? #f) (string-trim "  abc  " #:right? #f)))
(test "trim ascii only" "\u00A0 x \u2003" (string-trim "\u00A0 x \u2003"))
(test "normalize-spaces" '("a b c" "a  b" "a--b" "-a--b-")
      (list (string-normalize-spaces "  a   b  c ") (string-normalize-spaces "a,,b" ",")
            (string-normalize-spaces "a,,b" "," "-") (string-normalize-spaces ",a,,b," "," "-" #:trim? #f)))
(test "replace" '("a+b+c" "a+b-c" "xaxbxcx") (list (string-replace "a-b-c" "-" "+") (string-replace "a-b-c" "-" "+" #:all? #f)
                                                (string-replace "abc" "" "x")))
(test "prefix suffix contains" '(#t #t #t #f #f)
      (list (string-prefix? "racket" "rac") (string-suffix? "racket" "et") (string-contains? "racket" "ck")
            (string-prefix? "r" "racket") (string-contains? "abc" "d")))
(test "non-empty-string?" '(#t #f #f) (list (non-empty-string? "a") (non-empty-string? "") (non-empty-string? 5)))
(test "split keyword error"
      "application: procedure does not expect an argument with given keyword\n  procedure: string-split\n  given keyword: #:foo\n  arguments...:\n   \"a b\"\n   #:foo 1"
      (message (lambda () (string-split "a b" #:foo 1))))
(test "split sep type" "string-split: contract violation\n  expected: (or/c string? regexp?)\n  given: 5"
      (message (lambda () (string-split "a" 5))))

;; --- format and printf -----------------------------------------------------------------------------
(test "format basic" "x (a \"b\") c|\"s\"|'c" (format "~a ~s ~a|~s|~v" 'x '(a "b") #\c "s" 'c))
(test "format radix" "101 10 ff ff 101 -ff" (format "~b ~o ~x ~X ~B ~x" 5 8 255 255 5 -255))
(test "format newline tilde" "\n\n~" (format "~%~n~~"))
(test "format whitespace skip" '("ab" "ab" "ab") (list (format "a~  \n   b") (format "a~\n   b") (format "a~ b")))
(test "format ~e ~c" "\"x\" z" (format "~e ~c" "x" #\z))
(test "format too few" "format: format string requires 2 arguments, given 1; arguments were: 1"
      (message (lambda () (format "~a ~a" 1))))
(test "format too few none" "format: format string requires 1 arguments, given 0"
      (message (lambda () (format "~a"))))
(test "format too many" "format: format string requires 1 arguments, given 3; arguments were: 'x '(a \"b\") #\\c"
      (message (lambda () (format "~a" 'x '(a "b") #\c))))
(test "format bad tag" "format: ill-formed pattern string\n  explanation: tag `~z` not allowed; arguments were: 'x 1"
      (message (lambda () (format "~z" 'x 1))))
(test "format trailing tilde" "format: ill-formed pattern string\n  explanation: cannot end in `~`"
      (message (lambda () (format "abc~"))))
(test "format ~c type" "format: format string requires a character, given something else\n  bad argument: 'x; arguments were: 'x"
      (message (lambda () (format "~c" 'x))))
(test "format ~x type" "format: format string requires a exact integer, given something else\n  bad argument: 1.5; arguments were: 1.5"
      (message (lambda () (format "~x" 1.5))))
(test "format not string" "format: contract violation\n  expected: string?\n  given: 'a" (message (lambda () (format 'a))))
(test "printf to string" "1-\"x\"\n" (with-output-to-string (lambda () (printf "~a-~s\n" 1 "x"))))

;; --- racket/format ------------------------------------------------------------------------------------
(test "~a" '("abc1x" "abc, 1, x" "") (list (~a "abc" 1 'x) (~a "abc" 1 'x #:separator ", ") (~a)))
(test "~s ~v ~e" '("\"x\" y" "\"x\" 'y" "\"x\" 'y") (list (~s "x" 'y) (~v "x" 'y) (~e "x" 'y)))
(test "~a widths" '("abc" "\"a..." "'a..." "ab..." "ab   " "   ab" "  ab  " "*-ab-*-" "ab45" "123451ab" "abcd" "...f" "<<ab>>>")
      (list (~a "abcdef" #:max-width 3) (~s "abcdef" #:max-width 5) (~v 'abcdef #:max-width 5)
            (~a "abcdef" #:max-width 5 #:limit-marker "...") (~a "ab" #:min-width 5) (~a "ab" #:min-width 5 #:align 'right)
            (~a "ab" #:min-width 6 #:align 'center) (~a "ab" #:min-width 7 #:align 'center #:pad-string "*-")
            (~a "ab" #:width 4 #:pad-string "12345") (~a "ab" #:min-width 8 #:align 'right #:pad-string "12345")
            (~a "abcdefgh" #:width 4) (~a "abcdef" #:max-width 4 #:limit-marker "..." #:limit-prefix? #t)
            (~a "ab" #:min-width 7 #:align 'center #:left-pad-string "<" #:right-pad-string ">")))
(test "~.a" 256 (string-length (~.a (make-string 300 #\a))))
(test "~r" '("3.141593" "2.5" "10" "3.14" "3.100" "    42" "000042" "ff" "-000042" "1000000000000000000000")
      (list (~r 3.14159265) (~r 2.5) (~r 10) (~r 3.14159 #:precision 2) (~r 3.10 #:precision '(= 3))
            (~r 42 #:min-width 6) (~r 42 #:min-width 6 #:pad-string "0") (~r 255 #:base 16)
            (~r -42 #:min-width 6 #:pad-string "0") (~r 1e21)))
(test "~r rounding" '("123456.789" "0.000001" "1" "3" "1" "-3.7" "+17" "10001.1" "-0" "0")
      (list (~r 123456.789) (~r 0.000001234) (~r 0.5 #:precision 0) (~r 2.5 #:precision 0) (~r 1.005 #:precision 2)
            (~r -3.7) (~r 17 #:sign '+) (~r 17.5 #:base 2) (~r -0.0) (~r 0.0)))
(test "~r exponential" '("1.234568e+04" "1.2345e+04" "1e-01" "0e+00" "1e-10" "1e+01" "1.23E+02" "1*2^+01")
      (list (~r 12345.678 #:notation 'exponential) (~r 12345 #:notation 'exponential) (~r 0.1 #:notation 'exponential)
            (~r 0 #:notation 'exponential) (~r 1e-10 #:notation 'exponential #:precision 2)
            (~r 9.9999999 #:notation 'exponential) (~r 123 #:notation 'exponential #:format-exponent "E")
            (~r 2 #:notation 'exponential #:base 2)))
(test "~r misc" '("     3.142" "1,234,567.891" "(5)" "+5" "+0" "FF" "5.00" "123,456" "0.1" "12")
      (list (~r 3.14159 #:precision 3 #:min-width 10) (~r 1234567.891 #:groups '(3) #:group-sep ",")
            (~r -5 #:sign 'parens) (~r 5 #:sign '++) (~r 0 #:sign '++) (~r 255 #:base '(up 16))
            (~r 5 #:precision '(= 2)) (~r 123.456 #:decimal-sep ",")
            (~r 0.05 #:precision 1) (~r 12 #:min-width 1)))
(test-error "~r not rational" (~r 'a))
(test-error "~r infinity" (~r +inf.0))
(test-error "~a bad align" (~a "x" #:align 'middle))

;; Exact rationals (when the numeric tower has them).
(when (with-handlers ((exn? (lambda (e) #f))) (exact? (/ 1 3)))
  (test "format ~x rational" "1/2" (format "~x" (/ 1 2)))
  (test "~r rationals" '("0.333333" "0.143") (list (~r (/ 1 3)) (~r (/ 1 7) #:precision '(= 3)))))

;; Case conversion in context (word boundaries, final sigma, letters without case mappings).
(test "titlecase words" '("A;B" "A:b" "A.1B" "1,2A" "A_b" "中A" "Ffa" "ªA" "ͅA" "_Ι" "1'ΙA" "Aא" "Aאσ" "Ɑ-ǅ")
      (map string-titlecase (list "a;b" "a:b" "a.1b" "1,2a" "a_b" "中a" "ﬀa" "ªa" "\u0345a" "_\u0345" "1'\u0345a" "aא" "aאσ" "ɑ-ǆ")))
(test "final sigma context" '("aǰσ" "σςŉ_" "éaςß") (map string-downcase (list "aǰΣ" "ΣΣŉ_" "ÉaΣß")))
(test "~r rounds the fraction in floating point" '("0.0768" "13.4" "0.13" "-40482518919.828331" "0.")
      (list (~r 0.07675 #:precision 4) (~r 13.45 #:precision '(= 1)) (~r 0.125 #:precision 2)
            (~r -40482518919.82833) (~r 0.00002105003916155738 #:precision '(= 0))))
