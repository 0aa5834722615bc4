// macro_util.hpp — building expansions in C++: hygienic references, fresh names, syntax errors.
#pragma once

#include <initializer_list>
#include <string>

#include "core/interp.hpp"

namespace ergo {

// Builds the data of a macro expansion. Every Value it creates is kept in
// its own RootedValues until the builder dies, so partial expansions held
// only in C++ heap memory stay alive. Identifiers it makes come in two
// kinds, which together give native macros hygiene:
//  * keyword(name): an Alias that always means the top-level binding of
//    name (a special form, macro or global), whatever local bindings of
//    name surround the use;
//  * fresh(base): an uninterned symbol, which no user identifier can name.
class FormBuilder {
 public:
  explicit FormBuilder(Interp& I) : I(I), kept_(I.heap) {}

  Value keep(Value v) {
    kept_.push_back(v);
    return v;
  }
  Value keyword(const char* name);
  Value fresh(const char* base);
  // The builtin procedure itself (a constant in the expansion, immune to
  // redefinition of its global name).
  Value builtin(const char* name);
  Value list(std::initializer_list<Value> items) { return keep(I.list(items)); }
  Value list_from(const Value* items, size_t n, Value tail = kNull) { return keep(I.list_from(items, n, tail)); }
  Value cons(Value a, Value d) { return keep(I.heap.cons(a, d)); }
  Value quote(Value datum) { return list({keyword("quote"), datum}); }

  Interp& I;

 private:
  RootedValues kept_;
};

// Raise Racket's syntax error for a macro use: "[loc: ]name: what", then
// "\n  at: <at>" when `at` is given, then "\n  in: <form>".
[[noreturn]] void macro_syntax_error(Interp& I, Value form, const std::string& what, Value at = Value());
// The same with the name given.
[[noreturn]] void named_syntax_error(Interp& I, std::string_view name, Value form, const std::string& what,
                                     Value at = Value());

// The number of elements of a proper list, or -1.
long proper_length(Value l);

}  // namespace ergo
