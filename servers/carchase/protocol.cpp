// protocol.cpp — classifying the driver's lines and writing the sensor's reports.
#include "protocol.hpp"

#include <algorithm>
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
  std::string_view action = line.substr(0, line.find(';'));
  const std::size_t first = action.find_first_not_of(" \t");
  if (first == std::string_view::npos) return d;   // Blank
  action = action.substr(first, action.find_last_not_of(" \t") + 1 - first);
  if (std::optional<Command> c = command_named(action)) {
    d.kind = DriverLine::Kind::Perform;
    d.command = *c;
    return d;
  }
  d.kind = DriverLine::Kind::Ignored;
  servers::ActionLine parsed = servers::parse_action_line(line);
  if (parsed.kind == servers::ActionLine::Kind::Malformed)
    d.why = fmt::format("{} is not one datum: {}", servers::string_literal(servers::abbreviate(line)),
                        parsed.error);
  else
    d.why = fmt::format("{} is not a command of the JoyRide car", servers::abbreviate(action));
  return d;
}

void DriverStream::take(const servers::LineSplitter::Line& line, std::vector<DriverLine>& out) {
  if (garbage_) return;
  DriverLine d;
  if (line.overlong) {
    d.kind = DriverLine::Kind::Garbage;
    d.why = fmt::format("a line longer than the limit of {} bytes", splitter_.max_line());
  } else {
    d = classify_driver_line(line.text);
  }
  garbage_ = d.kind == DriverLine::Kind::Garbage;
  out.push_back(std::move(d));
}

void DriverStream::feed(const char* data, std::size_t size, std::vector<DriverLine>& out) {
  if (garbage_) return;
  std::vector<servers::LineSplitter::Line> lines;
  splitter_.feed(data, size, lines);
  for (const servers::LineSplitter::Line& l : lines) take(l, out);
  if (splitter_.overlong()) {   // the line has gone over the limit: no need to wait for its end
    servers::LineSplitter::Line l;
    l.overlong = true;
    take(l, out);
  }
}

void DriverStream::finish(std::vector<DriverLine>& out) {
  if (garbage_) return;
  if (std::optional<servers::LineSplitter::Line> last = splitter_.finish()) take(*last, out);
}

std::string object_detected_report(double distance) {
  double rounded = std::max(kMinObjectReport, std::round(distance * 100) / 100);
  return fmt::format("(object-detect! {})", servers::format_real(rounded));
}

std::string object_gone_report() { return "(object-detect! 0)"; }

std::string refusal_reason(int driver, const std::string& peer) {
  return fmt::format("driver {} ({}) is driving", driver, peer);
}

}  // namespace carchase
