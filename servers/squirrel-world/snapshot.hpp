// snapshot.hpp — the state of a game at one moment, as the views show it, and its JSON.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "game.hpp"

namespace servers::squirrels {

struct SquirrelView {
  std::string name;
  Cell cell;
  Heading heading = Heading::North;
  int carrying = 0, eaten = 0;
  long energy = 0;   // ticks left
  int percent = 0;   // what feel would say
  long actions = 0;
  Fate fate = Fate::Absent;
  std::string doing;   // the action in progress ("" when idle)
};

// Everything a view draws. `waiting` is how many more clients the game waits
// for before its clock starts; `end` is empty until the game is over.
struct Snapshot {
  int columns = 0, rows = 0;
  long time = 0;
  long time_limit = 0;
  double speed = 1;           // of the real-time clock; 0 for the actions clock
  std::uint64_t seed = 0;
  bool started = false;
  int waiting = 0;
  std::string end;
  std::optional<std::string> winner;
  std::vector<WallSegment> walls;
  std::vector<std::pair<Cell, int>> acorns;
  std::vector<SquirrelView> squirrels;
};

// `time` is the game's time; `times` each squirrel's reading of the clock.
Snapshot take_snapshot(const Game& g, double time, const std::vector<double>& times, double speed,
                       std::uint64_t seed, int waiting, const std::string& end);

// The snapshot as one JSON object (what the browser view receives):
//   {"columns":50,"rows":30,"time":812,"limit":100000,"speed":1,"clock":"speed 1","seed":"42",
//    "started":true,"waiting":0,"end":"","winner":null,
//    "walls":[[x0,y0,x1,y1],...],"acorns":[[x,y,n],...],
//    "squirrels":[{"name":"Nutty","x":0,"y":29,"heading":"north","carrying":0,
//                  "eaten":0,"energy":2188,"percent":73,"actions":52,
//                  "fate":"playing","doing":"look"},...]}
// The seed is a string: a 64-bit seed does not fit a JavaScript number.
std::string snapshot_json(const Snapshot& s);

// How the clock goes, in words: "speed 2", or "actions clock".
std::string clock_text(const Snapshot& s);

}  // namespace servers::squirrels
