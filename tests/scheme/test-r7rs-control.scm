;;; test-r7rs-control.scm — R7RS 4.2, 5.3, 6.2, 6.11, 6.12, 6.14: syntax Racket rejects,
;;; integer division, error objects, environments and the system interface.
;;; Expected values are the R7RS report's.

(test "define-values with a rest" 10
      (let () (define-values (x y . z) (values 1 2 3 4)) (+ x y (car z) (cadr z))))
(test "define-values with one identifier" '(1 2) (let () (define-values x (values 1 2)) x))
(define-values (dv-a . dv-rest) (values 'a 'b 'c))
(test "top-level define-values with a rest" '(a (b c)) (list dv-a dv-rest))
(test "let*-values with a rest" '(1 (2 3)) (let*-values (((a . b) (values 1 2 3))) (list a b)))

(test "floor/" '(-3 1) (call-with-values (lambda () (floor/ -5 2)) list))
(test "floor/ negative divisor" '(-3 -1) (call-with-values (lambda () (floor/ 5 -2)) list))
(test "truncate/" '(-2 -1) (call-with-values (lambda () (truncate/ -5 2)) list))
(test "truncate/ inexact" '(2.0 -1.0) (call-with-values (lambda () (truncate/ -5.0 -2)) list))
(test "floor-quotient and floor-remainder" '(-3 1) (list (floor-quotient -5 2) (floor-remainder -5 2)))
(test "exact-integer-sqrt" '(4 1) (call-with-values (lambda () (exact-integer-sqrt 17)) list))
(test "exact-integer-sqrt of a bignum" '(1630477228166597776 1772969445592542976)
      (call-with-values (lambda () (exact-integer-sqrt (expt 2 121))) list))
(test "exact-integer-sqrt of a negative" 'raised
      (with-handlers ((exn:fail? (lambda (e) 'raised))) (exact-integer-sqrt -1)))
(test "rationalize" '(1/3 #t) (list (rationalize (inexact->exact .3) 1/10)
                                    (< (abs (- (rationalize .3 1/10) 0.3333333333333333)) 1e-12)))
(test "finite?" '(#t #f #f) (list (finite? 3) (finite? +inf.0) (finite? +nan.0)))

(test "error-object-message and irritants" '("BOOM!" (1 2 3))
      (guard (e (#t (list (error-object-message e) (error-object-irritants e)))) (error "BOOM!" 1 2 3)))
(test "exn-message of (error msg irritant ...) stays Racket's" "BOOM! 1 \"two\""
      (with-handlers ((exn? exn-message)) (error "BOOM!" 1 "two")))
(test "error-object? of a raised non-exn" #f (guard (e (#t (error-object? e))) (raise 'sym)))
(test "file-error?" '(#t #f)
      (list (guard (e (#t (file-error? e))) (open-input-file " no such file "))
            (guard (e (#t (file-error? e))) (error "BOOM!"))))
(test "read-error?" #t (guard (e (#t (read-error? e))) (read (open-input-string ")"))))
(test "raise-continuable" 65
      (with-exception-handler (lambda (c) 42) (lambda () (+ (raise-continuable "oops") 23))))

(test "eval in an environment" 1024 (eval '(expt 2 10) (environment '(scheme base))))
(test "eval in null-environment" 20 ((eval '(lambda (f x) (f x x)) (null-environment 5)) + 10))
(test "scheme-report-environment" 21 (eval '(* 7 3) (scheme-report-environment 5)))

(test "features" #t (and (memq 'r7rs (features)) #t))
(test "command-line is a list of strings" #t (andmap string? (command-line)))
(test "get-environment-variables" #t
      (andmap (lambda (p) (and (string? (car p)) (string? (cdr p)))) (get-environment-variables)))
(test "get-environment-variable" #t (string? (get-environment-variable "PATH")))
(test "current-second is inexact" #t (inexact? (current-second)))
(test "jiffies are exact" '(#t #t) (list (exact? (current-jiffy)) (exact? (jiffies-per-second))))
(test "delete-file of a missing file is a file error" #t
      (guard (e (#t (file-error? e))) (delete-file " no such file ")))

(test "write-shared labels shared structure" "(#0=(1 2 3) #0#)"
      (let ((o (open-output-string)) (x (list 1 2 3))) (write-shared (list x x) o) (get-output-string o)))
(test "write-simple does not" "((1 2 3) (1 2 3))"
      (let ((o (open-output-string)) (x (list 1 2 3))) (write-simple (list x x) o) (get-output-string o)))
(test "input-port-open?" '(#t #f)
      (let* ((p (open-input-string "abc")) (before (input-port-open? p))) (close-port p) (list before (input-port-open? p))))
(test "output-port-open? after close-port" #f
      (let ((p (open-output-string))) (close-port p) (output-port-open? p)))
(test "flush-output-port on a string port" "" (let ((p (open-output-string))) (flush-output-port p) (get-output-string p)))
(test "eof-object" #t (eof-object? (eof-object)))
(test "call-with-port closes the port" '(3 #f)
      (let* ((p (open-input-string "abc")) (n (call-with-port p (lambda (q) (string-length (read-line q))))))
        (list n (input-port-open? p))))
