// bat.cpp — fluents and actions: define-fluent(s), define-action, legal-action?, change-state.
#include "ergo/bat.hpp"

#include "front/compiler.hpp"
#include "ergo/search_record.hpp"
#include "print/printer.hpp"
#include "data/port.hpp"
#include "data/structs.hpp"
#include "vm/vm.hpp"

namespace ergo {

ErgoState::ErgoState(Interp& interp) : I(interp), trail_(interp.heap) { I.heap.add_root_scanner(this); }

FluentsShownScope::FluentsShownScope(ErgoState& e) : E(e) { ++E.planners_running; }
FluentsShownScope::~FluentsShownScope() {
  if (--E.planners_running == 0) E.hide_fluents();
}

void ErgoState::hide_fluents() {
  if (!multi() || planners_running > 0) return;
  size_t w = states::width(states);
  for (size_t k = 0; k < w && k < fluents.size(); ++k)
    I.heap.store(fluents[k].as_object(), &cell_value(fluents[k]), kUndefined);
}

void ErgoState::show_fluents() {
  if (!multi()) return;
  if (states::count(states) > 0) {
    states::load(I, states, 0);
    return;
  }
  for (Value cell : fluents)
    if (cell_value(cell).is_undefined()) I.heap.store(cell.as_object(), &cell_value(cell), kFalse);
}

bool ErgoState::hidden_fluent(Value symbol) const {
  if (!multi()) return false;
  size_t w = states::width(states);
  for (size_t k = 0; k < w && k < fluents.size(); ++k)
    if (cell_symbol(fluents[k]) == symbol) return cell_value(fluents[k]).is_undefined();
  return false;
}

ErgoState::~ErgoState() { I.heap.remove_root_scanner(this); }

ErgoState& ergo_state(Interp& I) { return *static_cast<ErgoState*>(I.extension(kErgoStateSlot)); }

void ErgoState::scan_roots(Heap& heap) {
  for (Value c : fluents) heap.mark_value(c);
  for (auto& [k, v] : actions_) heap.mark_value(v);
  heap.mark_value(states);
  for (auto& c : action_context) heap.mark_value(c.first);
}

// ---------------------------------------------------------------------------
// Fluents and states
// ---------------------------------------------------------------------------

namespace {
[[noreturn]] void bat_error(Interp& I, const std::string& msg) { throw_exn(I, ExnKind::Fail, "BAT-ERROR: " + msg); }
}  // namespace

bool ErgoState::is_fluent(Value symbol) const {
  if (!is_symbol(symbol)) return false;
  Value cell = as_generic(symbol)->vals[0];
  return cell.is_object() && cell.as_object()->has(kCellFluent);
}

void ErgoState::register_fluent(Value sym) {
  if (!is_symbol(sym)) bat_error(I, print_to_string(I, sym, PrintStyle::Display) + " is not a symbol");
  if (is_fluent(sym)) bat_error(I, std::string(symbol_name(sym)) + " is already used");
  Value cell = I.symbols.global_cell(sym);
  cell.as_object()->set(kCellFluent);
  fluent_index_[cell.bits()] = fluents.size();
  fluents.push_back(cell);
}

Value ErgoState::current_state_vector() {
  size_t n = fluents.size();
  Value v = I.make_vector(n, kFalse);
  for (size_t i = 0; i < n; ++i) vector_data(v)[i] = cell_value(fluents[n - 1 - i]);
  return v;
}

void ErgoState::restore_state_vector(Value v) {
  size_t n = fluents.size();
  if (!is_vector(v) || vector_length(v) != n) throw_wrong_type(I, "restore-state", "state vector", v);
  for (size_t i = 0; i < n; ++i) set_fluent(fluents[n - 1 - i], vector_data(v)[i]);
}

RootedValues ErgoState::snapshot() const {
  RootedValues s(I.heap);
  s.vec().reserve(fluents.size() + 1);
  for (Value c : fluents) s.push_back(cell_value(c));
  s.push_back(states);
  return s;
}

void ErgoState::restore_snapshot(const RootedValues& s) {
  size_t n = std::min(fluents.size(), s.size() - 1);
  for (size_t i = 0; i < n; ++i) I.heap.store(fluents[i].as_object(), &cell_value(fluents[i]), s[i]);
  states = s[s.size() - 1];
}

void ErgoState::undo_to(size_t mark) {
  size_t n = trail_.size();
  while (n > mark) {
    Value cell = trail_[n - 2], old = trail_[n - 1];
    if (cell.is_empty_slot()) {
      states = old;  // the list of states (define-states)
    } else {
      I.heap.store(cell.as_object(), &cell_value(cell), old);
    }
    n -= 2;
  }
  trail_.truncate(n);
}

// ---------------------------------------------------------------------------
// Actions
// ---------------------------------------------------------------------------

Value ErgoState::action_definition_slow(Value name) {
  Value def = kFalse;
  if (is_symbol(name)) {
    auto it = actions_.find(name.bits());
    if (it != actions_.end()) def = it->second;
    // only symbols are cached: they never move (their bits name them)
    ActionCacheEntry& e = action_cache_[(name.bits() >> 3) % kActionCacheSize];
    e.key = name.bits();
    e.def = def;
  }
  return def;
}

void ErgoState::define_action(Value symbol, Value def) {
  actions_[symbol.bits()] = def;
  for (ActionCacheEntry& e : action_cache_) e = ActionCacheEntry{};
}

Value ErgoState::call_with_args(Value proc, Value action, std::initializer_list<Value> before) {
  Value args[10];
  int n = 0;
  for (Value b : before) args[n++] = b;
  Value l = is_pair(action) ? cdr(action) : kNull;
  for (; is_pair(l) && n < 10; l = cdr(l)) args[n++] = car(l);
  if (!is_pair(l)) {
    Value v;
    if (vm_of(I).leaf_value(proc, args, n, &v)) return v;
    return I.apply(proc, args, n);
  }
  // many arguments (rare)
  RootedValues many(I.heap);
  for (Value b : before) many.push_back(b);
  for (Value x = cdr(action); is_pair(x); x = cdr(x)) many.push_back(car(x));
  return I.apply(proc, many.vec().data(), int(many.size()));
}

// An error raised while a prerequisite or an effect of an action runs names
// the action: the exn annotator installed by register_bat calls add_context for the
// innermost action being evaluated.
namespace {
struct ActionScope {
  ErgoState& E;
  ActionScope(ErgoState& e, Value action, const char* what) : E(e) { E.action_context.push_back({action, what}); }
  ~ActionScope() { E.action_context.pop_back(); }
};
}  // namespace

void ErgoState::add_context(Value payload) {
  if (action_context.empty()) return;
  if (!is_type(payload, Type::Struct) || struct_nfields(payload) < 1 || !is_string(struct_fields(payload)[0])) return;
  auto& [action, what] = action_context.back();
  Value m = struct_fields(payload)[0];
  std::string msg = utf8_encode(std::u32string_view(string_data(m), string_length(m)));
  if (msg.find("\n  in action: ") != std::string::npos) return;
  msg += "\n  in action: " + print_to_string(I, action, PrintStyle::Write) + " (" + what + ")";
  I.heap.store(payload.as_object(), &struct_fields(payload)[0], I.make_string(msg));
}

Value ErgoState::legal(Value action) {
  if (multi()) return legal_in(states, action);
  Value def = action_definition(action);
  if (def.is_false()) return kTrue;
  Value pre = as_generic(def)->vals[kActPrereq];
  if (pre.is_false()) return kTrue;
  ActionScope scope(*this, action, "its prerequisite");
  return call_with_args(pre, action);
}

Value ErgoState::sensing_value(Value action) {
  if (multi()) {
    Value col = sensing_column(states, action);
    return states::distinct_values(I, col);
  }
  Value def = action_definition(action);
  if (def.is_false()) return kFalse;
  Value sen = as_generic(def)->vals[kActSensing];
  if (sen.is_false()) return kFalse;
  return call_with_args(sen, action);
}

void ErgoState::change_state(Value action) {
  if (multi()) {
    Value next = effects_in(states, action);
    if (next != states) set_states(next);
    return;
  }
  if (apply_leaf_effects(action)) return;
  ActionScope scope(*this, action, "its effects");
  apply_effects(action);
}

bool ErgoState::apply_leaf_effects(Value action) {
  Value def = action_definition(action);
  if (def.is_false()) return true;
  Value effects = as_generic(def)->vals[kActEffects];
  size_t n = vector_length(effects) / 2;
  if (n == 0) return true;
  constexpr size_t kMost = 8;
  // sequential effects see the stores before them: only one of them here
  if (n > kMost || (n > 1 && reinterpret_cast<ActionInfo*>(as_generic(def)->raw())->sequential)) return false;
  Value args[kMost];
  int argc = 0;
  for (Value l = is_pair(action) ? cdr(action) : kNull; is_pair(l); l = cdr(l)) {
    if (argc == int(kMost)) return false;
    args[argc++] = car(l);
  }
  Vm& vm = vm_of(I);
  Value values[kMost];
  for (size_t i = 0; i < n; ++i)
    if (!vm.leaf_value(vector_data(effects)[2 * i + 1], args, argc, &values[i])) return false;
  for (size_t i = 0; i < n; ++i) set_fluent(vector_data(effects)[2 * i], values[i]);
  return true;
}

// ---------------------------------------------------------------------------
// Actions over several states: one call of the action's multi-state
// procedure runs the loop over the states (see bat_forms.cpp).
// ---------------------------------------------------------------------------

Value ErgoState::legal_in(Value set, Value action) {
  Value def = action_definition(action);
  if (def.is_false()) return kTrue;
  Value pre = as_generic(def)->vals[kActMultiPrereq];
  if (pre.is_false()) return kTrue;
  ActionScope scope(*this, action, "its prerequisite");
  return call_with_args(pre, action, {set});
}

Value ErgoState::sensing_column(Value set, Value action) {
  Value def = action_definition(action);
  Value sen = def.is_false() ? kFalse : as_generic(def)->vals[kActMultiSensing];
  if (sen.is_false()) {
    Value c = states::make_const_column(I, kFalse);
    return c;
  }
  ColumnBuilder b(I);
  b.reserve(states::count(set));
  ScanPuts puts;
  puts.builders.push_back(&b);
  puts.cells.push_back(kFalse);
  RootedValue bv(I.heap, make_scan_puts(I, &puts));
  struct Close {
    Value v;
    ~Close() { close_scan_puts(v); }
  } close{bv.get()};
  ActionScope scope(*this, action, "its sensing");
  call_with_args(sen, action, {set, bv.get()});
  if (b.size() != states::count(set)) throw_exn(I, ExnKind::Fail, "sensing: the states changed while sensing");
  return b.finish();
}

Value ErgoState::effects_in(Value set, Value action) {
  Value def = action_definition(action);
  if (def.is_false()) return set;
  Value effects = as_generic(def)->vals[kActEffects];
  size_t n = vector_length(effects) / 2;
  if (n == 0) return set;
  RootedValue result(I.heap, set);
  // every effect fluent needs a column
  size_t need = 0;
  for (size_t j = 0; j < n; ++j) need = std::max(need, fluent_index(vector_data(effects)[2 * j]) + 1);
  if (need > states::width(set)) result.set(states::widen(I, set, fluents.size()));
  std::vector<std::unique_ptr<ColumnBuilder>> builders;
  ScanPuts puts;
  for (size_t j = 0; j < n; ++j) {
    builders.push_back(std::make_unique<ColumnBuilder>(I));
    builders.back()->reserve(states::count(result.get()));
    puts.builders.push_back(builders.back().get());
    puts.cells.push_back(vector_data(effects)[2 * j]);
  }
  RootedValue bv(I.heap, make_scan_puts(I, &puts));
  {
    struct Close {
      Value v;
      ~Close() { close_scan_puts(v); }
    } close{bv.get()};
    ActionScope scope(*this, action, "its effects");
    call_with_args(as_generic(def)->vals[kActMultiEffects], action, {result.get(), bv.get()});
  }
  size_t count = states::count(result.get());
  Value out = result.get();
  for (size_t j = 0; j < n; ++j) {
    if (builders[j]->size() != count) throw_exn(I, ExnKind::Fail, "change-state: the states changed during the change");
    Value col = builders[j]->finish();
    RootedValue keep(I.heap, col);
    out = states::with_column(I, out, fluent_index(puts.cells[j]), col);
    result.set(out);
  }
  return out;
}

void ErgoState::apply_effects(Value action) {
  Value def = action_definition(action);
  if (def.is_false()) return;
  Value effects = as_generic(def)->vals[kActEffects];
  size_t n = vector_length(effects) / 2;
  if (n == 0) return;
  auto* info = reinterpret_cast<ActionInfo*>(as_generic(def)->raw());
  if (info->sequential || n == 1) {
    for (size_t i = 0; i < n; ++i) {
      Value v = call_with_args(vector_data(effects)[2 * i + 1], action);
      set_fluent(vector_data(effects)[2 * i], v);
    }
    return;
  }
  // simultaneous: compute every new value in the old state, then store
  if (n <= 8) {
    Value fixed[8];
    for (size_t i = 0; i < n; ++i) fixed[i] = call_with_args(vector_data(effects)[2 * i + 1], action);
    for (size_t i = 0; i < n; ++i) set_fluent(vector_data(effects)[2 * i], fixed[i]);
    return;
  }
  RootedValues values(I.heap);
  for (size_t i = 0; i < n; ++i) values.push_back(call_with_args(vector_data(effects)[2 * i + 1], action));
  for (size_t i = 0; i < n; ++i) set_fluent(vector_data(effects)[2 * i], values[i]);
}

namespace {

// --- primitives ----------------------------------------------------------------

Value p_register_fluent(Interp& I, Value* a, int) {
  ergo_state(I).register_fluent(a[0]);
  return kVoid;
}

// (%ergo-define-action 'name prereq sensing sequential? (vector cell proc ...)
//                      multi-prereq multi-sensing multi-effects)
Value p_define_action(Interp& I, Value* a, int) {
  ErgoState& E = ergo_state(I);
  Generic* g = I.heap.make_generic(kTypeAction, kActValCount, sizeof(ActionInfo));
  g->vals[kActName] = a[0];
  g->vals[kActPrereq] = a[1];
  g->vals[kActSensing] = a[2];
  g->vals[kActEffects] = a[4];
  g->vals[kActMultiPrereq] = a[5];
  g->vals[kActMultiSensing] = a[6];
  g->vals[kActMultiEffects] = a[7];
  reinterpret_cast<ActionInfo*>(g->raw())->sequential = a[3].is_true();
  E.define_action(a[0], Value::object(g));
  return kVoid;
}

// (%ergo-fluent-cell 'sym): the cell of a defined fluent (errors otherwise)
Value p_fluent_cell(Interp& I, Value* a, int) {
  ErgoState& E = ergo_state(I);
  if (!E.is_fluent(a[0]))
    throw_exn(I, ExnKind::Fail, "BAT-ERROR: " + print_to_string(I, a[0], PrintStyle::Display) +
                                    " is not defined as a fluent");
  return as_generic(a[0])->vals[0];
}

Value p_legal_action(Interp& I, Value* a, int) { return ergo_state(I).legal(a[0]); }

Value p_change_state(Interp& I, Value* a, int) {
  ergo_state(I).change_state(a[0]);
  return kVoid;
}

Value p_sensing_value(Interp& I, Value* a, int) { return ergo_state(I).sensing_value(a[0]); }

Value p_current_state(Interp& I, Value*, int) { return ergo_state(I).current_state_vector(); }

Value p_restore_state(Interp& I, Value* a, int) {
  ergo_state(I).restore_state_vector(a[0]);
  return kVoid;
}

// (%save-state-excursion thunk): run thunk, then put every fluent back.
Value p_save_state_excursion(Interp& I, Value* a, int) {
  ErgoState& E = ergo_state(I);
  RootedValues saved = E.snapshot();
  Value r = I.call0(a[0]);
  RootedValue keep(I.heap, r);
  Value states = E.states;
  E.restore_snapshot(saved);
  // The list of states is not brought back (as the book's implementation).
  E.states = states;
  return keep.get();
}

// (display-execution show acts)
Value p_display_execution(Interp& I, Value* a, int) {
  ErgoState& E = ergo_state(I);
  Value show = a[0], acts = a[1];
  Port& out = output_port(I);
  if (acts.is_false()) {
    out.write("No list of actions given.\n");
    return kVoid;
  }
  RootedValues saved = E.snapshot();
  struct Restore {
    ErgoState& E;
    RootedValues& s;
    ~Restore() { E.restore_snapshot(s); }
  } restore{E, saved};
  output_port(I).write("    The first state is:\n");
  I.call0(show);
  for (Value l = acts; is_pair(l); l = cdr(l)) {
    std::string line = "\n    Executing action ";
    print_value(I, line, car(l), PrintStyle::Display);
    line += ".";
    output_port(I).write(line);
    E.change_state(car(l));
    output_port(I).write("  The resulting state is:\n");
    I.call0(show);
  }
  output_port(I).write("\n    That was the final state.\n");
  return kVoid;
}

Value p_reset_states(Interp& I, Value*, int) {
  ergo_state(I).show_fluents();
  ergo_state(I).states = kFalse;
  return kVoid;
}

const PrimDef kBatPrims[] = {
    {"%ergo-register-fluent", p_register_fluent, 1, 1},
    {"%ergo-define-action", p_define_action, 8, 8},
    {"%ergo-fluent-cell", p_fluent_cell, 1, 1},
    {"%ergo-reset-states", p_reset_states, 0, 0},
    {"legal-action?", p_legal_action, 1, 2},
    {"change-state", p_change_state, 1, 2},
    {"sensing-value", p_sensing_value, 1, 2},
    {"current-state", p_current_state, 0, 0},
    {"restore-state", p_restore_state, 1, 1},
    {"%save-state-excursion", p_save_state_excursion, 1, 1},
    {"display-execution", p_display_execution, 2, 2},
};

}  // namespace

void register_bat(Interp& I) {
  I.install_extension(kErgoStateSlot, std::make_unique<ErgoState>(I));
  // set! of a fluent during a search is undone on backtracking, like any
  // change of the state; an error in an action's prerequisite, effects or
  // sensing names the action.
  I.hooks.store_hook = [](Interp& I, Value cell, Value v) { ergo_state(I).set_fluent(cell, v); };
  I.hooks.undefined_global = [](Interp& I, Value symbol) {
    if (ergo_state(I).hidden_fluent(symbol))
      throw_exn(I, ExnKind::Fail,
                std::string(symbol_name(symbol)) +
                    ": a fluent read outside a knowledge form; after define-states it has a value in each "
                    "possible state: ask with known?, possible-values or belief");
  };
  I.hooks.exn_annotators.push_back([](Interp& I, Value exn) { ergo_state(I).add_context(exn); });
  I.define_primitives(kBatPrims);
}

}  // namespace ergo
