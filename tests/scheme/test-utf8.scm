;;; test-utf8.scm — strict UTF-8 decoding, as Racket decodes (expected values from racket -e).
;;; A byte that does not start a well-formed sequence (an overlong form, an
;;; encoded surrogate, a code point over 10FFFF, a stray continuation byte)
;;; decodes to one U+FFFD, and decoding resumes at the next byte.

(define (codes s) (map char->integer (string->list s)))
(define (lenient b) (codes (bytes->string/utf-8 b #\?)))
(define (from-port b) (codes (read-string 10 (open-input-bytes b))))

(define cases
  (list (list "overlong /" (bytes #xC0 #xAF) '(63 63))
        (list "overlong / in three" (bytes #xE0 #x80 #xAF) '(63 63 63))
        (list "surrogate D800" (bytes #xED #xA0 #x80) '(63 63 63))
        (list "over 10FFFF" (bytes #xF4 #x90 #x80 #x80) '(63 63 63 63))
        (list "emoji" (bytes #xF0 #x9F #x98 #x80) '(128512))
        (list "euro" (bytes #xE2 #x82 #xAC) '(8364))
        (list "truncated" (bytes #xE2 #x82) '(63 63))
        (list "stray continuation" (bytes #x80 #x41) '(63 65))
        (list "FF FE" (bytes #xFF #xFE) '(63 63))
        (list "copyright" (bytes #xC2 #xA9) '(169))
        (list "five-byte form" (bytes #xF8 #x88 #x80 #x80 #x80) '(63 63 63 63 63))
        (list "a real U+FFFD" (bytes #xEF #xBF #xBD) '(65533))
        (list "overlong C1" (bytes #xC1 #xBF) '(63 63))))

(for-each
 (lambda (c)
   (let ((name (car c)) (b (cadr c)) (want (caddr c)))
     (test (string-append "bytes->string/utf-8 with #\\?: " name) want (lenient b))
     ;; a port gives U+FFFD where the err-char went, except for a real U+FFFD
     (test (string-append "read-string: " name)
           (map (lambda (k) (if (= k 63) 65533 k)) want)
           (from-port b))))
 cases)

(test "strict bytes->string/utf-8 rejects a surrogate"
      '(exception "bytes->string/utf-8: byte string is not a well-formed UTF-8 encoding\n  byte string: #\"\\355\\240\\200\"")
      (bytes->string/utf-8 (bytes #xED #xA0 #x80)))
(test "strict bytes->string/utf-8 rejects an overlong /"
      #t
      (with-handlers ((exn:fail:contract? (lambda (e) #t))) (bytes->string/utf-8 (bytes #xC0 #xAF))))
(test "a well-formed string decodes" "a€😀" (bytes->string/utf-8 (bytes 97 #xE2 #x82 #xAC #xF0 #x9F #x98 #x80)))
(test "start and end" "B" (bytes->string/utf-8 (bytes 65 66 67) #\? 1 2))
(test "the error names only the part decoded" #t
      (string? (bytes->string/utf-8 (bytes #xC0 65) #f 1)))

;; the reader decodes source text the same way: no / from C0 AF
(test "a symbol with an overlong byte pair"
      '(97 65533 65533 98)
      (codes (symbol->string (car (read (open-input-bytes (bytes #x28 #x61 #xC0 #xAF #x62 #x29)))))))
(test "peek-char agrees with read-char"
      '(65533 65533)
      (let ((p (open-input-bytes (bytes #xE0 #x80))))
        (let* ((a (peek-char p)) (b (read-char p)))
          (list (char->integer a) (char->integer b)))))

;; a character literal or string escape must name a Unicode scalar value
;; (racket -e: "bad character constant"), not a surrogate or beyond U+10FFFF
(define (read-failure s)
  (with-handlers ((exn:fail:read? exn-message)) (read (open-input-string s)) 'no-error))
(test "#\\uD800 is not a character" "read: bad character constant `#\\uD800`" (read-failure "#\\uD800"))
(test "#\\xDFFF is not a character" "read: bad character constant `#\\xDFFF`" (read-failure "#\\xDFFF"))
(test "#\\U110000 is not a character" "read: bad character constant `#\\U110000`" (read-failure "#\\U110000"))
(test "#\\U10FFFF is" 1114111 (char->integer (read (open-input-string "#\\U10FFFF"))))
(test "\\uD800 in a string" "read: escape sequence \\uD800 in string is not a character"
      (read-failure "\"\\uD800\""))
(test "\\xD800; in a string" "read: escape sequence \\xD800; in string is not a character"
      (read-failure "\"\\xD800;\""))
(test "\\U00110000 in a string" "read: escape sequence \\U00110000 in string is not a character"
      (read-failure "\"\\U00110000\""))
(test "\\x110000; in a |symbol| is not an escape" "\\x110000;" (symbol->string (read (open-input-string "|\\x110000;|"))))
(test "\\uE000 in a string is" '(57344) (codes (read (open-input-string "\"\\uE000\""))))
