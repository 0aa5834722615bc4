// symbols.cpp — symbol and keyword interning.
#include "core/symbols.hpp"

namespace ergo {

namespace {
// The hash of a symbol's name, over its code points: the function Racket CS
// uses for symbols, so that hash tables keyed by symbols iterate in Racket's
// order (see runtime/hash.hpp). Masked to 60 bits.
uint64_t symbol_name_hash(std::string_view s) {
  size_t n = 0;
  for (unsigned char c : s) n += (c & 0xc0) != 0x80;  // code points
  uint64_t h = uint64_t(n) + 401887359;
  for (size_t i = 0; i < s.size();) {
    unsigned char c = static_cast<unsigned char>(s[i]);
    int len = c < 0x80 ? 1 : c < 0xe0 ? 2 : c < 0xf0 ? 3 : 4;
    uint32_t cp = len == 1 ? c : len == 2 ? (c & 0x1f) : len == 3 ? (c & 0x0f) : (c & 0x07);
    for (int k = 1; k < len && i + k < s.size(); ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3f);
    i += size_t(len);
    h += cp;
    h += h << 10;
    h ^= h >> 6;
  }
  return h & ((uint64_t(1) << 60) - 1);
}
}  // namespace

Value SymbolTable::make_symbol(std::string_view name) {
  Generic* g = heap_.make_generic(Type::Symbol, 1, uint32_t(8 + name.size()));
  uint64_t h = symbol_name_hash(name);
  std::memcpy(g->raw(), &h, 8);
  std::memcpy(g->raw() + 8, name.data(), name.size());
  return Value::object(g);
}

Value SymbolTable::intern(std::string_view name) {
  auto it = symbols_.find(name);
  if (it != symbols_.end()) return it->second;
  Value s = make_symbol(name);
  symbols_.emplace(std::string(name), s);
  roots_.push_back(s);
  return s;
}

Value SymbolTable::uninterned(std::string_view name) { return make_symbol(name); }

Value SymbolTable::keyword(std::string_view name) {
  auto it = keywords_.find(name);
  if (it != keywords_.end()) return it->second;
  Generic* g = heap_.make_generic(Type::Keyword, 0, uint32_t(name.size()));
  std::memcpy(g->raw(), name.data(), name.size());
  Value k = Value::object(g);
  keywords_.emplace(std::string(name), k);
  roots_.push_back(k);
  return k;
}

Value SymbolTable::global_cell(Value symbol) {
  Generic* s = as_generic(symbol);
  if (s->vals[0].is_object()) return s->vals[0];
  Generic* c = heap_.make_generic(Type::Cell, 2, 0);
  c->vals[0] = kUndefined;
  c->vals[1] = symbol;
  heap_.store(s, &s->vals[0], Value::object(c));
  return Value::object(c);
}

}  // namespace ergo
