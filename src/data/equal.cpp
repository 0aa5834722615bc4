// equal.cpp — eqv?, equal? and their hash functions.
#include "data/equal.hpp"

#include <vector>

#include "data/hash.hpp"
#include "data/numbers.hpp"
#include "data/structs.hpp"

namespace ergo {

namespace {

inline bool is_num_obj(Value v) {
  if (!v.is_object()) return false;
  Type t = v.as_object()->type();
  return t == Type::Flonum || t == Type::Bignum || t == Type::Ratnum || t == Type::Complex;
}

// A full-avalanche 64-bit mixer, for the hashes this implementation chooses
// itself (addresses, contents).
inline uint64_t mix64(uint64_t h) {
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdull;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ull;
  h ^= h >> 33;
  return h;
}

// Racket's combination step for structural hashes (fixnum arithmetic that
// wraps around).
inline uint64_t mix_code(uint64_t hc) {
  uint64_t h2 = hc + ((hc + 1) << 10);
  return h2 ^ (h2 >> 6);
}

inline uint64_t fixnum_code(int64_t n) { return uint64_t(n) & kHashMask; }

uint64_t bytes_code(const unsigned char* p, size_t n, uint64_t seed) {
  uint64_t h = 0xcbf29ce484222325ull ^ seed;
  for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
  return mix64(h);
}

// Hash of a number for eqv? and equal? (exactness matters, as in eqv?).
uint64_t number_code(Value v) {
  if (v.is_fixnum()) return fixnum_code(v.as_fixnum());
  switch (v.as_object()->type()) {
    case Type::Flonum: {
      double d = flonum_value(v);
      if (d != d) return 0x7ff8;  // every NaN is eqv? to every other
      uint64_t bits;
      std::memcpy(&bits, &d, 8);
      return mix64(bits) & kHashMask;
    }
    case Type::Bignum: {
      // raw: int32 signed limb count (GMP convention), then the limbs
      auto g = as_generic(v);
      int32_t size;
      std::memcpy(&size, g->raw(), 4);
      size_t limbs = size_t(size < 0 ? -int64_t(size) : size);
      size_t bytes = std::min<size_t>(limbs * sizeof(uint64_t), g->nraw > 8 ? g->nraw - 8 : 0);
      return bytes_code(g->raw() + 8, bytes, size < 0 ? 1 : 0) & kHashMask;
    }
    case Type::Ratnum: {
      auto g = as_generic(v);
      return (number_code(g->vals[0]) * 5 + number_code(g->vals[1])) & kHashMask;
    }
    case Type::Complex: {
      auto g = as_generic(v);
      return (number_code(g->vals[0]) * 7 + number_code(g->vals[1])) & kHashMask;
    }
    default: return mix64(v.bits()) & kHashMask;
  }
}

uint64_t string_code(Value s) {
  const char32_t* d = string_data(s);
  size_t n = string_length(s);
  uint64_t h = 0x9e3779b97f4a7c15ull + n;
  for (size_t i = 0; i < n; ++i) h = (h ^ d[i]) * 0x100000001b3ull;
  return mix64(h) & kHashMask;
}

// Hash shared by eq?, eqv? and equal? for the values they all compare by
// identity or by an immediate code.
uint64_t atom_code(Value v) {
  if (v.is_fixnum()) return fixnum_code(v.as_fixnum());
  if (v.is_char()) return v.as_char();
  if (is_symbol(v)) return symbol_hash(v) & kHashMask;
  if (is_keyword(v)) {
    std::string_view n = keyword_name(v);
    return bytes_code(reinterpret_cast<const unsigned char*>(n.data()), n.size(), 0x4b) & kHashMask;
  }
  return mix64(v.bits()) & kHashMask;
}

// A stack of value pairs whose first 32 entries live in the object itself:
// the usual comparison (a short list, a small vector, a board of a few
// rows) then costs no allocation.
class PairStack {
 public:
  bool empty() const { return n_ == 0; }
  void push(Value a, Value b) {
    if (n_ < kInline) {
      inline_[2 * n_] = a.bits();
      inline_[2 * n_ + 1] = b.bits();
    } else {
      more_.emplace_back(a, b);
    }
    ++n_;
  }
  std::pair<Value, Value> pop() {
    --n_;
    if (n_ < kInline) return {Value::from_bits(inline_[2 * n_]), Value::from_bits(inline_[2 * n_ + 1])};
    auto p = more_.back();
    more_.pop_back();
    return p;
  }

 private:
  static constexpr size_t kInline = 32;
  uint64_t inline_[2 * kInline];  // left uninitialised: only the first n_ pairs are read
  std::vector<std::pair<Value, Value>> more_;
  size_t n_ = 0;
};

}  // namespace

bool eqv(Value a, Value b) {
  if (a == b) return true;
  if (is_num_obj(a) && is_num_obj(b)) return num::eqv(a, b);
  return false;
}

bool equal(Interp& I, Value a, Value b) {
  if (eqv(a, b)) return true;
  // Pairs still to compare. The Values are reachable from a and b, and
  // nothing here allocates on the heap, so the stack needs no rooting.
  PairStack todo;
  todo.push(a, b);
  while (!todo.empty()) {
    auto [x, y] = todo.pop();
    for (;;) {
      if (eqv(x, y)) break;
      if (!x.is_object() || !y.is_object()) return false;
      Type tx = x.as_object()->type(), ty = y.as_object()->type();
      if (tx != ty) return false;
      if (tx == Type::Pair) {
        // walk the spine here, the cars later; cars that are the same value
        // are done, and two that are not both on the heap differ (as below)
        Value cx = car(x), cy = car(y);
        if (cx != cy) {
          if (!cx.is_object() || !cy.is_object()) return false;
          todo.push(cx, cy);
        }
        x = cdr(x);
        y = cdr(y);
        continue;
      }
      switch (tx) {
        case Type::String: {
          size_t n = string_length(x);
          if (n != string_length(y)) return false;
          if (std::memcmp(string_data(x), string_data(y), n * 4) != 0) return false;
          break;
        }
        case Type::Bytes: {
          auto gx = as_generic(x), gy = as_generic(y);
          if (gx->nraw != gy->nraw || std::memcmp(gx->raw(), gy->raw(), gx->nraw) != 0) return false;
          break;
        }
        case Type::Vector:
        case Type::Box: {
          auto gx = as_generic(x), gy = as_generic(y);
          if (gx->nvals != gy->nvals) return false;
          for (uint32_t i = 0; i < gx->nvals; ++i) {
            // elements that are the same value, or not both on the heap,
            // are decided here rather than pushed
            Value p = gx->vals[i], q = gy->vals[i];
            if (p == q) continue;
            if (!p.is_object() || !q.is_object()) return false;
            todo.push(p, q);
          }
          break;
        }
        case Type::Struct: {
          Value st = struct_type_of(x);
          if (st != struct_type_of(y) || !struct_type_info(st)->transparent) return false;
          size_t n = struct_nfields(x);
          for (size_t i = 0; i < n; ++i) todo.push(struct_fields(x)[i], struct_fields(y)[i]);
          break;
        }
        case Type::HashTable: {
          HashInfo* hx = hash_info(x);
          HashInfo* hy = hash_info(y);
          if (hx->kind != hy->kind || hx->count != hy->count || hx->is_mutable != hy->is_mutable ||
              hx->weak != hy->weak)
            return false;
          bool ok = true;
          Value other = y;  // a structured binding cannot be captured (C++20 as clang 14 has it)
          hash_each_in(x, HashOrder::Table, [&](Value k, Value v) {
            Value w = hash_lookup(I, other, k);
            if (w.is_undefined()) {
              ok = false;
              return false;
            }
            todo.push(v, w);
            return true;
          });
          if (!ok) return false;
          break;
        }
        default:
          return false;
      }
      break;
    }
  }
  return true;
}

uint64_t eq_hash(Value v) { return atom_code(v); }

uint64_t eqv_hash(Value v) {
  if (is_num_obj(v)) return number_code(v);
  return atom_code(v);
}

namespace {

// A bounded walk: it hashes a prefix of the structure (128 parts), which is
// all a hash code needs. The parts still to visit are on a fixed array: each
// part visited pushes at most 16, so 1 + 128 * 15 entries always suffice.
// The keys of a hash table are hashed with nested = true, which counts a
// table among them by its size only: the walk recurses on the C++ stack one
// level at most, however deeply tables hold tables.
uint64_t equal_hash_walk(Value v, bool nested) {
  if (!v.is_object()) return atom_code(v) & kHashMask;
  constexpr int kBudget = 128;
  alignas(Value) unsigned char storage[sizeof(Value) * (1 + kBudget * 15)];  // left uninitialized
  Value* todo = reinterpret_cast<Value*>(storage);
  int pending = 0;
  todo[pending++] = v;
  uint64_t h = 0;
  int budget = kBudget;
  bool top = true;
  while (pending > 0 && budget > 0) {
    Value x = todo[--pending];
    --budget;
    uint64_t code;
    if (!x.is_object()) {
      code = atom_code(x);
    } else {
      switch (x.as_object()->type()) {
        case Type::Pair:
          todo[pending++] = cdr(x);
          todo[pending++] = car(x);
          code = 0x0cabd122;
          break;
        case Type::String: code = string_code(x); break;
        case Type::Bytes: {
          auto g = as_generic(x);
          code = bytes_code(g->raw(), g->nraw, 0x62) & kHashMask;
          break;
        }
        case Type::Vector:
        case Type::Box: {
          auto g = as_generic(x);
          code = 0x5678 + g->nvals + (x.as_object()->type() == Type::Box ? 0x100000 : 0);
          for (uint32_t i = g->nvals; i-- > 0;)
            if (g->nvals - i <= 16) todo[pending++] = g->vals[i];
          break;
        }
        case Type::Struct: {
          Value st = struct_type_of(x);
          code = atom_code(st);
          if (struct_type_info(st)->transparent) {
            size_t n = struct_nfields(x);
            for (size_t i = n; i-- > 0;)
              if (n - i <= 16) todo[pending++] = struct_fields(x)[i];
          } else {
            code ^= atom_code(x);
          }
          break;
        }
        case Type::HashTable: {
          // order-independent (equal tables may list their entries in
          // different orders): a sum over every key's code
          uint64_t sum = 0x9abc + hash_count(x);
          if (!nested)
            hash_each_in(x, HashOrder::Table, [&](Value k, Value) {
              sum += equal_hash_walk(k, true);
              return true;
            });
          code = sum;
          break;
        }
        case Type::Flonum:
        case Type::Bignum:
        case Type::Ratnum:
        case Type::Complex: code = number_code(x); break;
        default: code = atom_code(x);
      }
    }
    // A lone atom keeps its own code (Racket's codes for fixnums, characters
    // and symbols); structure mixes its parts in.
    h = top ? code : mix_code(h) + code;
    top = false;
  }
  return h & kHashMask;
}

}  // namespace

uint64_t equal_hash(Value v) { return equal_hash_walk(v, false); }

}  // namespace ergo
