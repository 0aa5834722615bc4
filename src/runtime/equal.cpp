// equal.cpp — eqv?, equal? and their hash functions.
#include "runtime/equal.hpp"

#include <vector>

#include "runtime/hash.hpp"
#include "runtime/numbers.hpp"
#include "runtime/structs.hpp"

namespace ergo {

namespace {
inline bool is_num_obj(Value v) {
  return v.is_object() && (v.as_object()->type() == Type::Flonum || v.as_object()->type() == Type::Bignum ||
                           v.as_object()->type() == Type::Ratnum);
}
inline uint64_t mix(uint64_t h) {
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdull;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ull;
  h ^= h >> 33;
  return h;
}
}  // namespace

bool eqv(Value a, Value b) {
  if (a == b) return true;
  if (is_num_obj(a) && is_num_obj(b)) return num::eqv(a, b);
  return false;
}

bool equal(Interp& I, Value a, Value b) {
  std::vector<std::pair<Value, Value>> todo;  // values also reachable from a and b: no rooting needed
  todo.emplace_back(a, b);
  while (!todo.empty()) {
    auto [x, y] = todo.back();
    todo.pop_back();
    for (;;) {
      if (eqv(x, y)) break;
      if (!x.is_object() || !y.is_object()) return false;
      Type tx = x.as_object()->type(), ty = y.as_object()->type();
      if (tx != ty) return false;
      if (tx == Type::Pair) {
        todo.emplace_back(car(x), car(y));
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
          for (uint32_t i = 0; i < gx->nvals; ++i) todo.emplace_back(gx->vals[i], gy->vals[i]);
          break;
        }
        case Type::Struct: {
          Value st = struct_type_of(x);
          if (st != struct_type_of(y) || !struct_type_info(st)->transparent) return false;
          size_t n = struct_nfields(x);
          for (size_t i = 0; i < n; ++i) todo.emplace_back(struct_fields(x)[i], struct_fields(y)[i]);
          break;
        }
        case Type::HashTable: {
          HashInfo* hx = hash_info(x);
          HashInfo* hy = hash_info(y);
          if (hx->kind != hy->kind || hx->count != hy->count || hx->is_mutable != hy->is_mutable) return false;
          bool ok = true;
          hash_each(x, [&](Value k, Value v) {
            Value w = hash_lookup(I, y, k);
            if (w.is_undefined()) { ok = false; return false; }
            todo.emplace_back(v, w);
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

uint64_t eq_hash(Value v) { return mix(v.bits()); }

uint64_t eqv_hash(Value v) {
  if (is_num_obj(v)) return mix(num::hash(v));
  return mix(v.bits());
}

uint64_t equal_hash(Value v) {
  // Bounded walk: hashes a prefix of the structure, which is all a hash needs.
  uint64_t h = 0x9e3779b97f4a7c15ull;
  int budget = 64;
  std::vector<Value> todo{v};
  while (!todo.empty() && budget-- > 0) {
    Value x = todo.back();
    todo.pop_back();
    if (!x.is_object()) {
      h = mix(h ^ x.bits());
      continue;
    }
    switch (x.as_object()->type()) {
      case Type::Pair:
        h = mix(h ^ 0x1234);
        todo.push_back(cdr(x));
        todo.push_back(car(x));
        break;
      case Type::String: {
        size_t n = string_length(x);
        const char32_t* d = string_data(x);
        uint64_t s = 0xcbf29ce484222325ull;
        for (size_t i = 0; i < n; ++i) s = (s ^ d[i]) * 0x100000001b3ull;
        h = mix(h ^ s);
        break;
      }
      case Type::Bytes: {
        auto g = as_generic(x);
        uint64_t s = 0xcbf29ce484222325ull;
        for (uint32_t i = 0; i < g->nraw; ++i) s = (s ^ g->raw()[i]) * 0x100000001b3ull;
        h = mix(h ^ s);
        break;
      }
      case Type::Vector:
      case Type::Box: {
        auto g = as_generic(x);
        h = mix(h ^ (0x5678 + g->nvals));
        for (uint32_t i = 0; i < g->nvals && i < 16; ++i) todo.push_back(g->vals[i]);
        break;
      }
      case Type::Struct: {
        Value st = struct_type_of(x);
        h = mix(h ^ st.bits());
        if (struct_type_info(st)->transparent) {
          for (size_t i = 0; i < struct_nfields(x) && i < 16; ++i) todo.push_back(struct_fields(x)[i]);
        } else {
          h = mix(h ^ x.bits());
        }
        break;
      }
      case Type::HashTable:
        h = mix(h ^ (0x9abc + hash_count(x)));
        break;
      case Type::Flonum:
      case Type::Bignum:
      case Type::Ratnum:
        h = mix(h ^ num::hash(x));
        break;
      default:
        h = mix(h ^ x.bits());
    }
  }
  return h;
}

}  // namespace ergo
