// vector_prims.cpp — vectors, boxes and the book's arrays.
#include "runtime/numbers.hpp"

namespace ergo {

namespace {

Value p_vector(Interp& I, Value* a, int n) {
  Value v = I.make_vector(size_t(n), kFalse);
  for (int i = 0; i < n; ++i) vector_data(v)[i] = a[i];
  return v;
}
Value p_vector_p(Interp&, Value* a, int) { return Value::boolean(is_vector(a[0])); }
Value p_vector_length(Interp& I, Value* a, int) {
  if (!is_vector(a[0])) throw_wrong_type(I, "vector-length", "vector?", a[0]);
  return Value::fixnum(int64_t(vector_length(a[0])));
}
size_t index_arg(Interp& I, const char* who, Value vec, Value k) {
  int64_t i;
  if (!k.is_fixnum() || (i = k.as_fixnum()) < 0) throw_wrong_type(I, who, "exact-nonnegative-integer?", k);
  if (size_t(i) >= vector_length(vec)) throw_index_range(I, who, "vector", k, vector_length(vec), vec);
  return size_t(i);
}
Value p_vector_ref(Interp& I, Value* a, int n) {
  if (!is_vector(a[0])) throw_wrong_type_at(I, "vector-ref", "vector?", 0, a, n);
  return vector_data(a[0])[index_arg(I, "vector-ref", a[0], a[1])];
}
Value p_vector_set(Interp& I, Value* a, int n) {
  if (!is_vector(a[0]) || as_generic(a[0])->has(kVectorImmutable))
    throw_wrong_type_at(I, "vector-set!", "(and/c vector? (not/c immutable?))", 0, a, n);
  size_t i = index_arg(I, "vector-set!", a[0], a[1]);
  I.heap.store(a[0].as_object(), &vector_data(a[0])[i], a[2]);
  return kVoid;
}
Value p_box(Interp& I, Value* a, int) { return I.make_box(a[0]); }
Value p_unbox(Interp& I, Value* a, int) {
  if (!is_type(a[0], Type::Box)) throw_wrong_type(I, "unbox", "box?", a[0]);
  return box_value(a[0]);
}
Value p_set_box(Interp& I, Value* a, int) {
  if (!is_type(a[0], Type::Box)) throw_wrong_type(I, "set-box!", "box?", a[0]);
  I.heap.store(a[0].as_object(), &box_value(a[0]), a[1]);
  return kVoid;
}
Value p_list_to_vector(Interp& I, Value* a, int) {
  size_t n = 0;
  Value l = a[0];
  for (; is_pair(l); l = cdr(l)) ++n;
  if (!l.is_null()) throw_wrong_type(I, "list->vector", "list?", a[0]);
  Value v = I.make_vector(n, kFalse);
  size_t i = 0;
  for (Value x = a[0]; is_pair(x); x = cdr(x)) vector_data(v)[i++] = car(x);
  return v;
}

const PrimDef kVectorPrims[] = {
    {"vector", p_vector, 0, -1},          {"vector?", p_vector_p, 1, 1},
    {"vector-length", p_vector_length, 1, 1}, {"vector-ref", p_vector_ref, 2, 2},
    {"vector-set!", p_vector_set, 3, 3},  {"box", p_box, 1, 1},
    {"unbox", p_unbox, 1, 1},             {"set-box!", p_set_box, 2, 2},
    {"list->vector", p_list_to_vector, 1, 1},
};

}  // namespace

void register_vector_primitives(Interp& I) { I.define_primitives(kVectorPrims); }

}  // namespace ergo
