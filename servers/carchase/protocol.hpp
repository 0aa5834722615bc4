// protocol.hpp — the JoyRide car's protocol: the driver's commands and the sensor's reports.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "car.hpp"
#include "line_splitter.hpp"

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

// What one line from the driver is, by the rules the Unity ErgoServer
// follows too (tests/carchase/protocol-cases.txt holds both to them):
// - Garbage: not text (a control character other than a tab), or longer
//   than the line limit: not an ERGO driver, so the connection is dropped;
// - Blank: nothing but spaces, tabs and a comment (from ';');
// - Perform: one of the commands, with spaces, tabs and a comment round it;
// - Ignored: anything else (the JoyRide car takes it, and ignores it).
// `why` says what an Ignored or Garbage line was.
struct DriverLine {
  enum class Kind { Blank, Perform, Ignored, Garbage };
  Kind kind = Kind::Blank;
  Command command = Command::Stop;   // when Perform
  std::string why;                   // when Ignored or Garbage
};
DriverLine classify_driver_line(std::string_view line);

// The driver's bytes as lines, cut at '\n' (a '\r' before it dropped) and
// classified; a last line without a newline is taken at the end. A line
// goes Garbage as soon as it is longer than max_line, without waiting for
// its end. Invariant: after a Garbage line, nothing more is produced.
class DriverStream {
 public:
  explicit DriverStream(std::size_t max_line) : splitter_(max_line) {}

  // Adds the bytes; appends the lines they complete (Blank ones included).
  void feed(const char* data, std::size_t size, std::vector<DriverLine>& out);
  // At the end of the stream.
  void finish(std::vector<DriverLine>& out);
  bool garbage() const { return garbage_; }

 private:
  void take(const servers::LineSplitter::Line& line, std::vector<DriverLine>& out);

  servers::LineSplitter splitter_;
  bool garbage_ = false;
};

// The look-ahead sensor's exogenous actions. An object at a distance:
// (object-detect! 12.35), rounded to hundredths (halves away from zero) and
// never below kMinObjectReport, so that a touching object is not taken for
// the 0 that means "clear"; and that nothing is ahead: (object-detect! 0).
constexpr double kMinObjectReport = 0.01;
std::string object_detected_report(double distance);
std::string object_gone_report();

// Why a second driver is refused while driver `driver`, connected from
// `peer` ("127.0.0.1:40312"), drives: "driver 1 (127.0.0.1:40312) is
// driving", sent as (refused "...") before it is closed.
std::string refusal_reason(int driver, const std::string& peer);

}  // namespace carchase
