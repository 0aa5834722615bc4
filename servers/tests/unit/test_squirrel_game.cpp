// test_squirrel_game.cpp — units of the Squirrel World's rules: actions, energy, hearing, winning.
#include <catch2/catch.hpp>

#include <string>

#include "board_text.hpp"
#include "game.hpp"
#include "snapshot.hpp"

using namespace servers::squirrels;

namespace {

// A game on an empty world with all four squirrels joined and the clock started at 0.
Game four_squirrels(World w = World()) {
  Game g(std::move(w));
  for (int i = 0; i < 4; ++i) REQUIRE(g.join(0) == i);
  g.start(0);
  return g;
}

}  // namespace

TEST_CASE("squirrels start in the corners, the edge behind them and to their left", "[squirrel-game]") {
  Game g(World{});
  CHECK(g.join(0) == 0);
  CHECK(g.join(0) == 1);
  CHECK(g.join(0) == 2);
  CHECK(g.join(0) == 3);
  CHECK_FALSE(g.join(0));
  const World& w = g.world();
  for (const Squirrel& s : g.squirrels()) {
    CHECK(w.blocked(s.cell, left_of(s.heading)));
    CHECK(w.blocked(s.cell, right_of(right_of(s.heading))));
    CHECK_FALSE(w.blocked(s.cell, s.heading));
  }
  CHECK(g.squirrel(0).name == "Nutty");
  CHECK(g.squirrel(0).cell == Cell{0, 29});
  CHECK(g.squirrel(0).heading == Heading::North);
  CHECK(g.squirrel(1).name == "Skwirl");
  CHECK(g.squirrel(1).cell == Cell{49, 0});
  CHECK(g.squirrel(2).name == "Edgy");
  CHECK(g.squirrel(2).heading == Heading::East);
  CHECK(g.squirrel(3).name == "Wally");
  CHECK(g.squirrel(3).heading == Heading::West);
}

TEST_CASE("moving and turning; a bump costs 750 and fails", "[squirrel-game]") {
  Game g = four_squirrels();
  Outcome o = g.act(0, "forward", 0);
  CHECK(o.answer == "ok");
  CHECK(o.duration == 1);
  CHECK(g.squirrel(0).cell == Cell{0, 28});
  CHECK(g.act(0, "left", 1).answer == "ok");
  CHECK(g.squirrel(0).heading == Heading::West);
  CHECK(g.act(0, "look", 2).answer == "wall");
  o = g.act(0, "forward", 12);
  CHECK(o.answer == "fail");
  CHECK(o.expiry_changed);
  CHECK(g.squirrel(0).cell == Cell{0, 28});
  CHECK(g.energy(0, 12) == Approx(3000 - 750 - 12));
  CHECK(g.act(0, "right", 13).answer == "ok");
  CHECK(g.act(0, "right", 14).answer == "ok");
  CHECK(g.squirrel(0).heading == Heading::East);
  CHECK(g.act(0, "look", 15).answer == "nothing");
}

TEST_CASE("feel is the energy in percent, rounded; the clock starves a squirrel", "[squirrel-game]") {
  Game g = four_squirrels();
  CHECK(g.act(1, "feel", 0).answer == "100");
  CHECK(g.act(1, "feel", 1484).answer == "51");   // 1516 / 3000 = 50.53%
  CHECK(g.act(1, "feel", 1516).answer == "49");
  CHECK_FALSE(g.starve_if_due(1, 3000));   // alive while the clock is at its expiry time
  CHECK(g.starve_if_due(1, 3000.5));
  CHECK(g.squirrel(1).fate == Fate::Starved);
  CHECK(g.energy(1, 3001) == 0);
}

TEST_CASE("picking, dropping and eating acorns", "[squirrel-game]") {
  World w;
  w.add_acorns({0, 29}, 3);
  Game g = four_squirrels(std::move(w));
  CHECK(g.act(0, "smell", 0).answer == "(3 0)");
  Outcome o = g.act(0, "pick", 4);
  CHECK(o.answer == "ok");
  CHECK(o.duration == 30);
  CHECK(g.act(0, "pick", 34).answer == "ok");
  CHECK(g.act(0, "pick", 64).answer == "fail");   // two in its paws already
  CHECK(g.squirrel(0).carrying == 2);
  CHECK(g.world().acorns({0, 29}) == 1);
  o = g.act(0, "eat", 1000);
  CHECK(o.answer == "ok");
  CHECK(o.duration == 60);
  CHECK(g.energy(0, 1000) == Approx(3000));   // 2000 + 2700, capped at 3000 above now
  CHECK(g.squirrel(0).eaten == 1);
  CHECK(g.act(0, "drop", 1060).answer == "ok");
  CHECK(g.act(0, "drop", 1090).answer == "fail");   // nothing left to drop
  CHECK(g.act(0, "eat", 1120).answer == "fail");
  CHECK(g.world().acorns({0, 29}) == 2);
  CHECK(g.act(1, "pick", 0).answer == "fail");   // no acorn where Skwirl is
}

TEST_CASE("no picking while another squirrel is on the cell", "[squirrel-game]") {
  World w;
  w.add_acorns({0, 1}, 1);
  Game g = four_squirrels(std::move(w));
  g.act(2, "right", 0);   // Edgy at (0,0) turns south
  g.act(2, "forward", 1);
  CHECK(g.act(2, "smell", 2).answer == "(1 0)");
  // Nutty walks up the west edge from (0,29) to (0,1).
  for (int i = 0; i < 28; ++i) REQUIRE(g.act(0, "forward", 2 + i).answer == "ok");
  CHECK(g.squirrel(0).cell == Cell{0, 1});
  CHECK(g.act(2, "smell", 40).answer == "(1 1)");
  CHECK(g.act(2, "pick", 44).answer == "fail");
  g.act(0, "forward", 74);
  CHECK(g.act(2, "pick", 75).answer == "ok");
}

TEST_CASE("the first drop that makes a pile of four wins", "[squirrel-game]") {
  World w;
  w.add_acorns({0, 29}, 3);
  w.add_acorns({0, 28}, 1);
  Game g = four_squirrels(std::move(w));
  g.act(0, "forward", 0);
  g.act(0, "pick", 1);
  g.act(0, "right", 31);
  g.act(0, "right", 32);
  g.act(0, "forward", 33);
  CHECK_FALSE(g.winner());
  Outcome o = g.act(0, "drop", 34);
  CHECK(o.answer == "ok");
  CHECK(o.won);
  CHECK(g.winner() == 0);
  CHECK(g.squirrel(0).fate == Fate::Won);
  CHECK(g.over(35));
}

TEST_CASE("building a wall ahead, once", "[squirrel-game]") {
  Game g = four_squirrels();
  Outcome o = g.act(2, "build", 0);   // Edgy at (0,0) facing east
  CHECK(o.answer == "ok");
  CHECK(o.duration == 40);
  CHECK(g.world().blocked({0, 0}, Heading::East));
  CHECK(g.act(2, "build", 40).answer == "fail");
  CHECK(g.act(2, "look", 80).answer == "wall");
}

TEST_CASE("listen: squirrels within 6 cells, unwalled, in the listener's frame", "[squirrel-game]") {
  Game g = four_squirrels();
  CHECK(g.act(0, "listen", 0).answer == "()");
  // Bring Edgy (from (0,0), facing east) to (2,24) and Nutty (from (0,29)) to (0,27).
  g.act(2, "right", 0);
  for (int i = 0; i < 24; ++i) g.act(2, "forward", 1 + i);
  g.act(2, "left", 30);
  g.act(2, "forward", 31);
  g.act(2, "forward", 32);
  g.act(0, "forward", 33);
  g.act(0, "forward", 34);
  REQUIRE(g.squirrel(2).cell == Cell{2, 24});
  REQUIRE(g.squirrel(0).cell == Cell{0, 27});
  // Edgy is at dx = 2, dy = -3 from Nutty; Nutty faces north: (dx -dy).
  CHECK(g.act(0, "listen", 40).answer == "((2 3))");
  g.act(0, "right", 80);   // east: (dy dx)
  CHECK(g.act(0, "listen", 81).answer == "((-3 2))");
  g.act(0, "right", 121);   // south: (-dx dy)
  CHECK(g.act(0, "listen", 122).answer == "((-2 -3))");
  g.act(0, "right", 162);   // west: (-dy -dx)
  CHECK(g.act(0, "listen", 163).answer == "((3 -2))");
  // Edgy faces east; Nutty is at dx = -2, dy = 3 from it: (dy dx).
  CHECK(g.act(2, "listen", 200).answer == "((3 -2))");
  // A wall between them cuts the sound, both ways.
  g.act(0, "right", 240);   // Nutty faces north again
  CHECK(g.act(0, "build", 241).answer == "ok");   // between (0,26) and (0,27)
  CHECK(g.act(0, "listen", 290).answer == "()");
  CHECK(g.act(2, "listen", 290).answer == "()");
  // Out of range: more than 6 cells away in either direction.
  CHECK(g.act(1, "listen", 0).answer == "()");
}

TEST_CASE("quit, garbage and unknown actions", "[squirrel-game]") {
  World w;
  w.add_acorns({49, 0}, 1);
  Game g = four_squirrels(std::move(w));
  Outcome o = g.act(3, "fly", 0);
  CHECK(o.answer == "(left right forward pick drop eat build feel look smell listen quit)");
  CHECK(o.duration == 1);
  CHECK(g.squirrel(3).fate == Fate::Playing);
  o = g.act(3, "quit", 1);
  CHECK(o.answer == "ok");
  CHECK(o.left);
  CHECK(g.squirrel(3).fate == Fate::Quit);
  // A squirrel that leaves drops what it carried where it is.
  REQUIRE(g.act(1, "pick", 0).answer == "ok");
  CHECK(g.world().acorns({49, 0}) == 0);
  g.leave(1, Fate::Expelled, 40);
  CHECK(g.world().acorns({49, 0}) == 1);
  CHECK(g.squirrel(1).carrying == 0);
  CHECK(g.anyone_playing());
  g.leave(0, Fate::Disconnected, 41);
  g.leave(2, Fate::Disconnected, 42);
  CHECK_FALSE(g.anyone_playing());
  CHECK(g.over(43));
}

TEST_CASE("a squirrel that joins late plays from then on", "[squirrel-game]") {
  Game g(World{});
  g.join(0);
  g.start(0);
  REQUIRE(g.join(500) == 1);
  CHECK(g.energy(1, 500) == Approx(3000));
  CHECK(g.energy(0, 500) == Approx(2500));
  CHECK(g.over(100000));
  CHECK_FALSE(g.over(99999));
}

TEST_CASE("the result line names the winner and every squirrel's numbers", "[squirrel-game]") {
  World w;
  w.add_acorns({0, 29}, 4);
  Game g(std::move(w));
  g.join(0);
  g.join(0);
  g.start(0);
  g.act(0, "pick", 0);
  g.act(0, "drop", 30);
  g.leave(1, Fate::Disconnected, 50);
  CHECK(result_line(g, 7, 60.7, "won") ==
        "(squirrel-world (seed 7) (time 60) (end won) (winner Nutty) (squirrels"
        " (Nutty won (acorns 0) (eaten 0) (energy 2939) (actions 2))"
        " (Skwirl disconnected (acorns 0) (eaten 0) (energy 0) (actions 0))"
        " (Edgy absent (acorns 0) (eaten 0) (energy 0) (actions 0))"
        " (Wally absent (acorns 0) (eaten 0) (energy 0) (actions 0))))");
}

TEST_CASE("the terminal's board shows the squirrels, the acorns and the walls", "[squirrel-game]") {
  World w;
  w.add_acorns({3, 2}, 2);
  w.build({5, 5}, Heading::East);
  w.build({7, 7}, Heading::South);
  Game g = four_squirrels(std::move(w));
  Snapshot s = take_snapshot(g, 10, std::vector<double>(4, 10.0), 1, 42, 0, "");
  std::vector<std::string> lines = render_board(s, {"an event"}, "q quits", false);
  REQUIRE(static_cast<int>(lines.size()) == board_rows(30, 1));
  for (int y = 0; y < 30; ++y) CHECK(static_cast<int>(lines[2 + y].size()) == board_columns(50));
  CHECK(lines[0].find("time 10 of 100000") != std::string::npos);
  CHECK(lines[0].find("seed 42") != std::string::npos);
  auto cell = [&](int x, int y) { return lines[2 + y][1 + 2 * x]; };
  auto east = [&](int x, int y) { return lines[2 + y][2 + 2 * x]; };
  CHECK(cell(0, 29) == '^');   // Nutty
  CHECK(cell(49, 0) == 'v');   // Skwirl
  CHECK(cell(0, 0) == '>');    // Edgy
  CHECK(cell(49, 29) == '<');  // Wally
  CHECK(cell(3, 2) == '2');
  CHECK(east(5, 5) == '|');
  CHECK(cell(7, 7) == '_');
  CHECK(cell(7, 8) == '.');
  CHECK(east(49, 10) == '|');   // the boundary
  CHECK(cell(10, 29) == '_');
  CHECK(lines[2 + 30].find("Nutty") != std::string::npos);
  CHECK(lines.back() == "an event");
  std::string json = snapshot_json(s);
  CHECK(json.find("\"acorns\":[[3,2,2]]") != std::string::npos);
  CHECK(json.find("\"name\":\"Edgy\",\"x\":0,\"y\":0,\"heading\":\"east\"") != std::string::npos);
  CHECK(json.find("\"seed\":\"42\"") != std::string::npos);
}
