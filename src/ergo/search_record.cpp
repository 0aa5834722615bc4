// search_record.cpp — recording a search (steps, backtracks, its deepest failures) and explaining it.
#include "ergo/search_record.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <unordered_set>

#include "core/code.hpp"
#include "data/equal.hpp"
#include "data/port.hpp"
#include "ergo/bat.hpp"
#include "print/printer.hpp"

namespace ergo {

namespace {

constexpr size_t kCodesWalked = 64;    // procedures looked into for the fluents a condition reads
constexpr size_t kValueChars = 60;     // a fluent's value is cut there

// The fluent cells a procedure may read: those its code refers to, and
// those of the global procedures and lambdas it refers to, in order of
// first appearance (a bounded walk).
class FluentsRead {
 public:
  explicit FluentsRead(std::vector<Value>& cells) : cells_(cells) {}
  void procedure(Value p) {
    if (!is_closure(p)) return;
    Value code = closure_code(p);
    this->code(code);
    const CodeInfo* ci = code_info(code);
    for (uint32_t i = 0; i < ci->nfree; ++i) procedure(closure_free(p)[i]);
  }

 private:
  void code(Value code) {
    if (!seen_.insert(code.bits()).second || seen_.size() > kCodesWalked) return;
    const CodeInfo* ci = code_info(code);
    for (uint32_t i = 0; i < ci->nconsts; ++i) {
      Value c = ci->consts[i];
      if (is_type(c, Type::Cell)) {
        if (c.as_object()->has(kCellFluent)) {
          bool known = false;
          for (Value x : cells_) known = known || x == c;
          if (!known) cells_.push_back(c);
        } else if (is_closure(cell_value(c))) {
          procedure(cell_value(c));
        }
      } else if (is_type(c, Type::Code)) {
        this->code(c);
      } else if (is_closure(c)) {
        procedure(c);
      }
    }
  }
  std::vector<Value>& cells_;
  std::unordered_set<uint64_t> seen_;
};

SrcLoc location_of(Value proc) {
  if (!is_closure(proc)) return SrcLoc{};
  return code_info(closure_code(proc))->loc;
}

// The text of the datum that starts at loc in its file, on one line, cut
// at 72 characters; "" when the file cannot be read.
std::string source_text(Interp& I, SrcLoc loc) {
  if (!loc.known()) return "";
  std::ifstream in(I.file_name(loc.file), std::ios::binary);
  if (!in) return "";
  std::string line;
  for (uint32_t n = 1; n < loc.line && std::getline(in, line); ++n) {}
  std::stringstream rest;
  rest << in.rdbuf();
  std::string text = rest.str();
  if (loc.col > text.size()) return "";
  text = text.substr(loc.col);
  // the extent of one datum: balanced brackets, outside strings, comments
  // and #\ characters; comments left out and white space run together
  std::string out;
  auto put = [&](char c) {
    if (c == '\n' || c == '\t' || c == '\r') c = ' ';
    if (c == ' ' && (out.empty() || out.back() == ' ')) return;
    if (c == ')' && !out.empty() && out.back() == ' ') out.pop_back();  // "x )" left by a comment
    out += c;
  };
  size_t i = 0;
  int depth = 0;
  bool started = false;
  while (i < text.size() && i < 4096) {
    char c = text[i];
    if (c == '"') {
      put(c);
      for (++i; i < text.size() && text[i] != '"'; ++i) {
        if (text[i] == '\\' && i + 1 < text.size()) put(text[i++]);
        put(text[i]);
      }
      if (i < text.size()) put('"');
    } else if (c == ';') {
      while (i < text.size() && text[i] != '\n') ++i;
      put(' ');
      continue;
    } else if (c == '#' && i + 1 < text.size() && text[i + 1] == '\\') {
      put(c);
      put(text[++i]);
      if (i + 1 < text.size()) put(text[++i]);
    } else if (c == '(' || c == '[') {
      ++depth;
      started = true;
      put(c);
    } else if (c == ')' || c == ']') {
      put(c);
      if (--depth <= 0) break;
    } else if (!started && depth == 0 && (c == ' ' || c == '\n' || c == '\t')) {
      break;  // the end of an atom
    } else {
      put(c);
    }
    ++i;
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  if (out.size() > 72) out = out.substr(0, 69) + "...";
  return out;
}

std::string shown(Interp& I, Value v, PrintStyle style = PrintStyle::Print) {
  std::string s = print_to_string(I, v, style);
  if (s.size() > kValueChars) s = s.substr(0, kValueChars - 3) + "...";
  return s;
}

std::string plural(uint64_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace

bool why_from_environment() {
  const char* w = std::getenv("ERGO_WHY");
  return w && *w && std::string(w) != "0";
}

WhyScope::WhyScope(Interp& interp, bool why) : I(interp) {
  ErgoState& E = ergo_state(I);
  saved_ = E.why_asked;
  E.why_asked = saved_ || why;
}
WhyScope::~WhyScope() { ergo_state(I).why_asked = saved_; }

SearchRecorder::SearchRecorder(Interp& interp, const char* who, bool progress)
    : I(interp),
      nested_(ergo_state(interp).searches_running > 0),
      uncaught_(std::uncaught_exceptions()),
      report_(std::make_unique<SearchReport>(interp.heap)),
      progress_(interp, who, progress) {
  report_->who = who;
  ++ergo_state(I).searches_running;
}

SearchRecorder::~SearchRecorder() {
  progress_.clear();
  --ergo_state(I).searches_running;
  if (finished_ || nested_) return;
  // Left by an error (an online run that stops, a Scheme error): keep the
  // record; explain it only when asked, and never let that throw here.
  if (std::uncaught_exceptions() > uncaught_) {
    report_->stopped = true;
    report_->steps = progress_.steps();
    try {
      ErgoState& E = ergo_state(I);
      if (E.why_asked || why_from_environment()) print_explanation(*report_);
      E.last_search = std::move(report_);
    } catch (...) {
    }
  }
}

void SearchRecorder::print_explanation(const SearchReport& r) {
  ErgoState& E = ergo_state(I);
  ++E.searches_running;  // the explanation runs no search
  std::string text;
  try {
    text = describe_search(I, r);
  } catch (...) {
    --E.searches_running;
    throw;
  }
  --E.searches_running;
  error_port(I).write(text);
  error_port(I).flush();
}

void SearchRecorder::performed(Value action) {
  ++performed_;
  report_->online = true;
  report_->performed = performed_;
  RootedValues& p = report_->path;
  if (p.size() >= 2 * kPathKept) {
    std::vector<Value> last(p.vec().end() - long(kPathKept), p.vec().end());
    p.clear();
    for (Value v : last) p.push_back(v);
  }
  p.push_back(action);
}

void SearchRecorder::record(FailCause cause, size_t depth, const std::function<Value(size_t)>& path_at,
                            Value subject, Value proc) {
  SearchReport& r = *report_;
  ErgoState& E = ergo_state(I);
  if (depth > r.deepest || (r.entries.empty() && r.more == 0)) {
    r.deepest = depth;
    r.entries.clear();
    r.more = 0;
    r.values.clear();
    entry_procs_ = 0;
    if (!r.online) {
      r.path.clear();
      size_t from = depth > kPathKept ? depth - kPathKept : 0;
      for (size_t i = from; i < depth; ++i) r.path.push_back(path_at(i));
    }
  }
  for (auto& e : r.entries) {
    if (e.cause == cause && e.proc == proc && (e.subject == subject || equal(I, e.subject, subject))) {
      ++e.count;
      return;
    }
  }
  if (r.entries.size() >= kEntriesKept) {
    ++r.more;
    return;
  }
  SearchReport::Entry e{cause, 1, subject, proc, 0, 0, nullptr};
  if (cause == FailCause::SearchFailed) e.inner = std::move(E.inner_search);
  r.values.push_back(subject);
  r.values.push_back(proc);
  r.nstates = E.multi() ? states::count(E.states) : 0;
  // the fluents that decided it: those of the prerequisite, for an action
  Value decider = cause == FailCause::SearchFailed ? kFalse : proc;  // (the search's own failures say)
  if (cause == FailCause::Prereq) {
    Value def = E.action_definition(subject);
    decider = def.is_false() ? kFalse : as_generic(def)->vals[kActPrereq];
  }
  std::vector<Value> cells;
  if (!E.multi()) FluentsRead(cells).procedure(decider);
  e.first_fluent = r.values.size();
  e.fluent_count = cells.size();
  for (Value c : cells) {
    r.values.push_back(cell_symbol(c));
    r.values.push_back(cell_value(c));
  }
  r.entries.push_back(e);
  entry_procs_ |= proc_bit(proc);
}

void SearchRecorder::finish(bool found, bool print) {
  progress_.clear();
  if (finished_) return;
  finished_ = true;
  report_->found = found;
  report_->steps = progress_.steps();
  ErgoState& E = ergo_state(I);
  if (nested_) {  // for the search around it to explain (FailCause::SearchFailed)
    E.inner_search = found ? nullptr : std::shared_ptr<SearchReport>(std::move(report_));
    return;
  }
  E.inner_search.reset();
  if (!found && (print || E.why_asked || why_from_environment())) print_explanation(*report_);
  E.last_search = std::move(report_);
}

namespace {

// The deepest point of a report and what failed there, each line after
// `indent`; `more` says the actions are after those of an outer search.
std::string describe_failures(Interp& I, const SearchReport& r, const std::string& indent, bool more) {
  std::string out;
  size_t depth = r.deepest;
  if (depth == 0) {
    out += indent + (more ? "The deepest point reached: its start, before any action of its own.\n"
                          : "The deepest point reached: the start, before any action.\n");
  } else {
    out += indent + "The deepest point reached: after " + plural(depth, more ? "more action" : "action",
                                                               more ? "more actions" : "actions") + ",";
    if (r.path.size() < depth) out += " ...";
    for (Value a : r.path.vec()) out += " " + shown(I, a, PrintStyle::Write);
    out += ".\n";
  }
  if (r.nstates > 0) out += indent + "(with " + std::to_string(r.nstates) + " possible states)\n";
  out += indent + "What failed there:\n";
  const std::string in = indent + "  ", in2 = indent + "    ";
  for (const auto& e : r.entries) {
    std::string times = e.count > 1 ? " (" + std::to_string(e.count) + " times)" : "";
    SrcLoc loc = location_of(e.proc);
    std::string where = I.format_srcloc(loc);
    std::string src = source_text(I, loc);
    auto located = [&](const std::string& text) {
      return in + (where.empty() ? std::string() : where + ": ") + text + "\n";
    };
    auto or_else = [&](const char* text) { return src.empty() ? std::string(text) : src; };
    switch (e.cause) {
      case FailCause::Prereq: {
        std::string what = "the prerequisite of " + shown(I, e.subject, PrintStyle::Write) + " is false" + times;
        out += where.empty() ? in + what + "\n" : located(src + ": " + what);
        Value def = ergo_state(I).action_definition(e.subject);
        SrcLoc ploc = def.is_false() ? SrcLoc{} : location_of(as_generic(def)->vals[kActPrereq]);
        std::string pwhere = I.format_srcloc(ploc);
        if (!pwhere.empty()) out += in2 + pwhere + ": " + source_text(I, ploc) + "\n";
        break;
      }
      case FailCause::Test:
        out += located(or_else("(:test ...)") + " is false" + times);
        break;
      case FailCause::NoElement:
        out += located(or_else("(:for-some ...)") + " has no element to try" + times);
        break;
      case FailCause::SearchFailed:
        out += located(or_else("(:search ...)") + " found nothing" + times);
        if (e.inner) {
          const SearchReport& inner = *e.inner;
          out += in2 + "Inside it (" + plural(inner.steps, "step", "steps") + ", " +
                 plural(inner.backtracks, "backtrack", "backtracks") + "):\n";
          if (inner.entries.empty() && inner.more == 0)
            out += in2 + "  Nothing failed: no branch of the search was tried.\n";
          else
            out += describe_failures(I, inner, in2 + "  ", true);
        }
        break;
      case FailCause::FailNode:
        out += in + ":fail" + times + "\n";
        break;
      case FailCause::Rejected:
        out += in + "the execution was not accepted (the answer was not y)" + times + "\n";
        break;
      case FailCause::Goal:
        out += located("the goal " + (src.empty() ? std::string() : src + " ") + "is false" + times);
        break;
      case FailCause::Pruned:
        out += located("#:prune " + (src.empty() ? std::string() : src + " ") + "is true" + times);
        break;
      case FailCause::Loop:
        out += in + "the state repeats an earlier one on the path (#:loop?)" + times + "\n";
        break;
      case FailCause::OtherStates:
        out += in + "the plan does not work in every possible state" + times + "\n";
        break;
    }
    if (e.fluent_count > 0) {
      out += in2 + "where ";
      for (size_t i = 0; i < e.fluent_count; ++i) {
        if (i > 0) out += ", ";
        out += std::string(symbol_name(r.values[e.first_fluent + 2 * i])) + " = " +
               shown(I, r.values[e.first_fluent + 2 * i + 1]);
      }
      out += "\n";
    }
  }
  if (r.more > 0) out += in + "and " + plural(r.more, "other failure", "other failures") + "\n";
  return out;
}

}  // namespace

std::string describe_search(Interp& I, const SearchReport& r) {
  std::string out;
  std::string counts = plural(r.steps, "step", "steps") + ", " + plural(r.backtracks, "backtrack", "backtracks");
  if (r.found) return r.who + " succeeded (" + counts + ").\n";
  if (r.online) {
    out += r.who + (r.stopped ? ": the online run stopped" : ": the online run failed") + " after " +
           plural(r.performed, "action", "actions") + " (" + counts + ").\n";
  } else if (r.stopped) {
    out += r.who + " was stopped by an error (" + counts + ").\n";
  } else {
    out += r.who + " found nothing (" + counts + ").\n";
  }
  if (!r.entries.empty() || r.more > 0) return out + describe_failures(I, r, "  ", false);
  if (r.online && !r.path.empty()) {
    out += "  The last actions performed:";
    if (r.path.size() < r.performed) out += " ...";
    for (Value a : r.path.vec()) out += " " + shown(I, a, PrintStyle::Write);
    out += ".\n";
  } else if (!r.stopped) {
    out += "  Nothing failed: no branch of the search was tried.\n";
  }
  return out;
}

namespace {

// (%ergo-why-text): the explanation of the last search, or #f before any.
Value p_ergo_why_text(Interp& I, Value*, int) {
  ErgoState& E = ergo_state(I);
  if (!E.last_search) return kFalse;
  return I.make_string(describe_search(I, *E.last_search));
}

}  // namespace

void register_search_record(Interp& I) { I.define_primitive("%ergo-why-text", p_ergo_why_text, 0, 0); }

}  // namespace ergo
