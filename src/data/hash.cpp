// hash.cpp — hash tables: the persistent trie of immutable tables, the open-addressing mutable table.
#include "data/hash.hpp"

#include <algorithm>
#include <bit>

#include "data/equal.hpp"
#include "data/numbers.hpp"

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

// ===========================================================================
// Immutable tables: a CHAMP trie
// ===========================================================================
//
// A bitmap node (Type::Other) covers one 4-bit digit of the key hash at its
// depth (the root the lowest digit). raw: u32 datamap, u32 nodemap, then one
// u64 hash per entry; vals: key0 val0 key1 val1 ... then the subnodes. Bit d
// of datamap says digit d holds an entry in this node, bit d of nodemap that
// it continues in a subnode; entries and subnodes are stored in digit order,
// and no digit is in both maps.
//
// Below the last digit (shift kMaxShift) keys with the same hash share a
// collision node (flag kCollisionNode): raw: u64 hash; vals: key val ...
//
// Canonical form, kept by every update: a subnode always holds at least two
// keys (a subnode that would hold one is replaced by an entry in its
// parent). The shape therefore depends only on the set of hashes, so the
// iteration order (entries of a node, then its subnodes, depth first) does
// too. Nodes are never changed once they are reachable from a table.

constexpr int kBits = 4;
constexpr uint32_t kDigitMask = (1u << kBits) - 1;
constexpr int kMaxShift = kHashBits;  // shifts 0, 4, ..., 56 use digits
constexpr uint64_t kCollisionNode = kFlagA;

inline bool is_collision(const Generic* n) { return n->has(kCollisionNode); }
inline uint32_t& datamap(Generic* n) { return reinterpret_cast<uint32_t*>(n->raw())[0]; }
inline uint32_t& nodemap(Generic* n) { return reinterpret_cast<uint32_t*>(n->raw())[1]; }
inline uint64_t* entry_hashes(Generic* n) { return reinterpret_cast<uint64_t*>(n->raw() + 8); }
inline uint64_t& collision_hash(Generic* n) { return *reinterpret_cast<uint64_t*>(n->raw()); }
inline uint32_t ndata(Generic* n) { return is_collision(n) ? n->nvals / 2 : uint32_t(std::popcount(datamap(n))); }
inline uint32_t nchildren(Generic* n) { return is_collision(n) ? 0 : uint32_t(std::popcount(nodemap(n))); }
inline Generic* node_of(Value v) { return as_generic(v); }
inline uint32_t digit(uint64_t hash, int shift) { return uint32_t(hash >> shift) & kDigitMask; }
inline uint32_t rank(uint32_t map, uint32_t bit) { return uint32_t(std::popcount(map & (bit - 1))); }

// A fresh bitmap node; the caller fills every slot before allocating again.
Generic* new_bitmap(Interp& I, uint32_t nd, uint32_t nc, uint32_t dmap, uint32_t nmap) {
  Generic* n = I.heap.make_generic(Type::Other, 2 * nd + nc, 8 + 8 * nd);
  datamap(n) = dmap;
  nodemap(n) = nmap;
  return n;
}

Generic* new_collision(Interp& I, uint32_t nentries, uint64_t hash) {
  Generic* n = I.heap.make_generic(Type::Other, 2 * nentries, 8);
  n->set(kCollisionNode);
  collision_hash(n) = hash;
  return n;
}

// A node holding exactly the two entries (distinct keys), from `shift` on.
Value merge_entries(Interp& I, int shift, Value k1, Value v1, uint64_t h1, Value k2, Value v2, uint64_t h2) {
  if (shift >= kMaxShift) {
    Generic* n = new_collision(I, 2, h1);
    n->vals[0] = k1;
    n->vals[1] = v1;
    n->vals[2] = k2;
    n->vals[3] = v2;
    return Value::object(n);
  }
  uint32_t d1 = digit(h1, shift), d2 = digit(h2, shift);
  if (d1 == d2) {
    Value child = merge_entries(I, shift + kBits, k1, v1, h1, k2, v2, h2);
    Generic* n = new_bitmap(I, 0, 1, 0, 1u << d1);
    n->vals[0] = child;
    return Value::object(n);
  }
  Generic* n = new_bitmap(I, 2, 0, (1u << d1) | (1u << d2), 0);
  if (d1 > d2) {
    std::swap(k1, k2);
    std::swap(v1, v2);
    std::swap(h1, h2);
  }
  n->vals[0] = k1;
  n->vals[1] = v1;
  n->vals[2] = k2;
  n->vals[3] = v2;
  entry_hashes(n)[0] = h1;
  entry_hashes(n)[1] = h2;
  return Value::object(n);
}

// The value slot of key, or null.
Value* trie_find(Interp& I, HashKind kind, Value root, Value key, uint64_t hash) {
  if (!root.is_object()) return nullptr;
  Generic* n = node_of(root);
  for (int shift = 0;; shift += kBits) {
    if (is_collision(n)) {
      if (collision_hash(n) != hash) return nullptr;
      for (uint32_t i = 0; i < n->nvals; i += 2)
        if (key_equal(I, kind, n->vals[i], key)) return &n->vals[i + 1];
      return nullptr;
    }
    uint32_t bit = 1u << digit(hash, shift);
    if (datamap(n) & bit) {
      uint32_t i = rank(datamap(n), bit);
      if (entry_hashes(n)[i] == hash && key_equal(I, kind, n->vals[2 * i], key)) return &n->vals[2 * i + 1];
      return nullptr;
    }
    if (!(nodemap(n) & bit)) return nullptr;
    n = node_of(n->vals[2 * ndata(n) + rank(nodemap(n), bit)]);
  }
}

// The node with key set to val (the same node when nothing changes).
// Recursion depth is bounded by the number of digits.
Value trie_insert(Interp& I, HashKind kind, Value node, int shift, Value key, Value val, uint64_t hash,
                  bool* added) {
  if (!node.is_object()) {
    *added = true;
    Generic* n = new_bitmap(I, 1, 0, 1u << digit(hash, shift), 0);
    n->vals[0] = key;
    n->vals[1] = val;
    entry_hashes(n)[0] = hash;
    return Value::object(n);
  }
  Generic* n = node_of(node);
  if (is_collision(n)) {
    uint32_t count = n->nvals / 2;
    for (uint32_t i = 0; i < count; ++i) {
      if (key_equal(I, kind, n->vals[2 * i], key)) {
        if (n->vals[2 * i + 1] == val) return node;
        Generic* c = new_collision(I, count, hash);
        std::copy(n->vals, n->vals + n->nvals, c->vals);
        c->vals[2 * i + 1] = val;
        return Value::object(c);
      }
    }
    *added = true;
    Generic* c = new_collision(I, count + 1, hash);
    std::copy(n->vals, n->vals + n->nvals, c->vals);
    c->vals[2 * count] = key;
    c->vals[2 * count + 1] = val;
    return Value::object(c);
  }
  uint32_t bit = 1u << digit(hash, shift);
  uint32_t nd = ndata(n), nc = nchildren(n);
  if (datamap(n) & bit) {
    uint32_t i = rank(datamap(n), bit);
    Value k0 = n->vals[2 * i];
    uint64_t h0 = entry_hashes(n)[i];
    if (h0 == hash && key_equal(I, kind, k0, key)) {
      if (n->vals[2 * i + 1] == val) return node;
      Generic* c = new_bitmap(I, nd, nc, datamap(n), nodemap(n));
      std::copy(n->vals, n->vals + n->nvals, c->vals);
      std::copy(entry_hashes(n), entry_hashes(n) + nd, entry_hashes(c));
      c->vals[2 * i + 1] = val;
      return Value::object(c);
    }
    // Two keys on one digit: the entry moves down into a new subnode.
    *added = true;
    Value sub = merge_entries(I, shift + kBits, k0, n->vals[2 * i + 1], h0, key, val, hash);
    Generic* c = new_bitmap(I, nd - 1, nc + 1, datamap(n) & ~bit, nodemap(n) | bit);
    uint32_t j = rank(nodemap(n), bit);  // position among the subnodes
    Value* src = n->vals;
    Value* dst = c->vals;
    for (uint32_t e = 0; e < nd; ++e) {
      if (e == i) continue;
      *dst++ = src[2 * e];
      *dst++ = src[2 * e + 1];
    }
    for (uint32_t s = 0; s < nc; ++s) {
      if (s == j) *dst++ = sub;
      *dst++ = src[2 * nd + s];
    }
    if (j == nc) *dst++ = sub;
    for (uint32_t e = 0, o = 0; e < nd; ++e)
      if (e != i) entry_hashes(c)[o++] = entry_hashes(n)[e];
    return Value::object(c);
  }
  if (nodemap(n) & bit) {
    uint32_t j = rank(nodemap(n), bit);
    Value child = n->vals[2 * nd + j];
    Value nchild = trie_insert(I, kind, child, shift + kBits, key, val, hash, added);
    if (nchild == child) return node;
    Generic* c = new_bitmap(I, nd, nc, datamap(n), nodemap(n));
    std::copy(n->vals, n->vals + n->nvals, c->vals);
    std::copy(entry_hashes(n), entry_hashes(n) + nd, entry_hashes(c));
    c->vals[2 * nd + j] = nchild;
    return Value::object(c);
  }
  *added = true;
  uint32_t i = rank(datamap(n), bit);
  Generic* c = new_bitmap(I, nd + 1, nc, datamap(n) | bit, nodemap(n));
  Value* src = n->vals;
  Value* dst = c->vals;
  std::copy(src, src + 2 * i, dst);
  dst[2 * i] = key;
  dst[2 * i + 1] = val;
  std::copy(src + 2 * i, src + n->nvals, dst + 2 * i + 2);
  uint64_t* hs = entry_hashes(n);
  uint64_t* hd = entry_hashes(c);
  std::copy(hs, hs + i, hd);
  hd[i] = hash;
  std::copy(hs + i, hs + nd, hd + i + 1);
  return Value::object(c);
}

// A node that holds a single entry (to be inlined into its parent).
bool is_singleton(Generic* n) {
  if (is_collision(n)) return n->nvals == 2;
  return nodemap(n) == 0 && std::popcount(datamap(n)) == 1;
}
uint64_t singleton_hash(Generic* n) { return is_collision(n) ? collision_hash(n) : entry_hashes(n)[0]; }

// The node without key: the same node when key is absent, kFalse when the
// node becomes empty. A subnode left with one entry is returned as is; the
// parent inlines it.
Value trie_remove(Interp& I, HashKind kind, Value node, int shift, Value key, uint64_t hash, bool* removed) {
  Generic* n = node_of(node);
  if (is_collision(n)) {
    if (collision_hash(n) != hash) return node;
    uint32_t count = n->nvals / 2;
    for (uint32_t i = 0; i < count; ++i) {
      if (!key_equal(I, kind, n->vals[2 * i], key)) continue;
      *removed = true;
      Generic* c = new_collision(I, count - 1, hash);
      for (uint32_t e = 0, o = 0; e < count; ++e) {
        if (e == i) continue;
        c->vals[2 * o] = n->vals[2 * e];
        c->vals[2 * o + 1] = n->vals[2 * e + 1];
        ++o;
      }
      return Value::object(c);
    }
    return node;
  }
  uint32_t bit = 1u << digit(hash, shift);
  uint32_t nd = ndata(n), nc = nchildren(n);
  if (datamap(n) & bit) {
    uint32_t i = rank(datamap(n), bit);
    if (entry_hashes(n)[i] != hash || !key_equal(I, kind, n->vals[2 * i], key)) return node;
    *removed = true;
    if (nd == 1 && nc == 0) return kFalse;
    Generic* c = new_bitmap(I, nd - 1, nc, datamap(n) & ~bit, nodemap(n));
    Value* src = n->vals;
    std::copy(src, src + 2 * i, c->vals);
    std::copy(src + 2 * i + 2, src + n->nvals, c->vals + 2 * i);
    uint64_t* hs = entry_hashes(n);
    std::copy(hs, hs + i, entry_hashes(c));
    std::copy(hs + i + 1, hs + nd, entry_hashes(c) + i);
    return Value::object(c);
  }
  if (!(nodemap(n) & bit)) return node;
  uint32_t j = rank(nodemap(n), bit);
  Value child = n->vals[2 * nd + j];
  Value nchild = trie_remove(I, kind, child, shift + kBits, key, hash, removed);
  if (nchild == child) return node;
  Generic* ch = node_of(nchild);
  if (is_singleton(ch)) {
    // The subnode shrank to one entry: it becomes an entry of this node,
    // unless this node then holds only that entry (its parent inlines it).
    Value k = ch->vals[0], v = ch->vals[1];
    uint64_t h = singleton_hash(ch);
    if (nd == 0 && nc == 1 && shift > 0) return nchild;
    uint32_t i = rank(datamap(n), bit);
    Generic* c = new_bitmap(I, nd + 1, nc - 1, datamap(n) | bit, nodemap(n) & ~bit);
    Value* src = n->vals;
    Value* dst = c->vals;
    std::copy(src, src + 2 * i, dst);
    dst[2 * i] = k;
    dst[2 * i + 1] = v;
    std::copy(src + 2 * i, src + 2 * nd, dst + 2 * i + 2);
    for (uint32_t s = 0, o = 2 * nd + 2; s < nc; ++s)
      if (s != j) dst[o++] = src[2 * nd + s];
    uint64_t* hs = entry_hashes(n);
    uint64_t* hd = entry_hashes(c);
    std::copy(hs, hs + i, hd);
    hd[i] = h;
    std::copy(hs + i, hs + nd, hd + i + 1);
    return Value::object(c);
  }
  Generic* c = new_bitmap(I, nd, nc, datamap(n), nodemap(n));
  std::copy(n->vals, n->vals + n->nvals, c->vals);
  std::copy(entry_hashes(n), entry_hashes(n) + nd, entry_hashes(c));
  c->vals[2 * nd + j] = nchild;
  return Value::object(c);
}

// Depth-first, entries before subnodes. Depth is bounded by the digits.
void trie_collect(Value node, std::vector<std::pair<Value, Value>>& out) {
  if (!node.is_object()) return;
  Generic* n = node_of(node);
  uint32_t nd = ndata(n), nc = nchildren(n);
  for (uint32_t i = 0; i < nd; ++i) out.emplace_back(n->vals[2 * i], n->vals[2 * i + 1]);
  for (uint32_t s = 0; s < nc; ++s) trie_collect(n->vals[2 * nd + s], out);
}

// Depth-first, subnodes before entries: the order of Racket CS's fold over
// a table (hash-map, hash-for-each, hash->list, hash-values).
void trie_fold_collect(Value node, std::vector<std::pair<Value, Value>>& out) {
  if (!node.is_object()) return;
  Generic* n = node_of(node);
  uint32_t nd = ndata(n), nc = nchildren(n);
  for (uint32_t s = 0; s < nc; ++s) trie_fold_collect(n->vals[2 * nd + s], out);
  for (uint32_t i = 0; i < nd; ++i) out.emplace_back(n->vals[2 * i], n->vals[2 * i + 1]);
}

Value& trie_root(Value h) { return as_generic(h)->vals[0]; }

Value new_immutable(Interp& I, HashKind kind, Value root, uint32_t count) {
  Generic* g = I.heap.make_generic(Type::HashTable, 2, sizeof(HashInfo));
  g->vals[0] = root;
  g->vals[1] = kFalse;
  auto* info = reinterpret_cast<HashInfo*>(g->raw());
  info->count = count;
  info->kind = kind;
  info->is_mutable = false;
  return Value::object(g);
}

// ===========================================================================
// Mutable tables: insertion-ordered open addressing
// ===========================================================================

inline int32_t* index_slots(Value h) {
  return reinterpret_cast<int32_t*>(as_generic(as_generic(h)->vals[1])->raw());
}
inline uint32_t index_size(Value h) { return as_generic(as_generic(h)->vals[1])->nraw / 4; }
// Key hashes keep their low bits (small integers hash to themselves), so
// probing starts from a scrambled position.
inline uint32_t probe_start(uint64_t hv) { return uint32_t((hv * 0x9e3779b97f4a7c15ull) >> 32); }

// Allocate entries for `capacity` and an index of at least twice that.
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

// Position in the index of key, or of the free slot where it would go (-1
// when the index is full).
int64_t find_slot(Interp& I, Value h, Value key, uint64_t hv, bool* found) {
  HashInfo* info = hash_info(h);
  int32_t* idx = index_slots(h);
  uint32_t mask = index_size(h) - 1;
  Value* entries = vector_data(as_generic(h)->vals[0]);
  uint32_t i = probe_start(hv) & mask;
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
      if (uint64_t(ent[0].as_fixnum()) == hv && key_equal(I, info->kind, ent[1], key)) {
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
    uint64_t hv = uint64_t(src[3 * e].as_fixnum());
    uint32_t i = probe_start(hv) & mask;
    while (idx[i] != -1) i = (i + 1) & mask;
    idx[i] = int32_t(n);
    ++info->count;
  }
  I.heap.write_barrier(g->vals[0].as_object());
}

Value* mutable_find(Interp& I, Value h, Value key) {
  HashInfo* info = hash_info(h);
  if (info->count == 0) return nullptr;
  bool found;
  int64_t s = find_slot(I, h, key, key_hash(info->kind, key), &found);
  if (!found) return nullptr;
  return vector_data(as_generic(h)->vals[0]) + 3 * index_slots(h)[s] + 2;
}

void mutable_put(Interp& I, Value h, Value key, Value val) {
  HashInfo* info = hash_info(h);
  uint64_t hv = key_hash(info->kind, key);
  bool found;
  int64_t s = find_slot(I, h, key, hv, &found);
  if (found) {
    Value entries = as_generic(h)->vals[0];
    I.heap.store(entries.as_object(), &vector_data(entries)[3 * index_slots(h)[s] + 2], val);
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
  ent[0] = Value::fixnum(int64_t(hv));
  ent[1] = key;
  ent[2] = val;
  I.heap.write_barrier(entries.as_object());
  index_slots(h)[s] = int32_t(n);
  ++info->count;
}

bool mutable_delete(Interp& I, Value h, Value key) {
  HashInfo* info = hash_info(h);
  if (info->count == 0) return false;
  bool found;
  int64_t s = find_slot(I, h, key, key_hash(info->kind, key), &found);
  if (!found) return false;
  Value* ent = vector_data(as_generic(h)->vals[0]) + 3 * index_slots(h)[s];
  ent[1] = Value();
  ent[2] = Value();
  index_slots(h)[s] = -2;
  --info->count;
  return true;
}

void mutable_clear(Interp& I, Value h) {
  HashInfo* info = hash_info(h);
  allocate_storage(I, as_generic(h), 4);
  info->count = 0;
  info->used = 0;
}

// ===========================================================================
// Printing order
// ===========================================================================

// Racket's kinds of orderable keys, in printing order; -1: not orderable.
int orderable_kind(Value v) {
  if (v.is_bool()) return 0;
  if (v.is_char()) return 1;
  if (v.is_fixnum() || is_type(v, Type::Flonum) || is_type(v, Type::Bignum) || is_type(v, Type::Ratnum)) return 2;
  if (is_symbol(v)) return 3;
  if (is_keyword(v)) return 4;
  if (is_string(v)) return 5;
  if (is_type(v, Type::Bytes)) return 6;
  if (v.is_null()) return 7;
  if (v.is_void()) return 8;
  if (v.is_eof()) return 9;
  return -1;
}

// The kinds of keys that write sorts (when all keys are of that kind).
bool write_sorts_kind(int kind) { return kind >= 2 && kind <= 6; }

bool real_less(Value a, Value b) {
  if (a.is_fixnum() && b.is_fixnum()) return a.as_fixnum() < b.as_fixnum();
  return num::to_double(a) < num::to_double(b);
}

bool orderable_less(Value a, Value b) {
  int ka = orderable_kind(a), kb = orderable_kind(b);
  if (ka != kb) return ka < kb;
  switch (ka) {
    case 0: return a.is_false() && b.is_true();
    case 1: return a.as_char() < b.as_char();
    case 2: return real_less(a, b);
    case 3: return symbol_name(a) < symbol_name(b);  // utf-8 order is code-point order
    case 4: return keyword_name(a) < keyword_name(b);
    case 5: {
      std::u32string_view x(string_data(a), string_length(a)), y(string_data(b), string_length(b));
      return x < y;
    }
    case 6: {
      auto ga = as_generic(a), gb = as_generic(b);
      std::string_view x(reinterpret_cast<const char*>(ga->raw()), ga->nraw);
      std::string_view y(reinterpret_cast<const char*>(gb->raw()), gb->nraw);
      return std::lexicographical_compare(x.begin(), x.end(), y.begin(), y.end(), [](char p, char q) {
        return static_cast<unsigned char>(p) < static_cast<unsigned char>(q);
      });
    }
    default: return false;
  }
}

}  // namespace

// ===========================================================================
// The table API
// ===========================================================================

Value make_hash_table(Interp& I, HashKind kind, bool is_mutable, size_t capacity) {
  if (!is_mutable) return new_immutable(I, kind, kFalse, 0);
  if (capacity < 4) capacity = 4;
  Generic* g = I.heap.make_generic(Type::HashTable, 2, sizeof(HashInfo));
  auto* info = reinterpret_cast<HashInfo*>(g->raw());
  info->kind = kind;
  info->is_mutable = true;
  allocate_storage(I, g, uint32_t(capacity));
  return Value::object(g);
}

size_t hash_count(Value h) { return hash_info(h)->count; }

Value* hash_value_slot(Interp& I, Value h, Value key) {
  HashInfo* info = hash_info(h);
  if (info->count == 0) return nullptr;
  if (info->is_mutable) return mutable_find(I, h, key);
  return trie_find(I, info->kind, trie_root(h), key, key_hash(info->kind, key));
}

Value hash_lookup(Interp& I, Value h, Value key) {
  Value* slot = hash_value_slot(I, h, key);
  return slot ? *slot : kUndefined;
}

void hash_put(Interp& I, Value h, Value key, Value val) {
  HashInfo* info = hash_info(h);
  if (info->is_mutable) return mutable_put(I, h, key, val);
  bool added = false;
  Value root = trie_insert(I, info->kind, trie_root(h), 0, key, val, key_hash(info->kind, key), &added);
  I.heap.store(h.as_object(), &trie_root(h), root);
  if (added) ++hash_info(h)->count;
}

bool hash_delete(Interp& I, Value h, Value key) {
  HashInfo* info = hash_info(h);
  if (info->is_mutable) return mutable_delete(I, h, key);
  if (info->count == 0) return false;
  bool removed = false;
  Value root = trie_remove(I, info->kind, trie_root(h), 0, key, key_hash(info->kind, key), &removed);
  I.heap.store(h.as_object(), &trie_root(h), root);
  if (removed) --hash_info(h)->count;
  return removed;
}

void hash_clear(Interp& I, Value h) {
  if (hash_info(h)->is_mutable) mutable_clear(I, h);
}

Value hash_with(Interp& I, Value h, Value key, Value val) {
  HashInfo* info = hash_info(h);
  bool added = false;
  Value old_root = trie_root(h);
  Value root = trie_insert(I, info->kind, old_root, 0, key, val, key_hash(info->kind, key), &added);
  if (root == old_root) return h;
  return new_immutable(I, info->kind, root, info->count + (added ? 1 : 0));
}

Value hash_without(Interp& I, Value h, Value key) {
  HashInfo* info = hash_info(h);
  if (info->count == 0) return h;
  bool removed = false;
  Value old_root = trie_root(h);
  Value root = trie_remove(I, info->kind, old_root, 0, key, key_hash(info->kind, key), &removed);
  if (!removed) return h;
  return new_immutable(I, info->kind, root, info->count - 1);
}

void hash_entries(Value h, std::vector<std::pair<Value, Value>>& out, HashOrder order) {
  HashInfo* info = hash_info(h);
  out.reserve(out.size() + info->count);
  auto start = out.end() - out.begin();
  if (info->is_mutable) {
    Value entries = as_generic(h)->vals[0];
    uint32_t used = info->used;
    for (uint32_t i = 0; i < used; ++i) {
      Value* e = vector_data(entries) + 3 * i;
      if (!e[1].is_empty_slot()) out.emplace_back(e[1], e[2]);
    }
  } else if (order == HashOrder::Fold) {
    trie_fold_collect(trie_root(h), out);
  } else {
    trie_collect(trie_root(h), out);
  }
  auto first = out.begin() + start;
  if (order == HashOrder::Table || order == HashOrder::Fold || first == out.end()) return;
  int kind = orderable_kind(first->first);
  for (auto it = first; it != out.end(); ++it) {
    int k = orderable_kind(it->first);
    if (k < 0) return;
    if (order == HashOrder::Write && (k != kind || !write_sorts_kind(k))) return;
  }
  std::stable_sort(first, out.end(), [](const auto& a, const auto& b) { return orderable_less(a.first, b.first); });
}

Value hash_copy(Interp& I, Value h, bool is_mutable) {
  HashInfo* info = hash_info(h);
  std::vector<std::pair<Value, Value>> entries;  // reachable through h, which stays unchanged
  hash_entries(h, entries, HashOrder::Table);
  Value c = make_hash_table(I, info->kind, is_mutable, entries.size() + 1);
  for (auto& [k, v] : entries) hash_put(I, c, k, v);
  return c;
}

}  // namespace ergo
