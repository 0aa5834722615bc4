// list_prims.cpp — pairs and lists: car/cdr family, list construction and traversal.
#include "runtime/equal.hpp"
#include "runtime/numbers.hpp"

namespace ergo {

namespace {

Value p_car(Interp& I, Value* a, int) {
  if (!is_pair(a[0])) throw_wrong_type(I, "car", "pair?", a[0]);
  return car(a[0]);
}
Value p_cdr(Interp& I, Value* a, int) {
  if (!is_pair(a[0])) throw_wrong_type(I, "cdr", "pair?", a[0]);
  return cdr(a[0]);
}
Value p_cons(Interp& I, Value* a, int) { return I.heap.cons(a[0], a[1]); }
Value p_list(Interp& I, Value* a, int n) { return I.list_from(a, size_t(n)); }
Value p_null_p(Interp&, Value* a, int) { return Value::boolean(a[0].is_null()); }
Value p_pair_p(Interp&, Value* a, int) { return Value::boolean(is_pair(a[0])); }
Value p_not(Interp&, Value* a, int) { return Value::boolean(a[0].is_false()); }
Value p_eq_p(Interp&, Value* a, int) { return Value::boolean(a[0] == a[1]); }
Value p_eqv_p(Interp&, Value* a, int) { return Value::boolean(eqv(a[0], a[1])); }
Value p_equal_p(Interp& I, Value* a, int) { return Value::boolean(equal(I, a[0], a[1])); }
Value p_symbol_p(Interp&, Value* a, int) { return Value::boolean(is_symbol(a[0])); }

Value cxr(Interp& I, Value v, const char* path, const char* name) {
  // path is read right to left: "ad" = cadr
  Value x = v;
  for (const char* p = path + std::strlen(path); p-- > path;) {
    if (!is_pair(x)) {
      std::string expected = "pair?";
      throw_wrong_type(I, name, expected, v);
    }
    x = *p == 'a' ? car(x) : cdr(x);
  }
  return x;
}
#define CXR(fname, path) \
  Value p_##fname(Interp& I, Value* a, int) { return cxr(I, a[0], path, #fname); }
CXR(caar, "aa")
CXR(cadr, "ad")
CXR(cdar, "da")
CXR(cddr, "dd")

Value p_length(Interp& I, Value* a, int) {
  int64_t n = 0;
  Value l = a[0];
  for (; is_pair(l); l = cdr(l)) ++n;
  if (!l.is_null()) throw_wrong_type(I, "length", "list?", a[0]);
  return Value::fixnum(n);
}

Value p_append(Interp& I, Value* a, int n) {
  if (n == 0) return kNull;
  Value result = a[n - 1];
  for (int i = n - 1; i-- > 0;) {
    RootedValues items(I.heap);
    Value l = a[i];
    for (; is_pair(l); l = cdr(l)) items.push_back(car(l));
    if (!l.is_null()) throw_wrong_type(I, "append", "list?", a[i]);
    result = I.list_from(items.vec().data(), items.size(), result);
  }
  return result;
}

Value p_reverse(Interp& I, Value* a, int) {
  Value r = kNull;
  Value l = a[0];
  for (; is_pair(l); l = cdr(l)) r = I.heap.cons(car(l), r);
  if (!l.is_null()) throw_wrong_type(I, "reverse", "list?", a[0]);
  return r;
}

Value p_member(Interp& I, Value* a, int) {
  for (Value l = a[1]; is_pair(l); l = cdr(l))
    if (equal(I, a[0], car(l))) return l;
  return kFalse;
}

const PrimDef kListPrims[] = {
    {"car", p_car, 1, 1},       {"cdr", p_cdr, 1, 1},         {"cons", p_cons, 2, 2},
    {"list", p_list, 0, -1},    {"null?", p_null_p, 1, 1},    {"pair?", p_pair_p, 1, 1},
    {"not", p_not, 1, 1},       {"eq?", p_eq_p, 2, 2},        {"eqv?", p_eqv_p, 2, 2},
    {"equal?", p_equal_p, 2, 2}, {"symbol?", p_symbol_p, 1, 1}, {"caar", p_caar, 1, 1},
    {"cadr", p_cadr, 1, 1},     {"cdar", p_cdar, 1, 1},       {"cddr", p_cddr, 1, 1},
    {"length", p_length, 1, 1}, {"append", p_append, 0, -1},  {"reverse", p_reverse, 1, 1},
    {"member", p_member, 2, 2},
};

}  // namespace

void register_list_primitives(Interp& I) { I.define_primitives(kListPrims); }

}  // namespace ergo
