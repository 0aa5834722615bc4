;;; u3d-bridge.scm -- the ERGO side of the CarChase game's connection (Section 9.2.1).
;;;
;;; (u3d-start-comm port trace?) connects to the game on 127.0.0.1:port --
;;; the Unity game's ErgoServer or carchase-server, which speak alike -- and
;;; defines the two interfaces of an online ERGO program over it: each
;;; endogenous action goes to the game as one line; each line from the game
;;; is read as one exogenous action.  With trace? true, both are shown on
;;; standard output ("Sending go!", "Received (object-detect! 48.2)").
;;; When the game closes the connection (it ends when the Patrol car catches
;;; the JoyRide car), the program ends: there is nothing left to drive.

(define (u3d-start-comm portnum trace?)
  (eprintf "Connecting to the Unity 3d engine on port ~a\n" portnum)
  (let* ((ports (open-tcp-client portnum "127.0.0.1"))
         (from-game (car ports))
         (to-game (cadr ports)))
    (define-interface 'out
      (lambda (act)
        (when trace? (printf "Sending ~a\n" act))
        (displayln act to-game)))
    (define-interface 'in
      (lambda ()
        (let ((act (read from-game)))
          (when (eof-object? act)
            (eprintf "The game has closed the connection\n")
            (flush-output)
            (exit 0))
          (when trace? (printf "Received ~a\n" act))
          act)))))
