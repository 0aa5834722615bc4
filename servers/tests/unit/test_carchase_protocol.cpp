// test_carchase_protocol.cpp — units of the JoyRide car's protocol and the Patrol car's keys.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "carchase/keyboard.hpp"
#include "carchase/protocol.hpp"

using namespace carchase;

TEST_CASE("the six commands, by name and by effect", "[carchase][protocol]") {
  for (const char* name : {"right-turn!", "left-turn!", "straight!", "go!", "stop!", "reverse!"}) {
    auto c = command_named(name);
    REQUIRE(c);
    CHECK(std::string(command_name(*c)) == name);
  }
  CHECK_FALSE(command_named("fly!"));
  Controls k;
  apply(Command::Go, k);
  apply(Command::RightTurn, k);
  CHECK(k.throttle == 1);
  CHECK(k.turn == 1);
  apply(Command::Straight, k);
  CHECK(k.throttle == 1);
  CHECK(k.turn == 0);
  apply(Command::Reverse, k);
  apply(Command::LeftTurn, k);
  CHECK(k.throttle == -1);
  CHECK(k.turn == -1);
  apply(Command::Stop, k);
  CHECK(k.throttle == 0);
}

TEST_CASE("driver lines: commands, blanks, ignored data and garbage", "[carchase][protocol]") {
  DriverLine d = classify_driver_line("  go!  ");
  CHECK(d.kind == DriverLine::Kind::Perform);
  CHECK(d.command == Command::Go);
  CHECK(classify_driver_line("").kind == DriverLine::Kind::Blank);
  CHECK(classify_driver_line("  ; a comment").kind == DriverLine::Kind::Blank);
  d = classify_driver_line("fly!");
  CHECK(d.kind == DriverLine::Kind::Ignored);
  CHECK(d.why == "fly! is not a command of the JoyRide car");
  CHECK(classify_driver_line("(go!)").kind == DriverLine::Kind::Ignored);
  CHECK(classify_driver_line("(go! 3)").kind == DriverLine::Kind::Ignored);
  d = classify_driver_line("(go!");
  CHECK(d.kind == DriverLine::Kind::Ignored);
  CHECK(d.why.find("is not one datum") != std::string::npos);
  CHECK(classify_driver_line("\tstop!").kind == DriverLine::Kind::Perform);
  d = classify_driver_line(std::string("go!\x01", 4));
  CHECK(d.kind == DriverLine::Kind::Garbage);
  CHECK(d.why.find("code 1") != std::string::npos);
  CHECK(classify_driver_line(std::string("\0junk", 5)).kind == DriverLine::Kind::Garbage);
}

TEST_CASE("reports: (object-detect! D) in hundredths, never 0 for an object; 0 for clear", "[carchase][protocol]") {
  CHECK(object_detected_report(12.3456) == "(object-detect! 12.35)");
  CHECK(object_detected_report(48) == "(object-detect! 48.0)");
  CHECK(object_detected_report(0.001) == "(object-detect! 0.01)");
  CHECK(object_gone_report() == "(object-detect! 0)");
}

TEST_CASE("keys from terminal bytes, sequences cut anywhere", "[carchase][keyboard]") {
  KeyParser p;
  std::vector<Key> keys;
  p.feed("\x1b[A\x1b[D\x1bO", keys);
  p.feed("C q", keys);
  CHECK(keys == std::vector<Key>{Key::Up, Key::Left, Key::Right, Key::Space, Key::Quit});
  keys.clear();
  p.feed("\x1b[15~wasdx", keys);   // a function key is skipped
  CHECK(keys == std::vector<Key>{Key::Up, Key::Left, Key::Down, Key::Right});
}

TEST_CASE("the arrows: throttle until changed, turns for a while after a press", "[carchase][keyboard]") {
  using namespace std::chrono_literals;
  PatrolKeys k;
  auto t0 = PatrolKeys::Clock::now();
  k.press(Key::Up, t0);
  k.press(Key::Right, t0);
  Controls c = k.controls(t0 + 100ms);
  CHECK(c.throttle == 1);
  CHECK(c.turn == 1);
  c = k.controls(t0 + PatrolKeys::kTurnHold + 1ms);
  CHECK(c.throttle == 1);
  CHECK(c.turn == 0);
  k.press(Key::Left, t0 + 1s);
  k.press(Key::Down, t0 + 1s);
  c = k.controls(t0 + 1100ms);
  CHECK(c.throttle == -1);
  CHECK(c.turn == -1);
  k.press(Key::Space, t0 + 1200ms);
  c = k.controls(t0 + 1300ms);
  CHECK(c.throttle == 0);
  CHECK(c.turn == 0);
}
