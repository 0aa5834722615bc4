// states_forms.cpp — define-states, and the puts through which actions' loops over states build columns.
#include <cmath>
#include <cstring>

#include "front/compiler.hpp"
#include "ergo/bat.hpp"
#include "ergo/states.hpp"
#include "front/macro_util.hpp"
#include "print/printer.hpp"
#include "data/numbers.hpp"

namespace ergo {

namespace {

ErgoState& E_of(Interp& I) { return ergo_state(I); }

constexpr uint64_t kScanPuts = kFlagB;  // StateScan flag (scan.cpp uses kFlagA)

// --- puts: the multi-state procedures of actions ---------------------------

Value p_put(Interp& I, Value* a, int) {
  ScanPuts* p = scan_puts_of(I, a[0]);
  if (!a[1].is_fixnum() || size_t(a[1].as_fixnum()) >= p->builders.size())
    throw_wrong_type(I, "%ergo-put!", "effect index", a[1]);
  p->builders[size_t(a[1].as_fixnum())]->put(a[2]);
  return kVoid;
}

// sequential effects: later effects of the same state see the new value
Value p_put_seq(Interp& I, Value* a, int) {
  ScanPuts* p = scan_puts_of(I, a[0]);
  if (!a[1].is_fixnum() || size_t(a[1].as_fixnum()) >= p->builders.size())
    throw_wrong_type(I, "%ergo-put-seq!", "effect index", a[1]);
  size_t j = size_t(a[1].as_fixnum());
  p->builders[j]->put(a[2]);
  Value cell = p->cells[j];
  I.heap.store(cell.as_object(), &cell_value(cell), a[2]);
  return kVoid;
}

// --- define-states -----------------------------------------------------------

// (%ergo-init-fluent! 'f): give the global f a value (#f) unless it has
// one, so define-states works inside a body too (its fluents are globals).
Value p_init_fluent(Interp& I, Value* a, int) {
  Value cell = I.symbols.global_cell(a[0]);
  if (cell_value(cell).is_undefined()) I.define_global_cell(cell, kFalse);
  return kVoid;
}

// (%ergo-states-begin default-weight?): start collecting states, one
// column per fluent. With default-weight?, weight is 1.0 in every state
// (its column is made at the end, not collected).
Value p_states_begin(Interp& I, Value* a, int) {
  ErgoState& E = E_of(I);
  E.show_fluents();  // fluents the new states do not set keep their first value
  E.building.clear();
  for (size_t k = 0; k < E.fluents.size(); ++k) E.building.push_back(std::make_unique<ColumnBuilder>(I));
  E.building_on = true;
  E.building_weight = a[0].is_true() ? E.weight_index : SIZE_MAX;
  if (E.building_weight != SIZE_MAX) {
    Value cell = E.fluents[E.building_weight];
    I.heap.store(cell.as_object(), &cell_value(cell), I.heap.flonum(1.0));
  }
  return kVoid;
}

// (%ergo-states-push!): the fluent cells are one more state.
Value p_states_push(Interp& I, Value*, int) {
  ErgoState& E = E_of(I);
  if (!E.building_on) throw_exn(I, ExnKind::Fail, "define-states: no states are being defined");
  size_t n = E.building.size(), skip = E.building_weight;
  for (size_t k = 0; k < n; ++k)
    if (k != skip) E.building[k]->put(cell_value(E.fluents[k]));
  return kVoid;
}

// (%ergo-states-end): the states collected become the set of possible
// states, last collected first; the fluents hold the first state.
Value p_states_end(Interp& I, Value*, int) {
  ErgoState& E = E_of(I);
  if (!E.building_on) throw_exn(I, ExnKind::Fail, "define-states: no states are being defined");
  size_t w = E.building.size(), skip = E.building_weight;
  size_t n = 0;
  for (size_t k = 0; k < w; ++k)
    if (k != skip) n = E.building[k]->size();
  RootedValues cols(I.heap);
  for (size_t k = 0; k < w; ++k)
    cols.push_back(k == skip ? states::make_const_column(I, I.heap.flonum(1.0)) : E.building[k]->finish(true));
  E.building.clear();
  E.building_on = false;
  Value set = states::make_set(I, cols.vec().data(), w, n);
  E.set_states(set);
  E.states_defined = true;
  E.hide_fluents();
  return kVoid;
}

const PrimDef kStatePrims[] = {
    {"%ergo-put!", p_put, 3, 3},
    {"%ergo-put-seq!", p_put_seq, 3, 3},
    {"%ergo-init-fluent!", p_init_fluent, 1, 1},
    {"%ergo-states-begin", p_states_begin, 1, 1},
    {"%ergo-states-push!", p_states_push, 0, 0},
    {"%ergo-states-end", p_states_end, 0, 0},
};

// (define-states ((v d) ...) [#:known e0] f e ...)
//   =>
// (begin
//   (%ergo-init-fluent! 'f) ...          ; and weight, the first time
//   (%ergo-states-begin weight-not-given?)   ; then weight is 1.0 in every state
//   (%ergo-each-domain d1 (lambda (v1)
//     ... (%ergo-each-domain dk (lambda (vk)
//           (set! f e) ...
//           (if e0 (%ergo-states-push!) (void))))))
//   (%ergo-states-end))
// Each e sees the fluents set before it; an inner domain is evaluated for
// each value of the outer variables, as nested loops.
Value m_define_states(Interp& I, Value* a, int) {
  Value form = a[0];
  FormBuilder B(I, form);
  ErgoState& E = ergo_state(I);
  std::vector<Value> parts = list_elements(I, cdr(form), form);
  if (parts.empty()) I.compiler().syntax_error(form, "bad syntax (no variables)");
  std::vector<Value> vars, doms;
  for (Value b : list_elements(I, parts[0], form)) {
    long len = proper_length(b);
    if (len != 2 || !is_identifier(car(b)))
      I.compiler().syntax_error(form, "bad syntax (a variable is not of the form (v d))");
    vars.push_back(car(b));
    doms.push_back(car(cdr(b)));
  }
  size_t i = 1;
  Value known = kTrue;
  if (i < parts.size() && is_keyword(parts[i]) && keyword_name(parts[i]) == "known") {
    if (i + 1 >= parts.size()) I.compiler().syntax_error(form, "bad syntax (#:known without an expression)");
    known = parts[i + 1];
    i += 2;
  }
  if ((parts.size() - i) % 2 != 0) I.compiler().syntax_error(form, "bad syntax (a fluent without a value)");
  std::vector<Value> out{B.kw("begin")};
  std::vector<Value> body{B.kw("begin")};
  Value weight = I.intern("weight");
  bool weight_given = false;
  for (size_t j = i; j < parts.size(); j += 2) {
    if (is_keyword(parts[j]))
      throw_exn(I, ExnKind::Fail, "BAT-ERROR: " + print_to_string(I, parts[j], PrintStyle::Display) + " is a reserved name");
    if (!is_identifier(parts[j]))
      throw_exn(I, ExnKind::Fail,
                "BAT-ERROR: " + print_to_string(I, strip_aliases(I, parts[j]), PrintStyle::Display) + " is not a symbol");
    if (identifier_symbol(parts[j]) == weight) weight_given = true;
  }
  // the fluents: weight first when define-states makes it
  auto declare = [&](Value sym) {
    if (!E.is_fluent(sym)) E.register_fluent(sym);
    out.push_back(B.located(B.list({B.kw("%ergo-init-fluent!"), B.quote(sym)})));
  };
  if (!E.is_fluent(weight)) declare(weight);
  E.weight_index = E.fluent_index(I.symbols.global_cell(weight));
  for (size_t j = i; j < parts.size(); j += 2) {
    Value sym = identifier_symbol(parts[j]);
    if (sym != weight) declare(sym);
  }
  for (size_t j = i; j < parts.size(); j += 2) body.push_back(B.list({B.kw("set!"), parts[j], parts[j + 1]}));
  body.push_back(B.list({B.kw("if"), known, B.list({B.kw("%ergo-states-push!")}), B.list({B.kw("void")})}));
  Value loop = B.located(B.list_from(body));
  for (size_t k = vars.size(); k-- > 0;) {
    Value fn = B.list({B.kw("lambda"), B.list({vars[k]}), loop});
    loop = B.located(B.list({B.kw("%ergo-each-domain"), doms[k], fn}));
  }
  out.push_back(B.list({B.kw("%ergo-states-begin"), Value::boolean(!weight_given)}));
  out.push_back(loop);
  out.push_back(B.list({B.kw("%ergo-states-end")}));
  return B.located(B.list_from(out));
}

}  // namespace

// --- ScanPuts ------------------------------------------------------------------

Value make_scan_puts(Interp& I, ScanPuts* p) {
  Generic* g = I.heap.make_generic(kTypeStateScan, 0, sizeof(ScanPuts*));
  g->set(kScanPuts);
  std::memcpy(g->raw(), &p, sizeof p);
  return Value::object(g);
}

void close_scan_puts(Value b) {
  ScanPuts* none = nullptr;
  std::memcpy(as_generic(b)->raw(), &none, sizeof none);
}

ScanPuts* scan_puts_of(Interp& I, Value b) {
  if (!is_type(b, kTypeStateScan) || !b.as_object()->has(kScanPuts))
    throw_wrong_type(I, "%ergo-put!", "effects builder", b);
  ScanPuts* p;
  std::memcpy(&p, as_generic(b)->raw(), sizeof p);
  if (!p) throw_exn(I, ExnKind::Fail, "%ergo-put!: the loop over states has ended");
  return p;
}

void register_states(Interp& I) {
  I.define_primitives(kStatePrims);
  I.compiler().define_native_macro("define-states", m_define_states);
}

}  // namespace ergo
