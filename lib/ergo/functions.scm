;;; functions.scm — racket/function: thunk, curry, compose, const, negate, conjoin, identity, void?.

(define-syntax thunk
  (syntax-rules () ((_ body ...) (lambda () body ...))))
(define-syntax thunk*
  (syntax-rules () ((_ body ...) (lambda ignored body ...))))

(define (identity x) x)
(define (const v) (lambda args v))
(define (void? v) (eq? v (void)))

(define (%check-function-argument who f) (unless (procedure? f) (raise-argument-error who "procedure?" f)))

(define (negate f)
  (%check-function-argument 'negate f)
  (lambda args (not (apply f args))))
(define (conjoin . fs)
  (for-each (lambda (f) (%check-function-argument 'conjoin f)) fs)
  (lambda args (let loop ((fs fs) (last #t))
                 (if (null? fs) last
                     (let ((r (apply (car fs) args))) (and r (loop (cdr fs) r)))))))
(define (disjoin . fs)
  (for-each (lambda (f) (%check-function-argument 'disjoin f)) fs)
  (lambda args (let loop ((fs fs))
                 (and (pair? fs) (or (apply (car fs) args) (loop (cdr fs)))))))

;; (compose f g h) = (lambda args (f (g (apply h args)))), passing multiple values along.
(define (compose . fs)
  (for-each (lambda (f) (%check-function-argument 'compose f)) fs)
  (cond ((null? fs) values)
        ((null? (cdr fs)) (car fs))
        (else (let ((f (car fs)) (g (apply compose (cdr fs))))
                (lambda args (call-with-values (lambda () (apply g args)) f))))))
(define (compose1 . fs)
  (for-each (lambda (f) (%check-function-argument 'compose1 f)) fs)
  (cond ((null? fs) identity)
        ((null? (cdr fs)) (car fs))
        (else (let ((f (car fs)) (g (apply compose1 (cdr fs))))
                (lambda args (f (apply g args)))))))

;; (curry f a ...) collects arguments: f is called once it has as many as it
;; can take at most (for a fixed maximum), or on any later application whose
;; arguments it accepts (when it takes any number).
(define (%max-arity f)
  (define (at-least? a) (and (pair? a) (eq? (car a) 'arity-at-least)))
  (let ((a (procedure-arity f)))
    (cond ((exact-integer? a) a)
          ((at-least? a) #f)
          ((ormap at-least? a) #f)
          (else (apply max a)))))
(define (%curry who f left? args)
  (%check-function-argument who f)
  (let ((most (%max-arity f)))
    (define (go collected)
      (lambda more
        (let* ((all (if left? (append collected more) (append more collected))) (n (length all)))
          (cond ((and most (>= n most)) (apply f all))
                ((and (procedure-arity-includes? f n) (or (not most) (null? more)) (or most (pair? more)))
                 (apply f all))
                (else (go all))))))
    (if (and most (pair? args) (>= (length args) most))
        (apply f args)
        (go args))))
(define (curry f . args) (%curry 'curry f #t args))
(define (curryr f . args) (%curry 'curryr f #f args))
