;;; test-r7rs-pairs.scm — R7RS 6.4: mutable pairs, list-set!, circular lists, map over lists of unequal length.
;;; Racket's pairs are immutable, so expected values are the R7RS report's.

(test "set-car!" '(x 2) (let ((p (list 1 2))) (set-car! p 'x) p))
(test "set-cdr!" '(1 . 4) (let ((p (list 1 2))) (set-cdr! p 4) p))
(test "set-car! on a non-pair" '(exception "set-car!: contract violation\n  expected: pair?\n  given: 5")
      (set-car! 5 1))
(test "set-cdr! on a non-pair" '(exception "set-cdr!: contract violation\n  expected: pair?\n  given: '()")
      (set-cdr! '() 1))
(test "list? after set-cdr! makes it improper" '(#t #f)
      (let* ((x (list 'a 'b 'c)) (before (list? x)))
        (set-cdr! (cdr x) 4)
        (list before (list? x))))
(test "list? of a tail after set-cdr! of a marked pair" #f
      (let* ((x (list 1 2 3)) (y (cdr x)))
        (list? x) (list? y)
        (set-cdr! (cddr x) 5)
        (list? y)))
(test "a circular list is not a list" #f (let ((x (list 'a))) (set-cdr! x x) (list? x)))
(test "length of a circular list is an error" 'raised
      (let ((x (list 1 2))) (set-cdr! (cdr x) x) (with-handlers ((exn:fail? (lambda (e) 'raised))) (length x))))
(test "set-cdr! to '() keeps a list" '(#t (1))
      (let ((x (list 1 2))) (list? x) (set-cdr! x '()) (list (list? x) x)))
(test "list-set!" '(0 ("Sue" "Sue") "Anna")
      (let ((lst (list 0 '(2 2 2 2) "Anna"))) (list-set! lst 1 '("Sue" "Sue")) lst))
(test "list-set! out of range" 'raised
      (with-handlers ((exn:fail? (lambda (e) 'raised))) (list-set! (list 1) 3 'x)))
(test "make-list without a fill" 2 (length (make-list 2)))
(test "map stops at the shortest list" '(5 7 9) (map + '(1 2 3) '(4 5 6 7)))
(test "map with three lists of unequal length" '((1 a x)) (map list '(1 2) '(a) '(x y z)))
(test "map over a circular list and a finite one" '(10 200 3000 40 500 6000)
      (let ((ls1 (list 10 100 1000)) (ls2 (list 1 2 3 4 5 6)))
        (set-cdr! (cddr ls1) ls1)
        (map * ls1 ls2)))
(test "for-each over a circular list and a finite one" 9750
      (let ((ls1 (list 10 100 1000)) (ls2 (list 1 2 3 4 5 6)) (count 0))
        (set-cdr! (cddr ls1) ls1)
        (for-each (lambda (x y) (set! count (+ count (* x y)))) ls2 ls1)
        count))
(test "map over two circular lists is an error" 'raised
      (let ((x (list 1))) (set-cdr! x x) (with-handlers ((exn:fail? (lambda (e) 'raised))) (map + x x))))
(test "a cycle is written with a datum label" "#0=(1 . #0#)"
      (let ((x (list 1))) (set-cdr! x x) (let ((o (open-output-string))) (write x o) (get-output-string o))))
