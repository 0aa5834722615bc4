;;; ports.scm — port procedures built on the primitives: with-output-to-string, call-with-*-file, file->string...
;;;
;;; Redirection works by parameterizing current-output-port and
;;; current-input-port, so output inside the thunk follows the parameter and
;;; an escape (an exception, a continuation) restores the previous port.
;;; As in Racket, the call-with-*-file and with-*-file procedures close the
;;; file port when the procedure returns normally; an escape leaves it to be
;;; flushed when the process exits.

(define (%check-thunk who f)
  (unless (and (procedure? f) (procedure-arity-includes? f 0))
    (raise-argument-error who "(-> any)" f)))
(define (%check-port-proc who f in?)
  (unless (and (procedure? f) (procedure-arity-includes? f 1))
    (raise-argument-error who (if in? "(input-port? . -> . any)" "(output-port? . -> . any)") f)))

;; --- strings ---------------------------------------------------------------

(define (with-output-to-string thunk)
  (%check-thunk 'with-output-to-string thunk)
  (let ((port (open-output-string)))
    (parameterize ((current-output-port port)) (thunk))
    (get-output-string port)))

(define (call-with-output-string proc)
  (%check-port-proc 'call-with-output-string proc #f)
  (let ((port (open-output-string)))
    (proc port)
    (get-output-string port)))

(define (with-input-from-string str thunk)
  (unless (string? str) (raise-argument-error 'with-input-from-string "string?" 0 str thunk))
  (%check-thunk 'with-input-from-string thunk)
  (parameterize ((current-input-port (open-input-string str))) (thunk)))

(define (call-with-input-string str proc)
  (unless (string? str) (raise-argument-error 'call-with-input-string "string?" 0 str proc))
  (%check-port-proc 'call-with-input-string proc #t)
  (proc (open-input-string str)))

;; --- files -------------------------------------------------------------------

(define (%call-closing port proc)
  (call-with-values (lambda () (proc port))
    (lambda results
      (if (input-port? port) (close-input-port port) (close-output-port port))
      (apply values results))))

(define (call-with-output-file path proc #:exists [exists 'error] #:mode [mode 'binary])
  (%check-port-proc 'call-with-output-file proc #f)
  (%call-closing (%open-output-file path exists mode) proc))

(define (call-with-input-file path proc #:mode [mode 'binary])
  (%check-port-proc 'call-with-input-file proc #t)
  (%call-closing (%open-input-file path mode) proc))

(define (with-output-to-file path thunk #:exists [exists 'error] #:mode [mode 'binary])
  (%check-thunk 'with-output-to-file thunk)
  (%call-closing (%open-output-file path exists mode)
                 (lambda (port) (parameterize ((current-output-port port)) (thunk)))))

(define (with-input-from-file path thunk #:mode [mode 'binary])
  (%check-thunk 'with-input-from-file thunk)
  (%call-closing (%open-input-file path mode)
                 (lambda (port) (parameterize ((current-input-port port)) (thunk)))))

(define (port->list [reader read] [in (current-input-port)] #:close? [close? #f])
  (unless (and (procedure? reader) (procedure-arity-includes? reader 1))
    (raise-argument-error 'port->list "(procedure-arity-includes/c 1)" reader))
  (let loop ((acc '()))
    (let ((x (reader in)))
      (if (eof-object? x)
          (begin (when close? (close-input-port in)) (reverse acc))
          (loop (cons x acc))))))

(define (file->string path #:mode [mode 'binary])
  (call-with-input-file path port->string #:mode mode))

(define (file->lines path #:line-mode [line-mode 'any] #:mode [mode 'binary])
  (call-with-input-file path (lambda (in) (port->lines in #:line-mode line-mode)) #:mode mode))

(define (file->list path [reader read] #:mode [mode 'binary])
  (call-with-input-file path (lambda (in) (port->list reader in)) #:mode mode))

(define (display-to-file v path #:exists [exists 'error] #:mode [mode 'binary])
  (call-with-output-file path (lambda (out) (display v out)) #:exists exists #:mode mode))

(define (write-to-file v path #:exists [exists 'error] #:mode [mode 'binary])
  (call-with-output-file path (lambda (out) (write v out)) #:exists exists #:mode mode))

(define (display-lines-to-file lst path #:separator [sep "\n"] #:exists [exists 'error] #:mode [mode 'binary])
  (call-with-output-file path
    (lambda (out) (for-each (lambda (v) (display v out) (display sep out)) lst))
    #:exists exists #:mode mode))

(define (display-lines lst [out (current-output-port)] #:separator [sep "\n"])
  (for-each (lambda (v) (display v out) (display sep out)) lst))
