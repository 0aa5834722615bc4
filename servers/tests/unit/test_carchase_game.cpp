// test_carchase_game.cpp — units of a CarChase game: commands a frame, the chaser, the end, the view.
#include <catch2/catch.hpp>

#include <string>

#include "carchase/game.hpp"
#include "carchase/view.hpp"

using namespace carchase;

namespace {

GameConfig config(PatrolDriver patrol, std::uint64_t seed = 5) {
  GameConfig c;
  c.terrain.seed = seed;
  c.patrol = patrol;
  return c;
}

}  // namespace

TEST_CASE("nothing moves before the game starts", "[carchase][game]") {
  Game g(config(PatrolDriver::Chaser));
  g.queue(Command::Go);
  FrameOutcome o = g.step();
  CHECK_FALSE(o.performed);
  CHECK(g.world().frame() == 0);
}

TEST_CASE("one command a frame, in order", "[carchase][game]") {
  Game g(config(PatrolDriver::Parked));
  g.start();
  CHECK(g.queue(Command::Go));
  CHECK(g.queue(Command::RightTurn));
  FrameOutcome a = g.step();
  REQUIRE(a.performed);
  CHECK(*a.performed == Command::Go);
  CHECK(g.world().joyride().controls.turn == 0);
  FrameOutcome b = g.step();
  REQUIRE(b.performed);
  CHECK(*b.performed == Command::RightTurn);
  CHECK_FALSE(g.step().performed);
  CHECK(g.last_command() == "right-turn!");
  CHECK(g.world().joyride().speed() > 0);
}

TEST_CASE("a line the car ignores takes its frame, as in the Unity game", "[carchase][game]") {
  Game g(config(PatrolDriver::Parked));
  g.start();
  CHECK(g.queue(std::nullopt));
  CHECK(g.queue(Command::Go));
  CHECK_FALSE(g.step().performed);
  CHECK(g.world().frame() == 1);
  FrameOutcome b = g.step();
  REQUIRE(b.performed);
  CHECK(*b.performed == Command::Go);
}

TEST_CASE("the queue is bounded", "[carchase][game]") {
  Game g(config(PatrolDriver::Parked));
  for (std::size_t i = 0; i < Game::kMaxQueued; ++i) REQUIRE(g.queue(Command::Go));
  CHECK_FALSE(g.wants_more());
  CHECK_FALSE(g.queue(Command::Stop));
}

TEST_CASE("the chaser catches a JoyRide car that does not move", "[carchase][chaser]") {
  for (std::uint64_t seed : {1, 2, 3}) {
    Game g(config(PatrolDriver::Chaser, seed));
    g.start();
    while (!g.over() && g.world().seconds() < 60) g.step();
    INFO("seed " << seed);
    CHECK(g.end() == Game::End::Caught);
    CHECK(g.result_line().find("the Patrol car touched its rear bumper") != std::string::npos);
  }
}

TEST_CASE("the time limit ends the game with its result line", "[carchase][game]") {
  GameConfig c = config(PatrolDriver::Parked);
  c.time_limit = 2;
  Game g(c);
  g.start();
  g.queue(Command::Go);
  while (!g.over()) g.step();
  CHECK(g.end() == Game::End::TimeUp);
  CHECK(g.world().frame() == 120);
  std::string line = g.result_line();
  CHECK(line.rfind("JoyRide survived 2.00 s (120 frames, ", 0) == 0);
  CHECK(line.find("): the time limit was reached") != std::string::npos);
}

TEST_CASE("the keyboard's keys drive the Patrol car", "[carchase][game]") {
  Game g(config(PatrolDriver::Keyboard));
  g.start();
  Controls keys;
  keys.throttle = 1;
  g.set_patrol_keys(keys);
  for (int i = 0; i < 60; ++i) g.step();
  CHECK(g.world().patrol().speed() > 20);
}

TEST_CASE("the view draws the field, both cars, the rocks and the status", "[carchase][view]") {
  Game g(config(PatrolDriver::Parked));
  ViewText text{"waiting on 127.0.0.1:8123", "q quits"};
  std::vector<std::string> lines = render(g, text, 30, 100, false);
  REQUIRE(lines.size() == 30);
  std::string all;
  for (const std::string& l : lines) {
    CHECK(l.size() <= 100);
    all += l + "\n";
  }
  CHECK(all.find('J') != std::string::npos);
  CHECK(all.find('P') != std::string::npos);
  CHECK(all.find('#') != std::string::npos);
  CHECK(all.find('.') != std::string::npos);   // the look-ahead zone
  CHECK(lines[0].rfind("+---", 0) == 0);
  CHECK(lines[27].rfind("CarChase  0.00 s", 0) == 0);
  CHECK(lines[28] == "driver: waiting on 127.0.0.1:8123 | last: none | report: none");
  CHECK(lines[29] == "q quits");
}
