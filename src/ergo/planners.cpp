// planners.cpp — what the FSA planners share: their options, the states they start from, and their registration.
#include "ergo/planners.hpp"

#include "ergo/bat.hpp"
#include "ergo/states.hpp"
#include "vm/vm.hpp"

namespace ergo {

Value p_ergo_genplan(Interp& I, Value* a, int argc);  // genplan.cpp
Value p_ergo_gendo(Interp& I, Value* a, int argc);    // gendo.cpp

void planner_check_thunk(Interp& I, const char* who, const char* what, Value f) {
  bool ok = false;
  if (is_closure(f)) {
    ok = code_info(closure_code(f))->nreq == 0;
  } else if (is_primitive(f)) {
    ok = reinterpret_cast<const PrimitiveInfo*>(as_generic(f)->raw())->min_args == 0;
  } else {
    ok = is_type(f, Type::CaseLambda) || is_type(f, Type::Parameter);
  }
  if (!ok) throw_exn(I, ExnKind::Fail, std::string(who) + ": " + what + " must be a function of no arguments");
}

void planner_check_states(Interp& I) {
  if (!ergo_state(I).multi()) throw_exn(I, ExnKind::Fail, "States have not been initialized");
}

int64_t PlannerArgs::count(const char* key, int64_t dflt, int64_t least) const {
  Value v = get(key);
  if (v.is_unsupplied()) return dflt;
  if (!v.is_fixnum() || v.as_fixnum() < least)
    throw_wrong_type(I, who_, least > 0 ? "exact-positive-integer?" : "exact-nonnegative-integer?", v);
  return v.as_fixnum();
}

PlannerScope::PlannerScope(Interp& interp)
    : I(interp), E(ergo_state(interp)), saved_(E.snapshot()), trail_on_(E.trail_on),
      trail_mark_(E.trail_mark()) {
  E.trail_on = false;
}

PlannerScope::~PlannerScope() { restore(); }

void PlannerScope::restore_fluents() {
  for (size_t i = 0; i < E.fluents.size() && i + 1 < saved_.size(); ++i) {
    Value cell = E.fluents[i];
    I.heap.store(cell.as_object(), &cell_value(cell), saved_[i]);
  }
}

void PlannerScope::restore() {
  if (restored_) return;
  restored_ = true;
  E.undo_to(trail_mark_);
  E.restore_snapshot(saved_);
  E.trail_on = trail_on_;
}

BeliefSets::BeliefSets(Interp& interp, WorldTable& wt) : I(interp), wt_(wt), kept_(interp.heap) {}

int32_t BeliefSets::belief_of(Value set) {
  if (set.bits() == last_set_ && last_belief_ >= 0) return last_belief_;
  auto it = belief_.find(set.bits());
  if (it != belief_.end()) {
    last_set_ = set.bits();
    last_belief_ = it->second;
    return it->second;
  }
  ErgoState& E = ergo_state(I);
  size_t n = states::count(set), width = states::width(set), all = wt_.width();
  std::vector<Value> row(all);
  std::vector<int32_t> ws(n);
  // (the values stay reachable from the set and the fluent cells)
  for (size_t i = 0; i < n; ++i) {
    for (size_t k = 0; k < all; ++k) row[k] = k < width ? states::value(I, set, k, i) : cell_value(E.fluents[k]);
    ws[i] = wt_.intern_row(row.data());
  }
  int32_t b = wt_.intern_belief(ws.data(), n);
  kept_.push_back(set);
  belief_.emplace(set.bits(), b);
  if (set_.size() <= size_t(b)) set_.resize(size_t(b) + 1, kFalse);
  if (set_[size_t(b)].is_false()) set_[size_t(b)] = set;
  last_set_ = set.bits();
  last_belief_ = b;
  return b;
}

Value BeliefSets::set_of(int32_t b) {
  if (set_.size() > size_t(b) && !set_[size_t(b)].is_false()) return set_[size_t(b)];
  size_t n = wt_.belief_size(b), width = wt_.width();
  RootedValues columns(I.heap);
  std::vector<Value> vals(n);
  for (size_t k = 0; k < width; ++k) {
    for (size_t i = 0; i < n; ++i) vals[i] = wt_.row(wt_.belief(b)[i])[k];
    columns.push_back(states::column_from_values(I, vals.data(), n));
  }
  Value set = states::make_set(I, columns.vec().data(), width, n);
  kept_.push_back(set);
  belief_.emplace(set.bits(), b);
  if (set_.size() <= size_t(b)) set_.resize(size_t(b) + 1, kFalse);
  set_[size_t(b)] = set;
  return set;
}

Value BeliefSets::call_with(int32_t b, Value thunk) {
  ErgoState& E = ergo_state(I);
  Value set = set_of(b);
  struct Back {
    ErgoState& E;
    Value old;
    ~Back() { E.states = old; }
  } back{E, E.states};
  E.states = set;
  return I.call0(thunk);
}

void register_planners(Interp& I) {
  I.define_primitive("ergo-genplan", p_ergo_genplan, 2, -1, kPrimKeywords);
  I.define_primitive("ergo-gendo", p_ergo_gendo, 1, -1, kPrimKeywords);
}

}  // namespace ergo
