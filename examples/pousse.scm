;;; pousse.scm — pousse on a 3x3 board: two minimax players of different depths play a whole game.
;;; Run: build/ergo -f examples/pousse.scm -m
;;;
;;; The rules, shrunk to a 3x3 board. X and O take turns; X pushes first.
;;; A move pushes one of your tokens into the board from the top or bottom
;;; of a column, or from the left or right of a row. Tokens already in that
;;; line slide along to make room, up to the first empty square; when the
;;; line is full, the token at the far end falls off the board. You win by
;;; owning a whole row or column (no diagonals); when one push completes
;;; lines for both players, whoever owns more lines wins, and play goes on
;;; when the numbers are equal. A push that recreates an earlier position
;;; loses at once. To keep the example short, a game still undecided after
;;; 20 pushes is a draw.
;;;
;;; X looks six pushes ahead and O only three, both through
;;; ergo-generate-move with the same static evaluation.

(define sides '(top bottom left right))
(define ks '(0 1 2))                 ; a column (top, bottom) or a row (left, right)
(define limit 20)                    ; pushes before the game is called a draw

;; squares are numbered 0..8 row by row; a line lists them in the order a
;; token entering from side travels through them
(define (line side k)
  (case side
    ((top) (list k (+ k 3) (+ k 6)))
    ((bottom) (list (+ k 6) (+ k 3) k))
    ((left) (list (* 3 k) (+ (* 3 k) 1) (+ (* 3 k) 2)))
    ((right) (list (+ (* 3 k) 2) (+ (* 3 k) 1) (* 3 k)))))

(define rows-and-columns
  (append (map (lambda (k) (line 'left k)) ks) (map (lambda (k) (line 'top k)) ks)))

;; the board b after token t enters along a line: each square takes the
;; token carried so far and hands on the one it held, until an empty square
;; swallows it or it falls off the far end
(define (pushed b squares t)
  (if (or (not t) (null? squares))
      b
      (pushed (vector-set b (car squares) t) (cdr squares) (vector-ref b (car squares)))))

(define-fluents
  board (make-vector 9 #f)           ; each square holds x, o or #f
  turn 'x                            ; who pushes next
  history '()                        ; every earlier board
  pushes 0)                          ; how many pushes so far

;; every push is always legal; repeating a position is punished by winner
(define-action (push! side k)
  board (pushed board (line side k) turn)
  turn (if (eq? turn 'x) 'o 'x)
  history (cons board history)
  pushes (+ pushes 1))

(define all-pushes (for/append ((side sides)) (for/list ((k ks)) (push! side k))))

(define (tokens who squares)         ; how many of squares who holds
  (for/sum ((sq squares)) (if (eq? (vector-ref board sq) who) 1 0)))
(define (lines-owned who)
  (for/sum ((ln rows-and-columns)) (if (= (tokens who ln) 3) 1 0)))

;; 1 when X has won, -1 when O has, 0 for a draw, #f while play goes on
(define (winner)
  (if (member board history)
      (if (eq? turn 'x) 1 -1)        ; the player who just pushed repeated
      (let ((margin (- (lines-owned 'x) (lines-owned 'o))))
        (cond ((> margin 0) 1)
              ((< margin 0) -1)
              ((>= pushes limit) 0)
              (else #f)))))

;; X's prospects: a line held by one player alone counts the square of its
;; tokens for that player, and the centre square is worth 2 more; the value
;; stays within 6*9 + 2, under the infinity of 64
(define (line-value ln)
  (let ((xs (tokens 'x ln)) (os (tokens 'o ln)))
    (cond ((= os 0) (* xs xs))
          ((= xs 0) (- (* os os)))
          (else 0))))
(define (static)
  (+ (for/sum ((ln rows-and-columns)) (line-value ln))
     (case (vector-ref board 4) ((x) 2) ((o) -2) (else 0))))

(define x-player
  (ergo-generate-move winner all-pushes #t #:static static #:depth 6 #:infinity 64))
(define o-player
  (ergo-generate-move winner all-pushes #f #:static static #:depth 3 #:infinity 64))

(define (show-board)
  (for ((row ks))
    (display "   ")
    (for ((sq (line 'left row))) (display (or (vector-ref board sq) "-")))
    (newline)))

(define (main)
  (show-board)
  (let play ()
    (let ((result (winner)))
      (if result
          (begin
            (display (case result ((1) "X wins") ((-1) "O wins") (else "A draw")))
            (display (format " after ~a pushes.\n" pushes)))
          (let ((move ((if (eq? turn 'x) x-player o-player))))
            (display (format "Push ~a by ~a: ~a\n" (+ pushes 1) turn move))
            (change-state move)
            (show-board)
            (play))))))
