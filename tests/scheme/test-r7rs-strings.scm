;;; test-r7rs-strings.scm — R7RS 6.5 to 6.8: symbols, characters, strings and vectors beyond racket/base.
;;; Where Racket has the procedure the expected value is Racket's; the optional
;;; ranges and multi-sequence maps follow the R7RS report.

(test "boolean=?" '(#t #f) (list (boolean=? #t #t #t) (boolean=? #t #f)))
(test "boolean=? on a non-boolean" '(exception "boolean=?: contract violation\n  expected: boolean?\n  given: 1")
      (boolean=? 1 #t))
(test "symbol=?" '(#t #f) (list (symbol=? 'a 'a) (symbol=? 'a 'A)))
(test "digit-value" '(0 9 4 0 #f #f) (map digit-value (list #\0 #\9 #\x0664 #\x0AE6 #\. #\a)))
(test "string->list with a range" '(#\b #\c) (string->list "abc" 1 3))
(test "string-copy with a start" "bc" (string-copy "abc" 1))
(test "string-copy with a range" "b" (string-copy "abc" 1 2))
(test "string-copy out of range" 'raised (with-handlers ((exn:fail? (lambda (e) 'raised))) (string-copy "abc" 4)))
(test "string-fill! with a range" "xx-xx" (let ((s (make-string 5 #\x))) (string-fill! s #\- 2 3) s))
(test "string->vector" #(#\B #\C) (string->vector "ABC" 1))
(test "vector->string" "23" (vector->string #(#\1 #\2 #\3) 1))
(test "string-map on two strings" "StUdLyCaPs"
      (string-map (lambda (c k) (if (eqv? k #\u) (char-upcase c) (char-downcase c))) "studlycaps xxx" "ululululul"))
(test "string-map result must be a char" 'raised
      (with-handlers ((exn:fail? (lambda (e) 'raised))) (string-map (lambda (c) 1) "ab")))
(test "string-for-each on two strings" '((#\b . #\d) (#\a . #\c))
      (let ((acc '())) (string-for-each (lambda (a b) (set! acc (cons (cons a b) acc))) "ab" "cde") acc))
(test "vector->list with a range" '(dah) (vector->list #(dah dah didah) 1 2))
(test "vector-fill! with a range" #(1 2 smash smash 5)
      (let ((v (vector 1 2 3 4 5))) (vector-fill! v 'smash 2 4) v))
(test "vector-map stops at the shortest" #(5 7 9) (vector-map + #(1 2 3) #(4 5 6 7)))
(test "vector-for-each stops at the shortest" '(3 1)
      (let ((acc '())) (vector-for-each (lambda (a b) (set! acc (cons (+ a b) acc))) #(0 1) #(1 2 3)) acc))
