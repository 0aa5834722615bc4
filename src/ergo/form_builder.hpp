// form_builder.hpp — small helpers for native macros that build expansions as data.
#pragma once

#include <initializer_list>
#include <string>

#include "compile/compiler.hpp"
#include "core/interp.hpp"

namespace ergo {

// Builds data for macro expansions. Keywords of the core language are
// inserted as global aliases (kw), so that a user's local binding named like
// them cannot change the expansion's meaning.
class FormBuilder {
 public:
  FormBuilder(Interp& I, Value use) : I(I), use_(use), keep_(I.heap) {}

  Value kw(const char* name) {
    Generic* g = I.heap.make_generic(Type::Alias, 2, 0);
    g->vals[0] = I.intern(name);
    g->vals[1] = kTrue;
    return keep(Value::object(g));
  }
  Value sym(const char* name) { return I.intern(name); }
  Value list(std::initializer_list<Value> xs) { return keep(I.list(xs)); }
  Value list_from(const std::vector<Value>& xs, Value tail = kNull) {
    return keep(I.list_from(xs.data(), xs.size(), tail));
  }
  Value cons(Value a, Value d) { return keep(I.heap.cons(a, d)); }
  Value quote(Value v) { return list({kw("quote"), v}); }
  // (lambda formals body ...) from a list of body forms
  Value lambda(Value formals, Value body_list) { return cons(kw("lambda"), cons(formals, body_list)); }
  Value thunk(Value expr) { return list({kw("lambda"), kNull, expr}); }
  Value thunk_body(Value body_list) { return lambda(kNull, body_list); }
  Value str(const std::string& s) { return keep(I.make_string(s)); }
  // Give the built form the source location of the macro use.
  Value located(Value form) {
    if (is_pair(form) && is_pair(use_) && use_.as_object()->has(kPairHasLoc)) {
      form.as_object()->set_payload(use_.as_object()->payload());
      form.as_object()->set(kPairHasLoc);
    }
    return form;
  }
  Value keep(Value v) {
    keep_.push_back(v);
    return v;
  }

  Interp& I;

 private:
  Value use_;
  RootedValues keep_;
};

// The elements of a proper list (or a syntax error naming the form).
std::vector<Value> list_elements(Interp& I, Value lst, Value form);

}  // namespace ergo
