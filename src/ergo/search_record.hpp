// search_record.hpp — what a search did: its steps, backtracks, the deepest point it reached and what failed there (#:why, ,why, ERGO_WHY).
#pragma once

#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/interp.hpp"
#include "ergo/progress_line.hpp"

namespace ergo {

// Why one branch of a search failed.
enum class FailCause : uint8_t {
  Prereq,       // (:act a): the prerequisite of a is false (subject a, procedure its prerequisite)
  Test,         // (:test e) is false (procedure the thunk of e)
  NoElement,    // (:for-some v l ...) with an empty l (procedure the thunk of l)
  FailNode,     // :fail
  Rejected,     // 'offline: the execution was not accepted
  Goal,         // ergo-simplan: the goal is false after the actions (procedure the goal)
  Pruned,       // ergo-simplan: #:prune is true (procedure the prune thunk)
  Loop,         // ergo-simplan #:loop?: the state repeats one on the path
  OtherStates,  // ergo-simplan, several states: the plan fails in another possible state
  SearchFailed, // (:search p): the offline search of p found nothing (procedure the thunk of p)
};

// The record of one search, kept by the engine for ,why after the search.
// The deepest point is the largest number of actions on a path where a
// branch failed; `entries` are the failures at that depth (the first eight
// distinct ones), each with the values that the fluents its procedure
// reads had at its first occurrence.
struct SearchReport {
  explicit SearchReport(Heap& heap) : path(heap), values(heap) {}

  struct Entry {
    FailCause cause;
    uint64_t count;
    Value subject, proc;                // in `values` as well, which keeps them
    size_t first_fluent, fluent_count;  // (symbol, value) pairs in `values`
    std::shared_ptr<SearchReport> inner;  // SearchFailed: the report of that search
  };

  std::string who;           // "ergo-do", "ergo-simplan", ...
  bool found = false;        // the search succeeded
  bool stopped = false;      // an error ended it
  bool online = false;
  size_t performed = 0;      // online: the actions performed
  uint64_t steps = 0, backtracks = 0;
  size_t deepest = 0;        // actions before the deepest failure
  size_t nstates = 0;        // possible states (0: a single state)
  RootedValues path;         // the last actions before it (kPathKept at most)
  std::vector<Entry> entries;
  uint64_t more = 0;         // failures there beyond the entries kept
  RootedValues values;
};

// The recorder a search calls at a few points. Cheap when nothing fails:
// a step costs two counter updates. A search inside another one (:search,
// the planners' own calls) is nested: its report, when it finds nothing,
// goes to ErgoState::inner_search for the search around it, never to
// last_search, and it prints nothing.
class SearchRecorder {
 public:
  static constexpr size_t kPathKept = 40;
  static constexpr size_t kEntriesKept = 8;  // distinct failures kept at the deepest depth

  // who names the search in the report and the progress line; progress:
  // draw the progress line (standard error a terminal, after a second).
  SearchRecorder(Interp& I, const char* who, bool progress);
  ~SearchRecorder();
  SearchRecorder(const SearchRecorder&) = delete;
  SearchRecorder& operator=(const SearchRecorder&) = delete;

  // A step was made (progress_ counts them); the current path has `depth` actions.
  void step(size_t depth) { progress_.step(depth); }
  // The search went back to a choice point.
  void backtrack() { ++report_->backtracks; }
  // A branch failed after the `depth` actions path_at(0) .. path_at(depth - 1).
  template <class PathAt>
  void failed(FailCause cause, size_t depth, const PathAt& path_at, Value subject = kFalse, Value proc = kFalse) {
    if (depth < report_->deepest) return;
    // At the deepest depth with every entry taken, a failure none of whose
    // procedures it shares is one more (the common case of a long search:
    // each (:act a) has a fresh thunk), counted without a call.
    if (depth == report_->deepest && report_->entries.size() >= kEntriesKept && !(entry_procs_ & proc_bit(proc))) {
      ++report_->more;
      return;
    }
    record(cause, depth, std::function<Value(size_t)>(path_at), subject, proc);
  }
  // A branch failed after `depth` actions, with a procedure that is a new
  // object (no entry can have it): true if that is counted already, as
  // failed() would count it; false if failed() must be called.
  bool failed_fresh(size_t depth) {
    if (depth < report_->deepest) return true;
    if (depth == report_->deepest && report_->entries.size() >= kEntriesKept) {
      ++report_->more;
      return true;
    }
    return false;
  }
  // The search is an online run (its path is what was performed).
  void set_online() { report_->online = true; }
  // Online: the action was performed (it is now part of every path).
  void performed(Value action);
  size_t performed_count() const { return performed_; }
  // What the progress line says besides steps and depth ("plans of 3 actions").
  void set_detail(std::string detail) { progress_.set_detail(std::move(detail)); }
  // The search is over. Keep the record for ,why; when it found nothing and
  // #:why, ERGO_WHY or the caller asked (print), explain on standard error.
  void finish(bool found, bool print = false);

 private:
  void record(FailCause cause, size_t depth, const std::function<Value(size_t)>& path_at, Value subject, Value proc);
  static uint64_t proc_bit(Value proc) { return uint64_t(1) << ((proc.bits() * 0x9e3779b97f4a7c15ULL) >> 58); }
  void print_explanation(const SearchReport& r);  // on standard error

  Interp& I;
  bool nested_;         // inside another search
  bool finished_ = false;
  int uncaught_;        // std::uncaught_exceptions() at construction
  size_t performed_ = 0;
  std::unique_ptr<SearchReport> report_;
  ProgressLine progress_;
  uint64_t entry_procs_ = 0;  // the proc_bit of every entry of report_
};

// The explanation of a report, as #:why prints it.
std::string describe_search(Interp& I, const SearchReport& r);

// Is #:why asked for by ERGO_WHY (set and not "0") for the whole run?
bool why_from_environment();

// The keyword #:why of a search procedure: sets the engine's flag for the
// duration of the call.
class WhyScope {
 public:
  WhyScope(Interp& I, bool why);
  ~WhyScope();

 private:
  Interp& I;
  bool saved_;
};

// %ergo-why-text: the explanation of the last search, or #f before any
// (the REPL's ,why).
void register_search_record(Interp& I);

}  // namespace ergo
