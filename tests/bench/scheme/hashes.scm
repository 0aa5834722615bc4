;;; hashes.scm — a mutable hash table keyed by symbols and by integers.
(define (bench)
  (let ((h (make-hash)) (syms (let loop ((i 0) (l '())) (if (= i 1000) l (loop (+ i 1) (cons (string->symbol (string-append "k" (number->string i))) l))))))
    (let loop ((i 0))
      (when (< i 200)
        (for-each (lambda (s) (hash-set! h s (+ 1 (hash-ref h s 0)))) syms)
        (let inner ((j 0)) (when (< j 1000) (hash-set! h j (* j i)) (inner (+ j 1))))
        (loop (+ i 1))))
    (+ (hash-ref h (car syms) 0) (hash-ref h 999 0))))
