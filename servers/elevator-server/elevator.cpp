// elevator.cpp — Elevator and elevator_action.
#include "elevator.hpp"

#include <fmt/format.h>

#include "action.hpp"

namespace servers {

Result<ElevatorAction> elevator_action(const Datum& d) {
  using R = Result<ElevatorAction>;
  Result<Action> a = action_from_datum(d);
  if (!a) return R::failure(a.error());
  const std::string text = abbreviate(to_text(d));
  ElevatorAction e;
  if (a->name == "up") {
    e.kind = ElevatorAction::Kind::Up;
  } else if (a->name == "down") {
    e.kind = ElevatorAction::Kind::Down;
  } else if (a->name == "turnoff") {
    e.kind = ElevatorAction::Kind::Turnoff;
  } else {
    return R::failure(fmt::format(
        "{} is not an elevator action (they are (up n), (down n) and (turnoff n))", text));
  }
  if (a->args.size() != 1)
    return R::failure(fmt::format("{}: {} takes one floor number", text, a->name));
  const Datum& n = a->args[0];
  if (!n.is_number() || !n.integer)
    return R::failure(fmt::format("{}: the floor must be an integer, not {}", text,
                                  abbreviate(to_text(n))));
  if (n.integer_value < -1000000 || n.integer_value > 1000000)
    return R::failure(fmt::format("{}: there is no floor {}", text, n.text));
  e.floor = static_cast<int>(n.integer_value);
  e.text = to_text(d);
  e.line = d.line;
  e.column = d.column;
  return e;
}

std::optional<std::string> check_config(const ElevatorConfig& c) {
  if (c.floors < 2 || c.floors > 99)
    return fmt::format("the elevator has 2 to 99 floors, not {}", c.floors);
  if (c.start_floor < 1 || c.start_floor > c.floors)
    return fmt::format("the car cannot start on floor {}: the floors are 1 to {}", c.start_floor,
                       c.floors);
  for (int b : c.buttons)
    if (b < 1 || b > c.floors)
      return fmt::format("there is no call button {}: the floors are 1 to {}", b, c.floors);
  return std::nullopt;
}

Elevator::Elevator(const ElevatorConfig& c)
    : floors_(c.floors), floor_(c.start_floor), buttons_(c.buttons.begin(), c.buttons.end()) {}

std::optional<std::string> Elevator::check(const ElevatorAction& a) const {
  if (a.floor < 1 || a.floor > floors_)
    return fmt::format("{}: there is no floor {} (the floors are 1 to {})", a.text, a.floor,
                       floors_);
  switch (a.kind) {
    case ElevatorAction::Kind::Up:
      if (a.floor <= floor_)
        return fmt::format("{}: the car is then at floor {}, and up needs a floor above it",
                           a.text, floor_);
      break;
    case ElevatorAction::Kind::Down:
      if (a.floor >= floor_)
        return fmt::format("{}: the car is then at floor {}, and down needs a floor below it",
                           a.text, floor_);
      break;
    case ElevatorAction::Kind::Turnoff:
      break;
  }
  return std::nullopt;
}

void Elevator::apply(const ElevatorAction& a) {
  if (a.kind == ElevatorAction::Kind::Turnoff)
    buttons_.erase(a.floor);
  else
    floor_ = a.floor;
}

std::string Elevator::buttons_text() const {
  if (buttons_.empty()) return "buttons on: none";
  std::string s = "buttons on:";
  for (int b : buttons_) s += fmt::format(" {}", b);
  return s;
}

std::string Elevator::completion_line(const ElevatorAction& a, bool was_on) const {
  if (a.kind == ElevatorAction::Kind::Turnoff)
    return fmt::format("{}: button {} {}; {}", a.text, a.floor, was_on ? "is off" : "was already off",
                       buttons_text());
  return fmt::format("{}: the car is at floor {}; {}", a.text, floor_, buttons_text());
}

}  // namespace servers
