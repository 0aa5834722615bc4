// macro_util.hpp — building expansions in C++: hygienic references, fresh names, syntax errors.
#pragma once

#include <initializer_list>
#include <string>
#include <vector>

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
  // use: the macro use being expanded, whose source location located()
  // copies onto the forms it builds.
  explicit FormBuilder(Interp& I, Value use = Value()) : I(I), use_(use), kept_(I.heap) {}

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

  // --- shorthands used by the ERGO forms ---
  Value kw(const char* name) { return keyword(name); }
  Value sym(const char* name) { return I.intern(name); }
  Value list_from(const std::vector<Value>& xs, Value tail = kNull) { return list_from(xs.data(), xs.size(), tail); }
  // (lambda formals body ...) from a list of body forms
  Value lambda(Value formals, Value body_list) { return cons(keyword("lambda"), cons(formals, body_list)); }
  Value thunk(Value expr) { return list({keyword("lambda"), kNull, expr}); }
  Value thunk_body(Value body_list) { return lambda(kNull, body_list); }
  Value str(const std::string& s) { return keep(I.make_string(s)); }
  // Give a built form the source location of the macro use.
  Value located(Value form) { return located_like(form, use_); }
  // Give a built form the source location of src (a pair read from a file),
  // or else that of the macro use.
  Value located_like(Value form, Value src) {
    if (!is_pair(src) || !src.as_object()->has(kPairHasLoc)) src = use_;
    if (is_pair(form) && is_pair(src) && src.as_object()->has(kPairHasLoc)) {
      form.as_object()->set_payload(src.as_object()->payload());
      form.as_object()->set(kPairHasLoc);
    }
    return form;
  }

  Interp& I;

 private:
  Value use_;
  RootedValues kept_;
};

// The elements of a proper list (a syntax error naming form otherwise). The
// elements stay reachable through lst, which the caller holds.
std::vector<Value> list_elements(Interp& I, Value lst, Value form);

// Raise Racket's syntax error for a macro use: "[loc: ]name: what", then
// "\n  at: <at>" when `at` is given, then "\n  in: <form>".
[[noreturn]] void macro_syntax_error(Interp& I, Value form, const std::string& what, Value at = Value());
// The same with the name given.
[[noreturn]] void named_syntax_error(Interp& I, std::string_view name, Value form, const std::string& what,
                                     Value at = Value());

// The number of elements of a proper list, or -1.
long proper_length(Value l);

}  // namespace ergo
