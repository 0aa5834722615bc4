// fsa.hpp — FSA plans under construction (a trail of transitions), as lists, and drawn for Graphviz.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/interp.hpp"

namespace ergo {

// An FSA plan is a list of transitions (q q' a r): from plan state q, do
// action a, and on sensing result r (#t for none) go to plan state q'. State
// 0 is the final state, 1 the start state. The planners build a plan one
// transition at a time and take transitions back when they backtrack, so a
// plan under construction is a stack. Invariants: all the transitions from
// one state have the same action; there is at most one transition for each
// (q, r). Actions and results are small integers given by the caller.
class PlanTrail {
 public:
  struct Transition {
    int32_t q, q2, act, r;
  };

  explicit PlanTrail(int32_t max_states = 0) { reserve_states(max_states); }

  size_t size() const { return trs_.size(); }
  const Transition& operator[](size_t i) const { return trs_[i]; }

  void add(int32_t q, int32_t q2, int32_t act, int32_t r) {
    reserve_states(std::max(q, q2));
    from_[size_t(q)].push_back(int32_t(trs_.size()));
    trs_.push_back(Transition{q, q2, act, r});
  }
  // Take back the transitions above n, newest first.
  void truncate(size_t n) {
    while (trs_.size() > n) {
      from_[size_t(trs_.back().q)].pop_back();
      trs_.pop_back();
    }
  }
  // The action of plan state q, or -1 when q has no transition yet.
  int32_t act_of(int32_t q) const {
    if (size_t(q) >= from_.size() || from_[size_t(q)].empty()) return -1;
    return trs_[size_t(from_[size_t(q)].back())].act;
  }
  // The state reached from q on result r, or -1.
  int32_t next_of(int32_t q, int32_t r) const {
    if (size_t(q) >= from_.size()) return -1;
    for (int32_t i : from_[size_t(q)])
      if (trs_[size_t(i)].r == r) return trs_[size_t(i)].q2;
    return -1;
  }

 private:
  void reserve_states(int32_t q) {
    if (size_t(q) >= from_.size()) from_.resize(size_t(q) + 1);
  }
  std::vector<Transition> trs_;
  std::vector<std::vector<int32_t>> from_;  // per state: indices into trs_, oldest first
};

// The plan as the list the planners return, newest transition first.
// action(i) and result(i) give the Values of the caller's numbers.
template <class ActionFn, class ResultFn>
Value plan_to_list(Interp& I, const PlanTrail& p, ActionFn action, ResultFn result) {
  Value list = kNull;
  for (size_t i = 0; i < p.size(); ++i) {
    const auto& t = p[i];
    Value items[4] = {Value::fixnum(t.q), Value::fixnum(t.q2), action(t.act), result(t.r)};
    list = I.heap.cons(I.list_from(items, 4), list);
  }
  return list;
}

// Write the plan (a list of transitions) for the dot utility into the file
// tmp.dot of the current directory, saying so on standard error; then, when
// Graphviz is installed, render it to a picture beside it. `draw` is the
// value of the planner's #:draw?: #t for tmp.svg, or a format such as 'png.
void draw_plan(Interp& I, Value plan, Value draw);

// graphviz.cpp: the picture format #:draw? asks for ("" for #f, "svg" for #t).
std::string plan_picture_format(Interp& I, Value draw);
// Run `dot -Tformat dot_file -o picture` if dot is on PATH, saying so on
// standard error; a failure of dot is reported there too, not raised. When
// dot is missing, say so only if the format was asked for by name.
void render_plan_picture(Interp& I, const std::string& dot_file, const std::string& format, bool asked);

// Milliseconds of a steady clock, for "Plan found after N ms."
int64_t plan_clock_ms();

}  // namespace ergo
