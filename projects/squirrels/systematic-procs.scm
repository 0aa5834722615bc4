;;; systematic-procs.scm — the procedures of the systematic squirrel (the book's Figure 7.6):
;;; turning and stepping by direction, sensing, and its two reactive behaviours.

;; the direction after a left or a right turn
(define dirL '((north west) (west south) (south east) (east north)))
(define dirR '((north east) (west north) (south west) (east south)))
;; how far north goes: Nutty and Skwirl face along the 30 rows, Edgy and Wally the 50 columns
(define (ymax) (case sw-name ((Edgy Wally) 50) (else 30)))

;; a sensing action, then its report
(define (check a) (:atomic (:act a) (:wait)))

(define (face-dir dir)   ; turn (at most twice) to face dir
  (:if (eq? dir direction) :nil
    (:if (eq? dir (cadr (assq direction dirR))) (:act right)
      (:if (eq? dir (cadr (assq direction dirL))) (:act left)
        (:begin (:act right) (:act right))))))

(define (go-dir dir)   ; face dir and take one step
  (:begin (face-dir dir) (:act forward)))

(define (dump-at-nest)   ; take what it carries to the nest
  (do-at-nest (:for-all i carrying (:act drop))))

(define (status-report)
  (:>> (printf "Energy=~a Carrying=~a Stashed=~a\n" energy carrying stashed)))

;; acorns here: pick them up, emptying its paws at the nest first when full;
;; with four in paws and nest together, it goes to the nest and wins
(define (acorns-present)
  (:while (> smelled 0)
    (:when (= carrying 2) (dump-at-nest))
    (:act pick)
    (:when (= 4 (+ carrying stashed)) (dump-at-nest))
    (check feel) (check smell)))

;; hungry: eat one it carries, or one from the nest; with none anywhere, give up
(define (low-energy)
  (:when (< energy 25)
    (:>> (printf "*** Low energy! ")) (status-report)
    (:when (= carrying 0)
      (:if (> stashed 0) (do-at-nest (:act pick)) (:act quit)))
    (:act eat) (check feel)))
