;;; match.scm — racket/match: match, match*, match-lambda, match-let, match-define.
;;;
;;; A pattern is compiled into nested tests (%match-compile): each test gets
;;; the expression to evaluate on success (in the scope of the variables the
;;; pattern binds) and a failure expression, always a call of a thunk, so it
;;; may be copied freely. Supported patterns: _, identifiers, literals,
;;; 'datum, (list p ...) and (list p ... q ...) with one ellipsis, (list* p ...
;;; tail), (cons p q), (vector p ...), (? pred p ...), (and p ...), (or p ...),
;;; (not p), (app f p), (== v), quasi-patterns `(a ,p ...), and (struct-id p
;;; ...) for structs with printed fields.

(define (%match-literal? p)
  (or (number? p) (string? p) (char? p) (boolean? p) (keyword? p) (null? p) (bytes? p)))

(define (%match-ellipsis? p) (and (symbol? p) (memq p '(... ___))))

;; The variables a pattern binds, in order.
(define (%match-vars p)
  (cond ((and (symbol? p) (not (eq? p '_)) (not (%match-ellipsis? p))) (list p))
        ((and (pair? p) (memq (car p) '(list list* cons vector and app)))
         (apply append (map %match-vars (if (eq? (car p) 'app) (cddr p) (cdr p)))))
        ((and (pair? p) (eq? (car p) '?)) (apply append (map %match-vars (cddr p))))
        ((and (pair? p) (eq? (car p) 'or)) (if (null? (cdr p)) '() (%match-vars (cadr p))))
        ((and (pair? p) (memq (car p) '(quote not ==))) '())
        ((and (pair? p) (eq? (car p) 'quasiquote)) (%match-vars (%match-quasi (cadr p))))
        ((pair? p) (apply append (map %match-vars (cdr p))))
        (else '())))

;; `qp as an ordinary pattern
(define (%match-quasi q)
  (cond ((and (pair? q) (eq? (car q) 'unquote)) (cadr q))
        ((pair? q)
         (if (and (pair? (cdr q)) (%match-ellipsis? (cadr q)))
             (list 'list (%match-quasi (car q)) (cadr q))
             (list 'cons (%match-quasi (car q)) (%match-quasi (cdr q)))))
        ((vector? q) (cons 'vector (map %match-quasi (vector->list q))))
        ((symbol? q) (list 'quote q))
        (else q)))

;; Split the elements of a list pattern around its ellipsis:
;; (before repeated after), or #f when there is none.
(define (%match-split-ellipsis ps)
  (let loop ((ps ps) (before '()))
    (cond ((null? ps) #f)
          ((and (pair? (cdr ps)) (%match-ellipsis? (cadr ps)))
           (list (reverse before) (car ps) (cddr ps)))
          (else (loop (cdr ps) (cons (car ps) before))))))

(define (%match-list ps v sk fk)
  (let ((split (%match-split-ellipsis ps)))
    (if split
        (let ((before (car split)) (rep (cadr split)) (after (caddr split))
              (rest (gensym 'rest)) (mid (gensym 'mid)) (tail (gensym 'tail)) (rows (gensym 'rows)) (e (gensym 'e)))
          (let ((vars (%match-vars rep)))
            ;; before: matched one by one; then the list splits into the
            ;; repeated part and the last (length after) elements
            (%match-list-prefix before v
              (lambda (rest-expr)
                `(let ((,rest ,rest-expr))
                   (let ((,mid (%match-split-tail ,rest ,(length after))))
                     (if ,mid
                         (let ((,rows (%match-each (lambda (,e) ,(%match-compile rep e `(list ,@vars) '#f))
                                                  (car ,mid))))
                           (if ,rows
                               (apply (lambda ,vars
                                        ,(%match-list after `(cdr ,mid) sk fk))
                                      (%match-columns ,rows ,(length vars)))
                               ,fk))
                         ,fk))))
              fk)))
        (%match-compile (let build ((ps ps)) (if (null? ps) ''() (list 'cons (car ps) (build (cdr ps))))) v sk fk))))

;; Match the patterns ps against the first elements of v, then call
;; (k rest-expression) for the code that goes on with the rest.
(define (%match-list-prefix ps v k fk)
  (if (null? ps)
      (k v)
      (let ((x (gensym 'x)) (d (gensym 'd)))
        `(if (pair? ,v)
             (let ((,x (car ,v)) (,d (cdr ,v)))
               ,(%match-compile (car ps) x (%match-list-prefix (cdr ps) d k fk) fk))
             ,fk))))

(define (%match-compile p v sk fk)
  (cond
    ((eq? p '_) sk)
    ((and (symbol? p) (not (%match-ellipsis? p))) `(let ((,p ,v)) ,sk))
    ((%match-literal? p) `(if (equal? ,v ',p) ,sk ,fk))
    ((not (pair? p)) (raise-syntax-error 'match "unsupported pattern" p))
    ((eq? (car p) 'quote) `(if (equal? ,v ',(cadr p)) ,sk ,fk))
    ((eq? (car p) 'quasiquote) (%match-compile (%match-quasi (cadr p)) v sk fk))
    ((eq? (car p) '==) `(if (equal? ,v ,(cadr p)) ,sk ,fk))
    ((eq? (car p) 'cons)
     (let ((a (gensym 'a)) (d (gensym 'd)))
       `(if (pair? ,v)
            (let ((,a (car ,v)) (,d (cdr ,v)))
              ,(%match-compile (cadr p) a (%match-compile (caddr p) d sk fk) fk))
            ,fk)))
    ((eq? (car p) 'list) (%match-list (cdr p) v sk fk))
    ((eq? (car p) 'list*)
     (%match-compile (let build ((ps (cdr p))) (if (null? (cdr ps)) (car ps) (list 'cons (car ps) (build (cdr ps)))))
                     v sk fk))
    ((eq? (car p) 'vector)
     (let ((l (gensym 'l)))
       `(if (vector? ,v) (let ((,l (vector->list ,v))) ,(%match-list (cdr p) l sk fk)) ,fk)))
    ((eq? (car p) '?)
     `(if (,(cadr p) ,v) ,(%match-compile (cons 'and (cddr p)) v sk fk) ,fk))
    ((eq? (car p) 'and)
     (if (null? (cdr p)) sk (%match-compile (cadr p) v (%match-compile (cons 'and (cddr p)) v sk fk) fk)))
    ((eq? (car p) 'or)
     (if (null? (cdr p))
         fk
         (let ((vars (%match-vars (cadr p))) (succ (gensym 'succ)) (next (gensym 'next)))
           `(let ((,succ (lambda ,vars ,sk))
                  (,next (lambda () ,(%match-compile (cons 'or (cddr p)) v (cons succ vars) fk))))
              ,(%match-compile (cadr p) v (cons succ vars) (list next))))))
    ((eq? (car p) 'not) (%match-compile (cadr p) v fk sk))
    ((eq? (car p) 'app)
     (let ((r (gensym 'r)))
       `(let ((,r (,(cadr p) ,v))) ,(%match-compile (cons 'and (cddr p)) r sk fk))))
    ((symbol? (car p))
     ;; (struct-id p ...): the struct's predicate, then its fields in order
     (let ((fields (gensym 'fields)))
       `(if (,(string->symbol (string-append (symbol->string (car p)) "?")) ,v)
            (let ((,fields (cdr (vector->list (struct->vector ,v)))))
              ,(%match-list (cdr p) fields sk fk))
            ,fk)))
    (else (raise-syntax-error 'match "unsupported pattern" p))))

;; Runtime helpers of the compiled patterns.
(define (%match-split-tail l n)
  (and (list? l) (>= (length l) n)
       (let ((k (- (length l) n))) (cons (take l k) (drop l k)))))
(define (%match-each f l)
  (let loop ((l l) (acc '()))
    (if (null? l)
        (reverse acc)
        (let ((r (f (car l)))) (and r (loop (cdr l) (cons r acc)))))))
(define (%match-columns rows n)
  (if (null? rows) (make-list n '()) (apply map list rows)))
(define (%match-failure v) (error 'match "no matching clause for ~e" v))

;; The clauses of a match on the expression v, innermost failure last.
(define (%match-clauses v clauses)
  (let loop ((cs (reverse clauses)) (fail `(lambda () (%match-failure ,v))))
    (if (null? cs)
        `(,fail)
        (let* ((c (car cs)) (pat (car c)) (body (cdr c)) (f (gensym 'fail))
               (sk (if (and (pair? body) (eq? (car body) '#:when))
                       `(if ,(cadr body) (let () ,@(cddr body)) (,f))
                       `(let () ,@body))))
          (loop (cdr cs) `(lambda () (let ((,f ,fail)) ,(%match-compile pat v sk (list f)))))))))

(define-macro (match e . clauses)
  (let ((v (gensym 'v)))
    `(let ((,v ,e)) ,(%match-clauses v clauses))))

(define-macro (match* es . clauses)
  (let ((vs (map (lambda (e) (gensym 'v)) es)))
    `(let ,(map list vs es)
       (match (list ,@vs) ,@(map (lambda (c) (cons (cons 'list (car c)) (cdr c))) clauses)))))

(define-macro (match-lambda . clauses)
  (let ((x (gensym 'x))) `(lambda (,x) (match ,x ,@clauses))))
(define-macro (match-lambda* . clauses)
  (let ((xs (gensym 'xs))) `(lambda ,xs (match ,xs ,@(map (lambda (c) (cons (car c) (cdr c))) clauses)))))

(define-macro (match-let bindings . body)
  `(match* ,(map cadr bindings) (,(map car bindings) (let () ,@body))))
(define-macro (match-let* bindings . body)
  (if (null? bindings)
      `(let () ,@body)
      `(match-let (,(car bindings)) (match-let* ,(cdr bindings) ,@body))))

(define-macro (match-define pat e)
  (let ((vars (%match-vars pat)) (v (gensym 'v)))
    `(define-values ,vars
       (let ((,v ,e)) ,(%match-clauses v (list (list pat `(values ,@vars))))))))
