// game.hpp — the two-person game player: minimax search with alpha-beta pruning over a BAT.
#pragma once

#include <vector>

#include "core/interp.hpp"

namespace ergo {

// What a game player needs to know (the arguments of ergo-generate-move).
//
//   winner    thunk: #f while the game is not over, otherwise a number,
//             1 when the player moving first won, -1 when it lost, 0 a tie
//   acts      the moves to consider: a list (or vector) of actions, filtered
//             by legal-action? at every node, kept in this order
//   statics   thunk estimating a position from the first player's view, or
//             kUnsupplied for the default (lambda () 0)
//   depth     how many moves to look ahead before using statics (a number;
//             the search stops at the node where (= d 0))
//   infinity  a bound on the values of statics; a won position is worth
//             (* winner infinity)
//
// A GameSpec lives on the C++ stack (or in a primitive's data), never in C++
// heap memory, so its Values need no rooting.
struct GameSpec {
  Value winner = kFalse;
  Value acts = kNull;
  Value statics = kUnsupplied;
  Value depth = Value::fixnum(30);
  Value infinity = Value::fixnum(1);
};

// Counts of one search, for tests and profiling.
struct GameSearchStats {
  uint64_t nodes = 0;    // positions visited (calls of winner)
  uint64_t leaves = 0;   // positions valued by statics (depth exhausted)
  uint64_t cutoffs = 0;  // alpha or beta cutoffs
};

// The move the first (max = true) or second player should make in the
// current state: the first legal move reaching the minimax value, or #f when
// the game is over, the depth is 0, or no move is legal (or every move was
// cut off at the root). The fluents are as before when this returns or
// throws. Errors of winner, statics and the actions propagate.
Value best_game_move(Interp& I, const GameSpec& spec, bool max, GameSearchStats* stats = nullptr);

// The elements of acts as Racket's for iterates them (a list, a vector, or
// a count n meaning 0 .. n-1), appended to out, which the caller keeps rooted.
void collect_game_actions(Interp& I, Value acts, std::vector<Value>& out);

// ergo-generate-move, ergo-play-game.
void register_games(Interp& I);

}  // namespace ergo
