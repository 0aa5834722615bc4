;;; strings.scm — building, searching and converting strings.
(define (make-word i) (string-append "w" (number->string i)))
(define (bench)
  (let loop ((i 0) (total 0))
    (if (= i 200000)
        total
        (let* ((w (make-word i))
               (s (string-append w "-" (symbol->string (string->symbol w)) "-" w))
               (n (string-length s)))
          (loop (+ i 1) (+ total n (if (string=? (substring s 0 1) "w") 1 0)))))))
