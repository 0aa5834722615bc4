;;; deriv.scm — symbolic differentiation: short-lived lists, map, quoted symbols.
(define (derivative e)
  (cond ((number? e) 0)
        ((symbol? e) (if (eq? e 'x) 1 0))
        ((eq? (car e) '+) (cons '+ (map derivative (cdr e))))
        ((eq? (car e) '-) (cons '- (map derivative (cdr e))))
        ((eq? (car e) '*)
         ;; d(u v ...) = (u v ...) * (+ du/u dv/v ...)
         (list '* e (cons '+ (map (lambda (u) (list '/ (derivative u) u)) (cdr e)))))
        ((eq? (car e) '/)
         (let ((u (cadr e)) (v (caddr e)))
           (list '- (list '/ (derivative u) v)
                 (list '/ u (list '* v v (derivative v))))))
        (else (error "derivative: unknown operator" (car e)))))

(define polynomial '(+ (* 3 x x) (* a x x) (* b x) 5))

;; 200000 derivatives of the polynomial
(define (bench)
  (let repeat ((i 0) (last #f))
    (if (= i 200000) (length last) (repeat (+ i 1) (derivative polynomial)))))
