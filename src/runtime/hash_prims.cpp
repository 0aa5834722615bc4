// hash_prims.cpp — the hash-table procedures: make-hash, hash-ref, hash-set!, hash-update, hash-map...
#include <algorithm>

#include "data/equal.hpp"
#include "data/hash.hpp"
#include "data/numbers.hpp"
#include "data/procs.hpp"
#include "print/printer.hpp"

namespace ergo {

// ===========================================================================
// Primitives
// ===========================================================================

namespace {

std::string printed(Interp& I, Value v) { return print_to_string(I, v, PrintStyle::Print); }

const char* kind_maker(HashKind k, bool is_mutable) {
  if (is_mutable) return k == HashKind::Eq ? "make-hasheq" : k == HashKind::Eqv ? "make-hasheqv" : "make-hash";
  return k == HashKind::Eq ? "hasheq" : k == HashKind::Eqv ? "hasheqv" : "hash";
}

constexpr const char* kImmutableHash = "(and/c hash? immutable?)";
constexpr const char* kMutableHash = "(and/c hash? (not/c immutable?))";

void check_hash(Interp& I, const char* who, Value* a, int n) {
  if (!is_hash(a[0])) throw_wrong_type_at(I, who, "hash?", 0, a, n);
}
void check_immutable(Interp& I, const char* who, Value* a, int n) {
  if (!is_hash(a[0]) || hash_info(a[0])->is_mutable) throw_wrong_type_at(I, who, kImmutableHash, 0, a, n);
}
void check_mutable(Interp& I, const char* who, Value* a, int n) {
  if (!is_hash(a[0]) || !hash_info(a[0])->is_mutable) throw_wrong_type_at(I, who, kMutableHash, 0, a, n);
}

// (hash k v ...), (hasheq k v ...), (hasheqv k v ...)
Value build_from_args(Interp& I, HashKind kind, Value* a, int n) {
  if (n % 2) {
    throw_contract(I, kind_maker(kind, false),
                   "key does not have a value (i.e., an odd number of arguments were provided)\n  key: " +
                       printed(I, a[n - 1]));
  }
  Value h = make_hash_table(I, kind, false);
  for (int i = 0; i < n; i += 2) hash_put(I, h, a[i], a[i + 1]);
  return h;
}
Value p_hash(Interp& I, Value* a, int n) { return build_from_args(I, HashKind::Equal, a, n); }
Value p_hasheq(Interp& I, Value* a, int n) { return build_from_args(I, HashKind::Eq, a, n); }
Value p_hasheqv(Interp& I, Value* a, int n) { return build_from_args(I, HashKind::Eqv, a, n); }

// (make-hash [assocs]) and friends
Value build_from_assocs(Interp& I, const char* who, HashKind kind, bool is_mutable, bool weak, Value* a, int n) {
  Value assocs = n > 0 ? a[0] : kNull;
  size_t len = 0;
  Value l = assocs;
  for (; is_pair(l) && is_pair(car(l)); l = cdr(l)) ++len;
  if (!l.is_null()) throw_wrong_type(I, who, "(listof pair?)", assocs);
  Value h = make_hash_table(I, kind, is_mutable, len + 1);
  hash_info(h)->weak = weak;
  for (l = assocs; is_pair(l); l = cdr(l)) hash_put(I, h, car(car(l)), cdr(car(l)));
  return h;
}
#define ASSOC_MAKER(fname, who, kind, is_mutable, weak) \
  Value fname(Interp& I, Value* a, int n) { return build_from_assocs(I, who, kind, is_mutable, weak, a, n); }
ASSOC_MAKER(p_make_hash, "make-hash", HashKind::Equal, true, false)
ASSOC_MAKER(p_make_hasheq, "make-hasheq", HashKind::Eq, true, false)
ASSOC_MAKER(p_make_hasheqv, "make-hasheqv", HashKind::Eqv, true, false)
ASSOC_MAKER(p_make_weak_hash, "make-weak-hash", HashKind::Equal, true, true)
ASSOC_MAKER(p_make_weak_hasheq, "make-weak-hasheq", HashKind::Eq, true, true)
ASSOC_MAKER(p_make_weak_hasheqv, "make-weak-hasheqv", HashKind::Eqv, true, true)
ASSOC_MAKER(p_make_immutable_hash, "make-immutable-hash", HashKind::Equal, false, false)
ASSOC_MAKER(p_make_immutable_hasheq, "make-immutable-hasheq", HashKind::Eq, false, false)
ASSOC_MAKER(p_make_immutable_hasheqv, "make-immutable-hasheqv", HashKind::Eqv, false, false)
#undef ASSOC_MAKER

// The failure result of hash-ref and friends: the result of calling a
// procedure of no arguments, or the value itself.
Value failure_result(Interp& I, const char* who, Value fail) {
  if (!is_procedure_value(I, fail)) return fail;
  if (!accepts_args(I, fail, 0)) {
    throw_contract(I, who,
                   "arity mismatch for failure procedure;\n given procedure does not accept zero arguments\n"
                   "  procedure: " + printed(I, fail));
  }
  return I.call0(fail);
}

Value* value_slot(Interp& I, Value h, Value key) { return hash_value_slot(I, h, key); }

// (hash-ref h k [failure])
Value p_hash_ref(Interp& I, Value* a, int n) {
  check_hash(I, "hash-ref", a, n);
  Value v = hash_lookup(I, a[0], a[1]);
  if (!v.is_undefined()) return v;
  if (n < 3) throw_contract(I, "hash-ref", "no value found for key\n  key: " + printed(I, a[1]));
  return failure_result(I, "hash-ref", a[2]);
}

// (hash-ref-key h k [failure]): the key as stored in the table
Value p_hash_ref_key(Interp& I, Value* a, int n) {
  check_hash(I, "hash-ref-key", a, n);
  if (Value* slot = value_slot(I, a[0], a[1])) return slot[-1];
  if (n < 3) throw_contract(I, "hash-ref-key", "hash does not contain key\n  key: " + printed(I, a[1]));
  return failure_result(I, "hash-ref-key", a[2]);
}

Value p_hash_has_key(Interp& I, Value* a, int n) {
  check_hash(I, "hash-has-key?", a, n);
  return Value::boolean(!hash_lookup(I, a[0], a[1]).is_undefined());
}

// (hash-set h k v)
Value p_hash_set(Interp& I, Value* a, int n) {
  check_immutable(I, "hash-set", a, n);
  return hash_with(I, a[0], a[1], a[2]);
}

[[noreturn]] void throw_odd_pairs(Interp& I, const char* who, Value* pairs, int n) {
  throw_contract(I, who,
                 "expected an even number of association elements, but received an odd number of association "
                 "elements\n  association elements: " +
                     printed(I, I.list_from(pairs, size_t(n))));
}

// (hash-set* h k v ...)
Value p_hash_set_star(Interp& I, Value* a, int n) {
  check_immutable(I, "hash-set*", a, n);
  if ((n - 1) % 2) throw_odd_pairs(I, "hash-set*", a + 1, n - 1);
  Value h = a[0];
  for (int i = 1; i < n; i += 2) h = hash_with(I, h, a[i], a[i + 1]);
  return h;
}

Value p_hash_remove(Interp& I, Value* a, int n) {
  check_immutable(I, "hash-remove", a, n);
  return hash_without(I, a[0], a[1]);
}

Value p_hash_set_bang(Interp& I, Value* a, int n) {
  check_mutable(I, "hash-set!", a, n);
  hash_put(I, a[0], a[1], a[2]);
  return kVoid;
}

Value p_hash_set_star_bang(Interp& I, Value* a, int n) {
  check_mutable(I, "hash-set*!", a, n);
  if ((n - 1) % 2) throw_odd_pairs(I, "hash-set*!", a + 1, n - 1);
  for (int i = 1; i < n; i += 2) hash_put(I, a[0], a[i], a[i + 1]);
  return kVoid;
}

Value p_hash_remove_bang(Interp& I, Value* a, int n) {
  check_mutable(I, "hash-remove!", a, n);
  hash_delete(I, a[0], a[1]);
  return kVoid;
}

Value p_hash_clear_bang(Interp& I, Value* a, int n) {
  check_mutable(I, "hash-clear!", a, n);
  hash_clear(I, a[0]);
  return kVoid;
}

Value p_hash_clear(Interp& I, Value* a, int n) {
  check_immutable(I, "hash-clear", a, n);
  return make_hash_table(I, hash_info(a[0])->kind, false);
}

Value p_hash_count(Interp& I, Value* a, int n) {
  check_hash(I, "hash-count", a, n);
  return Value::fixnum(int64_t(hash_count(a[0])));
}

Value p_hash_empty(Interp& I, Value* a, int n) {
  check_hash(I, "hash-empty?", a, n);
  return Value::boolean(hash_count(a[0]) == 0);
}

// (hash-keys h [try-order?]), (hash-values h [try-order?]), (hash->list h [try-order?])
enum class Part { Keys, Values, Pairs };
Value entries_list(Interp& I, const char* who, Value* a, int n, Part part) {
  if (!is_hash(a[0])) throw_wrong_type(I, who, "hash?", a[0]);
  std::vector<std::pair<Value, Value>> entries;
  HashOrder unsorted = part == Part::Keys ? HashOrder::Table : HashOrder::Fold;
  hash_entries(a[0], entries, n > 1 && a[1].is_true() ? HashOrder::Pretty : unsorted);
  Value l = kNull;
  for (size_t i = entries.size(); i-- > 0;) {
    auto [k, v] = entries[i];
    Value x = part == Part::Keys ? k : part == Part::Values ? v : I.heap.cons(k, v);
    l = I.heap.cons(x, l);
  }
  return l;
}
Value p_hash_keys(Interp& I, Value* a, int n) { return entries_list(I, "hash-keys", a, n, Part::Keys); }
Value p_hash_values(Interp& I, Value* a, int n) { return entries_list(I, "hash-values", a, n, Part::Values); }
Value p_hash_to_list(Interp& I, Value* a, int n) { return entries_list(I, "hash->list", a, n, Part::Pairs); }

Value p_hash_copy(Interp& I, Value* a, int) {
  if (!is_hash(a[0])) throw_wrong_type(I, "hash-copy", "hash?", a[0]);
  Value c = hash_copy(I, a[0], true);
  hash_info(c)->weak = hash_info(a[0])->weak;
  return c;
}

Value p_hash_p(Interp&, Value* a, int) { return Value::boolean(is_hash(a[0])); }
Value kind_test(Interp& I, const char* who, Value h, HashKind k) {
  if (!is_hash(h)) throw_wrong_type(I, who, "hash?", h);
  return Value::boolean(hash_info(h)->kind == k);
}
Value p_hash_eq(Interp& I, Value* a, int) { return kind_test(I, "hash-eq?", a[0], HashKind::Eq); }
Value p_hash_eqv(Interp& I, Value* a, int) { return kind_test(I, "hash-eqv?", a[0], HashKind::Eqv); }
Value p_hash_equal(Interp& I, Value* a, int) { return kind_test(I, "hash-equal?", a[0], HashKind::Equal); }
Value p_hash_weak(Interp& I, Value* a, int) {
  if (!is_hash(a[0])) throw_wrong_type(I, "hash-weak?", "hash?", a[0]);
  return Value::boolean(hash_info(a[0])->weak);
}

// (%hash-ref/default h k absent): the value of k, or `absent` (the
// Scheme-level procedures of hashes.scm pass a value no table holds).
Value p_hash_ref_or_default(Interp& I, Value* a, int n) {
  check_hash(I, "hash-ref", a, n);
  Value v = hash_lookup(I, a[0], a[1]);
  return v.is_undefined() ? a[2] : v;
}

const PrimDef kHashPrims[] = {
    {"hash", p_hash, 0, -1},
    {"hasheq", p_hasheq, 0, -1},
    {"hasheqv", p_hasheqv, 0, -1},
    {"make-hash", p_make_hash, 0, 1},
    {"make-hasheq", p_make_hasheq, 0, 1},
    {"make-hasheqv", p_make_hasheqv, 0, 1},
    {"make-weak-hash", p_make_weak_hash, 0, 1},
    {"make-weak-hasheq", p_make_weak_hasheq, 0, 1},
    {"make-weak-hasheqv", p_make_weak_hasheqv, 0, 1},
    {"make-immutable-hash", p_make_immutable_hash, 0, 1},
    {"make-immutable-hasheq", p_make_immutable_hasheq, 0, 1},
    {"make-immutable-hasheqv", p_make_immutable_hasheqv, 0, 1},
    {"hash-ref", p_hash_ref, 2, 3},
    {"hash-ref-key", p_hash_ref_key, 2, 3},
    {"hash-has-key?", p_hash_has_key, 2, 2},
    {"hash-set", p_hash_set, 3, 3},
    {"hash-set*", p_hash_set_star, 1, -1},
    {"hash-remove", p_hash_remove, 2, 2},
    {"hash-set!", p_hash_set_bang, 3, 3},
    {"hash-set*!", p_hash_set_star_bang, 1, -1},
    {"hash-remove!", p_hash_remove_bang, 2, 2},
    {"hash-clear!", p_hash_clear_bang, 1, 1},
    {"hash-clear", p_hash_clear, 1, 1},
    {"hash-count", p_hash_count, 1, 1},
    {"hash-empty?", p_hash_empty, 1, 1},
    {"hash-keys", p_hash_keys, 1, 2},
    {"hash-values", p_hash_values, 1, 2},
    {"hash->list", p_hash_to_list, 1, 2},
    {"hash-copy", p_hash_copy, 1, 1},
    {"hash?", p_hash_p, 1, 1},
    {"hash-eq?", p_hash_eq, 1, 1},
    {"hash-eqv?", p_hash_eqv, 1, 1},
    {"hash-equal?", p_hash_equal, 1, 1},
    {"hash-weak?", p_hash_weak, 1, 1},
    {"%hash-ref/default", p_hash_ref_or_default, 3, 3},
};

}  // namespace

void register_hash_primitives(Interp& I) { I.define_primitives(kHashPrims); }

}  // namespace ergo
