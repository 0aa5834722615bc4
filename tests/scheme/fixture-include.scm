;;; fixture-include.scm — definitions included by test-forms.scm (include at top level).
(define included-value 41)
(define-syntax included-macro (syntax-rules () ((_ x) (+ x 1))))
(define (included-proc) (included-macro included-value))
