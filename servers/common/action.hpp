// action.hpp — an action as a robot manager sees it: a name and data arguments.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "datum.hpp"
#include "result.hpp"

namespace servers {

// An action is written as a symbol (sonar-request!) or as a list that starts
// with a symbol ((move! 2.5), (up 3)). Invariant: `name` is that symbol, `args`
// the remaining elements, `datum` the whole action as read.
struct Action {
  std::string name;
  std::vector<Datum> args;
  Datum datum;

  std::string text() const { return to_text(datum); }
};

// The action a datum denotes, or why it is not one.
Result<Action> action_from_datum(const Datum& d);

// What one line of a peer holds.
struct ActionLine {
  enum class Kind { Blank, Action, Malformed };
  Kind kind = Kind::Blank;
  Action action;       // when Kind::Action
  std::string error;   // when Kind::Malformed: "column C: what is wrong"
};

// Reads one line (without its newline) as exactly one action. A line of only
// spaces or a comment is Blank. Nothing is evaluated.
ActionLine parse_action_line(std::string_view line);

// `text` shortened to at most `max` bytes for a log message ("..." marks a cut).
std::string abbreviate(std::string_view text, std::size_t max = 80);

}  // namespace servers
