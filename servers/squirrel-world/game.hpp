// game.hpp — the rules of the Squirrel World: four squirrels, their actions, energy and winning.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "world.hpp"

namespace servers::squirrels {

// The numbers of the game (the defaults are the book's). Times are in ticks
// of the game clock.
struct Rules {
  double energy = 3000;       // a squirrel's energy at the start, and at most above now
  double meal = 2700;         // what eating an acorn adds
  double bump = 750;          // what walking into a wall costs
  int max_carry = 2;          // acorns a squirrel can hold
  int winning_pile = 4;       // acorns on a cell that make its dropper win
  int hearing = 6;            // listen reaches this many cells in both directions
  double time_limit = 100000; // the game stops at this time at the latest
};

// How a squirrel's game went; every squirrel but an Absent one was in play.
enum class Fate {
  Absent,        // no client took it
  Playing,       // in play
  Won,           // dropped the winning acorn
  Starved,       // its energy ran out (the clock passed its expiry time)
  Quit,          // it sent quit
  Disconnected,  // its client went away
  Expelled,      // its client sent garbage
};
const char* fate_name(Fate f);   // "absent", "playing", "won", ...

// A squirrel. Invariants: while Playing, `cell` is inside the world and it
// lives as long as the clock is at or before `expiry`; 0 <= carrying <= max_carry.
struct Squirrel {
  std::string name;
  Cell cell;
  Heading heading = Heading::North;
  int carrying = 0;
  int eaten = 0;
  long actions = 0;
  double expiry = 0;
  double left_at = 0;         // when it left play (not Absent nor Playing)
  Fate fate = Fate::Absent;
  std::string doing;          // the action it is doing, until busy_until
  double busy_until = 0;
};

// Where the four squirrels start, in the order clients get them: each in a
// corner with the world's edge behind it and to its left.
struct Start {
  const char* name;
  Cell cell;
  Heading heading;
};
std::array<Start, 4> starts(const World& w);

// What one action did: the answer to send, and how long the action takes.
struct Outcome {
  std::string answer;
  int duration = 1;
  bool won = false;      // this drop made the squirrel the winner
  bool left = false;     // the squirrel is out of play now (quit, or a bump starved it)
  bool expiry_changed = false;
};

// The game: the world, the squirrels, the clock's readings given by the
// caller (in ticks; the game never reads a clock itself). An action's effect
// happens when it starts; its answer is due `duration` ticks later. `now` is
// the time for the squirrel concerned: with one clock for all (the real-time
// clock) or one clock per squirrel (the actions clock of world_server.hpp),
// each squirrel's readings never decrease.
class Game {
 public:
  Game(World world, Rules rules = {});

  const World& world() const { return world_; }
  const Rules& rules() const { return rules_; }
  const std::vector<Squirrel>& squirrels() const { return squirrels_; }
  const Squirrel& squirrel(int seat) const { return squirrels_[seat]; }

  // The next free squirrel (0..3) for a new client, or none when four have
  // been given out (a squirrel that left play is not given again). It plays
  // from `now` if the game has started, else from the start.
  std::optional<int> join(double now);
  int joined() const { return joined_; }
  // The clock starts: every squirrel that joined gets its full energy.
  void start(double now);
  bool started() const { return started_; }

  // Does one action (known or not) of a Playing squirrel at `now`.
  Outcome act(int seat, std::string_view action, double now);
  // Takes a squirrel out of play; the acorns it carried fall where it is.
  void leave(int seat, Fate how, double now);
  // If the clock has passed the squirrel's expiry time, it starves: true.
  bool starve_if_due(int seat, double now);

  double energy(int seat, double now) const;   // what is left, 0 once out of play
  int feel(int seat, double now) const;        // energy as a percentage, rounded
  std::optional<int> winner() const { return winner_; }
  bool anyone_playing() const;
  // Whether the game is over at `now`: a winner, the time limit, or (once
  // it has started) nobody left in play.
  bool over(double now) const;

  // The answers of the sensing actions, as the protocol writes them.
  std::string smell(int seat) const;
  std::string listen(int seat) const;

  // The legal actions, and how long one takes (unknown ones: 1).
  static const std::vector<std::string>& action_names();
  static int duration(std::string_view action);

 private:
  World world_;
  Rules rules_;
  std::vector<Squirrel> squirrels_;
  std::optional<int> winner_;
  int joined_ = 0;
  bool started_ = false;
};

// The result of the game as one line of data:
//   (squirrel-world (seed 42) (time 5123) (end won) (winner Edgy)
//    (squirrels (Nutty starved (acorns 0) (eaten 1) (energy 0) (actions 412)) ...))
// `end` is why it ended: won, time, empty (nobody left in play), idle or
// stopped. `times` holds each squirrel's reading of the clock at the end
// (for its energy left); the overload without reads `time` for all.
std::string result_line(const Game& g, std::uint64_t seed, double time, std::string_view end,
                        const std::vector<double>& times);
std::string result_line(const Game& g, std::uint64_t seed, double time, std::string_view end);

}  // namespace servers::squirrels
