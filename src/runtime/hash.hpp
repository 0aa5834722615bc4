// hash.hpp — hash tables: mutable and immutable, keyed by eq?, eqv? or equal?.
#pragma once

#include <cstdint>

#include "core/interp.hpp"

namespace ergo {

enum class HashKind : uint8_t { Eq, Eqv, Equal };

// HashTable object (generic layout), an insertion-ordered open-addressing
// table:
//   vals [entries, index]
//     entries: Vector of 3*capacity slots (hash as fixnum, key, value);
//              a removed entry has an empty key slot (the zero word)
//     index:   Bytes of int32 slots (power-of-two count): -1 free,
//              -2 removed, otherwise an entry number
//   raw  HashInfo
// Immutable tables (hasheq, hash-set) are updated by copying; iteration
// order is insertion order.
struct HashInfo {
  uint32_t count;     // live entries
  uint32_t used;      // entries ever filled (live + removed)
  uint32_t capacity;  // entry capacity
  HashKind kind;
  bool is_mutable;
};

inline HashInfo* hash_info(Value h) { return reinterpret_cast<HashInfo*>(as_generic(h)->raw()); }
inline bool is_hash(Value v) { return is_type(v, Type::HashTable); }

Value make_hash_table(Interp& I, HashKind kind, bool is_mutable, size_t capacity = 8);
// kUndefined when the key is absent.
Value hash_lookup(Interp& I, Value h, Value key);
void hash_put(Interp& I, Value h, Value key, Value val);     // in place (any table)
bool hash_delete(Interp& I, Value h, Value key);             // in place
Value hash_copy(Interp& I, Value h, bool is_mutable);
size_t hash_count(Value h);

// Visit live entries in insertion order. f(key, value) -> bool (false stops).
template <class F>
void hash_each(Value h, F&& f) {
  Value entries = as_generic(h)->vals[0];
  uint32_t used = hash_info(h)->used;
  for (uint32_t i = 0; i < used; ++i) {
    Value* e = vector_data(entries) + 3 * i;
    if (e[1].is_empty_slot()) continue;
    if (!f(e[1], e[2])) return;
  }
}

void register_hash_primitives(Interp& I);

}  // namespace ergo
