// protocol.hpp — the JoyRide car's protocol: the driver's commands and the sensor's reports.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "car.hpp"

namespace carchase {

// The endogenous actions the JoyRide car performs (the book's JoyRideCar.cs),
// each a bare symbol on a line of its own.
enum class Command { RightTurn, LeftTurn, Straight, Go, Stop, Reverse };

const char* command_name(Command c);   // "right-turn!", ...
// The command a symbol names, if any.
std::optional<Command> command_named(std::string_view name);
// What a command does to the car's controls: a turn or straight! sets the
// turn, go!, stop! and reverse! the throttle; the other stays as it was.
void apply(Command c, Controls& controls);

// What one line from the driver is:
// - Blank: nothing (spaces, a comment);
// - Perform: a command;
// - Ignored: a datum that is not one of the commands, or text that is not
//   one datum (the Unity car ignores both; `why` says what it was);
// - Garbage: not text at all (a control character other than a tab), so
//   not an ERGO driver: the connection is dropped.
// Lines longer than the limit are garbage too (the link counts them).
struct DriverLine {
  enum class Kind { Blank, Perform, Ignored, Garbage };
  Kind kind = Kind::Blank;
  Command command = Command::Stop;   // when Perform
  std::string why;                   // when Ignored or Garbage
};
DriverLine classify_driver_line(std::string_view line);

// The exogenous action of the look-ahead sensor: (object-detect! 12.35), the
// distance rounded to hundredths; (object-detect! 0) for 0.
std::string object_detect_report(double distance);

}  // namespace carchase
