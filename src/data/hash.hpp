// hash.hpp — hash tables: mutable and immutable, keyed by eq?, eqv? or equal?.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "core/interp.hpp"

namespace ergo {

enum class HashKind : uint8_t { Eq, Eqv, Equal };

// A HashTable object (generic layout) has two Value fields and a HashInfo in
// its raw bytes. The two kinds of table store their entries differently:
//
// * Immutable tables (hash, hasheq, hash-set ...) are persistent hash array
//   mapped tries (CHAMP layout, 16-way): vals [root node or #f, #f]. An
//   update copies only the path from the root to the changed entry, so
//   hash-set is O(log16 n) time and space and the old table is untouched.
//   Trie nodes are Type::Other objects (see hash.cpp) that never escape to
//   Scheme code. The trie is canonical (its shape depends only on the set of
//   keys), and its iteration order is Racket CS's for fixnum, character and
//   symbol keys, because the key hashes (equal.hpp) and the node layout
//   (entries of a node before its subnodes, both by hash digit) agree.
//
// * Mutable tables (make-hash, ...) are insertion-ordered open-addressing
//   tables: vals [entries, index].
//     entries: Vector of 3*capacity slots (hash as fixnum, key, value); a
//              removed entry has an empty key slot (the zero word)
//     index:   Bytes of int32 slots (power-of-two count): -1 free,
//              -2 removed, otherwise an entry number
//   Their iteration order is insertion order.
struct HashInfo {
  uint32_t count;     // live entries
  uint32_t used;      // mutable: entries ever filled (live + removed)
  uint32_t capacity;  // mutable: entry capacity
  HashKind kind;
  bool is_mutable;
  bool weak;          // made by make-weak-hash* (held strongly all the same)
};

inline HashInfo* hash_info(Value h) { return reinterpret_cast<HashInfo*>(as_generic(h)->raw()); }
inline bool is_hash(Value v) { return is_type(v, Type::HashTable); }

Value make_hash_table(Interp& I, HashKind kind, bool is_mutable, size_t capacity = 8);
// kUndefined when the key is absent.
Value hash_lookup(Interp& I, Value h, Value key);
// The slot holding key's value, or null when absent; valid until the table changes.
Value* hash_value_slot(Interp& I, Value h, Value key);
// Store in place. On an immutable table this replaces its trie root, which
// is only proper while the table is being built (literals, constructors).
void hash_put(Interp& I, Value h, Value key, Value val);
bool hash_delete(Interp& I, Value h, Value key);  // in place, as hash_put
void hash_clear(Interp& I, Value h);              // a mutable table only
// Functional update of an immutable table: a new table.
Value hash_with(Interp& I, Value h, Value key, Value val);
Value hash_without(Interp& I, Value h, Value key);
Value hash_copy(Interp& I, Value h, bool is_mutable);
size_t hash_count(Value h);

// The orders in which Racket lists the entries of a table.
enum class HashOrder {
  Table,   // the table's own order (see above): hash-keys, in-hash, ...
  Fold,    // hash-values, hash->list, hash-map, hash-for-each: for an
           // immutable table, subnodes before entries (Racket CS folds its
           // tries so); for a mutable one the same as Table
  Write,   // write, display and print: sorted when the keys are all reals,
           // all symbols, all keywords, all strings or all byte strings;
           // the table's order otherwise
  Pretty,  // the pretty-printer (the REPL's results) and hash-keys with
           // try-order?: sorted when every key is orderable (booleans,
           // characters, reals, symbols, keywords, strings, byte strings,
           // null, void, eof, in that order of kinds); the table's order
           // otherwise
};

// Append the entries of h in the given order. The Values stay reachable
// through the table as long as it is not changed.
void hash_entries(Value h, std::vector<std::pair<Value, Value>>& out, HashOrder order);

// Visit the entries: f(key, value) -> bool (false stops). f must not
// change the table. hash_each uses the order of write/display/print.
template <class F>
void hash_each_in(Value h, HashOrder order, F&& f) {
  std::vector<std::pair<Value, Value>> entries;
  hash_entries(h, entries, order);
  for (auto& [k, v] : entries)
    if (!f(k, v)) return;
}
template <class F>
void hash_each(Value h, F&& f) { hash_each_in(h, HashOrder::Write, f); }
template <class F>
void hash_each_pretty(Value h, F&& f) { hash_each_in(h, HashOrder::Pretty, f); }


}  // namespace ergo
