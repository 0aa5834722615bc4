// list_prims.cpp — pairs and lists: car/cdr family, construction, search, slicing, and their checks.
#include <algorithm>

#include "print/printer.hpp"
#include "data/equal.hpp"
#include "runtime/format.hpp"
#include "runtime/list_copy.hpp"
#include "data/numbers.hpp"
#include "data/procs.hpp"

namespace ergo {

namespace {

std::string printed(Interp& I, Value v) { return print_to_string(I, v, PrintStyle::Print); }

// ---------------------------------------------------------------------------
// list?, with memoisation
// ---------------------------------------------------------------------------

// Is v a proper list? Cycles are detected (tortoise and hare). When the
// answer is yes, every pair of the list gets kPairIsList, so later tests
// of it or of its tails are O(1): loops that call first/rest/list? on
// successive tails stay linear. Once set-cdr! has changed the cdr of a
// marked pair (I.list_memo_off), the marks can lie and are ignored.
bool is_list_unmemoised(Value v) {
  Value slow = v, fast = v;
  for (;;) {
    if (fast.is_null()) return true;
    if (!is_pair(fast)) return false;
    fast = cdr(fast);
    if (fast.is_null()) return true;
    if (!is_pair(fast)) return false;
    fast = cdr(fast);
    slow = cdr(slow);
    if (fast == slow) return false;
  }
}

bool is_list(Interp& I, Value v) {
  if (I.list_memo_off) return is_list_unmemoised(v);
  Value slow = v, fast = v;
  for (;;) {
    if (fast.is_null() || (is_pair(fast) && fast.as_object()->has(kPairIsList))) break;
    if (!is_pair(fast)) return false;
    fast = cdr(fast);
    if (fast.is_null() || (is_pair(fast) && fast.as_object()->has(kPairIsList))) break;
    if (!is_pair(fast)) return false;
    fast = cdr(fast);
    slow = cdr(slow);
    if (fast == slow) return false;
  }
  for (Value p = v; is_pair(p) && !p.as_object()->has(kPairIsList); p = cdr(p)) p.as_object()->set(kPairIsList);
  return true;
}

// Length of a proper list, or -1.
int64_t list_length(Interp& I, Value v) {
  if (!is_list(I, v)) return -1;
  int64_t n = 0;
  for (; is_pair(v); v = cdr(v)) ++n;
  return n;
}

// A nonnegative fixnum argument, or -1.
int64_t index_value(Value k) { return k.is_fixnum() && k.as_fixnum() >= 0 ? k.as_fixnum() : -1; }

// ---------------------------------------------------------------------------
// Pairs
// ---------------------------------------------------------------------------

Value p_car(Interp& I, Value* a, int) {
  if (!is_pair(a[0])) throw_wrong_type(I, "car", "pair?", a[0]);
  return car(a[0]);
}
// R7RS mutable pairs. A pair marked by list? (kPairIsList) stays the start
// of a proper list when its cdr becomes '(); any other new cdr may make a
// cycle or an improper list behind the marks of other pairs, so the marks
// are no longer trusted.
Value p_set_car(Interp& I, Value* a, int) {
  if (!is_pair(a[0])) throw_wrong_type(I, "set-car!", "pair?", a[0]);
  I.heap.set_car(a[0], a[1]);
  return kVoid;
}
Value p_set_cdr(Interp& I, Value* a, int) {
  if (!is_pair(a[0])) throw_wrong_type(I, "set-cdr!", "pair?", a[0]);
  if (a[0].as_object()->has(kPairIsList) && !a[1].is_null()) I.list_memo_off = true;
  I.heap.set_cdr(a[0], a[1]);
  return kVoid;
}
Value p_cdr(Interp& I, Value* a, int) {
  if (!is_pair(a[0])) throw_wrong_type(I, "cdr", "pair?", a[0]);
  return cdr(a[0]);
}
Value p_cons(Interp& I, Value* a, int) { return I.heap.cons(a[0], a[1]); }
Value p_null_p(Interp&, Value* a, int) { return Value::boolean(a[0].is_null()); }
Value p_pair_p(Interp&, Value* a, int) { return Value::boolean(is_pair(a[0])); }
Value p_list_p(Interp& I, Value* a, int) { return Value::boolean(is_list(I, a[0])); }
Value p_not(Interp&, Value* a, int) { return Value::boolean(a[0].is_false()); }
Value p_boolean_p(Interp&, Value* a, int) { return Value::boolean(a[0].is_bool()); }
Value p_eq_p(Interp&, Value* a, int) { return Value::boolean(a[0] == a[1]); }
Value p_eqv_p(Interp&, Value* a, int) { return Value::boolean(eqv(a[0], a[1])); }
Value p_equal_p(Interp& I, Value* a, int) { return Value::boolean(equal(I, a[0], a[1])); }
Value p_symbol_p(Interp&, Value* a, int) { return Value::boolean(is_symbol(a[0])); }

// The contract Racket states for c[ad]+r, e.g. cadr: (cons/c any/c pair?).
// `path` is read right to left, as the operations apply.
std::string cxr_contract(std::string_view path) {
  if (path.size() == 1) return "pair?";
  std::string inner = cxr_contract(path.substr(0, path.size() - 1));
  return path.back() == 'a' ? "(cons/c " + inner + " any/c)" : "(cons/c any/c " + inner + ")";
}

Value cxr(Interp& I, Value v, std::string_view path, const char* name) {
  Value x = v;
  for (size_t i = path.size(); i-- > 0;) {
    if (!is_pair(x)) throw_wrong_type(I, name, cxr_contract(path), v);
    x = path[i] == 'a' ? car(x) : cdr(x);
  }
  return x;
}
#define CXR(fname, path) \
  Value p_##fname(Interp& I, Value* a, int) { return cxr(I, a[0], path, #fname); }
CXR(caar, "aa") CXR(cadr, "ad") CXR(cdar, "da") CXR(cddr, "dd")
CXR(caaar, "aaa") CXR(caadr, "aad") CXR(cadar, "ada") CXR(caddr, "add")
CXR(cdaar, "daa") CXR(cdadr, "dad") CXR(cddar, "dda") CXR(cdddr, "ddd")
CXR(caaaar, "aaaa") CXR(caaadr, "aaad") CXR(caadar, "aada") CXR(caaddr, "aadd")
CXR(cadaar, "adaa") CXR(cadadr, "adad") CXR(caddar, "adda") CXR(cadddr, "addd")
CXR(cdaaar, "daaa") CXR(cdaadr, "daad") CXR(cdadar, "dada") CXR(cdaddr, "dadd")
CXR(cddaar, "ddaa") CXR(cddadr, "ddad") CXR(cdddar, "ddda") CXR(cddddr, "dddd")
#undef CXR

// ---------------------------------------------------------------------------
// Construction
// ---------------------------------------------------------------------------

Value p_list(Interp& I, Value* a, int n) { return I.list_from(a, size_t(n)); }

// (list* a ... tail)
Value p_list_star(Interp& I, Value* a, int n) { return I.list_from(a, size_t(n - 1), a[n - 1]); }

// (make-list n v)
Value p_make_list(Interp& I, Value* a, int n) {
  int64_t k = index_value(a[0]);
  if (k < 0) throw_wrong_type_at(I, "make-list", "exact-nonnegative-integer?", 0, a, n);
  Value l = kNull;
  Value fill = n > 1 ? a[1] : Value::fixnum(0);  // R7RS allows no fill; Racket's (make-list k) is an error
  for (int64_t i = 0; i < k; ++i) l = I.heap.cons(fill, l);
  return l;
}

// The elements of a proper list, rooted (for rebuilding it).
void elements(Value l, RootedValues& out) {
  for (; is_pair(l); l = cdr(l)) out.push_back(car(l));
}

Value p_append(Interp& I, Value* a, int n) {
  if (n == 0) return kNull;
  for (int i = 0; i < n - 1; ++i)
    if (!is_list(I, a[i])) throw_wrong_type(I, "append", "list?", a[i]);
  Value result = a[n - 1];
  for (int i = n - 1; i-- > 0;) {
    size_t len = 0;
    for (Value l = a[i]; is_pair(l); l = cdr(l)) ++len;
    result = copy_prefix(I, a[i], len, result);
  }
  return result;
}

// (append* l ... lists): append of the ls and the elements of lists
Value p_append_star(Interp& I, Value* a, int n) {
  Value last = a[n - 1];
  if (!is_list(I, last)) throw_wrong_type_at(I, "append*", "list?", n - 1, a, n);
  RootedValues all(I.heap);
  for (int i = 0; i < n - 1; ++i) all.push_back(a[i]);
  elements(last, all);
  if (all.empty()) return kNull;
  return p_append(I, all.vec().data(), int(all.size()));
}

Value p_reverse(Interp& I, Value* a, int) {
  if (!is_list(I, a[0])) throw_wrong_type(I, "reverse", "list?", a[0]);
  Value r = kNull;
  for (Value l = a[0]; is_pair(l); l = cdr(l)) r = I.heap.cons(car(l), r);
  return r;
}

Value p_list_copy(Interp& I, Value* a, int) {
  RootedValues items(I.heap);
  Value l = a[0];
  for (; is_pair(l); l = cdr(l)) items.push_back(car(l));
  return I.list_from(items.vec().data(), items.size(), l);
}

// ---------------------------------------------------------------------------
// Access by position
// ---------------------------------------------------------------------------

Value p_length(Interp& I, Value* a, int) {
  int64_t n = list_length(I, a[0]);
  if (n < 0) throw_wrong_type(I, "length", "list?", a[0]);
  return Value::fixnum(n);
}

// The k-th tail for list-ref and list-tail, with Racket's messages.
Value walk_tail(Interp& I, const char* who, Value l, Value k, bool need_pair) {
  int64_t n = index_value(k);
  if (n < 0) throw_contract(I, who, "index " + printed(I, k) + " is not an exact nonnegative integer");
  Value x = l;
  for (int64_t i = 0; i < n || (need_pair && i == n); ++i) {
    if (!is_pair(x)) {
      if (x.is_null()) throw_contract(I, who, "index too large for list\n  index: " + printed(I, k) + "\n  in: " + printed(I, l));
      throw_contract(I, who, "index reaches a non-pair\n  index: " + printed(I, k) + "\n  in: " + printed(I, l));
    }
    if (i == n) break;
    x = cdr(x);
  }
  return x;
}
Value p_list_ref(Interp& I, Value* a, int) { return car(walk_tail(I, "list-ref", a[0], a[1], true)); }
Value p_list_tail(Interp& I, Value* a, int) { return walk_tail(I, "list-tail", a[0], a[1], false); }

// first ... tenth, last, rest: Racket requires a proper nonempty list.
constexpr const char* kNonEmptyList = "(and/c list? (not/c empty?))";
Value nth(Interp& I, Value l, int k, const char* who) {
  if (!is_pair(l) || !is_list(I, l)) throw_wrong_type(I, who, kNonEmptyList, l);
  Value x = l;
  for (int i = 0; i < k; ++i) {
    x = cdr(x);
    if (!is_pair(x)) throw_contract(I, who, "list contains too few elements\n  list: " + printed(I, l));
  }
  return car(x);
}
#define NTH(fname, k, name) \
  Value fname(Interp& I, Value* a, int) { return nth(I, a[0], k, name); }
NTH(p_first, 0, "first") NTH(p_second, 1, "second") NTH(p_third, 2, "third") NTH(p_fourth, 3, "fourth")
NTH(p_fifth, 4, "fifth") NTH(p_sixth, 5, "sixth") NTH(p_seventh, 6, "seventh") NTH(p_eighth, 7, "eighth")
NTH(p_ninth, 8, "ninth") NTH(p_tenth, 9, "tenth")
#undef NTH

Value p_rest(Interp& I, Value* a, int) {
  if (!is_pair(a[0]) || !is_list(I, a[0])) throw_wrong_type(I, "rest", kNonEmptyList, a[0]);
  return cdr(a[0]);
}
Value p_last(Interp& I, Value* a, int) {
  if (!is_pair(a[0]) || !is_list(I, a[0])) throw_wrong_type(I, "last", kNonEmptyList, a[0]);
  Value x = a[0];
  while (is_pair(cdr(x))) x = cdr(x);
  return car(x);
}
Value p_last_pair(Interp& I, Value* a, int) {
  if (!is_pair(a[0])) throw_wrong_type(I, "last-pair", "pair?", a[0]);
  Value x = a[0];
  while (is_pair(cdr(x))) x = cdr(x);
  return x;
}
Value p_empty_p(Interp&, Value* a, int) { return Value::boolean(a[0].is_null()); }
Value p_cons_p(Interp&, Value* a, int) { return Value::boolean(is_pair(a[0])); }

// ---------------------------------------------------------------------------
// Slicing: take, drop and friends work on improper lists too
// ---------------------------------------------------------------------------

[[noreturn]] void too_short(Interp& I, const char* who, int64_t n, Value l) {
  throw_wrong_type(I, who, "a list with at least " + std::to_string(n) + " elements", l);
}

int64_t count_arg(Interp& I, const char* who, Value* a, int argc) {
  int64_t n = index_value(a[1]);
  if (n < 0) throw_wrong_type_at(I, who, "exact-nonnegative-integer?", 1, a, argc);
  return n;
}

// The first n elements (rooted) and the tail after them.
Value split_prefix(Interp& I, const char* who, Value l, int64_t n, RootedValues& prefix) {
  Value x = l;
  for (int64_t i = 0; i < n; ++i) {
    if (!is_pair(x)) too_short(I, who, n, l);
    prefix.push_back(car(x));
    x = cdr(x);
  }
  return x;
}

Value p_take(Interp& I, Value* a, int argc) {
  int64_t n = count_arg(I, "take", a, argc);
  Value x = a[0];
  for (int64_t i = 0; i < n; ++i, x = cdr(x))
    if (!is_pair(x)) too_short(I, "take", n, a[0]);
  return copy_prefix(I, a[0], size_t(n), kNull);
}

Value p_drop(Interp& I, Value* a, int argc) {
  int64_t n = count_arg(I, "drop", a, argc);
  Value x = a[0];
  for (int64_t i = 0; i < n; ++i) {
    if (!is_pair(x)) too_short(I, "drop", n, a[0]);
    x = cdr(x);
  }
  return x;
}

Value p_split_at(Interp& I, Value* a, int argc) {
  int64_t n = count_arg(I, "split-at", a, argc);
  RootedValues prefix(I.heap);
  Value rest = split_prefix(I, "split-at", a[0], n, prefix);
  Value vals[2] = {I.list_from(prefix.vec().data(), prefix.size()), rest};
  return I.make_values(vals, 2);
}

// Number of pairs of a possibly improper list.
int64_t pair_count(Value l) {
  int64_t n = 0;
  for (; is_pair(l); l = cdr(l)) ++n;
  return n;
}

Value p_take_right(Interp& I, Value* a, int argc) {
  int64_t n = count_arg(I, "take-right", a, argc);
  int64_t len = pair_count(a[0]);
  if (len < n) too_short(I, "take-right", n, a[0]);
  Value x = a[0];
  for (int64_t i = 0; i < len - n; ++i) x = cdr(x);
  return x;
}

Value p_drop_right(Interp& I, Value* a, int argc) {
  int64_t n = count_arg(I, "drop-right", a, argc);
  int64_t len = pair_count(a[0]);
  if (len < n) too_short(I, "drop-right", n, a[0]);
  RootedValues prefix(I.heap);
  split_prefix(I, "drop-right", a[0], len - n, prefix);
  return I.list_from(prefix.vec().data(), prefix.size());
}

Value p_split_at_right(Interp& I, Value* a, int argc) {
  int64_t n = count_arg(I, "split-at-right", a, argc);
  int64_t len = pair_count(a[0]);
  if (len < n) too_short(I, "split-at-right", n, a[0]);
  RootedValues prefix(I.heap);
  Value rest = split_prefix(I, "split-at-right", a[0], len - n, prefix);
  Value vals[2] = {I.list_from(prefix.vec().data(), prefix.size()), rest};
  return I.make_values(vals, 2);
}

// (list-set l k v): a copy of l with element k replaced
Value p_list_set(Interp& I, Value* a, int argc) {
  int64_t k = index_value(a[1]);
  if (k < 0) throw_wrong_type_at(I, "list-set", "exact-nonnegative-integer?", 1, a, argc);
  RootedValues prefix(I.heap);
  Value x = a[0];
  for (int64_t i = 0; i < k; ++i) {
    if (!is_pair(x)) throw_wrong_type(I, "cdr", "pair?", x);
    prefix.push_back(car(x));
    x = cdr(x);
  }
  if (!is_pair(x)) throw_wrong_type(I, "car", "pair?", x);
  return I.list_from(prefix.vec().data(), prefix.size(), I.heap.cons(a[2], cdr(x)));
}

// ---------------------------------------------------------------------------
// Search
// ---------------------------------------------------------------------------

enum class Same { Eq, Eqv, Equal, Proc };

bool same(Interp& I, Same how, Value proc, Value a, Value b) {
  switch (how) {
    case Same::Eq: return a == b;
    case Same::Eqv: return eqv(a, b);
    case Same::Equal: return equal(I, a, b);
    default: return I.call2(proc, a, b).is_true();
  }
}

// (memq v l) ...: the first tail whose car is v
Value member_of(Interp& I, const char* who, Same how, Value proc, Value v, Value l) {
  Value x = l;
  for (; is_pair(x); x = cdr(x))
    if (same(I, how, proc, v, car(x))) return x;
  if (!x.is_null()) throw_contract(I, who, "not a proper list\n  in: " + printed(I, l));
  return kFalse;
}
Value p_memq(Interp& I, Value* a, int) { return member_of(I, "memq", Same::Eq, kFalse, a[0], a[1]); }
Value p_memv(Interp& I, Value* a, int) { return member_of(I, "memv", Same::Eqv, kFalse, a[0], a[1]); }
Value p_member(Interp& I, Value* a, int n) {
  if (n == 3 && !is_procedure_value(I, a[2])) throw_wrong_type_at(I, "member", "(any/c any/c . -> . any/c)", 2, a, n);
  return member_of(I, "member", n == 3 ? Same::Proc : Same::Equal, n == 3 ? a[2] : kFalse, a[0], a[1]);
}

// (assq v alist) ...
Value assoc_of(Interp& I, const char* who, Same how, Value proc, Value v, Value l) {
  Value x = l;
  for (; is_pair(x); x = cdr(x)) {
    Value p = car(x);
    if (!is_pair(p)) throw_contract(I, who, "non-pair found in list\n  non-pair: " + printed(I, p) + "\n  list: " + printed(I, l));
    if (same(I, how, proc, v, car(p))) return p;
  }
  if (!x.is_null()) throw_contract(I, who, "not a proper list: " + printed(I, l));
  return kFalse;
}
Value p_assq(Interp& I, Value* a, int) { return assoc_of(I, "assq", Same::Eq, kFalse, a[0], a[1]); }
Value p_assv(Interp& I, Value* a, int) { return assoc_of(I, "assv", Same::Eqv, kFalse, a[0], a[1]); }
Value p_assoc(Interp& I, Value* a, int n) {
  if (n == 3 && !is_procedure_value(I, a[2])) throw_wrong_type_at(I, "assoc", "(any/c any/c . -> . any/c)", 2, a, n);
  return assoc_of(I, "assoc", n == 3 ? Same::Proc : Same::Equal, n == 3 ? a[2] : kFalse, a[0], a[1]);
}

// (index-of l v [same?]) and (indexes-of l v [same?])
Value index_of(Interp& I, const char* who, Value* a, int n, bool all) {
  if (!is_list(I, a[0])) throw_wrong_type_at(I, who, "list?", 0, a, n);
  Same how = n == 3 ? Same::Proc : Same::Equal;
  RootedValues found(I.heap);
  int64_t i = 0;
  for (Value x = a[0]; is_pair(x); x = cdr(x), ++i) {
    if (same(I, how, n == 3 ? a[2] : kFalse, car(x), a[1])) {
      if (!all) return Value::fixnum(i);
      found.push_back(Value::fixnum(i));
    }
  }
  return all ? I.list_from(found.vec().data(), found.size()) : kFalse;
}
Value p_index_of(Interp& I, Value* a, int n) { return index_of(I, "index-of", a, n, false); }
Value p_indexes_of(Interp& I, Value* a, int n) { return index_of(I, "indexes-of", a, n, true); }

// ---------------------------------------------------------------------------
// Removal
// ---------------------------------------------------------------------------

// (remq v l) ...: l without the first element same as v
Value remove_first(Interp& I, const char* who, Same how, Value proc, Value v, Value l) {
  if (!is_list(I, l)) throw_wrong_type(I, who, "list?", l);
  RootedValues prefix(I.heap);
  for (Value x = l; is_pair(x); x = cdr(x)) {
    if (same(I, how, proc, v, car(x))) return I.list_from(prefix.vec().data(), prefix.size(), cdr(x));
    prefix.push_back(car(x));
  }
  return l;
}
Value p_remq(Interp& I, Value* a, int) { return remove_first(I, "remq", Same::Eq, kFalse, a[0], a[1]); }
Value p_remv(Interp& I, Value* a, int) { return remove_first(I, "remv", Same::Eqv, kFalse, a[0], a[1]); }
Value p_remove(Interp& I, Value* a, int n) {
  return remove_first(I, "remove", n == 3 ? Same::Proc : Same::Equal, n == 3 ? a[2] : kFalse, a[0], a[1]);
}

// (remq* vs l) ...: l without any element same as one of vs
Value remove_all(Interp& I, const char* who, Same how, Value proc, Value vs, Value l) {
  if (!is_list(I, vs)) throw_wrong_type(I, who, "list?", vs);
  if (!is_list(I, l)) throw_wrong_type(I, who, "list?", l);
  RootedValues kept(I.heap);
  bool changed = false;
  for (Value x = l; is_pair(x); x = cdr(x)) {
    bool drop = false;
    for (Value y = vs; is_pair(y) && !drop; y = cdr(y)) drop = same(I, how, proc, car(y), car(x));
    if (drop) changed = true;
    else kept.push_back(car(x));
  }
  return changed ? I.list_from(kept.vec().data(), kept.size()) : l;
}
Value p_remq_star(Interp& I, Value* a, int) { return remove_all(I, "remq*", Same::Eq, kFalse, a[0], a[1]); }
Value p_remv_star(Interp& I, Value* a, int) { return remove_all(I, "remv*", Same::Eqv, kFalse, a[0], a[1]); }
Value p_remove_star(Interp& I, Value* a, int n) {
  return remove_all(I, "remove*", n == 3 ? Same::Proc : Same::Equal, n == 3 ? a[2] : kFalse, a[0], a[1]);
}

// ---------------------------------------------------------------------------
// Reshaping
// ---------------------------------------------------------------------------

// (flatten v): the non-list leaves of a tree, left to right. Iterative.
Value p_flatten(Interp& I, Value* a, int) {
  RootedValues leaves(I.heap);
  RootedValues todo(I.heap);
  todo.push_back(a[0]);
  while (!todo.empty()) {
    Value x = todo.back();
    todo.pop_back();
    if (x.is_null()) continue;
    if (is_pair(x)) {
      todo.push_back(cdr(x));
      todo.push_back(car(x));
      continue;
    }
    leaves.push_back(x);
  }
  return I.list_from(leaves.vec().data(), leaves.size());
}

// (add-between l v [#:before-first b] [#:before-last bl] [#:after-last al] [#:splice? s])
Value p_add_between(Interp& I, Value* a, int n) {
  int npos = 0;
  Value before_first = kNull, after_last = kNull, before_last = kUndefined;
  bool splice = false;
  Value pos[2];
  for (int i = 0; i < n; ++i) {
    if (is_keyword(a[i]) && i + 1 < n) {
      std::string_view k = keyword_name(a[i]);
      Value v = a[++i];
      if (k == "before-first") before_first = v;
      else if (k == "after-last") after_last = v;
      else if (k == "before-last") before_last = v;
      else if (k == "splice?") splice = v.is_true();
      else throw_contract(I, "add-between", "unknown keyword " + printed(I, a[i - 1]));
      continue;
    }
    if (npos == 2) throw_arity(I, a[-1], a, n);
    pos[npos++] = a[i];
  }
  if (npos != 2) throw_arity(I, a[-1], a, n);
  Value l = pos[0], sep = pos[1];
  if (!is_list(I, l)) throw_wrong_type_at(I, "add-between", "list?", 0, pos, 2);
  if (before_last.is_undefined()) before_last = sep;
  if (!splice) {
    for (auto [kw, v] : {std::pair{"before-first", before_first}, std::pair{"after-last", after_last}}) {
      if (!v.is_null()) {
        throw_contract(I, "add-between", std::string("#:") + kw + " can only be used in splicing mode\n  given: " +
                                             printed(I, v) + "\n  given list...: " + printed(I, l));
      }
    }
  }
  RootedValues out(I.heap);
  auto put = [&](Value v, bool spliced) {
    if (spliced) {
      for (Value x = v; is_pair(x); x = cdr(x)) out.push_back(car(x));
    } else {
      out.push_back(v);
    }
  };
  put(before_first, true);
  for (Value x = l; is_pair(x); x = cdr(x)) {
    if (x != l) put(is_pair(cdr(x)) ? sep : before_last, splice);
    out.push_back(car(x));
  }
  put(after_last, true);
  return I.list_from(out.vec().data(), out.size());
}

// ---------------------------------------------------------------------------
// Checks shared with the higher-order procedures of lists.scm
// ---------------------------------------------------------------------------

// (%contract-error who fmt arg ...): raise exn:fail:contract "who: message"
Value p_contract_error(Interp& I, Value* a, int n) {
  std::string who = is_symbol(a[0]) ? std::string(symbol_name(a[0])) : printed(I, a[0]);
  throw_contract(I, who, format_directives(I, "%contract-error", a[1], a + 2, n - 2));
}

// (%check-lists who f l ...): the checks of map, for-each, andmap and
// ormap: f a procedure, every l a list, all of the same length. Returns
// the length.
Value p_check_lists(Interp& I, Value* a, int n) {
  std::string who(symbol_name(a[0]));
  Value f = a[1];
  if (!is_procedure_value(I, f)) throw_wrong_type(I, who, "procedure?", f);
  int64_t len = -1;
  for (int i = 2; i < n; ++i) {
    int64_t k = list_length(I, a[i]);
    if (k < 0) throw_wrong_type(I, who, "list?", a[i]);
    if (len < 0) len = k;
    else if (k != len) {
      throw_contract(I, who, "all lists must have same size\n  first list length: " + std::to_string(len) +
                                 "\n  other list length: " + std::to_string(k) + "\n  procedure: " + printed(I, f));
    }
  }
  if (!accepts_args(I, f, n - 2)) {
    std::string msg = "argument mismatch;\n the given procedure's expected number of arguments does not match the "
                      "given number of lists\n  given procedure: " + printed(I, f) + "\n  expected: " +
                      I.arity_description(f) + "\n  given: " + std::to_string(n - 2) + "\n  argument lists...: ";
    for (int i = 2; i < n; ++i) msg += "\n   " + printed(I, a[i]);
    throw_contract(I, who, msg);
  }
  return Value::fixnum(len);
}

// The number of pairs before v ends, or -1 when it ends in a non-list;
// a circular list counts as INT64_MAX.
int64_t length_or_circular(Interp& I, Value v) {
  if (is_list(I, v)) return list_length(I, v);
  Value slow = v, fast = v;
  for (;;) {
    if (!is_pair(fast) || !is_pair(cdr(fast))) return -1;
    fast = cdr(cdr(fast));
    slow = cdr(slow);
    if (fast == slow) return INT64_MAX;
  }
}

// (%check-lists/shortest who f l ...): the checks of map and for-each on
// several lists, as R7RS has them: the lists may differ in length, and all
// but one may be circular. Returns the length of the shortest.
Value p_check_lists_shortest(Interp& I, Value* a, int n) {
  std::string who(symbol_name(a[0]));
  Value f = a[1];
  if (!is_procedure_value(I, f)) throw_wrong_type(I, who, "procedure?", f);
  int64_t len = INT64_MAX;
  for (int i = 2; i < n; ++i) {
    int64_t k = length_or_circular(I, a[i]);
    if (k < 0) throw_wrong_type(I, who, "list?", a[i]);
    len = std::min(len, k);
  }
  if (len == INT64_MAX) throw_wrong_type(I, who, "list?", a[2]);
  if (!accepts_args(I, f, n - 2)) return p_check_lists(I, a, n);  // Racket's arity message
  return Value::fixnum(len);
}

// (%check-fold who f init l ...): the checks of foldl and foldr
Value p_check_fold(Interp& I, Value* a, int n) {
  std::string who(symbol_name(a[0]));
  Value* args = a + 1;
  int argc = n - 1;
  if (!is_procedure_value(I, args[0])) throw_wrong_type_at(I, who, "procedure?", 0, args, argc);
  int64_t len = -1;
  for (int i = 2; i < argc; ++i) {
    int64_t k = list_length(I, args[i]);
    if (k < 0) throw_wrong_type_at(I, who, "list?", i, args, argc);
    if (len < 0) len = k;
    else if (k != len) throw_contract(I, who, "given list does not have the same size as the first list: " + printed(I, args[i]));
  }
  if (!accepts_args(I, args[0], argc - 1))
    throw_contract(I, who, "given procedure does not accept " + std::to_string(argc - 1) + " arguments: " + printed(I, args[0]));
  return Value::fixnum(len);
}

// (%check-list who l [position args...]): l must be a list
Value p_check_list(Interp& I, Value* a, int n) {
  if (is_list(I, a[1])) return kVoid;
  std::string who(symbol_name(a[0]));
  if (n == 2) throw_wrong_type(I, who, "list?", a[1]);
  throw_wrong_type_at(I, who, "list?", int(a[2].as_fixnum()), a + 3, n - 3);
}

// (%check-procedure who f arity expected [position args...]): f must be a
// procedure accepting `arity` arguments (any number when arity is #f)
Value p_check_procedure(Interp& I, Value* a, int n) {
  Value f = a[1];
  if (is_procedure_value(I, f) && (a[2].is_false() || accepts_args(I, f, int(a[2].as_fixnum())))) return kVoid;
  std::string who(symbol_name(a[0]));
  std::string expected = string_utf8(a[3]);
  if (n == 4) throw_wrong_type(I, who, expected, f);
  throw_wrong_type_at(I, who, expected, int(a[4].as_fixnum()), a + 5, n - 5);
}

// ---------------------------------------------------------------------------
// Sorting
// ---------------------------------------------------------------------------

// Calls a two-argument procedure: a primitive's C++ function directly, any
// other procedure through a nested run of the VM.
struct Caller2 {
  Interp& I;
  Value proc;
  const PrimitiveInfo* prim = nullptr;
  Caller2(Interp& interp, Value p) : I(interp), proc(p) {
    if (is_primitive(p)) {
      auto* info = reinterpret_cast<const PrimitiveInfo*>(as_generic(p)->raw());
      if (info->vm_op == 0) prim = info;
    }
  }
  Value operator()(Value a, Value b) const {
    if (prim) {
      Value frame[3] = {proc, a, b};  // a primitive finds itself at args[-1]
      return prim->fn(I, frame + 1, 2);
    }
    return I.call2(proc, a, b);
  }
};

// (%sort l less? key cache?): the checked list l sorted stably. With a key
// procedure (else #f), elements compare by their keys, computed once each
// when cache? is true and at every comparison otherwise (as Racket does).
// A list that is already sorted is returned as it is.
Value p_sort(Interp& I, Value* a, int) {
  Value l = a[0], key = a[2];
  bool cache = a[3].is_true();
  Caller2 less(I, a[1]);
  RootedValues elems(I.heap);
  elements(l, elems);
  size_t n = elems.size();
  RootedValues keys(I.heap);
  if (!key.is_false() && cache)
    for (size_t i = 0; i < n; ++i) keys.push_back(I.call1(key, elems[i]));
  auto key_of = [&](size_t i) { return key.is_false() ? elems[i] : cache ? keys[i] : I.call1(key, elems[i]); };
  auto before = [&](size_t i, size_t j) {
    Value ki = key_of(i);
    Value kj = key_of(j);
    return less(ki, kj).is_true();
  };
  bool sorted = true;
  for (size_t i = 1; i < n && sorted; ++i) sorted = !before(i, i - 1);
  if (sorted) return l;
  std::vector<uint32_t> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = uint32_t(i);
  std::stable_sort(order.begin(), order.end(), [&](uint32_t i, uint32_t j) { return before(i, j); });
  Value out = kNull;
  for (size_t i = n; i-- > 0;) out = I.heap.cons(elems[order[i]], out);
  return out;
}

// (%index? v): a nonnegative fixnum (a count or an index)
Value p_index_p(Interp&, Value* a, int) { return Value::boolean(index_value(a[0]) >= 0); }

const PrimDef kListPrims[] = {
    {"car", p_car, 1, 1},
    {"cdr", p_cdr, 1, 1},
    {"set-car!", p_set_car, 2, 2},
    {"set-cdr!", p_set_cdr, 2, 2},
    {"cons", p_cons, 2, 2},
    {"null?", p_null_p, 1, 1},
    {"pair?", p_pair_p, 1, 1},
    {"list?", p_list_p, 1, 1},
    {"not", p_not, 1, 1},
    {"boolean?", p_boolean_p, 1, 1},
    {"eq?", p_eq_p, 2, 2},
    {"eqv?", p_eqv_p, 2, 2},
    {"equal?", p_equal_p, 2, 2},
    {"symbol?", p_symbol_p, 1, 1},
    {"caar", p_caar, 1, 1}, {"cadr", p_cadr, 1, 1}, {"cdar", p_cdar, 1, 1}, {"cddr", p_cddr, 1, 1},
    {"caaar", p_caaar, 1, 1}, {"caadr", p_caadr, 1, 1}, {"cadar", p_cadar, 1, 1}, {"caddr", p_caddr, 1, 1},
    {"cdaar", p_cdaar, 1, 1}, {"cdadr", p_cdadr, 1, 1}, {"cddar", p_cddar, 1, 1}, {"cdddr", p_cdddr, 1, 1},
    {"caaaar", p_caaaar, 1, 1}, {"caaadr", p_caaadr, 1, 1}, {"caadar", p_caadar, 1, 1}, {"caaddr", p_caaddr, 1, 1},
    {"cadaar", p_cadaar, 1, 1}, {"cadadr", p_cadadr, 1, 1}, {"caddar", p_caddar, 1, 1}, {"cadddr", p_cadddr, 1, 1},
    {"cdaaar", p_cdaaar, 1, 1}, {"cdaadr", p_cdaadr, 1, 1}, {"cdadar", p_cdadar, 1, 1}, {"cdaddr", p_cdaddr, 1, 1},
    {"cddaar", p_cddaar, 1, 1}, {"cddadr", p_cddadr, 1, 1}, {"cdddar", p_cdddar, 1, 1}, {"cddddr", p_cddddr, 1, 1},
    {"list", p_list, 0, -1},
    {"list*", p_list_star, 1, -1},
    {"make-list", p_make_list, 1, 2},
    {"append", p_append, 0, -1},
    {"append*", p_append_star, 1, -1},
    {"reverse", p_reverse, 1, 1},
    {"list-copy", p_list_copy, 1, 1},
    {"length", p_length, 1, 1},
    {"list-ref", p_list_ref, 2, 2},
    {"list-tail", p_list_tail, 2, 2},
    {"first", p_first, 1, 1}, {"second", p_second, 1, 1}, {"third", p_third, 1, 1}, {"fourth", p_fourth, 1, 1},
    {"fifth", p_fifth, 1, 1}, {"sixth", p_sixth, 1, 1}, {"seventh", p_seventh, 1, 1}, {"eighth", p_eighth, 1, 1},
    {"ninth", p_ninth, 1, 1}, {"tenth", p_tenth, 1, 1},
    {"rest", p_rest, 1, 1},
    {"last", p_last, 1, 1},
    {"last-pair", p_last_pair, 1, 1},
    {"empty?", p_empty_p, 1, 1},
    {"cons?", p_cons_p, 1, 1},
    {"take", p_take, 2, 2},
    {"drop", p_drop, 2, 2},
    {"split-at", p_split_at, 2, 2},
    {"take-right", p_take_right, 2, 2},
    {"drop-right", p_drop_right, 2, 2},
    {"split-at-right", p_split_at_right, 2, 2},
    {"list-set", p_list_set, 3, 3},
    {"memq", p_memq, 2, 2},
    {"memv", p_memv, 2, 2},
    {"member", p_member, 2, 3},
    {"assq", p_assq, 2, 2},
    {"assv", p_assv, 2, 2},
    {"assoc", p_assoc, 2, 3},
    {"index-of", p_index_of, 2, 3},
    {"indexes-of", p_indexes_of, 2, 3},
    {"remq", p_remq, 2, 2},
    {"remv", p_remv, 2, 2},
    {"remove", p_remove, 2, 3},
    {"remq*", p_remq_star, 2, 2},
    {"remv*", p_remv_star, 2, 2},
    {"remove*", p_remove_star, 2, 3},
    {"flatten", p_flatten, 1, 1},
    {"add-between", p_add_between, 2, -1, kPrimKeywords},
    {"%contract-error", p_contract_error, 2, -1},
    {"%check-lists", p_check_lists, 3, -1},
    {"%check-lists/shortest", p_check_lists_shortest, 3, -1},
    {"%check-fold", p_check_fold, 4, -1},
    {"%check-list", p_check_list, 2, -1},
    {"%check-procedure", p_check_procedure, 4, -1},
    {"%index?", p_index_p, 1, 1},
    {"%sort", p_sort, 4, 4},
};

}  // namespace

void register_list_primitives(Interp& I) {
  I.define_primitives(kListPrims);
  I.define_global("empty", kNull);
}

}  // namespace ergo
