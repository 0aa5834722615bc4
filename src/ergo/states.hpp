// states.hpp — the set of possible states (define-states): immutable state sets of one column per fluent.
#pragma once

#include <cstdint>
#include <vector>

#include "core/interp.hpp"
#include "ergo/types.hpp"

namespace ergo {

// ---------------------------------------------------------------------------
// How the possible states are stored
// ---------------------------------------------------------------------------
//
// ErgoState::states is #f while there is one state (the values in the
// fluent cells, as define-fluents makes it), or a StateSet after
// define-states. A StateSet is an immutable heap object (kTypeStateSet):
//
//   vals  [column of fluent 0, column of fluent 1, ...]
//         in ErgoState::fluents order (definition order)
//   raw   uint64 count: the number of states
//
// State i is row i of the columns. State 0 is the first of the book's list
// of states (define-states lists them last-generated first; see
// ergo-semantics.md). A fluent defined after the set was made has no
// column: its one value, in its cell, holds in every state (width(set) <
// number of fluents).
//
// A Column (kTypeStateColumn) is immutable too, and has one of four kinds:
//   kConst    vals [v]: v in every state
//   kDoubles  raw  count doubles: every value is a flonum (boxed on reading)
//   kCodes    vals [table of at most kMaxCodes distinct values];
//             raw  one byte per state, an index into the table
//   kValues   vals count Values
// A ColumnBuilder chooses the most compact kind as values arrive.
//
// Because sets and columns never change, a set is shared freely:
//  * copying a state set is keeping its Value (root it, as any Value);
//    restoring it is storing that Value back in ErgoState::states
//    (ErgoState::set_states records the old one on the trail, so search
//    backtracking undoes a change of the whole set in one step);
//  * change-state makes a new set whose unchanged columns are the old
//    column objects; select() (filtering states, e.g. by a sensing result)
//    shares every kConst column and copies only the rows kept of the others.
//
// Reading state i: value(I, set, k, i) is fluent k in state i. Code that
// evaluates Scheme expressions "in state i" calls load(I, set, i), which
// stores state i into the fluent cells (untrailed, since the cells are only
// a window on the set while it is being scanned), then runs the expression.
// Scheme-level loops over states (known?, belief, the effects of actions)
// do the same through scans (scan.cpp): (%ergo-scan S), then
// (%ergo-next! sc) loads each state in turn.
//
// Iterating in C++:
//     size_t n = states::count(set);
//     states::load_constants(I, set);          // once: the kConst columns
//     for (size_t i = 0; i < n; ++i) {
//       states::load_varying(I, set, i);       // the other columns
//       ... evaluate in state i ...
//     }
// (states::load(I, set, i) does both, for a single state.)
//
// Actions on a set (bat.hpp): ErgoState::legal_in(set, a), effects_in(set,
// a) (the new set, not installed), sensing_column(set, a) (the sensing
// result in each state, evaluated before the effects); partition(set, col)
// then splits a set by those results. ErgoState::set_states installs a set
// (trailed); change-state and legal-action? use the installed one.
//
// Weights: the fluent `weight` (ErgoState::weight_index) is a column like
// any other; states::weight(I, set, i) reads it as a double (1.0 when the
// set has no weight column).
namespace states {

enum class ColumnKind : uint8_t { kConst = 0, kDoubles = 1, kCodes = 2, kValues = 3 };
constexpr size_t kMaxCodes = 16;

inline bool is_set(Value v) { return is_type(v, kTypeStateSet); }
inline bool is_column(Value v) { return is_type(v, kTypeStateColumn); }

// --- sets ---
inline size_t count(Value set) { return size_t(*reinterpret_cast<const uint64_t*>(as_generic(set)->raw())); }
inline size_t width(Value set) { return as_generic(set)->nvals; }     // number of columns
inline Value column(Value set, size_t k) { return as_generic(set)->vals[k]; }  // k < width(set)
// A new set of n states from columns (each of n rows, or kConst).
Value make_set(Interp& I, const Value* columns, size_t width, size_t n);
// A copy of set with column k replaced (k < width(set)).
Value with_column(Interp& I, Value set, size_t k, Value column);
// The same states with kConst columns appended for the fluents defined
// since set was made, holding their current cell values.
Value widen(Interp& I, Value set, size_t width);
// The states idx[0], idx[1], ... of set, in that order (indices may repeat).
Value select(Interp& I, Value set, const uint32_t* idx, size_t n);
// A copy of set where fluent k has value v in state i (O(count) copy of
// column k: for tools, not for loops).
Value set_value(Interp& I, Value set, size_t k, size_t i, Value v);

// --- columns ---
ColumnKind kind(Value column);
size_t column_count(Value column);        // rows (1 for kConst)
// The rows of a column that is not kConst: double[] (kDoubles), uint8_t[]
// codes into the vals of the column (kCodes), Value[] (kValues).
const void* column_data(Value column);
Value column_value(Interp& I, Value column, size_t i);  // boxes kDoubles entries
Value make_const_column(Interp& I, Value v);
// A column holding vals[i] in state i (the most compact kind).
Value column_from_values(Interp& I, const Value* vals, size_t n);
// The rows idx[0..n) of a column.
Value select_column(Interp& I, Value column, const uint32_t* idx, size_t n);

// --- reading states ---
Value value(Interp& I, Value set, size_t k, size_t i);
double weight(Interp& I, Value set, size_t i);
// Store state i into the fluent cells (see above).
void load(Interp& I, Value set, size_t i);
void load_constants(Interp& I, Value set);
void load_varying(Interp& I, Value set, size_t i);

// --- grouping (sensing results) ---
// Group the rows of `set` by the value of column `by` (equal?), groups in
// order of first occurrence; returns a list of (value . subset) pairs.
Value partition(Interp& I, Value set, Value by);
// The distinct values (equal?) of a column, first occurrences first.
Value distinct_values(Interp& I, Value column);

}  // namespace states

// Accumulates the values of a column in state order and chooses its kind:
// kConst while every value is the same (eq?, or the same flonum), kDoubles
// while every value is a flonum, kCodes while there are at most kMaxCodes
// distinct (eq?) non-flonum values, kValues otherwise. GC-safe: the
// Values kept are rooted, and a long run of them costs minor collections
// nothing (AppendOnlyRoots).
class ColumnBuilder {
 public:
  explicit ColumnBuilder(Interp& I);
  void put(Value v);
  size_t size() const { return n_; }
  // Room for n values (when the number of states is known).
  void reserve(size_t n) { expect_ = n; }
  // The finished column; reverse: rows in the opposite order of put.
  // The builder is empty afterwards.
  Value finish(bool reverse = false);

 private:
  void to_doubles();
  void to_codes();
  void to_values();
  Interp& I;
  states::ColumnKind kind_ = states::ColumnKind::kConst;
  size_t n_ = 0;
  size_t expect_ = 0;
  RootedValues first_;               // [the first value] (kConst), or the code table (kCodes)
  std::vector<double> doubles_;
  std::vector<uint8_t> codes_;
  AppendOnlyRoots values_;
};

// The multi-state procedures of an action (bat_forms.cpp) put the value of
// effect j in each state, in state order, through a StateScan object
// (no vals, raw: a ScanPuts*) made by make_scan_puts. The C++
// caller owns the ScanPuts and closes the object when the loop is over, so
// a copy kept by Scheme code is inert (an error, never a dangling pointer).
struct ScanPuts {
  std::vector<ColumnBuilder*> builders;  // effect j -> the column being built
  std::vector<Value> cells;              // effect j -> its fluent cell (rooted by ErgoState::fluents)
};
Value make_scan_puts(Interp& I, ScanPuts* p);
void close_scan_puts(Value b);
ScanPuts* scan_puts_of(Interp& I, Value b);  // errors unless b is an open one

// Registered by register_states (states_forms.cpp): define-states, known?,
// possible-values, belief, sample-mean, sample-variance and the
// primitives they expand into.
void register_states(Interp& I);

}  // namespace ergo
