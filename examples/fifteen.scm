;;; fifteen.scm — tic-tac-toe in disguise: pick numbers, three summing to 15 win; two game players meet.
;;; Run: build/ergo -f examples/fifteen.scm -m
;;;
;;; Two players take turns picking a number from 1 to 9 that nobody has
;;; picked yet. Whoever first holds three numbers adding up to 15 wins; when
;;; the numbers run out it is a tie. Laid out as the magic square
;;;     2 7 6
;;;     9 5 1
;;;     4 3 8
;;; every row, column and diagonal sums to 15, so this is tic-tac-toe.
;;;
;;; The game is played twice by players from ergo-generate-move: first a
;;; full-depth searcher against a short-sighted one (which loses), then two
;;; full-depth searchers (a tie, as tic-tac-toe between perfect players is).

(define-fluents
  held '((first) (second))   ; the numbers each player holds
  turn 'first)               ; who picks next

(define (other p) (if (eq? p 'first) 'second 'first))
(define (holding p) (cdr (assq p held)))
(define (taken? n) (or (memv n (holding 'first)) (memv n (holding 'second))))

(define-action (pick! n)
  #:prereq (not (taken? n))
  held (for/list ((entry held))
         (if (eq? (car entry) turn) (cons turn (cons n (cdr entry))) entry))
  turn (other turn))

;; the triples of distinct numbers from 1 to 9 that sum to 15
(define triples
  (for*/list ((a 10) (b 10) (c 10)
              #:when (< 0 a b c)
              #:when (= (+ a b c) 15))
    (list a b c)))

(define (owns-triple? p)
  (for/or ((t triples)) (for/and ((n t)) (memv n (holding p)))))

;; 1 if the first player has won, -1 if the second has, 0 for a tie, else #f
(define (outcome)
  (cond ((owns-triple? 'first) 1)
        ((owns-triple? 'second) -1)
        ((= (+ (length (holding 'first)) (length (holding 'second))) 9) 0)
        (else #f)))

;; a cheap estimate for a cut-off search: triples still open to each player
(define (open-triples p)
  (for/sum ((t triples))
    (if (for/or ((n t)) (memv n (holding (other p)))) 0 1)))
(define (estimate) (- (open-triples 'first) (open-triples 'second)))

(define moves (map pick! '(1 2 3 4 5 6 7 8 9)))

(define (play first-player second-player)
  (let loop ()
    (define result (outcome))
    (cond
      (result
       (printf "  first holds ~a, second holds ~a: ~a\n"
               (sort (holding 'first) <) (sort (holding 'second) <)
               (case result ((1) "the first player wins") ((-1) "the second player wins") (else "a tie"))))
      (else
       (define move ((if (eq? turn 'first) first-player second-player)))
       (printf "  ~a picks ~a\n" turn (cadr move))
       (change-state move)
       (loop)))))

(define (main)
  (define deep-first (ergo-generate-move outcome moves #t))
  (define deep-second (ergo-generate-move outcome moves #f))
  (define shallow-second (ergo-generate-move outcome moves #f #:static estimate #:depth 1 #:infinity 100))
  (displayln "A full search against a one-move look-ahead:")
  (save-state-excursion (play deep-first shallow-second))
  (displayln "Two full searches:")
  (save-state-excursion (play deep-first deep-second)))
