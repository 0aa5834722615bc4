// simplan.cpp — ergo-simplan: the sequential planner of the book's Figure 3.7 (iterative deepening).
#include <chrono>

#include "ergo/bat.hpp"
#include "ergo/search_record.hpp"
#include "ergo/simplan.hpp"
#include "ergo/states.hpp"
#include "data/equal.hpp"
#include "data/port.hpp"
#include "runtime/keyword_args.hpp"
#include "vm/vm.hpp"

namespace ergo {

namespace {

bool is_nullary_procedure(Value f) {
  if (is_closure(f)) {
    const CodeInfo* ci = code_info(closure_code(f));
    return ci->nreq == 0;
  }
  if (is_primitive(f)) return reinterpret_cast<const PrimitiveInfo*>(as_generic(f)->raw())->min_args == 0;
  return is_type(f, Type::CaseLambda) || is_type(f, Type::Parameter);
}

class Planner {
 public:
  Planner(Interp& I, Value goal, Value acts, int64_t steps, bool loop, Value prune)
      : I(I), E(ergo_state(I)), goal_(goal), acts_(acts), steps_(steps), loop_(loop), prune_(prune),
        keep_(I.heap), path_(I.heap), seen_(I.heap), others_(I.heap), rec_(I, "ergo-simplan", true) {}

  Value plan();

 private:
  Value actions() { return is_pair(acts_) || acts_.is_null() ? acts_ : I.call0(acts_); }
  bool pruned() { return !prune_.is_false() && I.call0(prune_).is_true(); }
  bool works_in_other_states();
  // Depth-first search for a plan of exactly n actions.
  Value search(int64_t n);

  struct Level {
    Value remaining;  // actions still to try here (reachable from keep_)
    size_t mark;      // trail mark of the state at this level
  };

  Interp& I;
  ErgoState& E;
  Value goal_, acts_;
  int64_t steps_;
  bool loop_;
  Value prune_;
  RootedValues keep_;    // action lists of the levels
  RootedValues path_;    // actions chosen so far
  RootedValues seen_;    // states on the current path (loop checking)
  RootedValues others_;  // [the set of states] when there are several (conformant planning)
  SearchRecorder rec_;
  void why(FailCause c, Value subject = kFalse, Value proc = kFalse) {
    rec_.failed(c, path_.size(), [this](size_t i) { return path_.vec()[i]; }, subject, proc);
  }
};

// Conformant planning (the book's Section 12.1): the plan found in the
// first state must also be legal and reach the goal from every other state.
bool Planner::works_in_other_states() {
  if (others_.empty()) return true;
  Value set = others_[0];
  size_t n = states::count(set);
  RootedValues saved = E.snapshot();
  bool on = E.trail_on;
  E.trail_on = false;
  bool ok = true;
  for (size_t i = 1; i < n && ok; ++i) {
    states::load(I, set, i);
    for (Value a : path_.vec()) {
      if (E.legal(a).is_false()) {
        ok = false;
        break;
      }
      E.change_state(a);
    }
    if (ok && I.call0(goal_).is_false()) ok = false;
  }
  E.trail_on = on;
  E.restore_snapshot(saved);
  return ok;
}

Value Planner::search(int64_t n) {
  std::vector<Level> levels;
  keep_.clear();
  path_.clear();
  seen_.clear();
  // Enter the node at depth d: true when it is a plan; otherwise maybe
  // push a level for its actions.
  auto enter = [&](int64_t d) -> bool {
    Value cur = loop_ ? E.current_state_vector() : kFalse;
    if (d == n) {
      if (I.call0(goal_).is_false()) {
        why(FailCause::Goal, kFalse, goal_);
        return false;
      }
      if (works_in_other_states()) return true;
      why(FailCause::OtherStates);
      return false;
    }
    if (loop_) {
      for (Value s : seen_.vec())
        if (equal(I, s, cur)) {
          why(FailCause::Loop);
          return false;
        }
    }
    if (pruned()) {
      why(FailCause::Pruned, kFalse, prune_);
      return false;
    }
    Value acts = actions();
    keep_.push_back(acts);
    levels.push_back(Level{acts, E.trail_mark()});
    if (loop_) seen_.push_back(cur);
    return false;
  };
  if (enter(0)) return I.list_from(path_.vec().data(), path_.size());
  while (!levels.empty()) {
    Level& lv = levels.back();
    E.undo_to(lv.mark);
    if (path_.size() >= levels.size()) rec_.backtrack();
    path_.vec().resize(levels.size() - 1);
    bool advanced = false;
    while (is_pair(lv.remaining)) {
      Value a = car(lv.remaining);
      lv.remaining = cdr(lv.remaining);
      if (E.legal(a).is_false()) {
        why(FailCause::Prereq, a);
        continue;
      }
      E.change_state(a);
      path_.push_back(a);
      rec_.step(path_.size());
      int64_t depth = int64_t(levels.size());
      if (enter(depth)) return I.list_from(path_.vec().data(), path_.size());
      advanced = true;
      break;
    }
    if (!advanced) {
      levels.pop_back();
      keep_.pop_back();
      if (loop_) seen_.pop_back();
    }
  }
  return kFalse;
}

Value Planner::plan() {
  using clock = std::chrono::steady_clock;
  auto start = clock::now();
  RootedValues saved = E.snapshot();
  bool saved_on = E.trail_on;
  size_t base = E.trail_mark();
  struct Restore {
    ErgoState& E;
    RootedValues& s;
    bool on;
    size_t base;
    ~Restore() {
      E.undo_to(base);
      E.restore_snapshot(s);
      E.trail_on = on;
    }
  } restore{E, saved, saved_on, base};
  if (E.multi()) {
    // plan in the first state, as a single state; others_ holds the set
    Value set = E.states;
    if (states::count(set) > 0) {
      states::load(I, set, 0);
      others_.push_back(set);
    }
    E.states = kFalse;
  }
  E.trail_on = true;
  for (int64_t n = 0;; ++n) {
    rec_.set_detail("plans of " + std::to_string(n) + " actions");
    Value p = search(n);
    if (!p.is_false()) {
      rec_.finish(true);
      long ms = long(std::chrono::duration_cast<std::chrono::milliseconds>(clock::now() - start).count());
      output_port(I).write("Plan found after " + std::to_string(ms) + " ms.\n");
      return p;
    }
    if (n >= steps_) {
      rec_.finish(false);
      return kFalse;
    }
  }
}

// (ergo-simplan goal actions [#:steps n] [#:loop? b] [#:prune thunk] [#:why b])
Value p_ergo_simplan(Interp& I, Value* a, int n) {
  FluentsShownScope shown(ergo_state(I));
  KeywordArgs kw(I, "ergo-simplan", a, n, {"steps", "loop?", "prune", "why"});
  if (kw.positional() != 2) throw_arity(I, a[-1], a, kw.positional());
  Value* pos = a;
  int64_t steps = 30;
  if (kw.has("steps")) {
    Value v = kw.get("steps");
    if (!v.is_fixnum() || v.as_fixnum() < 0) throw_wrong_type(I, "ergo-simplan", "exact-nonnegative-integer?", v);
    steps = v.as_fixnum();
  }
  bool loop = kw.flag("loop?", false);
  Value prune = kw.has("prune") ? kw.get("prune") : kFalse;
  bool why = kw.flag("why", false);
  if (!is_nullary_procedure(pos[0])) throw_exn(I, ExnKind::Fail, "Argument 1 to ergo-simplan must be a function of no arguments");
  bool list = pos[1].is_null() || is_pair(pos[1]);
  if (!list && !is_nullary_procedure(pos[1]))
    throw_exn(I, ExnKind::Fail, "Argument 2 to ergo-simplan must be a list or nullary function");
  if (!prune.is_false() && !is_nullary_procedure(prune))
    throw_exn(I, ExnKind::Fail, "Prune for ergo-simplan must be a function of no arguments");
  WhyScope scope(I, why);  // #:why: explain on standard error if no plan is found
  Planner p(I, pos[0], pos[1], steps, loop, prune);
  return p.plan();
}

}  // namespace

void register_simplan(Interp& I) { I.define_primitive("ergo-simplan", p_ergo_simplan, 2, -1, kPrimKeywords); }

}  // namespace ergo
