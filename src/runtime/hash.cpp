// hash.cpp — the insertion-ordered hash table behind every Racket hash kind.
#include "runtime/hash.hpp"

#include "runtime/equal.hpp"

namespace ergo {

namespace {

uint64_t key_hash(HashKind k, Value key) {
  switch (k) {
    case HashKind::Eq: return eq_hash(key);
    case HashKind::Eqv: return eqv_hash(key);
    default: return equal_hash(key);
  }
}

bool key_equal(Interp& I, HashKind k, Value a, Value b) {
  switch (k) {
    case HashKind::Eq: return a == b;
    case HashKind::Eqv: return eqv(a, b);
    default: return equal(I, a, b);
  }
}

inline int32_t* index_slots(Value h) {
  return reinterpret_cast<int32_t*>(as_generic(as_generic(h)->vals[1])->raw());
}
inline uint32_t index_size(Value h) { return as_generic(as_generic(h)->vals[1])->nraw / 4; }

// Allocate entries for `capacity` and an index of twice that (power of two).
void allocate_storage(Interp& I, Generic* g, uint32_t capacity) {
  uint32_t isize = 8;
  while (isize < capacity * 2) isize <<= 1;
  Generic* entries = I.heap.make_generic(Type::Vector, capacity * 3, 0);
  Generic* index = I.heap.make_generic(Type::Bytes, 0, isize * 4);
  std::memset(index->raw(), 0xff, size_t(isize) * 4);
  I.heap.store(g, &g->vals[0], Value::object(entries));
  I.heap.store(g, &g->vals[1], Value::object(index));
  reinterpret_cast<HashInfo*>(g->raw())->capacity = capacity;
}

// Position in the index of key, or of the free slot where it would go.
int64_t find_slot(Interp& I, Value h, Value key, uint64_t hv, bool* found) {
  HashInfo* info = hash_info(h);
  int32_t* idx = index_slots(h);
  uint32_t mask = index_size(h) - 1;
  Value* entries = vector_data(as_generic(h)->vals[0]);
  uint32_t i = uint32_t(hv) & mask;
  int64_t first_removed = -1;
  for (uint32_t probes = 0; probes <= mask; ++probes) {
    int32_t e = idx[i];
    if (e == -1) {
      *found = false;
      return first_removed >= 0 ? first_removed : i;
    }
    if (e == -2) {
      if (first_removed < 0) first_removed = i;
    } else {
      Value* ent = entries + 3 * e;
      if (uint64_t(ent[0].as_fixnum()) == (hv >> 3) && key_equal(I, info->kind, ent[1], key)) {
        *found = true;
        return i;
      }
    }
    i = (i + 1) & mask;
  }
  *found = false;
  return first_removed;
}

void rehash(Interp& I, Value h, uint32_t new_capacity) {
  Generic* g = as_generic(h);
  HashInfo* info = hash_info(h);
  Value old_entries = g->vals[0];
  uint32_t old_used = info->used;
  allocate_storage(I, g, new_capacity);
  info->used = 0;
  info->count = 0;
  Value* src = vector_data(old_entries);
  Value* dst = vector_data(g->vals[0]);
  int32_t* idx = index_slots(h);
  uint32_t mask = index_size(h) - 1;
  for (uint32_t e = 0; e < old_used; ++e) {
    if (src[3 * e + 1].is_empty_slot()) continue;
    uint32_t n = info->used++;
    dst[3 * n] = src[3 * e];
    dst[3 * n + 1] = src[3 * e + 1];
    dst[3 * n + 2] = src[3 * e + 2];
    uint64_t hv = uint64_t(src[3 * e].as_fixnum()) << 3;
    uint32_t i = uint32_t(hv) & mask;
    while (idx[i] != -1) i = (i + 1) & mask;
    idx[i] = int32_t(n);
    ++info->count;
  }
}

}  // namespace

Value make_hash_table(Interp& I, HashKind kind, bool is_mutable, size_t capacity) {
  if (capacity < 4) capacity = 4;
  Generic* g = I.heap.make_generic(Type::HashTable, 2, sizeof(HashInfo));
  auto* info = reinterpret_cast<HashInfo*>(g->raw());
  info->kind = kind;
  info->is_mutable = is_mutable;
  allocate_storage(I, g, uint32_t(capacity));
  return Value::object(g);
}

size_t hash_count(Value h) { return hash_info(h)->count; }

Value hash_lookup(Interp& I, Value h, Value key) {
  HashInfo* info = hash_info(h);
  if (info->count == 0) return kUndefined;
  uint64_t hv = key_hash(info->kind, key);
  bool found;
  int64_t s = find_slot(I, h, key, hv, &found);
  if (!found) return kUndefined;
  int32_t e = index_slots(h)[s];
  return vector_data(as_generic(h)->vals[0])[3 * e + 2];
}

void hash_put(Interp& I, Value h, Value key, Value val) {
  HashInfo* info = hash_info(h);
  uint64_t hv = key_hash(info->kind, key);
  bool found;
  int64_t s = find_slot(I, h, key, hv, &found);
  if (found) {
    int32_t e = index_slots(h)[s];
    Value entries = as_generic(h)->vals[0];
    I.heap.store(entries.as_object(), &vector_data(entries)[3 * e + 2], val);
    return;
  }
  if (info->used >= info->capacity || s < 0) {
    uint32_t cap = info->count + 1 > info->capacity / 2 ? info->capacity * 2 : info->capacity;
    rehash(I, h, cap);
    s = find_slot(I, h, key, hv, &found);
  }
  uint32_t n = info->used++;
  Value entries = as_generic(h)->vals[0];
  Value* ent = vector_data(entries) + 3 * n;
  ent[0] = Value::fixnum(int64_t(hv >> 3));
  ent[1] = key;
  ent[2] = val;
  I.heap.write_barrier(entries.as_object());
  index_slots(h)[s] = int32_t(n);
  ++info->count;
}

bool hash_delete(Interp& I, Value h, Value key) {
  HashInfo* info = hash_info(h);
  if (info->count == 0) return false;
  uint64_t hv = key_hash(info->kind, key);
  bool found;
  int64_t s = find_slot(I, h, key, hv, &found);
  if (!found) return false;
  int32_t e = index_slots(h)[s];
  Value* ent = vector_data(as_generic(h)->vals[0]) + 3 * e;
  ent[1] = Value();
  ent[2] = Value();
  index_slots(h)[s] = -2;
  --info->count;
  return true;
}

Value hash_copy(Interp& I, Value h, bool is_mutable) {
  HashInfo* info = hash_info(h);
  Value c = make_hash_table(I, info->kind, is_mutable, info->count + 1);
  // Re-insert in order (hashes are recomputed; the kinds match).
  Value entries = as_generic(h)->vals[0];
  uint32_t used = info->used;
  for (uint32_t i = 0; i < used; ++i) {
    Value* e = vector_data(entries) + 3 * i;
    if (e[1].is_empty_slot()) continue;
    hash_put(I, c, e[1], e[2]);
  }
  return c;
}

}  // namespace ergo

namespace ergo {
void register_hash_primitives(Interp& I) { (void)I; }
}  // namespace ergo
