;;; libraries.scm — R7RS libraries and features: import, define-library, cond-expand.
;;;
;;; Every standard library, (scheme base) to (scheme r5rs), and the
;;; racket/... collections the book uses are already in the one global
;;; environment, so importing them does nothing. A define-library's body
;;; is evaluated at top level; its exports are all of its definitions.

(define %known-library-heads '(scheme srfi racket ergo only except prefix rename))

(define (%check-import-set spec)
  (unless (or (symbol? spec) (and (pair? spec) (memq (car spec) %known-library-heads)))
    (raise-syntax-error 'import "unknown library" spec)))

(define-macro (import . specs)
  (for-each %check-import-set specs)
  '(void))

(define-syntax define-library
  (syntax-rules ()
    ((_ name decl ...) (%library-declarations decl ...))))

(define-syntax %library-declarations
  (syntax-rules (export import begin include include-ci include-library-declarations cond-expand)
    ((_) (void))
    ((_ (export . specs) more ...) (%library-declarations more ...))
    ((_ (import . specs) more ...) (begin (import . specs) (%library-declarations more ...)))
    ((_ (begin body ...) more ...) (begin body ... (%library-declarations more ...)))
    ((_ (include file ...) more ...) (begin (include file ...) (%library-declarations more ...)))
    ((_ (include-ci file ...) more ...) (begin (include file ...) (%library-declarations more ...)))
    ((_ (cond-expand clause ...) more ...)
     (begin (cond-expand clause ...) (%library-declarations more ...)))))

;; (cond-expand (requirement body ...) ... [(else body ...)])
(define (%feature-requirement? r)
  (cond ((symbol? r) (and (memq r (features)) #t))
        ((and (pair? r) (eq? (car r) 'and)) (andmap %feature-requirement? (cdr r)))
        ((and (pair? r) (eq? (car r) 'or)) (ormap %feature-requirement? (cdr r)))
        ((and (pair? r) (eq? (car r) 'not)) (not (%feature-requirement? (cadr r))))
        ((and (pair? r) (eq? (car r) 'library)) (and (pair? (cadr r)) (memq (car (cadr r)) %known-library-heads) #t))
        (else #f)))

(define-macro (cond-expand . clauses)
  (let loop ((cs clauses))
    (cond ((null? cs) '(void))
          ((or (eq? (caar cs) 'else) (%feature-requirement? (caar cs))) (cons 'begin (cdar cs)))
          (else (loop (cdr cs))))))
