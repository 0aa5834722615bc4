// scan.cpp — loops over the states of a set from Scheme code: loading states into fluent cells, weighted sums.
#include <cstring>

#include "ergo/bat.hpp"
#include "ergo/states.hpp"
#include "data/numbers.hpp"
#include "vm/vm.hpp"

namespace ergo {

namespace {

// A scan is a StateScan object flagged kScanLoop:
//   vals [set or #f]
//   raw  ScanRaw, then nvar Entry records
// made by (%ergo-scan S), which loads the columns that are the same in
// every state into the fluent cells. (%ergo-next! sc) loads the next state
// and returns #t, or returns #f when every state has been visited; the
// accumulating forms (%ergo-acc-next! sc x) first add x for the state just
// visited. The entries point into the set's columns and at the fluent
// cells: objects never move, and the set (vals[0]) keeps its columns
// alive, so the pointers stay valid as long as the scan object lives.
// With no set (#f: a single state, already in the cells) a scan visits one
// state and loads nothing.
constexpr uint64_t kScanLoop = kFlagA;

struct Entry {
  Generic* cell;
  const void* data;    // kDoubles: double[]; kCodes: uint8_t[]; kValues: Value[]
  const Value* table;  // kCodes: the code table
  uint64_t kind;
};

struct ScanRaw {
  uint64_t n;         // states
  uint64_t next;      // the state the next %ergo-next! loads
  double w, wx, wxx;  // weighted sums
  uint64_t visited;
  // the weight of the states: a column of the set, or the constant wconst
  uint64_t wkind;
  const void* wdata;
  const Value* wtable;
  double wconst;
  bool wconst_checked;
  uint64_t nvar;
};

ScanRaw& raw_of(Value sc) { return *reinterpret_cast<ScanRaw*>(as_generic(sc)->raw()); }
Entry* entries_of(Value sc) {
  return reinterpret_cast<Entry*>(as_generic(sc)->raw() + ((sizeof(ScanRaw) + 7) & ~size_t(7)));
}

Value scan_of(Interp& I, Value sc, const char* who) {
  if (!is_type(sc, Type::StateScan) || !sc.as_object()->has(kScanLoop)) throw_wrong_type(I, who, "state scan", sc);
  return sc;
}

double to_real(Interp& I, Value x, const char* who) {
  if (x.is_fixnum()) return double(x.as_fixnum());
  if (is_flonum(x)) return flonum_value(x);
  if (!num::is_real(x)) throw_wrong_type(I, who, "real?", x);
  return num::to_double(x);
}

// (%ergo-scan S)
Value p_scan(Interp& I, Value* a, int) {
  Value s = a[0];
  if (!s.is_false() && !states::is_set(s)) throw_wrong_type(I, "%ergo-scan", "state set", s);
  ErgoState& E = ergo_state(I);
  size_t nvar = 0;
  if (!s.is_false()) {
    for (size_t k = 0; k < states::width(s); ++k)
      if (states::kind(states::column(s, k)) != states::ColumnKind::kConst) ++nvar;
  }
  size_t head = (sizeof(ScanRaw) + 7) & ~size_t(7);
  Generic* g = I.heap.make_generic(Type::StateScan, 1, uint32_t(head + nvar * sizeof(Entry)));
  g->set(kScanLoop);
  g->vals[0] = s;
  Value sc = Value::object(g);
  ScanRaw& r = raw_of(sc);
  r.n = s.is_false() ? 1 : states::count(s);
  r.nvar = nvar;
  r.wkind = uint64_t(states::ColumnKind::kConst);
  r.wconst = 1.0;
  size_t wk = E.weight_index;
  Value wcol;
  if (wk != SIZE_MAX && r.n > 0) {
    if (!s.is_false() && wk < states::width(s)) {
      wcol = states::column(s, wk);
    } else {
      r.wconst = to_real(I, cell_value(E.fluents[wk]), "weight");
    }
  }
  if (s.is_false()) return sc;
  states::load_constants(I, s);
  Entry* e = entries_of(sc);
  size_t j = 0;
  for (size_t k = 0; k < states::width(s); ++k) {
    Value c = states::column(s, k);
    states::ColumnKind kind = states::kind(c);
    if (kind == states::ColumnKind::kConst) continue;
    Entry& en = e[j++];
    en.cell = as_generic(E.fluents[k]);
    en.kind = uint64_t(kind);
    en.data = states::column_data(c);
    en.table = as_generic(c)->vals;
  }
  if (!wcol.is_empty_slot()) {
    states::ColumnKind kind = states::kind(wcol);
    r.wkind = uint64_t(kind);
    r.wdata = states::column_data(wcol);
    r.wtable = as_generic(wcol)->vals;
    if (kind == states::ColumnKind::kConst) r.wconst = to_real(I, as_generic(wcol)->vals[0], "weight");
  }
  return sc;
}

// Load state r.next into the cells and advance; false when none is left.
inline bool next_state(Interp& I, Value sc) {
  ScanRaw& r = raw_of(sc);
  if (r.next >= r.n) {
    ergo_state(I).hide_fluents();
    return false;
  }
  size_t i = size_t(r.next++);
  Entry* e = entries_of(sc);
  for (size_t j = 0, m = size_t(r.nvar); j < m; ++j) {
    Entry& en = e[j];
    Value v;
    switch (states::ColumnKind(en.kind)) {
      case states::ColumnKind::kDoubles: v = I.heap.flonum(static_cast<const double*>(en.data)[i]); break;
      case states::ColumnKind::kCodes: v = en.table[static_cast<const uint8_t*>(en.data)[i]]; break;
      default: v = static_cast<const Value*>(en.data)[i]; break;
    }
    en.cell->vals[0] = v;
    I.heap.write_barrier(en.cell);
  }
  return true;
}

// The weight of the state last loaded.
inline double current_weight(Interp& I, Value sc) {
  ScanRaw& r = raw_of(sc);
  size_t i = size_t(r.next - 1);
  switch (states::ColumnKind(r.wkind)) {
    case states::ColumnKind::kConst: return r.wconst;
    case states::ColumnKind::kDoubles: return static_cast<const double*>(r.wdata)[i];
    case states::ColumnKind::kCodes: return to_real(I, r.wtable[static_cast<const uint8_t*>(r.wdata)[i]], "weight");
    default: return to_real(I, static_cast<const Value*>(r.wdata)[i], "weight");
  }
}

Value p_next(Interp& I, Value* a, int) { return Value::boolean(next_state(I, scan_of(I, a[0], "%ergo-next!"))); }

// (%ergo-next-all! sc): as %ergo-next!, loading the constant fluents too
// (for loops whose body changes fluent cells: sequential effects).
Value p_next_all(Interp& I, Value* a, int) {
  Value sc = scan_of(I, a[0], "%ergo-next-all!");
  Value s = as_generic(sc)->vals[0];
  if (!s.is_false() && raw_of(sc).next < raw_of(sc).n) states::load_constants(I, s);
  return Value::boolean(next_state(I, sc));
}

// (%ergo-acc-next! sc x): add the number x of the state just visited, then next.
Value p_acc_next(Interp& I, Value* a, int) {
  Value sc = scan_of(I, a[0], "%ergo-acc-next!");
  ScanRaw& r = raw_of(sc);
  if (r.next == 0) throw_contract(I, "%ergo-acc-next!", "no state visited yet");
  double x = to_real(I, a[1], "sample-mean");
  double w = current_weight(I, sc);
  r.w += w;
  r.wx += w * x;
  r.wxx += w * (x * x);
  ++r.visited;
  return Value::boolean(next_state(I, sc));
}

// (%ergo-cond-next! sc e c): add the truth of e and of c, then next.
Value p_cond_next(Interp& I, Value* a, int) {
  Value sc = scan_of(I, a[0], "%ergo-cond-next!");
  ScanRaw& r = raw_of(sc);
  if (r.next == 0) throw_contract(I, "%ergo-cond-next!", "no state visited yet");
  double w = current_weight(I, sc);
  r.w += w;
  if (a[2].is_true()) {
    r.wx += w;
    if (a[1].is_true()) r.wxx += w;
  }
  ++r.visited;
  return Value::boolean(next_state(I, sc));
}

// (%ergo-put-next! P j v sc): put v as effect j of the state just visited,
// then next (the last effect of an action's loop over states).
Value p_put_next(Interp& I, Value* a, int) {
  ScanPuts* p = scan_puts_of(I, a[0]);
  if (!a[1].is_fixnum() || size_t(a[1].as_fixnum()) >= p->builders.size())
    throw_wrong_type(I, "%ergo-put-next!", "effect index", a[1]);
  p->builders[size_t(a[1].as_fixnum())]->put(a[2]);
  return Value::boolean(next_state(I, scan_of(I, a[3], "%ergo-put-next!")));
}

std::string who_of(Value sym) { return is_symbol(sym) ? std::string(symbol_name(sym)) : "belief"; }

void check_total(Interp& I, const ScanRaw& r, Value who) {
  if (r.visited == 0) throw_exn(I, ExnKind::Fail, who_of(who) + ": there are no possible states");
  if (r.w == 0) throw_exn(I, ExnKind::Fail, who_of(who) + ": the total weight of the states is 0");
}

Value mean_of(Interp& I, const ScanRaw& r, Value who) {
  check_total(I, r, who);
  return I.heap.flonum(r.wx / r.w);
}

// the mean of the squares minus the square of the mean
Value variance_of(Interp& I, const ScanRaw& r, Value who) {
  check_total(I, r, who);
  double m = r.wx / r.w;
  return I.heap.flonum(r.wxx / r.w - m * m);
}

// belief(e and c) / belief(c), each normalised by the total weight
Value conditional_of(Interp& I, const ScanRaw& r, Value who) {
  check_total(I, r, who);
  double bc = r.wx / r.w, bec = r.wxx / r.w;
  if (bc == 0) throw_exn(I, ExnKind::Fail, "belief: the condition has a degree of belief of 0");
  return I.heap.flonum(bec / bc);
}

Value p_mean(Interp& I, Value* a, int) { return mean_of(I, raw_of(scan_of(I, a[0], "%ergo-scan-mean")), a[1]); }
Value p_variance(Interp& I, Value* a, int) {
  return variance_of(I, raw_of(scan_of(I, a[0], "%ergo-scan-variance")), a[1]);
}
Value p_conditional(Interp& I, Value* a, int) {
  return conditional_of(I, raw_of(scan_of(I, a[0], "%ergo-scan-conditional")), a[1]);
}

// (%ergo-fluent-of thunk): the index of the fluent that calling thunk would
// only read (a bare fluent name: the statistics then read its column
// directly), or #f.
Value p_fluent_of(Interp& I, Value* a, int) {
  Value cell = Vm::thunk_global_cell(a[0]);
  if (cell.is_empty_slot() || !cell.as_object()->has(kCellFluent)) return kFalse;
  size_t k = ergo_state(I).fluent_index(cell);
  return k == SIZE_MAX ? kFalse : Value::fixnum(int64_t(k));
}

// (%ergo-column-stat S k what who): what is 'mean, 'variance or 'belief of
// fluent k over the states of S, by the same sums in the same order as the
// loops of lib/ergo/states.scm, without evaluating anything per state.
Value p_column_stat(Interp& I, Value* a, int) {
  Value s = a[0];
  size_t k = size_t(a[1].as_fixnum());
  std::string_view what = symbol_name(a[2]);
  bool truth = what == "belief";
  Value args[1] = {s};
  Value sc = p_scan(I, args, 1);
  ScanRaw& r = raw_of(sc);
  ErgoState& E = ergo_state(I);
  auto weight_of = [&](size_t i) {
    r.next = i + 1;
    return current_weight(I, sc);
  };
  auto add = [&](double w, double x) {
    r.w += w;
    r.wx += w * x;
    r.wxx += w * (x * x);
    ++r.visited;
  };
  auto number = [&](Value v) { return truth ? (v.is_true() ? 1.0 : 0.0) : to_real(I, v, who_of(a[3]).c_str()); };
  size_t n = size_t(r.n);
  Value col = s.is_false() || k >= states::width(s) ? Value() : states::column(s, k);
  if (col.is_empty_slot() || states::kind(col) == states::ColumnKind::kConst) {
    Value v = col.is_empty_slot() ? cell_value(E.fluents[k]) : as_generic(col)->vals[0];
    double x = number(v);
    for (size_t i = 0; i < n; ++i) add(weight_of(i), x);
  } else {
    switch (states::kind(col)) {
      case states::ColumnKind::kDoubles: {
        const double* d = static_cast<const double*>(states::column_data(col));
        if (truth) {
          for (size_t i = 0; i < n; ++i) add(weight_of(i), 1.0);
        } else {
          for (size_t i = 0; i < n; ++i) add(weight_of(i), d[i]);
        }
        break;
      }
      case states::ColumnKind::kCodes: {
        const uint8_t* c = static_cast<const uint8_t*>(states::column_data(col));
        size_t m = as_generic(col)->nvals;
        double xs[states::kMaxCodes];
        for (size_t j = 0; j < m; ++j) xs[j] = number(as_generic(col)->vals[j]);
        for (size_t i = 0; i < n; ++i) add(weight_of(i), xs[c[i]]);
        break;
      }
      default: {
        for (size_t i = 0; i < n; ++i) add(weight_of(i), number(as_generic(col)->vals[i]));
        break;
      }
    }
  }
  if (what == "variance") return variance_of(I, r, a[3]);
  return mean_of(I, r, a[3]);
}

Value p_states(Interp& I, Value*, int) { return ergo_state(I).states; }

// (%ergo-hide-fluents!): after a loop over the states that stopped early.
Value p_hide_fluents(Interp& I, Value*, int) {
  ergo_state(I).hide_fluents();
  return kVoid;
}

// (%ergo-states-for 'who): the states for a knowledge form, which is an
// error (a student's mistake) when define-states has never run.
Value p_states_for(Interp& I, Value* a, int) {
  ErgoState& E = ergo_state(I);
  if (!E.states_defined) {
    std::string who = is_symbol(a[0]) ? std::string(symbol_name(a[0])) : "knowledge form";
    throw_exn(I, ExnKind::Fail, who + ": there are no possible states; define them with define-states first");
  }
  return E.states;
}

const PrimDef kScanPrims[] = {
    {"%ergo-states", p_states, 0, 0},
    {"%ergo-hide-fluents!", p_hide_fluents, 0, 0},
    {"%ergo-states-for", p_states_for, 1, 1},
    {"%ergo-scan", p_scan, 1, 1},
    {"%ergo-next!", p_next, 1, 1},
    {"%ergo-next-all!", p_next_all, 1, 1},
    {"%ergo-put-next!", p_put_next, 4, 4},
    {"%ergo-acc-next!", p_acc_next, 2, 2},
    {"%ergo-cond-next!", p_cond_next, 3, 3},
    {"%ergo-scan-mean", p_mean, 2, 2},
    {"%ergo-scan-variance", p_variance, 2, 2},
    {"%ergo-scan-conditional", p_conditional, 2, 2},
    {"%ergo-fluent-of", p_fluent_of, 1, 1},
    {"%ergo-column-stat", p_column_stat, 4, 4},
};

}  // namespace

void register_scan_primitives(Interp& I) { I.define_primitives(kScanPrims); }

}  // namespace ergo
