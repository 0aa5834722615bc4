// test_games.cpp — unit tests of the game player: whole games through string ports, search counts, errors.
#include <catch2/catch.hpp>

#include <string>

#include "api/boot.hpp"
#include "front/eval.hpp"
#include "core/interp.hpp"
#include "ergo/bat.hpp"
#include "ergo/game.hpp"
#include "print/printer.hpp"
#include "data/port.hpp"

using namespace ergo;

namespace {

// Tic-tac-toe as in the book's Figure 5.5, written with core procedures only.
const char* kTicTacToe = R"scm(
(define (copy-set v i x)
  (let loop ((k (- (vector-length v) 1)) (acc '()))
    (if (< k 0) (list->vector acc) (loop (- k 1) (cons (if (= k i) x (vector-ref v k)) acc)))))
(define (any? p l) (and (pair? l) (or (p (car l)) (any? p (cdr l)))))
(define (every? p l) (or (null? l) (and (p (car l)) (every? p (cdr l)))))
(define-fluents board (vector #f #f #f #f #f #f #f #f #f #f) player 'x)
(define-action (move! sq)
  #:prereq (not (vector-ref board sq))
  board (copy-set board sq player)
  player (if (eq? player 'x) 'o 'x))
(define squares '(1 2 3 4 5 6 7 8 9))
(define lines '((1 2 3) (4 5 6) (7 8 9) (1 4 7) (2 5 8) (3 6 9) (3 5 7) (1 5 9)))
(define (occ sq) (vector-ref board sq))
(define (has-line? pl) (any? (lambda (ln) (every? (lambda (sq) (eq? pl (occ sq))) ln)) lines))
(define (winner) (if (has-line? 'x) 1 (if (has-line? 'o) -1 (and (andmap occ squares) 0))))
(define (print-board)
  (define (printsq sq) (display (or (occ sq) "-")))
  (define (println ln) (display "   ") (for-each printsq ln) (display "\n"))
  (for-each println '((1 2 3) (4 5 6) (7 8 9))))
)scm";

// Evaluate text with standard output and input replaced by string ports;
// the output written and the printed value of the last expression.
struct Run {
  std::string out;
  std::string value;
};

Run run_with_ports(Interp& I, const std::string& text, const std::string& input) {
  auto* out = new StringOutputPort();
  Value out_port = make_port_object(I, out);
  Value in_port = make_port_object(I, new StringInputPort(input));
  RootedValue keep_out(I.heap, out_port), keep_in(I.heap, in_port);
  Value old_out = I.current_output(), old_in = I.current_input();
  RootedValue keep_old_out(I.heap, old_out), keep_old_in(I.heap, old_in);
  I.heap.store(I.param_current_output.as_object(), &as_generic(I.param_current_output)->vals[0], out_port);
  I.heap.store(I.param_current_input.as_object(), &as_generic(I.param_current_input)->vals[0], in_port);
  Value v = eval_string(I, text, "test");
  Run r{out->contents(), print_to_string(I, v, PrintStyle::Print)};
  I.heap.store(I.param_current_output.as_object(), &as_generic(I.param_current_output)->vals[0], old_out);
  I.heap.store(I.param_current_input.as_object(), &as_generic(I.param_current_input)->vals[0], old_in);
  return r;
}

// The transcript of the conformance case ch5-ttt-main (input 0 0 0).
const char* kFirstTranscript = R"(--------------   Playing an entire game   ------------------
Player 1 moves will be generated (endogenous).
Player 2 moves must be entered (exogenous).
The current state is as follows:
   ---
   ---
   ---
Action (move! 1) is chosen.
The current state is as follows:
   x--
   ---
   ---
The following actions are now possible:
  0  (move! 2)
  1  (move! 3)
  2  (move! 4)
  3  (move! 5)
  4  (move! 6)
  5  (move! 7)
  6  (move! 8)
  7  (move! 9)
Enter a number from 0 to 7 to choose one: Action (move! 2) is chosen.
The current state is as follows:
   xo-
   ---
   ---
Action (move! 4) is chosen.
The current state is as follows:
   xo-
   x--
   ---
The following actions are now possible:
  0  (move! 3)
  1  (move! 5)
  2  (move! 6)
  3  (move! 7)
  4  (move! 8)
  5  (move! 9)
Enter a number from 0 to 5 to choose one: Action (move! 3) is chosen.
The current state is as follows:
   xoo
   x--
   ---
Action (move! 5) is chosen.
The current state is as follows:
   xoo
   xx-
   ---
The following actions are now possible:
  0  (move! 6)
  1  (move! 7)
  2  (move! 8)
  3  (move! 9)
Enter a number from 0 to 3 to choose one: Action (move! 6) is chosen.
The current state is as follows:
   xoo
   xxo
   ---
Action (move! 7) is chosen.
The current state is as follows:
   xoo
   xxo
   x--
The game is over and the winner is Player 1.
)";

// The generated player moving second (input 0 0 0 0 0), as the original
// algorithm plays it.
const char* kSecondTranscript = R"(--------------   Playing an entire game   ------------------
Player 2 moves will be generated (endogenous).
Player 1 moves must be entered (exogenous).
The current state is as follows:
   ---
   ---
   ---
The following actions are now possible:
  0  (move! 1)
  1  (move! 2)
  2  (move! 3)
  3  (move! 4)
  4  (move! 5)
  5  (move! 6)
  6  (move! 7)
  7  (move! 8)
  8  (move! 9)
Enter a number from 0 to 8 to choose one: Action (move! 1) is chosen.
The current state is as follows:
   x--
   ---
   ---
Action (move! 5) is chosen.
The current state is as follows:
   x--
   -o-
   ---
The following actions are now possible:
  0  (move! 2)
  1  (move! 3)
  2  (move! 4)
  3  (move! 6)
  4  (move! 7)
  5  (move! 8)
  6  (move! 9)
Enter a number from 0 to 6 to choose one: Action (move! 2) is chosen.
The current state is as follows:
   xx-
   -o-
   ---
Action (move! 3) is chosen.
The current state is as follows:
   xxo
   -o-
   ---
The following actions are now possible:
  0  (move! 4)
  1  (move! 6)
  2  (move! 7)
  3  (move! 8)
  4  (move! 9)
Enter a number from 0 to 4 to choose one: Action (move! 4) is chosen.
The current state is as follows:
   xxo
   xo-
   ---
Action (move! 7) is chosen.
The current state is as follows:
   xxo
   xo-
   o--
The game is over and the winner is Player 2.
)";

const char* kPlay = "(with-handlers ((exn? exn-message)) (ergo-play-game winner (map move! squares) print-board))";

}  // namespace

TEST_CASE("ergo-play-game: the generated player moving first", "[games]") {
  Interp I;
  boot(I);
  eval_string(I, kTicTacToe, "ttt");
  Run r = run_with_ports(I, kPlay, "0\n0\n0\n");
  CHECK(r.out == kFirstTranscript);
  CHECK(r.value == "#<void>");
  CHECK(print_to_string(I, eval_string(I, "(list board player)", "t"), PrintStyle::Write) ==
        "(#(#f #f #f #f #f #f #f #f #f #f) x)");
}

TEST_CASE("ergo-play-game: the generated player moving second", "[games]") {
  Interp I;
  boot(I);
  eval_string(I, kTicTacToe, "ttt");
  Run r = run_with_ports(
      I, "(ergo-play-game winner (map move! squares) print-board #:first? #f)", "0\n0\n0\n0\n0\n");
  CHECK(r.out == kSecondTranscript);
}

TEST_CASE("ergo-play-game: a tie", "[games]") {
  Interp I;
  boot(I);
  eval_string(I, kTicTacToe, "ttt");
  Run r = run_with_ports(I, kPlay, "3\n0\n0\n0\n");
  const std::string tail = "Action (move! 9) is chosen.\nThe current state is as follows:\n   xxo\n   oox\n   xox\n"
                           "The game is over in a tie.\n";
  REQUIRE(r.out.size() > tail.size());
  CHECK(r.out.substr(r.out.size() - tail.size()) == tail);
}

TEST_CASE("ergo-play-game: bad choices are errors and the state comes back", "[games]") {
  Interp I;
  boot(I);
  eval_string(I, kTicTacToe, "ttt");
  ErgoState& E = ergo_state(I);
  struct Case {
    const char* input;
    const char* message;
  } cases[] = {
      {"9\n", "\"GAME: Number 9 is an illegal move choice\""},
      {"-1\n", "\"GAME: Number -1 is an illegal move choice\""},
      {"foo\n", "\">=: contract violation\\n  expected: real?\\n  given: 'foo\""},
      {"", "\">=: contract violation\\n  expected: real?\\n  given: #<eof>\""},
      {"1.0\n", "\"list-ref: index 1.0 is not an exact nonnegative integer\""},
  };
  for (const Case& c : cases) {
    Run r = run_with_ports(I, kPlay, c.input);
    CHECK(r.value == c.message);
    const std::string prompt = "Enter a number from 0 to 7 to choose one: ";
    CHECK(r.out.substr(r.out.size() - prompt.size()) == prompt);
    CHECK(print_to_string(I, eval_string(I, "(list board player)", "t"), PrintStyle::Write) ==
          "(#(#f #f #f #f #f #f #f #f #f #f) x)");
    CHECK(!E.trail_on);
    CHECK(E.trail_mark() == 0);
  }
}

TEST_CASE("best_game_move: the full tic-tac-toe search", "[games]") {
  Interp I;
  boot(I);
  eval_string(I, kTicTacToe, "ttt");
  GameSpec spec;
  spec.winner = I.global_value("winner");
  spec.acts = eval_string(I, "(map move! squares)", "t");
  RootedValue keep(I.heap, spec.acts);
  GameSearchStats stats;
  Value m = best_game_move(I, spec, true, &stats);
  CHECK(print_to_string(I, m, PrintStyle::Write) == "(move! 1)");
  // positions visited by the original algorithm on this search
  CHECK(stats.nodes == 18297);
  CHECK(stats.leaves == 0);
  CHECK(stats.cutoffs > 0);

  // the same search with a collection at every few allocations
  I.heap.set_stress(3);
  GameSearchStats again;
  m = best_game_move(I, spec, true, &again);
  I.heap.set_stress(0);
  CHECK(print_to_string(I, m, PrintStyle::Write) == "(move! 1)");
  CHECK(again.nodes == stats.nodes);
  CHECK(again.cutoffs == stats.cutoffs);
}

TEST_CASE("best_game_move: an error deep in the search restores the trail and the state", "[games]") {
  Interp I;
  boot(I);
  eval_string(I, kTicTacToe, "ttt");
  eval_string(I, "(define calls 0)"
                "(define (bad-winner) (set! calls (+ calls 1)) (if (> calls 500) (error 'w \"gave up\") (winner)))",
                "t");
  ErgoState& E = ergo_state(I);
  Value r = eval_string(I, "(with-handlers ((exn? exn-message)) ((ergo-generate-move bad-winner (map move! squares) #t)))",
                          "t");
  CHECK(print_to_string(I, r, PrintStyle::Write) == "\"w: gave up\"");
  CHECK(!E.trail_on);
  CHECK(E.trail_mark() == 0);
  CHECK(print_to_string(I, eval_string(I, "(list board player)", "t"), PrintStyle::Write) ==
        "(#(#f #f #f #f #f #f #f #f #f #f) x)");
}
