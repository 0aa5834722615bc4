// symbols.hpp — interning of symbols and keywords, and global cells.
#pragma once

#include <string>
#include <string_view>
#include <unordered_map>

#include "core/heap.hpp"

namespace ergo {

// A hash for std::string keys that also takes string_views, so that looking
// a name up builds no std::string (heterogeneous lookup, with std::equal_to<>).
struct StringViewHash {
  using is_transparent = void;
  size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
};
template <class V>
using StringMap = std::unordered_map<std::string, V, StringViewHash, std::equal_to<>>;

// Symbols and keywords are interned per Interp and never collected: the
// table reports them all as roots, so C++ code may keep Symbol pointers in
// its own maps (the compiler's special-form table does). They are kept in an
// append-only root list, so a minor collection only scans the symbols made
// since the previous one (every later write into a symbol goes through the
// write barrier).
class SymbolTable {
 public:
  explicit SymbolTable(Heap& heap) : heap_(heap), roots_(heap) { symbols_.reserve(4096); }

  Value intern(std::string_view name);
  Value keyword(std::string_view name);
  // A fresh uninterned symbol (gensym).
  Value uninterned(std::string_view name);
  // The global variable cell of a symbol, created on first use. A new cell
  // holds kUndefined.
  Value global_cell(Value symbol);


 private:
  Value make_symbol(std::string_view name);
  Heap& heap_;
  AppendOnlyRoots roots_;  // every interned symbol and keyword
  StringMap<Value> symbols_;
  StringMap<Value> keywords_;
};

}  // namespace ergo
