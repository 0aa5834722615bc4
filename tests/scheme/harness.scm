;;; harness.scm — a tiny test macro for the Scheme-level tests.
;;; (test name expected expr) compares with equal?; (test-error name expr)
;;; expects an exception. (test-summary) exits nonzero when a test failed.

(define test-passed 0)
(define test-failed 0)

(define (test-report name ok expected actual)
  (if ok
      (set! test-passed (+ test-passed 1))
      (begin
        (set! test-failed (+ test-failed 1))
        (printf "FAIL ~a\n  expected: ~s\n  actual:   ~s\n" name expected actual))))

(define-syntax test
  (syntax-rules ()
    ((_ name expected expr)
     (let ((e expected)
           (a (with-handlers ((exn? (lambda (x) (list 'exception (exn-message x))))) expr)))
       (test-report name (equal? e a) e a)))))

(define-syntax test-error
  (syntax-rules ()
    ((_ name expr)
     (let ((a (with-handlers ((exn? (lambda (x) 'raised))) expr 'returned)))
       (test-report name (eq? a 'raised) 'raised a)))))

(define (test-summary)
  (printf "~a passed, ~a failed\n" test-passed test-failed)
  (exit (if (= test-failed 0) 0 1)))
