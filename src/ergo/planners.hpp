// planners.hpp — what the FSA planners share: their options, the states they start from, restoring the engine, the report.
#pragma once

#include <unordered_map>
#include <vector>

#include <string>

#include "core/interp.hpp"
#include "data/port.hpp"
#include "ergo/fsa.hpp"
#include "ergo/worlds.hpp"
#include "runtime/keyword_args.hpp"

namespace ergo {

class ErgoState;

// Raise "<who>: <what> must be a function of no arguments" unless v is a
// procedure accepting no arguments.
void planner_check_thunk(Interp& I, const char* who, const char* what, Value v);

// Raise "States have not been initialized" unless the engine holds a set
// of possible states (the planners start from it).
void planner_check_states(Interp& I);

// A planner's arguments: KeywordArgs with the options the planners share.
class PlannerArgs : public KeywordArgs {
 public:
  PlannerArgs(Interp& I, const char* who, Value* args, int argc, std::initializer_list<std::string_view> allowed)
      : KeywordArgs(I, who, args, argc, allowed), I(I), who_(who) {}
  // A count (#:states, #:steps): a fixnum of at least `least` (0 or 1),
  // dflt when not passed.
  int64_t count(const char* key, int64_t dflt, int64_t least) const;
  // #:draw?: #f, #t (the default) or a picture format such as 'png.
  Value draw() const { return has("draw?") ? get("draw?") : kTrue; }

 private:
  Interp& I;
  const char* who_;
};

// The end of a planner call that found the plan p: the plan as the list the
// planners return, "Plan found after N ms." (since t0) on standard error,
// and the drawing `draw` (#:draw?) asks for.
template <class ActionFn, class ResultFn>
Value report_plan(Interp& I, const PlanTrail& p, ActionFn action, ResultFn result, int64_t t0, Value draw) {
  Value plan = plan_to_list(I, p, action, result);
  RootedValue keep(I.heap, plan);
  error_port(I).write("Plan found after " + std::to_string(plan_clock_ms() - t0) + " ms.\n");
  if (draw.is_true()) draw_plan(I, plan, draw);
  return keep.get();
}

// For the duration of a planner call: the fluents, the list of possible
// states and the trail setting are saved, the trail is turned off (the
// planners evaluate worlds one at a time and restore them themselves), and
// everything is put back when the scope ends, even on an error.
class PlannerScope {
 public:
  explicit PlannerScope(Interp& I);
  ~PlannerScope();
  PlannerScope(const PlannerScope&) = delete;
  PlannerScope& operator=(const PlannerScope&) = delete;

  // The fluents as they were when the planner was called (the possible
  // states are left alone).
  void restore_fluents();
  // Everything back as it was (also done by the destructor).
  void restore();

 private:
  Interp& I;
  ErgoState& E;
  RootedValues saved_;
  bool trail_on_;
  size_t trail_mark_;
  bool restored_ = false;
};

// The correspondence between sets of possible states (StateSet values,
// states.hpp) and the belief states of a WorldTable, both ways, cached:
// the sets seen are kept alive for the life of this object, so their
// identity stays theirs.
class BeliefSets {
 public:
  BeliefSets(Interp& I, WorldTable& wt);
  // The belief state of the states of set, in order (their rows interned).
  int32_t belief_of(Value set);
  // A set of the worlds of b, in order.
  Value set_of(int32_t b);
  // Call thunk with the worlds of b as the possible states.
  Value call_with(int32_t b, Value thunk);

 private:
  Interp& I;
  WorldTable& wt_;
  AppendOnlyRoots kept_;
  std::unordered_map<uint64_t, int32_t> belief_;  // set bits -> belief
  std::vector<Value> set_;                        // belief -> set, or #f
  uint64_t last_set_ = 0;                         // the set of the latest belief_of
  int32_t last_belief_ = -1;
};

// ergo-genplan and ergo-gendo
void register_planners(Interp& I);

}  // namespace ergo
