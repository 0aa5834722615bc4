// elevator_input.hpp — reads the elevator's actions from a text stream, checking each.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "datum_reader.hpp"
#include "elevator.hpp"

namespace servers {

// The input is either one list of actions, ((down 3) (turnoff 3) ...), as
// ERGO prints a plan, read up to its closing parenthesis (what follows is not
// read), or actions one after another, (up 10) (down 2), until the end of the
// input. A quoted list, '((up 10) (down 2)), as ergo's REPL prints it, is the
// same list. Each action is checked when it is read, against the state the
// elevator will be in after the actions before it, so a bad plan is refused
// before the car moves for it. Invariant: after an error, nothing more is
// accepted and error() says what and where ("stdin:LINE:COL: ...").
class ElevatorInput {
 public:
  ElevatorInput(const ElevatorConfig& config, std::string source_name = "stdin",
                std::size_t max_datum = 1 << 20);

  // Feeds text; appends every action it completes (checked) to `out`.
  // Returns false on error.
  bool feed(std::string_view text, std::vector<ElevatorAction>& out);
  // The end of the input. Returns false on error (an unfinished list...).
  bool finish(std::vector<ElevatorAction>& out);

  // A whole list of actions has been read: no more input is wanted.
  bool complete() const { return complete_; }
  bool failed() const { return !error_.empty(); }
  const std::string& error() const { return error_; }
  int actions_read() const { return count_; }

 private:
  bool take(std::vector<Datum>& data, std::vector<ElevatorAction>& out);
  bool accept(const Datum& d, std::vector<ElevatorAction>& out);
  void fail(int line, int column, const std::string& message);

  std::string source_;
  DatumReader reader_;
  Elevator planned_;
  bool complete_ = false;
  std::string error_;
  int count_ = 0;
};

}  // namespace servers
