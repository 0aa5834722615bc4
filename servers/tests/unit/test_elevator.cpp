// test_elevator.cpp — units of the elevator's state machine, input reader and frames.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "datum_reader.hpp"
#include "elevator.hpp"
#include "elevator_input.hpp"
#include "render.hpp"

using namespace servers;

namespace {

ElevatorAction act(const std::string& text) {
  DatumReader r;
  std::vector<Datum> d;
  REQUIRE(r.feed(text, d));
  REQUIRE(r.finish(d));
  REQUIRE(d.size() == 1);
  Result<ElevatorAction> a = elevator_action(d[0]);
  REQUIRE(a);
  return *a;
}

std::string action_error(const std::string& text) {
  DatumReader r;
  std::vector<Datum> d;
  REQUIRE(r.feed(text, d));
  REQUIRE(r.finish(d));
  Result<ElevatorAction> a = elevator_action(d[0]);
  REQUIRE_FALSE(a);
  return a.error();
}

}  // namespace

TEST_CASE("the elevator starts on floor 7 with buttons 3 and 5", "[elevator]") {
  Elevator e{ElevatorConfig{}};
  CHECK(e.floor() == 7);
  CHECK(e.buttons() == std::set<int>{3, 5});
  CHECK(e.buttons_text() == "buttons on: 3 5");
}

TEST_CASE("the basic elevator's plan runs to floor 1 with every button off", "[elevator]") {
  Elevator e{ElevatorConfig{}};
  const char* plan[] = {"(down 3)", "(turnoff 3)", "(up 5)", "(turnoff 5)", "(down 1)"};
  std::vector<std::string> lines;
  for (const char* p : plan) {
    ElevatorAction a = act(p);
    REQUIRE_FALSE(e.check(a));
    bool was_on = e.buttons().count(a.floor) > 0;
    e.apply(a);
    lines.push_back(e.completion_line(a, was_on));
  }
  CHECK(e.floor() == 1);
  CHECK(e.buttons().empty());
  CHECK(lines[0] == "(down 3): the car is at floor 3; buttons on: 3 5");
  CHECK(lines[1] == "(turnoff 3): button 3 is off; buttons on: 5");
  CHECK(lines[4] == "(down 1): the car is at floor 1; buttons on: none");
}

TEST_CASE("up needs a higher floor, down a lower one, every floor must exist", "[elevator]") {
  Elevator e{ElevatorConfig{}};
  CHECK(e.check(act("(up 3)")).value() ==
        "(up 3): the car is then at floor 7, and up needs a floor above it");
  CHECK(e.check(act("(up 7)")));
  CHECK(e.check(act("(down 7)")));
  CHECK(e.check(act("(down 9)")));
  CHECK(e.check(act("(up 11)")).value() == "(up 11): there is no floor 11 (the floors are 1 to 10)");
  CHECK(e.check(act("(down 0)")));
  CHECK_FALSE(e.check(act("(up 10)")));
  CHECK_FALSE(e.check(act("(turnoff 4)")));
  CHECK(e.check(act("(turnoff 12)")));
}

TEST_CASE("turning off a button that is off is allowed and said", "[elevator]") {
  Elevator e{ElevatorConfig{}};
  ElevatorAction a = act("(turnoff 4)");
  e.apply(a);
  CHECK(e.completion_line(a, false) == "(turnoff 4): button 4 was already off; buttons on: 3 5");
}

TEST_CASE("what is not an elevator action is refused", "[elevator]") {
  CHECK(action_error("(open-door)").find("is not an elevator action") != std::string::npos);
  CHECK(action_error("(up)") == "(up): up takes one floor number");
  CHECK(action_error("(up 1 2)") == "(up 1 2): up takes one floor number");
  CHECK(action_error("(up 2.5)") == "(up 2.5): the floor must be an integer, not 2.5");
  CHECK(action_error("(up three)") == "(up three): the floor must be an integer, not three");
  CHECK(action_error("42").find("42 is not an action") == 0);
  CHECK(action_error("(down 99999999999)") == "(down 99999999999): there is no floor 99999999999");
}

TEST_CASE("configurations are checked", "[elevator]") {
  CHECK_FALSE(check_config(ElevatorConfig{}));
  CHECK(check_config(ElevatorConfig{1, 1, {}}));
  CHECK(check_config(ElevatorConfig{5, 7, {}}));
  CHECK(check_config(ElevatorConfig{10, 7, {11}}));
}

TEST_CASE("input: one list of actions, read up to its closing parenthesis", "[elevator]") {
  ElevatorInput in{ElevatorConfig{}};
  std::vector<ElevatorAction> got;
  REQUIRE(in.feed("((down 3) (turnoff 3) (up 5)\n (turnoff 5) (down 1))\n(up 9) garbage(", got));
  CHECK(in.complete());
  REQUIRE(got.size() == 5);
  CHECK(got[4].text == "(down 1)");
  CHECK(got[3].line == 2);
  REQUIRE(in.finish(got));
  CHECK(got.size() == 5);
}

TEST_CASE("input: actions one after another until the end", "[elevator]") {
  ElevatorInput in{ElevatorConfig{}};
  std::vector<ElevatorAction> got;
  REQUIRE(in.feed("(up 10)\n(do", got));
  CHECK(got.size() == 1);
  REQUIRE(in.feed("wn 2)\n", got));
  CHECK(got.size() == 2);
  CHECK_FALSE(in.complete());
  REQUIRE(in.finish(got));
  CHECK(in.actions_read() == 2);
}

TEST_CASE("input: each action is checked against the state the actions before it leave",
          "[elevator]") {
  ElevatorInput in{ElevatorConfig{}};
  std::vector<ElevatorAction> got;
  CHECK_FALSE(in.feed("((down 3) (turnoff 3) (down 5))", got));
  CHECK(got.size() == 2);
  CHECK(in.error() ==
        "stdin:1:23: action 3, (down 5): the car is then at floor 3, and down needs a floor below it");
}

TEST_CASE("input: malformed text is refused with its position", "[elevator]") {
  std::vector<ElevatorAction> got;
  {
    ElevatorInput in{ElevatorConfig{}};
    CHECK(in.feed("((up 10) (down 2)", got));
    CHECK_FALSE(in.finish(got));
    CHECK(in.error() == "stdin:1:1: unbalanced parentheses: the list opened here is never closed");
  }
  {
    ElevatorInput in{ElevatorConfig{}};
    CHECK_FALSE(in.feed("#f\n", got));
    CHECK(in.error().find("#f is not a list of actions") != std::string::npos);
  }
  {
    ElevatorInput in{ElevatorConfig{}};
    CHECK_FALSE(in.feed("\n\n  ((up 10) (fly 3))", got));
    CHECK(in.error().find("stdin:3:12: (fly 3) is not an elevator action") == 0);
  }
  {
    ElevatorInput in{ElevatorConfig{}, "stdin", 64};
    CHECK_FALSE(in.feed("(" + std::string(100, 'x'), got));
    CHECK(in.error().find("a datum longer than 64 bytes") != std::string::npos);
  }
}

TEST_CASE("input: a quoted list, as the REPL prints a plan, is the plan", "[elevator]") {
  ElevatorInput in{ElevatorConfig{}};
  std::vector<ElevatorAction> got;
  REQUIRE(in.feed("'((up 9) (down 4))\n", got));
  CHECK(in.complete());
  REQUIRE(got.size() == 2);
  CHECK(got[1].text == "(down 4)");
}

TEST_CASE("input: the empty list is an empty plan", "[elevator]") {
  ElevatorInput in{ElevatorConfig{}};
  std::vector<ElevatorAction> got;
  REQUIRE(in.feed("()", got));
  CHECK(in.complete());
  CHECK(got.empty());
}

TEST_CASE("frames: the car passes every floor, then the action completes", "[elevator]") {
  Elevator e{ElevatorConfig{}};
  std::vector<Frame> f = frames_for(e, act("(down 3)"), 2.0);
  REQUIRE(f.size() == 5);
  CHECK(f[0].car == 7);
  CHECK(f[1].car == 6);
  CHECK(f[4].car == 3);
  CHECK(f[4].completes);
  CHECK_FALSE(f[3].completes);
  CHECK(f[0].seconds == 0.5);
  CHECK(f[4].status == "(down 3): arrived at floor 3");
  e.apply(act("(down 3)"));
  f = frames_for(e, act("(turnoff 3)"), 2.0);
  REQUIRE(f.size() == 2);
  CHECK(f[0].highlight == 3);
  CHECK(f[1].buttons == std::set<int>{5});
  CHECK(f[1].completes);
}

TEST_CASE("render draws the shaft, the numbers, the buttons and the car", "[elevator]") {
  Frame f;
  f.car = 7;
  f.buttons = {3, 5};
  f.status = "(down 3): going down, at floor 7";
  std::vector<std::string> s = render(10, f, "q quits", false);
  REQUIRE(static_cast<int>(s.size()) == render_rows(10));
  CHECK(s[2] == "  10     |     |");
  CHECK(s[2 + 10 - 7] == "   7     |[ 7 ]|");
  CHECK(s[2 + 10 - 5] == "   5   o |     |");
  CHECK(s[2 + 10 - 3] == "   3   o |     |");
  CHECK(s[2 + 10 - 1] == "   1     |     |");
  CHECK(s[13] == "  (down 3): going down, at floor 7");
  CHECK(s[14] == "  q quits");
  for (const std::string& line : s) CHECK(static_cast<int>(line.size()) <= render_columns());
  std::vector<std::string> colored = render(10, f, "q quits", true);
  CHECK(colored[2 + 10 - 7].find("\x1b[") != std::string::npos);
}
