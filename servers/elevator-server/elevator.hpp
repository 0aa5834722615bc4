// elevator.hpp — the elevator of Section 6.1: its state, its actions, and their checks.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "datum.hpp"
#include "result.hpp"

namespace servers {

struct ElevatorConfig {
  int floors = 10;                 // floors 1..floors
  int start_floor = 7;
  std::vector<int> buttons = {3, 5};
};

// (up n), (down n) or (turnoff n). Invariant: floor is an integer written in
// the action; `text` is the action as written; line/column where it was read.
struct ElevatorAction {
  enum class Kind { Up, Down, Turnoff };
  Kind kind = Kind::Up;
  int floor = 1;
  std::string text;
  int line = 1, column = 1;
};

// The action a datum denotes, or why it is not an elevator action. The floor
// range and the car's position are checked later, by Elevator::check.
Result<ElevatorAction> elevator_action(const Datum& d);

// The car and the call buttons. Invariants: 1 <= floor() <= floors(); every
// button is a floor in 1..floors().
class Elevator {
 public:
  explicit Elevator(const ElevatorConfig& c);

  int floor() const { return floor_; }
  int floors() const { return floors_; }
  const std::set<int>& buttons() const { return buttons_; }

  // Why the action cannot be done now (as the book's BAT says: up needs a
  // higher floor, down a lower one; every floor must exist), or nothing.
  std::optional<std::string> check(const ElevatorAction& a) const;
  // Does a checked action.
  void apply(const ElevatorAction& a);

  // "buttons on: 3 5" or "buttons on: none".
  std::string buttons_text() const;
  // The line printed once an action is done: "(down 3): the car is at floor 3; buttons on: 5".
  // `was_on`: whether a turned-off button was on before.
  std::string completion_line(const ElevatorAction& a, bool was_on) const;

 private:
  int floors_;
  int floor_;
  std::set<int> buttons_;
};

// Checks a configuration (floors 2..99, start and buttons among them).
std::optional<std::string> check_config(const ElevatorConfig& c);

}  // namespace servers
