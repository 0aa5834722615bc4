// elevator_input.cpp — ElevatorInput.
#include "elevator_input.hpp"

#include <fmt/format.h>

#include "action.hpp"

namespace servers {

ElevatorInput::ElevatorInput(const ElevatorConfig& config, std::string source_name,
                             std::size_t max_datum)
    : source_(std::move(source_name)), reader_(max_datum), planned_(config) {}

void ElevatorInput::fail(int line, int column, const std::string& message) {
  if (error_.empty()) error_ = fmt::format("{}:{}:{}: {}", source_, line, column, message);
}

bool ElevatorInput::accept(const Datum& d, std::vector<ElevatorAction>& out) {
  Result<ElevatorAction> a = elevator_action(d);
  if (!a) {
    fail(d.line, d.column, a.error());
    return false;
  }
  if (auto why = planned_.check(*a)) {
    fail(d.line, d.column, fmt::format("action {}, {}", count_ + 1, *why));
    return false;
  }
  planned_.apply(*a);
  ++count_;
  out.push_back(*a);
  return true;
}

bool ElevatorInput::take(std::vector<Datum>& data, std::vector<ElevatorAction>& out) {
  for (const Datum& datum : data) {
    if (complete_) break;  // the list is read; the rest is not for us
    // '((up 9) (down 4)), as ergo's -e and REPL print a plan, is the plan.
    const bool quoted = datum.is_list() && datum.items.size() == 2 && datum.items[0].is_symbol("quote");
    const Datum& d = quoted ? datum.items[1] : datum;
    if (d.kind == Datum::Kind::Boolean && !d.boolean) {
      fail(d.line, d.column,
           "#f is not a list of actions (did the ERGO program find no execution?)");
      return false;
    }
    // A list of lists (or the empty list) is the whole plan.
    if (d.is_list() && (d.items.empty() || d.items[0].is_list())) {
      for (const Datum& item : d.items)
        if (!accept(item, out)) return false;
      complete_ = true;
      continue;
    }
    if (!accept(d, out)) return false;
  }
  data.clear();
  return true;
}

bool ElevatorInput::feed(std::string_view text, std::vector<ElevatorAction>& out) {
  if (failed()) return false;
  if (complete_) return true;
  std::vector<Datum> data;
  bool ok = reader_.feed(text, data);
  if (!take(data, out)) return false;
  if (!ok && !complete_) {
    error_ = fmt::format("{}:{}", source_, reader_.error());
    return false;
  }
  return true;
}

bool ElevatorInput::finish(std::vector<ElevatorAction>& out) {
  if (failed()) return false;
  if (complete_) return true;
  std::vector<Datum> data;
  bool ok = reader_.finish(data);
  if (!take(data, out)) return false;
  if (!ok) {
    error_ = fmt::format("{}:{}", source_, reader_.error());
    return false;
  }
  return true;
}

}  // namespace servers
