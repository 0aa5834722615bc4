// action.cpp — turning data and lines into actions.
#include "action.hpp"

#include <fmt/format.h>

#include "datum_reader.hpp"

namespace servers {

Result<Action> action_from_datum(const Datum& d) {
  Action a;
  a.datum = d;
  if (d.is_symbol()) {
    a.name = d.text;
    return a;
  }
  if (d.is_list() && !d.items.empty() && d.items[0].is_symbol()) {
    a.name = d.items[0].text;
    a.args.assign(d.items.begin() + 1, d.items.end());
    return a;
  }
  return Result<Action>::failure(fmt::format(
      "{} is not an action (an action is a symbol or a list that starts with a symbol)",
      abbreviate(to_text(d))));
}

ActionLine parse_action_line(std::string_view line) {
  ActionLine result;
  DatumReader reader;
  std::vector<Datum> data;
  if (!reader.feed(line, data) || !reader.finish(data)) {
    result.kind = ActionLine::Kind::Malformed;
    result.error = fmt::format("column {}: {}", reader.error_column(), reader.error_message());
    return result;
  }
  if (data.empty()) return result;  // Blank
  if (data.size() > 1) {
    result.kind = ActionLine::Kind::Malformed;
    result.error = fmt::format("column {}: more than one datum on the line (one action per line)",
                               data[1].column);
    return result;
  }
  Result<Action> a = action_from_datum(data[0]);
  if (!a) {
    result.kind = ActionLine::Kind::Malformed;
    result.error = fmt::format("column {}: {}", data[0].column, a.error());
    return result;
  }
  result.kind = ActionLine::Kind::Action;
  result.action = std::move(a.value());
  return result;
}

std::string abbreviate(std::string_view text, std::size_t max) {
  if (text.size() <= max) return std::string(text);
  return std::string(text.substr(0, max > 3 ? max - 3 : 0)) + "...";
}

}  // namespace servers
