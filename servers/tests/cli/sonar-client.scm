;;; sonar-client.scm — a Scheme client of sonar-robot-server, run by ergo: what
;;; the server answers reads back as Scheme data, and what ergo writes (with
;;; displayln, as the book's interfaces do) is what the server understands.
;;; Usage: ergo -f sonar-client.scm -m PORT   (prints one result line per check)

(define (mean xs) (/ (apply + xs) (length xs)))

(define (main port)
  (define-values (in out) (tcp-connect "127.0.0.1" (string->number port)))
  (define (ask)
    (displayln 'sonar-request! out)
    (flush-output out)
    (read in))
  (define (readings n) (for/list ([i n]) (cadr (ask))))
  (let ([first (ask)])
    (printf "reply is a list: ~a\n" (and (pair? first) (eq? (car first) 'sonar-response!)))
    (printf "reading is an inexact real: ~a\n" (and (real? (cadr first)) (inexact? (cadr first)))))
  (let ([before (mean (readings 10))])
    (printf "readings near 7.26: ~a\n" (< (abs (- before 7.26)) 0.1))
    (displayln (list 'move! 2.26) out)
    (flush-output out)
    (let ([after (mean (readings 10))])
      (printf "moved about 2.26: ~a\n" (< (abs (- (- before after) 2.26)) (* 5 0.226)))))
  (close-output-port out)
  (close-input-port in))
