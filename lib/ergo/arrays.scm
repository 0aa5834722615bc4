;;; arrays.scm — the book's arrays (System/arrays.scm): nested vectors indexed by lists of indices.
;;;
;;; An array of dimensions (d1 d2 ... dn) is a vector of d1 arrays of
;;; dimensions (d2 ... dn); a one-dimensional array is a vector. The
;;; functional updates (array-set, array-set*) copy only the vectors on the
;;; paths to the changed elements and share everything else.

(define (%check-dims who dims)
  (unless (and (list? dims) (andmap %index? dims))
    (raise-argument-error who "(listof exact-nonnegative-integer?)" dims)))

;; (make-array dims [init]): every element is init
(define (make-array dims [init #f])
  (%check-dims 'make-array dims)
  (let build ((dims dims))
    (if (null? (cdr dims))
        (make-vector (car dims) init)
        (let ((v (make-vector (car dims) #f)))
          (let loop ((i 0))
            (when (< i (car dims))
              (vector-set! v i (build (cdr dims)))
              (loop (+ i 1))))
          v))))

;; (build-array dims fn): element (i1 ... in) is (fn i1 ... in), computed
;; in row-major order
(define (build-array dims fn)
  (%check-dims 'build-array dims)
  (unless (procedure? fn) (raise-argument-error 'build-array "procedure?" 1 dims fn))
  (let build ((dims dims) (prefix '()))
    (let ((v (make-vector (car dims) #f)))
      (let loop ((i 0))
        (when (< i (car dims))
          (vector-set! v i (if (null? (cdr dims))
                               (apply fn (reverse (cons i prefix)))
                               (build (cdr dims) (cons i prefix))))
          (loop (+ i 1))))
      v)))

(define (array-ref a indices)
  (let loop ((a a) (l indices))
    (if (null? l) a (loop (vector-ref a (car l)) (cdr l)))))
;; The compiler turns (array-ref a (list i ...)) into (%array-ref/k a i ...)
;; (src/front/analyzer.cpp), which builds no index list; while array-ref
;; and list are still these procedures it is their composition.
(define %array-ref-of-library array-ref)
(define %list-of-library list)
(define (%array-ref/1 a i)
  (if (and (eq? array-ref %array-ref-of-library) (eq? list %list-of-library))
      (vector-ref a i)
      (array-ref a (list i))))
(define (%array-ref/2 a i j)
  (if (and (eq? array-ref %array-ref-of-library) (eq? list %list-of-library))
      (vector-ref (vector-ref a i) j)
      (array-ref a (list i j))))
(define (%array-ref/3 a i j k)
  (if (and (eq? array-ref %array-ref-of-library) (eq? list %list-of-library))
      (vector-ref (vector-ref (vector-ref a i) j) k)
      (array-ref a (list i j k))))

(define (array-set! a indices x)
  (let loop ((a a) (l indices))
    (if (null? (cdr l))
        (vector-set! a (car l) x)
        (loop (vector-ref a (car l)) (cdr l)))))

;; A copy of a with the element at indices replaced: the path is copied.
(define (array-set a indices x)
  (if (null? indices)
      x
      (vector-set a (car indices) (array-set (vector-ref a (car indices)) (cdr indices) x))))

;; (array-set* a indices1 x1 ...): the changes made in sequence on one
;; copy, in which each vector on a changed path is copied once.
(define (array-set* a . changes)
  (let ((copies (make-hasheq)))
    (define (fresh v)
      (or (hash-ref copies v #f)
          (let ((c (vector-copy v)))
            (hash-set! copies v c)
            (hash-set! copies c c)
            c)))
    (let loop ((root a) (cs changes))
      (cond ((null? cs) root)
            ((null? (cdr cs))
             (%contract-error 'array-set* "expected an even number of index and value arguments"))
            ((null? (car cs)) (loop (cadr cs) (cddr cs)))
            (else
             (let ((root (fresh root)))
               (let walk ((v root) (l (car cs)))
                 (unless (null? (cdr l))
                   (let ((child (fresh (vector-ref v (car l)))))
                     (vector-set! v (car l) child)
                     (walk child (cdr l)))))
               (array-set! root (car cs) (cadr cs))
               (loop root (cddr cs))))))))
