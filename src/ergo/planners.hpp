// planners.hpp — what the FSA planners share: argument checks, the states they start from, restoring the engine.
#pragma once

#include <unordered_map>
#include <vector>

#include "core/interp.hpp"
#include "ergo/worlds.hpp"

namespace ergo {

class ErgoState;

// Raise "<who>: <what> must be a function of no arguments" unless v is a
// procedure accepting no arguments.
void planner_check_thunk(Interp& I, const char* who, const char* what, Value v);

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
