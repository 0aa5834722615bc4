;;; structs.scm — run-time helpers of the struct forms (see runtime/structs.cpp).

;; The procedure of a struct type whose prop:procedure is a field index k
;; (among the type's own fields): it applies what that field holds.
(define (%struct-field-caller super k)
  (let ((i (+ k (if super (%struct-type-field-count super) 0))))
    (lambda (self . args) (apply (%struct-ref self i) args))))

;; Continuation marks are not kept: (current-continuation-marks) is an empty
;; mark set, so that (raise (make-exn:fail message (current-continuation-marks)))
;; works as in Racket.
(struct continuation-mark-set ())
(define %empty-continuation-marks (continuation-mark-set))
(define (current-continuation-marks . prompt-tag) %empty-continuation-marks)
