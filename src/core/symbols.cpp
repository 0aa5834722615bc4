// symbols.cpp — symbol and keyword interning.
#include "core/symbols.hpp"

namespace ergo {

namespace {
uint64_t hash_bytes(std::string_view s) {
  uint64_t h = 1469598103934665603ull;  // FNV-1a
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}
}  // namespace

Value SymbolTable::make_symbol(std::string_view name) {
  Generic* g = heap_.make_generic(Type::Symbol, 2, uint32_t(8 + name.size()));
  g->vals[1] = kFalse;
  uint64_t h = hash_bytes(name);
  std::memcpy(g->raw(), &h, 8);
  std::memcpy(g->raw() + 8, name.data(), name.size());
  return Value::object(g);
}

Value SymbolTable::intern(std::string_view name) {
  auto it = symbols_.find(std::string(name));
  if (it != symbols_.end()) return it->second;
  Value s = make_symbol(name);
  symbols_.emplace(std::string(name), s);
  return s;
}

Value SymbolTable::uninterned(std::string_view name) { return make_symbol(name); }

Value SymbolTable::keyword(std::string_view name) {
  auto it = keywords_.find(std::string(name));
  if (it != keywords_.end()) return it->second;
  Generic* g = heap_.make_generic(Type::Keyword, 0, uint32_t(name.size()));
  std::memcpy(g->raw(), name.data(), name.size());
  Value k = Value::object(g);
  keywords_.emplace(std::string(name), k);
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

void SymbolTable::scan_roots(Heap& heap) {
  for (auto& [name, v] : symbols_) heap.mark_value(v);
  for (auto& [name, v] : keywords_) heap.mark_value(v);
}

}  // namespace ergo
