// test_states.cpp — unit tests of state sets: column kinds, selection, grouping, loading, collections.
#include <catch2/catch.hpp>

#include <vector>

#include "api/boot.hpp"
#include "front/eval.hpp"
#include "core/interp.hpp"
#include "ergo/bat.hpp"
#include "ergo/states.hpp"
#include "print/printer.hpp"

using namespace ergo;
using states::ColumnKind;

namespace {

Value build(Interp& I, const std::vector<Value>& vals, bool reverse = false) {
  ColumnBuilder b(I);
  for (Value v : vals) b.put(v);
  return b.finish(reverse);
}

std::string show(Interp& I, Value v) { return print_to_string(I, v, PrintStyle::Write); }

}  // namespace

TEST_CASE("a column builder chooses the most compact kind", "[states]") {
  Interp I;
  boot(I);
  Value a = I.intern("a"), b = I.intern("b");
  Value one = I.heap.flonum(1.0);
  CHECK(states::kind(build(I, {a, a, a})) == ColumnKind::kConst);
  CHECK(states::kind(build(I, {one, I.heap.flonum(1.0)})) == ColumnKind::kConst);  // the same flonum value
  CHECK(states::kind(build(I, {one, I.heap.flonum(2.0)})) == ColumnKind::kDoubles);
  CHECK(states::kind(build(I, {a, b, a, kTrue})) == ColumnKind::kCodes);
  CHECK(states::kind(build(I, {a, one})) == ColumnKind::kValues);
  CHECK(states::kind(build(I, {one, I.heap.flonum(2.0), a})) == ColumnKind::kValues);
  std::vector<Value> many;
  for (int i = 0; i < int(states::kMaxCodes) + 1; ++i) many.push_back(Value::fixnum(i));
  CHECK(states::kind(build(I, many)) == ColumnKind::kValues);
  many.pop_back();
  CHECK(states::kind(build(I, many)) == ColumnKind::kCodes);
}

TEST_CASE("columns give back their rows, in either order", "[states]") {
  Interp I;
  boot(I);
  for (int kind = 0; kind < 3; ++kind) {
    std::vector<Value> vals;
    for (int i = 0; i < 5; ++i) {
      if (kind == 0) vals.push_back(I.heap.flonum(i * 0.5));
      if (kind == 1) vals.push_back(Value::boolean(i % 2));
      if (kind == 2) vals.push_back(I.list({Value::fixnum(i)}));
    }
    RootedValues keep(I.heap);
    for (Value v : vals) keep.push_back(v);
    Value c = build(I, vals), r = build(I, vals, true);
    RootedValue kc(I.heap, c), kr(I.heap, r);
    for (size_t i = 0; i < 5; ++i) {
      CHECK(show(I, states::column_value(I, c, i)) == show(I, vals[i]));
      CHECK(show(I, states::column_value(I, r, i)) == show(I, vals[4 - i]));
    }
  }
}

TEST_CASE("select shares constant columns and gathers the others", "[states]") {
  Interp I;
  boot(I);
  Value cols[2] = {states::make_const_column(I, I.intern("k")), Value()};
  RootedValue k0(I.heap, cols[0]);
  cols[1] = build(I, {Value::fixnum(10), Value::fixnum(11), Value::fixnum(12), Value::fixnum(13)});
  RootedValue k1(I.heap, cols[1]);
  Value set = states::make_set(I, cols, 2, 4);
  RootedValue ks(I.heap, set);
  uint32_t idx[3] = {3, 1, 1};
  Value sub = states::select(I, set, idx, 3);
  CHECK(states::count(sub) == 3);
  CHECK(states::column(sub, 0) == cols[0]);
  CHECK(states::value(I, sub, 1, 0) == Value::fixnum(13));
  CHECK(states::value(I, sub, 1, 2) == Value::fixnum(11));
  uint32_t same[2] = {2, 2};
  CHECK(states::kind(states::column(states::select(I, set, same, 2), 1)) == ColumnKind::kConst);
  Value changed = states::set_value(I, set, 1, 2, Value::fixnum(99));
  CHECK(states::value(I, changed, 1, 2) == Value::fixnum(99));
  CHECK(states::value(I, set, 1, 2) == Value::fixnum(12));  // the old set is untouched
}

TEST_CASE("partition groups states by equal? values in order of first occurrence", "[states]") {
  Interp I;
  boot(I);
  Value by = build(I, {I.list({Value::fixnum(1)}), I.list({Value::fixnum(2)}), I.list({Value::fixnum(1)})});
  RootedValue kb(I.heap, by);
  Value rows = build(I, {I.intern("x"), I.intern("y"), I.intern("z")});
  Value set = states::make_set(I, &rows, 1, 3);
  RootedValue ks(I.heap, set);
  Value groups = states::partition(I, set, by);
  REQUIRE(is_pair(groups));
  CHECK(show(I, car(car(groups))) == "(1)");
  CHECK(states::count(cdr(car(groups))) == 2);
  CHECK(states::value(I, cdr(car(groups)), 0, 1) == I.intern("z"));
  CHECK(show(I, car(car(cdr(groups)))) == "(2)");
  CHECK(show(I, states::distinct_values(I, by)) == "((1) (2))");
}

TEST_CASE("many states survive collections while they are built and scanned", "[states][gc]") {
  Interp I;
  boot(I);
  I.heap.set_stress(50);
  eval_string(I, 
      "(define-states ((i 20000)) h (exact->inexact i) tag (if (even? i) 'even 'odd) l (list i))");
  I.heap.set_stress(0);
  I.heap.collect(true);
  Value s = ergo_state(I).states;
  REQUIRE(states::is_set(s));
  CHECK(states::count(s) == 20000);
  CHECK(show(I, eval_string(I, "(list (sample-mean h) (belief (eq? tag 'odd)) (known? (pair? l)))")) == "(9999.5 0.5 #t)");
  CHECK(show(I, eval_string(I, "(possible-values (car l))")).substr(0, 12) == "(19999 19998");
}
