// analyzer.hpp — scopes, identifier resolution and the analysis of forms into the core tree.
#pragma once

#include <string>
#include <unordered_set>
#include <vector>

#include "front/ast.hpp"
#include "front/compiler.hpp"

namespace ergo {

// One lexical contour. Bindings map identifiers (compared with eq?) to a
// variable or, for let-syntax and internal define-syntax, to a macro.
struct Binding {
  Value id;
  Var* var = nullptr;
  Value macro;  // a Macro object, or empty
};

struct Scope {
  Scope* parent = nullptr;
  LambdaNode* lambda = nullptr;  // whose frame holds the variables
  std::vector<Binding> bindings;

  Binding* find_here(Value id) {
    for (auto it = bindings.rbegin(); it != bindings.rend(); ++it)
      if (it->id == id) return &*it;
    return nullptr;
  }
};

struct Resolution {
  enum Kind { Local, Global, LocalMacro, GlobalMacro, Special } kind;
  Var* var = nullptr;
  Value cell;        // Global, GlobalMacro
  Value macro;       // LocalMacro, GlobalMacro
  SpecialFormFn special = nullptr;
  Value symbol;      // the symbol for Global/Special
};

class Analyzer {
 public:
  Analyzer(Interp& I, Compiler& C);

  // The top-level form as the body of a lambda of no parameters.
  LambdaNode* analyze_toplevel(Value form);

  Node* analyze(Value form, Scope* s);
  // A body with internal definitions (letrec* semantics).
  Node* analyze_body(Value forms, Scope* s, Value whole);
  // A sequence of expressions (begin).
  Node* analyze_seq(Value forms, Scope* s, Value whole);
  // (lambda formals body ...). self: the letrec variable bound to it, if any.
  LambdaNode* analyze_lambda(Value formals, Value body, Scope* s, Value name, Value whole, Var* self = nullptr);

  // The parts of (define id expr), (define (id . formals) body ...+) or a
  // curried (define ((id . a) . b) body ...+) (whose inner levels become
  // lambdas in the body), checked with Racket's messages.
  struct DefineParts {
    Value id;
    bool procedure = false;
    Value formals, body;  // procedure
    Value expr;           // otherwise
  };
  DefineParts define_parts(Value form);
  // An identifier that always means the top-level binding of name.
  Value toplevel_keyword(const char* name);

  Resolution resolve(Value id, Scope* s);
  // Does identifier id, in scope s, mean the top-level keyword sym (else, =>)?
  bool refers_to(Value id, Scope* s, Value sym);
  // Expand the macro use at the head of form, if any; sets *expanded. Each
  // expansion is a safe point (Ctrl-C, the step budget) and deepens
  // expansion_depth, bounded by Interp::limits.macro_expansion_depth.
  Value expand_head(Value form, Scope* s, bool* expanded);
  // The syntax error for a use expanded more deeply than the limit allows.
  // It names the macro and where it was used, but does not print the
  // expansion, which may be exponentially large as a tree.
  [[noreturn]] void expansion_too_deep(Value form);
  // The syntax error for code nested so deeply that analyzing it would
  // overflow the C++ stack (Interp::native_stack_low).
  [[noreturn]] void too_deeply_nested(Value form);

  // Constant node (the value is rooted for the compilation).
  Node* constant(Value v, Value where = Value());
  Node* call(Node* fn, std::vector<Node*> args, Value where);
  Node* call_global(std::string_view name, std::vector<Node*> args, Value where);
  Node* primitive_call(std::string_view name, std::vector<Node*> args, Value where);
  Node* void_node() { return constant(kVoid); }
  Node* local_ref(Var* v, Scope* s);
  Var* new_var(Value name, Scope* s);
  Scope* new_scope(Scope* parent, LambdaNode* lambda = nullptr);
  // A local macro's definition scope as the environment of the Aliases its
  // expansions insert (a fixnum; see syntax_rules.hpp), and back. Scopes
  // live as long as the compilation, which is as long as such Aliases are
  // resolved; a token from elsewhere resolves to null.
  static Value scope_token(Scope* s) { return Value::fixnum(int64_t(reinterpret_cast<uintptr_t>(s))); }
  Scope* scope_of_token(Value token) const;

  // "[loc: ]name: what[\n  at: <at>]\n  in: <form>", name being the form's head.
  [[noreturn]] void bad_syntax(Value form, const std::string& what = "bad syntax", Value at = Value());
  Value root(Value v) {
    roots_.push_back(v);
    return v;
  }
  // (list) helpers on data
  Value list_ref(Value lst, size_t i);
  size_t list_length(Value lst, Value form);  // proper list or bad syntax
  static long proper_list_length(Value lst);  // -1 when improper
  Value gensym(const char* base);

  Interp& I;
  Compiler& C;
  AstArena arena;
  LambdaNode* current_lambda = nullptr;
  // The form being analyzed as a top-level form (a definition is allowed
  // there): the compiled form, its expansion, a form of a top-level begin.
  Value toplevel_form;

 private:
  Node* analyze_application(Value form, Scope* s);
  Node* array_ref_by_indices(CallNode* n);
  // Macro expansions on the way from the top-level form to the form being
  // analyzed (restored as analyze returns). A chain of expansions at one
  // place counts each step.
  size_t expansion_depth_ = 0;
  RootedValues roots_;
  std::vector<std::unique_ptr<Scope>> scopes_;
  std::unordered_set<const Scope*> known_scopes_;
};

// Registers the core special forms (quote, lambda, define, if, let...).
void register_core_forms(Compiler& C);

// (define-values formals e) with formals made a proper list of identifiers
// (forms.cpp): R7RS allows (a b . c) and c.
Value proper_define_values(Analyzer& A, Value form);

}  // namespace ergo
