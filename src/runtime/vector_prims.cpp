// vector_prims.cpp — vectors (including the book's functional vector-set), boxes, and immutable?.
#include "print/printer.hpp"
#include "data/equal.hpp"
#include "data/hash.hpp"
#include "data/numbers.hpp"

namespace ergo {

namespace {

std::string printed(Interp& I, Value v) { return print_to_string(I, v, PrintStyle::Print); }

bool is_mutable_vector(Value v) { return is_vector(v) && !as_generic(v)->has(kVectorImmutable); }

constexpr const char* kMutableVector = "(and/c vector? (not/c immutable?))";

// A fresh mutable vector of n slots, filled by the caller before it
// allocates again.
Value new_vector(Interp& I, size_t n) { return Value::object(I.heap.make_generic(Type::Vector, uint32_t(n), 0)); }

// Racket's message for a bad index argument of vector-ref and vector-set!:
// it names only the vector as the other argument.
[[noreturn]] void bad_index(Interp& I, const char* who, Value vec, Value k) {
  throw_contract(I, who, "contract violation\n  expected: exact-nonnegative-integer?\n  given: " + printed(I, k) +
                             "\n  argument position: 2nd\n  first argument...:\n   " + printed(I, vec));
}

size_t index_arg(Interp& I, const char* who, Value vec, Value k) {
  if (!k.is_fixnum() || k.as_fixnum() < 0) {
    if (is_type(k, Type::Bignum) && num::sign(I, k, who) > 0)
      throw_index_range(I, who, "vector", k, vector_length(vec), vec);
    bad_index(I, who, vec, k);
  }
  size_t i = size_t(k.as_fixnum());
  if (i >= vector_length(vec)) throw_index_range(I, who, "vector", k, vector_length(vec), vec);
  return i;
}

// The [start, end) range arguments of vector-copy and friends.
void range_args(Interp& I, const char* who, Value vec, Value* a, int n, int first, size_t* start, size_t* end) {
  size_t len = vector_length(vec);
  *start = 0;
  *end = len;
  if (n > first) {
    Value s = a[first];
    if (!s.is_fixnum() || s.as_fixnum() < 0) throw_wrong_type_at(I, who, "exact-nonnegative-integer?", first, a, n);
    if (size_t(s.as_fixnum()) > len) {
      throw_contract(I, who, "starting index is out of range\n  starting index: " + printed(I, s) +
                                 "\n  valid range: [0, " + std::to_string(len) + "]\n  vector: " + printed(I, vec));
    }
    *start = size_t(s.as_fixnum());
  }
  if (n > first + 1) {
    Value e = a[first + 1];
    if (!e.is_fixnum() || e.as_fixnum() < 0) throw_wrong_type_at(I, who, "exact-nonnegative-integer?", first + 1, a, n);
    size_t ev = size_t(e.as_fixnum());
    if (ev > len) {
      throw_contract(I, who, "ending index is out of range\n  ending index: " + printed(I, e) + "\n  valid range: [0, " +
                                 std::to_string(len) + "]\n  vector: " + printed(I, vec));
    }
    if (ev < *start) {
      throw_contract(I, who, "ending index is smaller than starting index\n  ending index: " + printed(I, e) +
                                 "\n  starting index: " + printed(I, a[first]) + "\n  valid range: [0, " +
                                 std::to_string(len) + "]\n  vector: " + printed(I, vec));
    }
    *end = ev;
  }
}

// ---------------------------------------------------------------------------
// Vectors
// ---------------------------------------------------------------------------

Value p_vector(Interp& I, Value* a, int n) {
  Value v = new_vector(I, size_t(n));
  std::copy(a, a + n, vector_data(v));
  return v;
}

Value p_vector_immutable(Interp& I, Value* a, int n) {
  Value v = p_vector(I, a, n);
  v.as_object()->set(kVectorImmutable);
  return v;
}

Value p_make_vector(Interp& I, Value* a, int n) {
  if (!a[0].is_fixnum() || a[0].as_fixnum() < 0 || a[0].as_fixnum() > (int64_t(1) << 31))
    throw_wrong_type_at(I, "make-vector", "valid-vector-length?", 0, a, n);
  return I.make_vector(size_t(a[0].as_fixnum()), n > 1 ? a[1] : Value::fixnum(0));
}

Value p_vector_p(Interp&, Value* a, int) { return Value::boolean(is_vector(a[0])); }

Value p_vector_length(Interp& I, Value* a, int) {
  if (!is_vector(a[0])) throw_wrong_type(I, "vector-length", "vector?", a[0]);
  return Value::fixnum(int64_t(vector_length(a[0])));
}

Value p_vector_ref(Interp& I, Value* a, int n) {
  if (!is_vector(a[0])) throw_wrong_type(I, "vector-ref", "vector?", a[0]);
  return vector_data(a[0])[index_arg(I, "vector-ref", a[0], a[1])];
}

Value p_vector_set_bang(Interp& I, Value* a, int n) {
  if (!is_mutable_vector(a[0])) throw_wrong_type(I, "vector-set!", kMutableVector, a[0]);
  size_t i = index_arg(I, "vector-set!", a[0], a[1]);
  I.heap.store(a[0].as_object(), &vector_data(a[0])[i], a[2]);
  return kVoid;
}

// (vector-set*! v i x ...)
Value p_vector_set_star_bang(Interp& I, Value* a, int n) {
  if (!is_mutable_vector(a[0])) throw_wrong_type_at(I, "vector-set*!", kMutableVector, 0, a, n);
  if ((n - 1) % 2) {
    throw_contract(I, "vector-set*!", "expected an even number of association elements, but received an odd number: " +
                                          printed(I, I.list_from(a + 1, size_t(n - 1))));
  }
  for (int k = 1; k < n; k += 2) {
    size_t i = index_arg(I, "vector-set*!", a[0], a[k]);
    I.heap.store(a[0].as_object(), &vector_data(a[0])[i], a[k + 1]);
  }
  return kVoid;
}

// The book's (vector-set v i x) and (vector-set* v i x ...): a fresh copy of
// v with the changes, made in sequence.
Value functional_set(Interp& I, const char* who, Value* a, int n) {
  if (!is_vector(a[0])) throw_wrong_type_at(I, who, "vector?", 0, a, n);
  if ((n - 1) % 2) throw_contract(I, who, "expected an even number of index and value arguments");
  for (int k = 1; k < n; k += 2) index_arg(I, who, a[0], a[k]);
  size_t len = vector_length(a[0]);
  Value v = new_vector(I, len);
  std::copy(vector_data(a[0]), vector_data(a[0]) + len, vector_data(v));
  for (int k = 1; k < n; k += 2) vector_data(v)[a[k].as_fixnum()] = a[k + 1];
  return v;
}
Value p_vector_set(Interp& I, Value* a, int n) { return functional_set(I, "vector-set", a, n); }
Value p_vector_set_star(Interp& I, Value* a, int n) { return functional_set(I, "vector-set*", a, n); }

// (vector->list v [start end]): R7RS's optional range
Value p_vector_to_list(Interp& I, Value* a, int n) {
  if (!is_vector(a[0])) throw_wrong_type(I, "vector->list", "vector?", a[0]);
  size_t start, end;
  range_args(I, "vector->list", a[0], a, n, 1, &start, &end);
  return I.list_from(vector_data(a[0]) + start, end - start);
}

Value p_list_to_vector(Interp& I, Value* a, int) {
  size_t n = 0;
  Value l = a[0];
  for (; is_pair(l); l = cdr(l)) ++n;
  if (!l.is_null()) throw_wrong_type(I, "list->vector", "list?", a[0]);
  Value v = new_vector(I, n);
  size_t i = 0;
  for (Value x = a[0]; is_pair(x); x = cdr(x)) vector_data(v)[i++] = car(x);
  return v;
}

Value p_vector_fill(Interp& I, Value* a, int n) {
  if (!is_vector(a[0])) throw_wrong_type(I, "vector-fill!", "vector?", a[0]);
  if (!is_mutable_vector(a[0])) throw_wrong_type(I, "vector-fill!", kMutableVector, a[0]);
  size_t start, end;
  range_args(I, "vector-fill!", a[0], a, n, 2, &start, &end);
  std::fill(vector_data(a[0]) + start, vector_data(a[0]) + end, a[1]);
  I.heap.write_barrier(a[0].as_object());
  return kVoid;
}

// (vector-copy v [start end])
Value p_vector_copy(Interp& I, Value* a, int n) {
  if (!is_vector(a[0])) throw_wrong_type_at(I, "vector-copy", "vector?", 0, a, n);
  size_t start, end;
  range_args(I, "vector-copy", a[0], a, n, 1, &start, &end);
  Value v = new_vector(I, end - start);
  std::copy(vector_data(a[0]) + start, vector_data(a[0]) + end, vector_data(v));
  return v;
}

// (vector-copy! dest dest-start src [src-start src-end])
Value p_vector_copy_bang(Interp& I, Value* a, int n) {
  if (!is_mutable_vector(a[0])) throw_wrong_type(I, "vector-copy!", kMutableVector, a[0]);
  if (!a[1].is_fixnum() || a[1].as_fixnum() < 0) throw_wrong_type_at(I, "vector-copy!", "exact-nonnegative-integer?", 1, a, n);
  if (!is_vector(a[2])) throw_wrong_type_at(I, "vector-copy!", "vector?", 2, a, n);
  size_t at = size_t(a[1].as_fixnum());
  size_t dlen = vector_length(a[0]);
  if (at > dlen) {
    throw_contract(I, "vector-copy!", "index is out of range\n  index: " + printed(I, a[1]) + "\n  valid range: [0, " +
                                          std::to_string(dlen) + "]\n  vector: " + printed(I, a[0]));
  }
  size_t start, end;
  range_args(I, "vector-copy!", a[2], a, n, 3, &start, &end);
  if (at + (end - start) > dlen) {
    throw_contract(I, "vector-copy!", "not enough room in target vector\n  target length: " + std::to_string(dlen) +
                                          "\n  needed length: " + std::to_string(at + end - start));
  }
  // Value is trivially copyable; memmove handles a source overlapping the target.
  std::memmove(vector_data(a[0]) + at, vector_data(a[2]) + start, (end - start) * sizeof(Value));
  I.heap.write_barrier(a[0].as_object());
  return kVoid;
}

Value p_vector_append(Interp& I, Value* a, int n) {
  size_t total = 0;
  for (int i = 0; i < n; ++i) {
    if (!is_vector(a[i])) throw_wrong_type_at(I, "vector-append", "vector?", i, a, n);
    total += vector_length(a[i]);
  }
  Value v = new_vector(I, total);
  Value* out = vector_data(v);
  for (int i = 0; i < n; ++i) out = std::copy(vector_data(a[i]), vector_data(a[i]) + vector_length(a[i]), out);
  return v;
}

Value p_vector_to_immutable(Interp& I, Value* a, int) {
  if (!is_vector(a[0])) throw_wrong_type(I, "vector->immutable-vector", "vector?", a[0]);
  if (!is_mutable_vector(a[0])) return a[0];
  Value v = new_vector(I, vector_length(a[0]));
  std::copy(vector_data(a[0]), vector_data(a[0]) + vector_length(a[0]), vector_data(v));
  v.as_object()->set(kVectorImmutable);
  return v;
}

// (vector-member v vec) and friends: the index of the first match, or #f
enum class Same { Eq, Eqv, Equal };
Value vector_member(Interp& I, const char* who, Same how, Value* a, int n) {
  if (!is_vector(a[1])) throw_wrong_type_at(I, who, "vector?", 1, a, n);
  size_t len = vector_length(a[1]);
  for (size_t i = 0; i < len; ++i) {
    Value x = vector_data(a[1])[i];
    bool hit = how == Same::Eq ? x == a[0] : how == Same::Eqv ? eqv(a[0], x) : equal(I, a[0], x);
    if (hit) return Value::fixnum(int64_t(i));
  }
  return kFalse;
}
Value p_vector_member(Interp& I, Value* a, int n) { return vector_member(I, "vector-member", Same::Equal, a, n); }
Value p_vector_memv(Interp& I, Value* a, int n) { return vector_member(I, "vector-memv", Same::Eqv, a, n); }
Value p_vector_memq(Interp& I, Value* a, int n) { return vector_member(I, "vector-memq", Same::Eq, a, n); }

// (vector-take v n), (vector-drop v n), (vector-take-right v n), (vector-drop-right v n)
Value vector_slice(Interp& I, const char* who, Value* a, int n, bool take, bool right) {
  if (!is_vector(a[0])) throw_wrong_type_at(I, who, "vector?", 0, a, n);
  if (!a[1].is_fixnum() || a[1].as_fixnum() < 0) throw_wrong_type_at(I, who, "exact-nonnegative-integer?", 1, a, n);
  size_t len = vector_length(a[0]), k = size_t(a[1].as_fixnum());
  if (k > len) {
    throw_contract(I, who, "index is out of range\n  index: " + printed(I, a[1]) + "\n  valid range: [0, " +
                               std::to_string(len) + "]\n  vector: " + printed(I, a[0]));
  }
  size_t start, end;
  if (take) {
    start = right ? len - k : 0;
    end = right ? len : k;
  } else {
    start = right ? 0 : k;
    end = right ? len - k : len;
  }
  Value v = new_vector(I, end - start);
  std::copy(vector_data(a[0]) + start, vector_data(a[0]) + end, vector_data(v));
  return v;
}
Value p_vector_take(Interp& I, Value* a, int n) { return vector_slice(I, "vector-take", a, n, true, false); }
Value p_vector_drop(Interp& I, Value* a, int n) { return vector_slice(I, "vector-drop", a, n, false, false); }
Value p_vector_take_right(Interp& I, Value* a, int n) { return vector_slice(I, "vector-take-right", a, n, true, true); }
Value p_vector_drop_right(Interp& I, Value* a, int n) { return vector_slice(I, "vector-drop-right", a, n, false, true); }

Value p_vector_empty_p(Interp& I, Value* a, int) {
  if (!is_vector(a[0])) throw_wrong_type(I, "vector-empty?", "vector?", a[0]);
  return Value::boolean(vector_length(a[0]) == 0);
}

// ---------------------------------------------------------------------------
// Boxes (flag kFlagA: immutable)
// ---------------------------------------------------------------------------

constexpr uint64_t kBoxImmutable = kFlagA;

Value p_box(Interp& I, Value* a, int) { return I.make_box(a[0]); }
Value p_box_immutable(Interp& I, Value* a, int) {
  Value b = I.make_box(a[0]);
  b.as_object()->set(kBoxImmutable);
  return b;
}
Value p_box_p(Interp&, Value* a, int) { return Value::boolean(is_type(a[0], Type::Box)); }
Value p_unbox(Interp& I, Value* a, int) {
  if (!is_type(a[0], Type::Box)) throw_wrong_type(I, "unbox", "box?", a[0]);
  return box_value(a[0]);
}
Value p_set_box(Interp& I, Value* a, int n) {
  if (!is_type(a[0], Type::Box) || a[0].as_object()->has(kBoxImmutable))
    throw_wrong_type(I, "set-box!", "(and/c box? (not/c immutable?))", a[0]);
  I.heap.store(a[0].as_object(), &box_value(a[0]), a[1]);
  return kVoid;
}

// (immutable? v): literal strings and vectors, immutable hash tables and boxes
Value p_immutable_p(Interp&, Value* a, int) {
  Value v = a[0];
  if (!v.is_object()) return kFalse;
  switch (v.as_object()->type()) {
    case Type::String: return Value::boolean(v.as_object()->has(kStringImmutable));
    case Type::Vector: return Value::boolean(v.as_object()->has(kVectorImmutable));
    case Type::Box: return Value::boolean(v.as_object()->has(kBoxImmutable));
    case Type::HashTable: return Value::boolean(!hash_info(v)->is_mutable);
    default: return kFalse;
  }
}

const PrimDef kVectorPrims[] = {
    {"vector", p_vector, 0, -1},
    {"vector-immutable", p_vector_immutable, 0, -1},
    {"make-vector", p_make_vector, 1, 2},
    {"vector?", p_vector_p, 1, 1},
    {"vector-length", p_vector_length, 1, 1},
    {"vector-ref", p_vector_ref, 2, 2},
    {"vector-set!", p_vector_set_bang, 3, 3},
    {"vector-set*!", p_vector_set_star_bang, 1, -1},
    {"vector-set", p_vector_set, 3, 3},
    {"vector-set*", p_vector_set_star, 1, -1},
    {"vector->list", p_vector_to_list, 1, 3},
    {"list->vector", p_list_to_vector, 1, 1},
    {"vector-fill!", p_vector_fill, 2, 4},
    {"vector-copy", p_vector_copy, 1, 3},
    {"vector-copy!", p_vector_copy_bang, 3, 5},
    {"vector-append", p_vector_append, 0, -1},
    {"vector->immutable-vector", p_vector_to_immutable, 1, 1},
    {"vector-member", p_vector_member, 2, 2},
    {"vector-memv", p_vector_memv, 2, 2},
    {"vector-memq", p_vector_memq, 2, 2},
    {"vector-take", p_vector_take, 2, 2},
    {"vector-drop", p_vector_drop, 2, 2},
    {"vector-take-right", p_vector_take_right, 2, 2},
    {"vector-drop-right", p_vector_drop_right, 2, 2},
    {"vector-empty?", p_vector_empty_p, 1, 1},
    {"box", p_box, 1, 1},
    {"box-immutable", p_box_immutable, 1, 1},
    {"box?", p_box_p, 1, 1},
    {"unbox", p_unbox, 1, 1},
    {"set-box!", p_set_box, 2, 2},
    {"immutable?", p_immutable_p, 1, 1},
};

}  // namespace

void register_vector_primitives(Interp& I) { I.define_primitives(kVectorPrims); }

}  // namespace ergo
