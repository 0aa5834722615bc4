// game_play.cpp — ergo-generate-move and ergo-play-game: the game player's primitives and the game loop.
#include <string>

#include "ergo/bat.hpp"
#include "ergo/game.hpp"
#include "print/printer.hpp"
#include "read/reader.hpp"
#include "data/numbers.hpp"
#include "data/port.hpp"

namespace ergo {

namespace {

std::string display(Interp& I, Value v) { return print_to_string(I, v, PrintStyle::Display); }

// Split a keyword-passing primitive's arguments: the positional ones into
// pos (exactly npos of them) and #:static, #:depth, #:infinity (and #:first?
// when first is given) into spec. Errors read as Racket's for a procedure
// with these keyword arguments.
void parse_game_args(Interp& I, const char* who, Value* a, int n, Value* pos, int npos, GameSpec& spec,
                     bool* first) {
  int got = 0;
  for (int i = 0; i < n; ++i) {
    if (!is_keyword(a[i])) {
      if (got < npos) pos[got] = a[i];
      ++got;
      continue;
    }
    std::string k(keyword_name(a[i]));
    if (i + 1 == n)
      throw_exn(I, ExnKind::Contract, std::string(who) + ": missing argument expression after keyword\n  keyword: #:" + k);
    Value v = a[++i];
    if (k == "static") {
      spec.statics = v;
    } else if (k == "depth") {
      spec.depth = v;
    } else if (k == "infinity") {
      spec.infinity = v;
    } else if (k == "first?" && first) {
      *first = v.is_true();
    } else {
      throw_exn(I, ExnKind::Contract,
                std::string("application: procedure does not expect an argument with given keyword\n  procedure: ") +
                    who + "\n  given keyword: #:" + k);
    }
  }
  if (got != npos)
    throw_exn(I, ExnKind::Arity,
              std::string(who) +
                  ": arity mismatch;\n the expected number of arguments does not match the given number\n"
                  "  expected: " + std::to_string(npos) + " plus optional arguments with keywords " +
                  (first ? "#:depth, #:first?, #:infinity, and #:static" : "#:depth, #:infinity, and #:static") +
                  "\n  given: " + std::to_string(got));
}

// The procedure made by ergo-generate-move: data [winner acts static depth
// infinity max?].
Value p_generated_player(Interp& I, Value* a, int) {
  GameSpec spec;
  spec.winner = primitive_data(a, 0);
  spec.acts = primitive_data(a, 1);
  spec.statics = primitive_data(a, 2);
  spec.depth = primitive_data(a, 3);
  spec.infinity = primitive_data(a, 4);
  return best_game_move(I, spec, primitive_data(a, 5).is_true());
}

// (ergo-generate-move winner acts max? [#:static st] [#:depth n] [#:infinity k])
Value p_ergo_generate_move(Interp& I, Value* a, int n) {
  GameSpec spec;
  Value pos[3];
  parse_game_args(I, "ergo-generate-move", a, n, pos, 3, spec, nullptr);
  return I.make_primitive_with_data("ergo-generate-move", p_generated_player, 0, 0,
                                    {pos[0], pos[1], spec.statics, spec.depth, spec.infinity, pos[2]});
}

// The exogenous player: show the legal moves numbered from 0, read a number
// from the current input port, and answer that move.
Value read_move(Interp& I, Value acts) {
  ErgoState& E = ergo_state(I);
  RootedValues all(I.heap), poss(I.heap);
  collect_game_actions(I, acts, all.vec());
  for (Value m : all.vec())
    if (E.legal(m).is_true()) poss.push_back(m);
  size_t len = poss.size();
  std::string menu = "The following actions are now possible:\n";
  for (size_t i = 0; i < len; ++i) menu += "  " + std::to_string(i) + "  " + display(I, poss[i]) + "\n";
  menu += "Enter a number from 0 to " + std::to_string(int64_t(len) - 1) + " to choose one: ";
  Port& out = I.output_port();
  out.write(menu);
  out.flush();

  Reader reader(I, *port_of(I.current_input()), 0);
  Value ch = reader.read();
  // (and (>= ch 0) (< ch len)), then (list-ref poss ch), as Racket checks them
  if (!num::is_real(ch)) throw_wrong_type(I, ">=", "real?", ch);
  int lo = num::compare(I, ch, Value::fixnum(0), ">=");
  int hi = num::compare(I, ch, Value::fixnum(int64_t(len)), "<");
  if (!((lo == 0 || lo == 1) && hi == -1))
    throw_exn(I, ExnKind::Fail, "GAME: Number " + display(I, ch) + " is an illegal move choice");
  if (!ch.is_fixnum())
    throw_contract(I, "list-ref",
                   "index " + print_to_string(I, ch, PrintStyle::Print) + " is not an exact nonnegative integer");
  return poss[size_t(ch.as_fixnum())];
}

// (ergo-play-game winner acts show [#:first? b] [#:static st] [#:depth n] [#:infinity k])
Value p_ergo_play_game(Interp& I, Value* a, int n) {
  GameSpec spec;
  Value pos[3];
  bool first = true;
  parse_game_args(I, "ergo-play-game", a, n, pos, 3, spec, &first);
  spec.winner = pos[0];
  spec.acts = pos[1];
  Value show = pos[2];
  ErgoState& E = ergo_state(I);

  I.output_port().write(std::string("--------------   Playing an entire game   ------------------\n") +
                        "Player " + (first ? "1" : "2") + " moves will be generated (endogenous).\n" +
                        "Player " + (first ? "2" : "1") + " moves must be entered (exogenous).\n");

  // Every move is undone when the game ends, normally or by an error.
  RootedValues saved = E.snapshot();
  struct Restore {
    ErgoState& E;
    RootedValues& saved;
    size_t base;
    ~Restore() {
      E.undo_to(base);
      Value states = E.states;
      E.restore_snapshot(saved);
      E.states = states;  // as save-state-excursion: the list of states stays
    }
  } restore{E, saved, E.trail_mark()};

  // Player 1 moves first; the generated player is player 1 when first?.
  for (bool player1 = true;; player1 = !player1) {
    I.output_port().write("The current state is as follows:\n");
    I.call0(show);
    Value w = I.call0(spec.winner);
    const char* over = nullptr;
    if (w == Value::fixnum(1)) over = "The game is over and the winner is Player 1.\n";
    else if (w == Value::fixnum(-1)) over = "The game is over and the winner is Player 2.\n";
    else if (w == Value::fixnum(0)) over = "The game is over in a tie.\n";
    if (over) {
      I.output_port().write(over);
      return kVoid;
    }
    Value move = player1 == first ? best_game_move(I, spec, first) : read_move(I, spec.acts);
    I.output_port().write("Action " + display(I, move) + " is chosen.\n");
    E.change_state(move);
  }
}

const PrimDef kGamePrims[] = {
    {"ergo-generate-move", p_ergo_generate_move, 0, -1, kPrimKeywords},
    {"ergo-play-game", p_ergo_play_game, 0, -1, kPrimKeywords},
};

}  // namespace

void register_games(Interp& I) { I.define_primitives(kGamePrims); }

}  // namespace ergo
