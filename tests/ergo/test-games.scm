;;; test-games.scm — ergo-generate-move: minimax with alpha-beta, its order, cutoffs, errors and state restoration.

;; --- helpers (only core procedures) -------------------------------------------
(define (iota n) (let loop ((k (- n 1)) (acc '())) (if (< k 0) acc (loop (- k 1) (cons k acc)))))
(define (copy-set v i x)               ; a copy of vector v with x at i
  (let loop ((k (- (vector-length v) 1)) (acc '()))
    (if (< k 0) (list->vector acc) (loop (- k 1) (cons (if (= k i) x (vector-ref v k)) acc)))))
(define (any? p l) (and (pair? l) (or (p (car l)) (any? p (cdr l)))))
(define (every? p l) (or (null? l) (and (p (car l)) (every? p (cdr l)))))
(define (message thunk) (with-handlers ((exn? exn-message)) (thunk) 'no-error))

;; --- tic-tac-toe (the book's Figure 5.5 without the missing core forms) ----------
(define-fluents
  board (vector #f #f #f #f #f #f #f #f #f #f)
  player 'x)
(define-action (move! sq)
  #:prereq (not (vector-ref board sq))
  board (copy-set board sq player)
  player (if (eq? player 'x) 'o 'x))
(define squares '(1 2 3 4 5 6 7 8 9))
(define lines '((1 2 3) (4 5 6) (7 8 9) (1 4 7) (2 5 8) (3 6 9) (3 5 7) (1 5 9)))
(define (occ sq) (vector-ref board sq))
(define (has-line? pl) (any? (lambda (ln) (every? (lambda (sq) (eq? pl (occ sq))) ln)) lines))
(define (winner) (if (has-line? 'x) 1 (if (has-line? 'o) -1 (and (andmap occ squares) 0))))
(define acts (map move! squares))
(define player1 (ergo-generate-move winner acts #t))

;; the moves of the conformance case ch5-ttt-generate-move
(test "ttt: the first move of a full search" '(move! 1) (player1))
(test "ttt: the search leaves the board as it was" '(#(#f #f #f #f #f #f #f #f #f #f) x) (list board player))
(change-state (move! 5))
(change-state (move! 1))
(test "ttt: x after x5 o1" '(move! 2) ((ergo-generate-move winner acts #t)))
(change-state (move! 9))
(test "ttt: o after x5 o1 x9" '(move! 3) ((ergo-generate-move winner acts #f)))
(test "ttt: the maximising player called in o's turn" '(move! 2) (player1))
(test "ttt: a won position has no move"
      #f (save-state-excursion (change-state (move! 3)) (change-state (move! 7)) (change-state (move! 2))
                               ((ergo-generate-move winner acts #f))))
(test "ttt: the state after the searches" '(#(#f o #f #f #f x #f #f #f x) o) (list board player))
(restore-state (vector 'x (vector #f #f #f #f #f #f #f #f #f #f)))

;; --- random game trees: moves, call counts and the order of static calls ----------
;; The expected results come from a model of the book's algorithm run on Racket:
;; (branching depth infinity max? mode move winner-calls static-calls checksum)
;; where the checksum folds the positions given to static in call order, and
;; mode 0 has exact values, 1 flonums, 2 flonums with some NaNs. Values may
;; exceed infinity, winners appear at random, and some moves are illegal.
(define-fluents path '())
(define (hash-path p)
  (let loop ((l (reverse p)) (h 7)) (if (null? l) h (loop (cdr l) (modulo (+ (* h 31) (car l) 7) 1000003)))))
(define mode 0) (define R 10) (define cs 0) (define nst 0) (define nwn 0)
(define (val h)
  (let ((v (- (modulo h R) (quotient R 2))))
    (cond ((and (= mode 2) (= (modulo h 17) 0)) (/ 0.0 0.0))
          ((>= mode 1) (* 0.5 v))
          (else v))))
(define (tree-winner)
  (set! nwn (+ nwn 1))
  (let ((h (hash-path path))) (and (= (modulo h 11) 0) (- (modulo (quotient h 11) 3) 1))))
(define (tree-static)
  (set! nst (+ nst 1))
  (let ((h (hash-path path))) (set! cs (modulo (+ (* cs 17) h) 1000003)) (val h)))
(define-action (mv k) #:prereq (not (= (modulo (+ (hash-path path) (* k 13)) 5) 0)) path (cons k path))
(define (first-five l) (if (= (length l) 4) '() (cons (car l) (first-five (cdr l)))))
(define (run-tree b depth inf max? m)
  (set! mode m) (set! R (+ (* 2 inf) 5)) (set! cs 0) (set! nst 0) (set! nwn 0)
  (let ((move ((ergo-generate-move tree-winner (map mv (iota b)) max?
                                   #:static tree-static #:depth depth #:infinity inf))))
    (list b depth inf max? m move nwn nst cs)))
(for-each
 (lambda (expected) (test (list 'tree (first-five expected)) expected
                          (apply run-tree (first-five expected))))
 '((1 3 1 #t 0 #f 4 1 215488)
   (2 0 1 #t 0 #f 1 1 7)
   (3 2 1 #f 0 (mv 0) 6 2 125180)
   (3 4 3 #t 0 (mv 0) 19 5 168028)
   (4 3 10 #f 0 (mv 3) 34 19 137222)
   (5 5 3 #t 0 (mv 0) 318 193 268278)
   (5 4 1 #f 0 #f 84 43 930480)
   (3 4 3 #t 1 (mv 0) 19 5 168028)
   (4 5 10 #f 1 (mv 3) 157 73 497045)
   (5 3 1 #t 1 (mv 3) 48 30 969720)
   (4 4 3 #t 2 (mv 2) 72 34 919748)
   (5 5 10 #f 2 (mv 2) 273 146 117582)
   (6 6 3 #t 2 (mv 2) 2268 1246 441928)
   (6 7 10 #f 0 (mv 3) 3758 2051 511958)))
(test "tree: path restored after the searches" '() path)
(test "tree: a vector of moves is searched like the list" '(mv 2)
      (begin (set! mode 2) (set! R 11)
             ((ergo-generate-move tree-winner (list->vector (map mv (iota 4))) #t
                                  #:static tree-static #:depth 4 #:infinity 3))))

;; --- the shape of the search on small explicit games -----------------------------
(define-fluents last #f scratch 0)
(define-action (pick x) last x)
(define (never-over) #f)
(test "ties keep the first move" '(pick a)
      ((ergo-generate-move never-over (map pick '(a b c)) #t #:depth 1)))
(test "a later strictly better move wins" '(pick c)
      ((ergo-generate-move never-over (map pick '(a b c d)) #t #:depth 1
                           #:static (lambda () (case last ((c) 1) ((d) 1) (else 0))))))
(test "the minimising player takes the least value" '(pick b)
      ((ergo-generate-move never-over (map pick '(a b c)) #f #:depth 1 #:infinity 10
                           #:static (lambda () (case last ((a) 3) ((b) -2) (else 5))))))
(test "depth 0 answers no move" #f
      ((ergo-generate-move never-over (map pick '(a b)) #t #:depth 0)))
(test "a position that is over answers no move" #f
      ((ergo-generate-move (lambda () 0) (map pick '(a b)) #t)))
(test "no legal move answers no move" #f
      ((ergo-generate-move never-over '() #t)))
(test "a value at the root's bound is a cutoff before any best move" #f
      ((ergo-generate-move never-over (map pick '(a b)) #t #:depth 1 #:static (lambda () 2))))
(test "a value just inside the bound is taken" '(pick a)
      ((ergo-generate-move never-over (map pick '(a b)) #t #:depth 1 #:static (lambda () 1.5))))
(test "a won position is worth winner times infinity" '(pick b)
      ((ergo-generate-move (lambda () (and (eq? last 'b) 1)) (map pick '(a b)) #t
                           #:depth 1 #:infinity 2 #:static (lambda () 1))))
(test "a won position beyond the bound is a cutoff" '(pick a)
      ((ergo-generate-move (lambda () (and (eq? last 'b) 2)) (map pick '(a b)) #t
                           #:depth 1 #:infinity 2 #:static (lambda () 1))))
(test "set! of a fluent during the search is undone" '(0 #f)
      (begin ((ergo-generate-move never-over (map pick '(a b)) #t #:depth 2
                                  #:static (lambda () (set! scratch (+ scratch 1)) scratch)))
             (list scratch last)))
(test "a search inside static does not disturb the outer one"
      ((ergo-generate-move tree-winner (map mv (iota 3)) #t #:static tree-static #:depth 3 #:infinity 3))
      (let ((inner (ergo-generate-move tree-winner (map mv (iota 2)) #f #:static tree-static #:depth 2)))
        ((ergo-generate-move tree-winner (map mv (iota 3)) #t #:depth 3 #:infinity 3
                             #:static (lambda () (inner) (tree-static))))))
(test "actions that no define-action made are legal and change nothing" 'q
      ((ergo-generate-move never-over '(q r) #t #:depth 2)))

;; --- errors propagate as Scheme errors, and the state is restored ------------------
(define (boom) (error 'boom "failed in the game"))
(test "an error in winner" "boom: failed in the game"
      (message (lambda () ((ergo-generate-move (lambda () (if (eq? last 'b) (boom) #f)) (map pick '(a b)) #t)))))
(test "the state after an error in winner" '(#f 0) (list last scratch))
(test "an error in static" "boom: failed in the game"
      (message (lambda () ((ergo-generate-move never-over (map pick '(a b)) #t #:depth 3 #:static boom)))))
(define-action (risky x) #:prereq (if (eq? x 'bad) (boom) #t) last x)
(test "an error in a prerequisite (naming the action)" "boom: failed in the game\n  in action: (risky bad) (its prerequisite)"
      (message (lambda () ((ergo-generate-move never-over (list (risky 'ok) (risky 'bad)) #t #:depth 2)))))
(define-action (faulty x) last (if (eq? x 'bad) (boom) x))
(test "an error in an effect (naming the action)" "boom: failed in the game\n  in action: (faulty bad) (its effects)"
      (message (lambda () ((ergo-generate-move never-over (list (faulty 'ok) (faulty 'bad)) #t #:depth 2)))))
(test "the state after these errors" '(#f 0) (list last scratch))
(test "a static value that is not a number (maximising)" ">=: contract violation\n  expected: real?\n  given: 'high"
      (message (lambda () ((ergo-generate-move never-over (map pick '(a b)) #t #:depth 1 #:static (lambda () 'high))))))
(test "a static value that is not a number (minimising)" "<=: contract violation\n  expected: real?\n  given: 'low"
      (message (lambda () ((ergo-generate-move never-over (map pick '(a b)) #f #:depth 1 #:static (lambda () 'low))))))
(test "a depth that is not a number" "=: contract violation\n  expected: number?\n  given: 'deep"
      (message (lambda () ((ergo-generate-move never-over (map pick '(a b)) #t #:depth 'deep)))))
(test-error "a winner value that is not a number" ((ergo-generate-move (lambda () 'yes) (map pick '(a)) #t)))
(test-error "an infinity that is not a number" ((ergo-generate-move never-over (map pick '(a)) #t #:infinity 'big)))
(test-error "a winner that is not a procedure" ((ergo-generate-move 5 (map pick '(a)) #t)))
(test-error "moves that are not a sequence" ((ergo-generate-move never-over 'moves #t)))
(test-error "an unknown keyword" (ergo-generate-move never-over '() #t #:width 3))
(test-error "too few arguments" (ergo-generate-move never-over '()))
(test "too many arguments"
      "ergo-generate-move: arity mismatch;\n the expected number of arguments does not match the given number\n  expected: 3 plus optional arguments with keywords #:depth, #:infinity, and #:static\n  given: 4"
      (message (lambda () (ergo-generate-move never-over '() #t #f #:depth 2))))
(test "a keyword without its value" "ergo-generate-move: missing argument expression after keyword\n  keyword: #:depth"
      (message (lambda () (ergo-generate-move never-over '() #:depth))))
(test-error "the player takes no arguments" ((ergo-generate-move never-over '() #t) 1))
(test "ergo-play-game: too few arguments"
      "ergo-play-game: arity mismatch;\n the expected number of arguments does not match the given number\n  expected: 3 plus optional arguments with keywords #:depth, #:first?, #:infinity, and #:static\n  given: 2"
      (message (lambda () (ergo-play-game never-over '() #:first? #f))))
(test-error "ergo-play-game: #:first? is not a keyword of ergo-generate-move"
            (ergo-generate-move never-over '() #t #:first? #f))
(test "the state after all of this" '(#f 0 ()) (list last scratch path))
