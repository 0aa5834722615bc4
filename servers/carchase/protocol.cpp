// protocol.cpp — classifying the driver's lines and writing the sensor's reports.
#include "protocol.hpp"

#include <array>
#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "action.hpp"
#include "datum.hpp"

namespace carchase {

namespace {

constexpr std::array<std::pair<Command, const char*>, 6> kCommands{{
    {Command::RightTurn, "right-turn!"},
    {Command::LeftTurn, "left-turn!"},
    {Command::Straight, "straight!"},
    {Command::Go, "go!"},
    {Command::Stop, "stop!"},
    {Command::Reverse, "reverse!"},
}};

}  // namespace

const char* command_name(Command c) {
  for (const auto& [command, name] : kCommands)
    if (command == c) return name;
  return "?";
}

std::optional<Command> command_named(std::string_view name) {
  for (const auto& [command, n] : kCommands)
    if (name == n) return command;
  return std::nullopt;
}

void apply(Command c, Controls& controls) {
  switch (c) {
    case Command::RightTurn: controls.turn = 1; break;
    case Command::LeftTurn: controls.turn = -1; break;
    case Command::Straight: controls.turn = 0; break;
    case Command::Go: controls.throttle = 1; break;
    case Command::Stop: controls.throttle = 0; break;
    case Command::Reverse: controls.throttle = -1; break;
  }
}

DriverLine classify_driver_line(std::string_view line) {
  DriverLine d;
  for (unsigned char ch : line) {
    if ((ch < 0x20 && ch != '\t') || ch == 0x7f) {
      d.kind = DriverLine::Kind::Garbage;
      d.why = fmt::format("a control character (code {}) in {}", static_cast<int>(ch),
                          servers::string_literal(servers::abbreviate(line)));
      return d;
    }
  }
  servers::ActionLine parsed = servers::parse_action_line(line);
  switch (parsed.kind) {
    case servers::ActionLine::Kind::Blank:
      return d;
    case servers::ActionLine::Kind::Malformed:
      d.kind = DriverLine::Kind::Ignored;
      d.why = fmt::format("{} is not one datum: {}", servers::string_literal(servers::abbreviate(line)),
                          parsed.error);
      return d;
    case servers::ActionLine::Kind::Action:
      break;
  }
  const servers::Action& a = parsed.action;
  std::optional<Command> c = a.datum.is_symbol() ? command_named(a.name) : std::nullopt;
  if (!c) {
    d.kind = DriverLine::Kind::Ignored;
    d.why = fmt::format("{} is not a command of the JoyRide car", servers::abbreviate(a.text()));
    return d;
  }
  d.kind = DriverLine::Kind::Perform;
  d.command = *c;
  return d;
}

std::string object_detect_report(double distance) {
  double rounded = std::round(distance * 100) / 100;
  if (rounded == 0) return "(object-detect! 0)";
  return fmt::format("(object-detect! {})", servers::format_real(rounded));
}

}  // namespace carchase
