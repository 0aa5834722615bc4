;;; expect.rkt — writes (test ...) forms whose expected values are what Racket gives.
#lang racket
;;; racket expect.rkt lists.in > ../test-lists.scm (after the banner lines). Input forms:
;;; an expression becomes a test; (both def) is evaluated here and copied; (raw form) is copied.
(define ns (make-base-namespace))
(parameterize ([current-namespace ns]) (namespace-require 'racket))
(define in (open-input-file (vector-ref (current-command-line-arguments) 0)))
(define (quotable? v)
  (cond [(or (pair? v) (null? v) (symbol? v) (vector? v) (box? v)) #t]
        [else #f]))
(let loop ()
  (define e (read in))
  (unless (eof-object? e)
    (cond
      [(and (pair? e) (eq? (car e) 'raw)) (write (cadr e)) (newline)]
      [(and (pair? e) (eq? (car e) 'both))
       (parameterize ([current-namespace ns]) (eval (cadr e)))
       (write (cadr e)) (newline)]
      [else
       (define name (format "~s" e))
       (define r (with-handlers ([exn:fail? (lambda (x) (list 'exception (exn-message x)))])
                   (call-with-values (lambda () (parameterize ([current-namespace ns]) (eval e)))
                                     (lambda vs (if (= 1 (length vs)) (list 'value (car vs)) (list 'values vs))))))
       (define expected
         (case (car r)
           [(exception) (list 'quote r)]
           [(value) (let ([v (cadr r)])
                      (cond [(void? v) '(void)]
                            [(quotable? v) (list 'quote v)]
                            [else v]))]
           [(values) (list 'quote (cadr r))]))
       (define expr (if (eq? (car r) 'values) `(call-with-values (lambda () ,e) list) e))
       (printf "(test ~s ~s ~s)\n" name expected expr)])
    (loop)))
