;;; prelude.scm — control in Scheme: raise, handlers, dynamic-wind, call/cc, parameterize.
;;;
;;; The VM keeps two registers per thread: the list of exception handlers
;;; (%handlers, innermost first) and the list of dynamic-wind frames
;;; (%winders, innermost first, each (before . after)). Everything here is
;;; built on those, %call/cc (which copies the stack) and %apply-values.

(define (call-with-values producer consumer)
  (%apply-values consumer (producer)))

;; --- dynamic-wind and continuations ---------------------------------------

(define (dynamic-wind before thunk after)
  (before)
  (%set-winders! (cons (cons before after) (%winders)))
  (%apply-values
   (lambda results
     (%set-winders! (cdr (%winders)))
     (after)
     (apply values results))
   (thunk)))

(define (%common-tail a b)
  (let ((la (length a)) (lb (length b)))
    (let loop ((a (if (> la lb) (list-tail a (- la lb)) a))
               (b (if (> lb la) (list-tail b (- lb la)) b)))
      (if (eq? a b) a (loop (cdr a) (cdr b))))))

;; Run the after thunks from the current winders up to the common part
;; with `to`, then the before thunks down to `to`.
(define (%travel-to to)
  (let* ((from (%winders)) (common (%common-tail from to)))
    (let unwind ((l from))
      (unless (eq? l common)
        (%set-winders! (cdr l))
        ((cdar l))
        (unwind (cdr l))))
    (let rewind ((l to))
      (unless (eq? l common)
        (rewind (cdr l))
        ((caar l))
        (%set-winders! l)))))

(define (call-with-current-continuation f)
  (%call/cc
   (lambda (k)
     (let ((saved-winders (%winders)) (saved-handlers (%handlers)))
       ;; A continuation that cannot be reached (a barrier) raises its
       ;; error here, under the handlers and winders of the caller.
       (f (lambda vals
            (when (%continuation-reachable? k)
              (%travel-to saved-winders)
              (%set-handlers! saved-handlers))
            (apply k vals)))))))
(define call/cc call-with-current-continuation)
(define call-with-escape-continuation call-with-current-continuation)
(define call/ec call-with-current-continuation)

(define-syntax let/ec
  (syntax-rules ()
    ((_ k body ...) (call/ec (lambda (k) body ...)))))
(define-syntax let/cc
  (syntax-rules ()
    ((_ k body ...) (call/cc (lambda (k) body ...)))))

;; --- raising and handling ---------------------------------------------------

;; Called by the VM for errors raised by primitives, and by user code. The
;; handler runs with the outer handlers installed.
(define (raise v [continuable? #f])
  (let ((hs (%handlers)))
    (if (null? hs)
        (%uncaught v)
        (begin
          (%set-handlers! (cdr hs))
          (let ((r ((car hs) v)))
            (%set-handlers! hs)
            (if continuable?
                r
                (%uncaught v)))))))
(%set-raise-procedure! raise)

(define (raise-continuable v) (raise v #t))

(define (with-exception-handler handler thunk)
  (let ((outer (%handlers)))
    (dynamic-wind
     (lambda () (%set-handlers! (cons handler outer)))
     thunk
     (lambda () (%set-handlers! outer)))))
(define call-with-exception-handler
  (lambda (handler thunk) (with-exception-handler handler thunk)))

;; (with-handlers ([pred handler] ...) body ...): the first clause whose
;; predicate accepts the raised value handles it, after escaping to the
;; with-handlers expression.
(define (%with-handlers clauses thunk)
  ((call/ec
    (lambda (k)
      (with-exception-handler
       (lambda (e)
         (let loop ((cs clauses))
           (cond ((null? cs) (raise e #t))
                 (((caar cs) e) (k (lambda () ((cdar cs) e))))
                 (else (loop (cdr cs))))))
       (lambda ()
         (%apply-values (lambda vs (lambda () (apply values vs))) (thunk))))))))

(define-syntax with-handlers
  (syntax-rules ()
    ((_ ((pred handler) ...) body ...)
     (%with-handlers (list (cons pred handler) ...) (lambda () body ...)))))
(define-syntax with-handlers*
  (syntax-rules ()
    ((_ ((pred handler) ...) body ...)
     (%with-handlers (list (cons pred handler) ...) (lambda () body ...)))))

;; R7RS guard: clauses are tried after escaping to the guard; with no match
;; the value is raised again from there.
(define (%guard handler thunk)
  ((call/ec
    (lambda (k)
      (with-exception-handler
       (lambda (e) (k (lambda () (handler e))))
       (lambda ()
         (%apply-values (lambda vs (lambda () (apply values vs))) (thunk))))))))

(define-syntax guard
  (syntax-rules (else)
    ((_ (var clause ... (else e ...)) body ...)
     (%guard (lambda (var) (cond clause ... (else e ...))) (lambda () body ...)))
    ((_ (var clause ...) body ...)
     (%guard (lambda (var) (cond clause ... (else (raise-continuable var)))) (lambda () body ...)))))


;; --- parameters ---------------------------------------------------------------

(define (%parameterize params vals thunk)
  (for-each (lambda (p)
              (unless (parameter? p) (raise-argument-error 'extend-parameterization "parameter?" p)))
            params)
  (let ((news (map (lambda (p v)
                     (let ((g (%parameter-guard p))) (if g (g v) v)))
                   params vals))
        (olds #f))
    ;; the values are converted once, above; they are stored as they are
    (dynamic-wind
     (lambda ()
       (set! olds (map (lambda (p) (p)) params))
       (for-each %parameter-set-raw! params news))
     thunk
     (lambda ()
       (set! news (map (lambda (p) (p)) params))
       (for-each %parameter-set-raw! params olds)))))

(define-syntax parameterize
  (syntax-rules ()
    ((_ () body ...) (let () body ...))
    ((_ ((p v) ...) body ...)
     (%parameterize (list p ...) (list v ...) (lambda () body ...)))))

;; --- small derived forms --------------------------------------------------------

(define-syntax time
  (syntax-rules ()
    ((_ e ...) (%time-thunk (lambda () e ...)))))

(define-syntax receive
  (syntax-rules ()
    ((_ formals expr body ...)
     (call-with-values (lambda () expr) (lambda formals body ...)))))

(define-syntax assert
  (syntax-rules ()
    ((_ e) (unless e (error 'assert "assertion failed: ~s" 'e)))))
