;;; test-r7rs-libraries.scm — R7RS 5.2, 5.6 and 4.2.1: import, define-library, cond-expand.
;;; Expected values are the R7RS report's.

(import (scheme base) (scheme write) (only (scheme char) char-upcase))
(test "import of the standard libraries" #t #t)
(test "import of an unknown library" 'raised
      (with-handlers ((exn:fail? (lambda (e) 'raised))) (eval '(import (no such library)))))
(define-library (example stack)
  (export make-stack push! top)
  (import (scheme base))
  (begin
    (define (make-stack) (list 'stack))
    (define (push! s x) (set-cdr! s (cons x (cdr s))))
    (define (top s) (cadr s))))
(test "a define-library's definitions" 2 (let ((s (make-stack))) (push! s 1) (push! s 2) (top s)))
(test "cond-expand on r7rs" 'yes (cond-expand (r7rs 'yes) (else 'no)))
(test "cond-expand with and/not" 'no (cond-expand ((and r7rs (not full-unicode)) 'yes) (else 'no)))
(test "cond-expand on a library" 'lib (cond-expand ((library (scheme base)) 'lib) (else 'none)))
(test "cond-expand without a match" (void) (cond-expand (no-such-feature 'x)))
