// forms.cpp — the core special forms: quote, lambda, define, if, let family, cond, case...
#include "compile/analyzer.hpp"
#include "expand/expand_prims.hpp"
#include "expand/for_macros.hpp"
#include "expand/macro_util.hpp"
#include "expand/macros.hpp"
#include "expand/sequences.hpp"
#include "read/printer.hpp"
#include "read/reader.hpp"
#include "runtime/port.hpp"

#include <fstream>
#include <sstream>

namespace ergo {

namespace {

// A reference to the top-level meaning of a keyword that no local binding
// can capture (used by the rewrites below).
Value kw(Analyzer& A, const char* name) {
  Generic* g = A.I.heap.make_generic(Type::Alias, 2, 0);
  g->vals[0] = A.I.intern(name);
  g->vals[1] = kTrue;
  return A.root(Value::object(g));
}

Value with_loc(Value built, Value from) {
  if (is_pair(built) && is_pair(from) && from.as_object()->has(kPairHasLoc)) {
    built.as_object()->set_payload(from.as_object()->payload());
    built.as_object()->set(kPairHasLoc);
  }
  return built;
}

size_t nargs(Analyzer& A, Value form) { return A.list_length(cdr(form), form); }
Value arg(Analyzer& A, Value form, size_t i) { return A.list_ref(cdr(form), i); }

bool at_toplevel(Analyzer& A, Scope* s) { return s->parent == nullptr && A.current_lambda && !A.current_lambda->parent; }

// (quote datum)
Node* f_quote(Analyzer& A, Value form, Scope*) {
  if (nargs(A, form) != 1) A.bad_syntax(form);
  return A.constant(strip_aliases(A.I, arg(A, form, 0)));
}

// (quasiquote template) with nested levels, unquote and unquote-splicing
Node* qq(Analyzer& A, Value x, int depth, Scope* s, Value form);

bool is_tagged(Analyzer& A, Value x, Scope* s, Value sym) {
  return is_pair(x) && A.refers_to(car(x), s, sym) && is_pair(cdr(x)) && cdr(cdr(x)).is_null();
}

bool qq_constant(Analyzer& A, Value x, int depth, Scope* s) {
  // true when the template has no unquote at this depth
  if (is_pair(x)) {
    if (is_tagged(A, x, s, A.I.sym.unquote) || is_tagged(A, x, s, A.I.sym.unquote_splicing)) {
      if (depth == 1) return false;
      return qq_constant(A, car(cdr(x)), depth - 1, s);
    }
    if (is_tagged(A, x, s, A.I.sym.quasiquote)) return qq_constant(A, car(cdr(x)), depth + 1, s);
    for (; is_pair(x); x = cdr(x)) {
      if (is_tagged(A, x, s, A.I.sym.unquote)) return qq_constant(A, x, depth, s);
      if (!qq_constant(A, car(x), depth, s)) return false;
    }
    return qq_constant(A, x, depth, s);
  }
  if (is_vector(x)) {
    for (size_t i = 0; i < vector_length(x); ++i)
      if (!qq_constant(A, vector_data(x)[i], depth, s)) return false;
  }
  return true;
}

Node* qq(Analyzer& A, Value x, int depth, Scope* s, Value form) {
  Interp& I = A.I;
  if (qq_constant(A, x, depth, s)) return A.constant(strip_aliases(I, x));
  if (is_pair(x)) {
    if (is_tagged(A, x, s, I.sym.unquote)) {
      if (depth == 1) return A.analyze(car(cdr(x)), s);
      return A.primitive_call("list", {A.constant(I.sym.unquote), qq(A, car(cdr(x)), depth - 1, s, form)}, form);
    }
    if (is_tagged(A, x, s, I.sym.quasiquote)) {
      return A.primitive_call("list", {A.constant(I.sym.quasiquote), qq(A, car(cdr(x)), depth + 1, s, form)}, form);
    }
    Value head = car(x);
    if (is_tagged(A, head, s, I.sym.unquote_splicing)) {
      Node* rest = qq(A, cdr(x), depth, s, form);
      if (depth == 1) return A.primitive_call("append", {A.analyze(car(cdr(head)), s), rest}, form);
      Node* inner = A.primitive_call(
          "list", {A.constant(I.sym.unquote_splicing), qq(A, car(cdr(head)), depth - 1, s, form)}, form);
      return A.primitive_call("cons", {inner, rest}, form);
    }
    return A.primitive_call("cons", {qq(A, head, depth, s, form), qq(A, cdr(x), depth, s, form)}, form);
  }
  if (is_vector(x)) {
    Value lst = I.list_from(vector_data(x), vector_length(x));
    A.root(lst);
    return A.primitive_call("list->vector", {qq(A, lst, depth, s, form)}, form);
  }
  return A.constant(x);
}

Node* f_quasiquote(Analyzer& A, Value form, Scope* s) {
  if (nargs(A, form) != 1) A.bad_syntax(form);
  return qq(A, arg(A, form, 0), 1, s, form);
}

// (lambda formals body ...+)
Node* f_lambda(Analyzer& A, Value form, Scope* s) {
  if (!is_pair(cdr(form)) || !is_pair(cdr(cdr(form)))) A.bad_syntax(form);
  return A.analyze_lambda(arg(A, form, 0), cdr(cdr(form)), s, Value(), form);
}

// (case-lambda [formals body ...+] ...)
Node* f_case_lambda(Analyzer& A, Value form, Scope* s) {
  std::vector<Node*> clauses;
  for (Value l = cdr(form); is_pair(l); l = cdr(l)) {
    Value c = car(l);
    if (!is_pair(c) || !is_pair(cdr(c))) A.bad_syntax(form);
    clauses.push_back(A.analyze_lambda(car(c), cdr(c), s, Value(), form));
  }
  return A.primitive_call("%case-lambda", clauses, form);
}

// (define id expr) | (define (id . formals) body ...+) | curried; top level only here
Node* f_define(Analyzer& A, Value form, Scope* s) {
  if (!at_toplevel(A, s)) A.bad_syntax(form, "not allowed in an expression context");
  if (!is_pair(cdr(form))) A.bad_syntax(form);
  Value target = arg(A, form, 0);
  Value body = cdr(cdr(form));
  Interp& I = A.I;
  while (is_pair(target) && is_pair(car(target))) {
    Value lam = A.root(I.heap.cons(kw(A, "lambda"), I.heap.cons(cdr(target), body)));
    body = A.root(I.list({lam}));
    target = car(target);
  }
  if (is_pair(target)) {
    Value name = car(target);
    if (!is_identifier(name)) A.bad_syntax(form);
    Value sym = identifier_symbol(name);
    Value cell = I.symbols.global_cell(sym);
    Node* lam = A.analyze_lambda(cdr(target), body, s, sym, form);
    return A.arena.make<GlobalSetNode>(cell, lam, true);
  }
  if (!is_identifier(target)) A.bad_syntax(form);
  Value sym = identifier_symbol(target);
  Value cell = I.symbols.global_cell(sym);
  Node* val;
  if (body.is_null()) {
    val = A.constant(kUndefined);
  } else {
    if (!cdr(body).is_null()) A.bad_syntax(form, "bad syntax (multiple expressions after identifier)");
    val = A.analyze(car(body), s);
    if (val->kind == NodeKind::Lambda) {
      auto* ln = static_cast<LambdaNode*>(val);
      if (!ln->name.is_object()) ln->name = sym;
    }
  }
  return A.arena.make<GlobalSetNode>(cell, val, true);
}

// (set! id expr)
Node* f_set(Analyzer& A, Value form, Scope* s) {
  if (nargs(A, form) != 2 || !is_identifier(arg(A, form, 0))) A.bad_syntax(form);
  Value id = arg(A, form, 0);
  Resolution r = A.resolve(id, s);
  Node* val = A.analyze(arg(A, form, 1), s);
  if (r.kind == Resolution::Local) {
    r.var->assigned = true;
    return A.arena.make<LocalSetNode>(r.var, val, false);
  }
  if (r.kind == Resolution::Global) return A.arena.make<GlobalSetNode>(r.cell, val, false);
  macro_syntax_error(A.I, form, "cannot mutate syntax identifier", id);
}

// (if test then [else])
Node* f_if(Analyzer& A, Value form, Scope* s) {
  size_t n = nargs(A, form);
  if (n != 2 && n != 3) A.bad_syntax(form);
  Node* c = A.analyze(arg(A, form, 0), s);
  Node* t = A.analyze(arg(A, form, 1), s);
  Node* e = n == 3 ? A.analyze(arg(A, form, 2), s) : A.void_node();
  return A.arena.make<IfNode>(c, t, e);
}

// (begin expr ...)  (top-level begin is spliced by the evaluator)
Node* f_begin(Analyzer& A, Value form, Scope* s) {
  A.list_length(cdr(form), form);
  return A.analyze_seq(cdr(form), s, form);
}

// (begin0 expr expr ...)
Node* f_begin0(Analyzer& A, Value form, Scope* s) {
  if (nargs(A, form) < 1) A.bad_syntax(form);
  // (let ((t expr)) rest ... t) — single value only
  auto let = A.arena.make<LetNode>();
  Scope* ls = A.new_scope(s);
  let->inits.push_back(A.analyze(arg(A, form, 0), s));
  Var* t = A.new_var(A.gensym("begin0"), ls);
  let->vars.push_back(t);
  auto seq = A.arena.make<SeqNode>();
  for (Value l = cdr(cdr(form)); is_pair(l); l = cdr(l)) seq->body.push_back(A.analyze(car(l), ls));
  seq->body.push_back(A.local_ref(t, ls));
  let->body = seq;
  return let;
}

// Parse ((id init) ...) bindings.
void parse_bindings(Analyzer& A, Value form, Value bindings, std::vector<Value>* ids, std::vector<Value>* inits) {
  for (Value l = bindings; is_pair(l); l = cdr(l)) {
    Value b = car(l);
    if (is_identifier(b)) {  // Racket does not allow this, but (let (x) ...) is harmless: x = void
      ids->push_back(b);
      inits->push_back(Value());
      continue;
    }
    if (!is_pair(b) || !is_identifier(car(b)) || !is_pair(cdr(b)) || !cdr(cdr(b)).is_null()) A.bad_syntax(form);
    ids->push_back(car(b));
    inits->push_back(car(cdr(b)));
  }
}

Node* named_let(Analyzer& A, Value form, Scope* s) {
  // (let name ((v init) ...) body ...) => ((letrec ((name (lambda (v ...) body ...))) name) init ...)
  Value name = arg(A, form, 0);
  std::vector<Value> ids, inits;
  parse_bindings(A, form, arg(A, form, 1), &ids, &inits);
  Interp& I = A.I;
  Value formals = I.list_from(ids.data(), ids.size());
  A.root(formals);
  std::vector<Node*> args;
  for (Value init : inits) args.push_back(init.is_empty_slot() ? A.void_node() : A.analyze(init, s));
  auto rec = A.arena.make<LetrecNode>();
  Scope* rs = A.new_scope(s);
  Var* v = A.new_var(name, rs);
  v->letrec = true;
  rec->vars.push_back(v);
  Node* lam = A.analyze_lambda(formals, cdr(cdr(cdr(form))), rs, identifier_symbol(name), form, v);
  auto seq = A.arena.make<SeqNode>();
  seq->body.push_back(A.arena.make<LocalSetNode>(v, lam, true));
  seq->body.push_back(A.call(A.local_ref(v, rs), args, form));
  rec->body = seq;
  return rec;
}

// (let ((id init) ...) body ...+) | named let
Node* f_let(Analyzer& A, Value form, Scope* s) {
  if (!is_pair(cdr(form))) A.bad_syntax(form);
  if (is_identifier(arg(A, form, 0))) {
    if (!is_pair(cdr(cdr(form))) || !is_pair(cdr(cdr(cdr(form))))) A.bad_syntax(form);
    return named_let(A, form, s);
  }
  if (!is_pair(cdr(cdr(form)))) A.bad_syntax(form);
  std::vector<Value> ids, inits;
  parse_bindings(A, form, arg(A, form, 0), &ids, &inits);
  auto let = A.arena.make<LetNode>();
  for (Value init : inits) {
    Node* n = init.is_empty_slot() ? A.void_node() : A.analyze(init, s);
    let->inits.push_back(n);
  }
  Scope* ls = A.new_scope(s);
  for (size_t i = 0; i < ids.size(); ++i) {
    for (size_t j = 0; j < i; ++j)
      if (ids[j] == ids[i]) A.bad_syntax(form, "duplicate identifier");
    let->vars.push_back(A.new_var(ids[i], ls));
    if (let->inits[i]->kind == NodeKind::Lambda) {
      auto* ln = static_cast<LambdaNode*>(let->inits[i]);
      if (!ln->name.is_object()) ln->name = identifier_symbol(ids[i]);
    }
  }
  let->body = A.analyze_body(cdr(cdr(form)), ls, form);
  return let;
}

// (let* ((id init) ...) body ...+)
Node* f_let_star(Analyzer& A, Value form, Scope* s) {
  if (!is_pair(cdr(form)) || !is_pair(cdr(cdr(form)))) A.bad_syntax(form);
  std::vector<Value> ids, inits;
  parse_bindings(A, form, arg(A, form, 0), &ids, &inits);
  if (ids.empty()) return A.analyze_body(cdr(cdr(form)), A.new_scope(s), form);
  Scope* cur = s;
  LetNode* outer = nullptr;
  LetNode* last = nullptr;
  for (size_t i = 0; i < ids.size(); ++i) {
    auto let = A.arena.make<LetNode>();
    Node* init = inits[i].is_empty_slot() ? A.void_node() : A.analyze(inits[i], cur);
    if (init->kind == NodeKind::Lambda) {
      auto* ln = static_cast<LambdaNode*>(init);
      if (!ln->name.is_object()) ln->name = identifier_symbol(ids[i]);
    }
    let->inits.push_back(init);
    Scope* ls = A.new_scope(cur);
    let->vars.push_back(A.new_var(ids[i], ls));
    if (last) last->body = let;
    else outer = let;
    last = let;
    cur = ls;
  }
  last->body = A.analyze_body(cdr(cdr(form)), cur, form);
  return outer;
}

// (letrec ((id init) ...) body ...+) and letrec*
Node* f_letrec(Analyzer& A, Value form, Scope* s) {
  if (!is_pair(cdr(form)) || !is_pair(cdr(cdr(form)))) A.bad_syntax(form);
  std::vector<Value> ids, inits;
  parse_bindings(A, form, arg(A, form, 0), &ids, &inits);
  auto rec = A.arena.make<LetrecNode>();
  Scope* rs = A.new_scope(s);
  std::vector<Var*> vars;
  for (Value id : ids) {
    Var* v = A.new_var(id, rs);
    v->letrec = true;
    vars.push_back(v);
    rec->vars.push_back(v);
  }
  auto seq = A.arena.make<SeqNode>();
  for (size_t i = 0; i < ids.size(); ++i) {
    Value init = inits[i];
    Node* val;
    if (!init.is_empty_slot() && is_pair(init) && A.refers_to(car(init), rs, A.I.sym.lambda) &&
        is_pair(cdr(init)) && is_pair(cdr(cdr(init)))) {
      val = A.analyze_lambda(car(cdr(init)), cdr(cdr(init)), rs, identifier_symbol(ids[i]), init, vars[i]);
    } else {
      val = init.is_empty_slot() ? A.void_node() : A.analyze(init, rs);
    }
    seq->body.push_back(A.arena.make<LocalSetNode>(vars[i], val, true));
  }
  seq->body.push_back(A.analyze_body(cdr(cdr(form)), rs, form));
  rec->body = seq;
  return rec;
}

// (and e ...) / (or e ...)
Node* f_and(Analyzer& A, Value form, Scope* s) {
  size_t n = nargs(A, form);
  if (n == 0) return A.constant(kTrue);
  std::vector<Value> es;
  for (Value l = cdr(form); is_pair(l); l = cdr(l)) es.push_back(car(l));
  Node* acc = A.analyze(es.back(), s);
  for (size_t i = es.size() - 1; i-- > 0;) acc = A.arena.make<IfNode>(A.analyze(es[i], s), acc, A.constant(kFalse));
  return acc;
}

Node* f_or(Analyzer& A, Value form, Scope* s) {
  size_t n = nargs(A, form);
  if (n == 0) return A.constant(kFalse);
  std::vector<Value> es;
  for (Value l = cdr(form); is_pair(l); l = cdr(l)) es.push_back(car(l));
  Node* acc = A.analyze(es.back(), s);
  for (size_t i = es.size() - 1; i-- > 0;) {
    auto let = A.arena.make<LetNode>();
    let->inits.push_back(A.analyze(es[i], s));
    Scope* ls = A.new_scope(s);
    Var* t = A.new_var(A.gensym("or"), ls);
    let->vars.push_back(t);
    let->body = A.arena.make<IfNode>(A.local_ref(t, ls), A.local_ref(t, ls), acc);
    acc = let;
  }
  return acc;
}

// (when test body ...) / (unless test body ...)
Node* f_when(Analyzer& A, Value form, Scope* s) {
  if (nargs(A, form) < 1) A.bad_syntax(form);
  Node* c = A.analyze(arg(A, form, 0), s);
  Node* b = A.analyze_seq(cdr(cdr(form)), s, form);
  return A.arena.make<IfNode>(c, b, A.void_node());
}

Node* f_unless(Analyzer& A, Value form, Scope* s) {
  if (nargs(A, form) < 1) A.bad_syntax(form);
  Node* c = A.analyze(arg(A, form, 0), s);
  Node* b = A.analyze_seq(cdr(cdr(form)), s, form);
  return A.arena.make<IfNode>(c, A.void_node(), b);
}

// (cond [test body ...] [test => proc] [else body ...])
Node* f_cond(Analyzer& A, Value form, Scope* s) {
  std::vector<Value> clauses;
  for (Value l = cdr(form); is_pair(l); l = cdr(l)) clauses.push_back(car(l));
  Node* acc = A.void_node();
  Value else_sym = A.I.sym.else_, arrow = A.I.sym.arrow;
  for (size_t i = clauses.size(); i-- > 0;) {
    Value c = clauses[i];
    if (!is_pair(c)) A.bad_syntax(form);
    if (A.refers_to(car(c), s, else_sym)) {
      if (i != clauses.size() - 1) A.bad_syntax(form, "bad syntax (`else' clause must be last)");
      acc = A.analyze_seq(cdr(c), s, c);
      continue;
    }
    if (cdr(c).is_null()) {
      // (test): the value of test if true
      auto let = A.arena.make<LetNode>();
      let->inits.push_back(A.analyze(car(c), s));
      Scope* ls = A.new_scope(s);
      Var* t = A.new_var(A.gensym("c"), ls);
      let->vars.push_back(t);
      let->body = A.arena.make<IfNode>(A.local_ref(t, ls), A.local_ref(t, ls), acc);
      acc = let;
      continue;
    }
    if (is_pair(cdr(c)) && A.refers_to(car(cdr(c)), s, arrow)) {
      if (!is_pair(cdr(cdr(c))) || !cdr(cdr(cdr(c))).is_null()) A.bad_syntax(form);
      auto let = A.arena.make<LetNode>();
      let->inits.push_back(A.analyze(car(c), s));
      Scope* ls = A.new_scope(s);
      Var* t = A.new_var(A.gensym("c"), ls);
      let->vars.push_back(t);
      Node* f = A.analyze(car(cdr(cdr(c))), ls);
      let->body = A.arena.make<IfNode>(A.local_ref(t, ls), A.call(f, {A.local_ref(t, ls)}, c), acc);
      acc = let;
      continue;
    }
    acc = A.arena.make<IfNode>(A.analyze(car(c), s), A.analyze_seq(cdr(c), s, c), acc);
  }
  return acc;
}

// (case key [(datum ...) body ...] ... [else body ...]); equal? as in Racket
Node* f_case(Analyzer& A, Value form, Scope* s) {
  if (nargs(A, form) < 1) A.bad_syntax(form);
  auto let = A.arena.make<LetNode>();
  let->inits.push_back(A.analyze(arg(A, form, 0), s));
  Scope* ls = A.new_scope(s);
  Var* t = A.new_var(A.gensym("key"), ls);
  let->vars.push_back(t);
  std::vector<Value> clauses;
  for (Value l = cdr(cdr(form)); is_pair(l); l = cdr(l)) clauses.push_back(car(l));
  Node* acc = A.void_node();
  for (size_t i = clauses.size(); i-- > 0;) {
    Value c = clauses[i];
    if (!is_pair(c)) A.bad_syntax(form);
    Node* body;
    if (is_pair(cdr(c)) && A.refers_to(car(cdr(c)), ls, A.I.sym.arrow)) {
      body = A.call(A.analyze(car(cdr(cdr(c))), ls), {A.local_ref(t, ls)}, c);
    } else {
      body = A.analyze_seq(cdr(c), ls, c);
    }
    if (A.refers_to(car(c), ls, A.I.sym.else_)) {
      acc = body;
      continue;
    }
    Value data = strip_aliases(A.I, car(c));
    Node* test;
    size_t n = A.list_length(data, form);
    if (n == 1) {
      test = A.primitive_call("equal?", {A.local_ref(t, ls), A.constant(car(data))}, c);
    } else {
      test = A.primitive_call("member", {A.local_ref(t, ls), A.constant(data)}, c);
    }
    acc = A.arena.make<IfNode>(test, body, acc);
  }
  let->body = acc;
  return let;
}

// (do ((var init step) ...) (test expr ...) body ...)
Node* f_do(Analyzer& A, Value form, Scope* s) {
  Interp& I = A.I;
  if (nargs(A, form) < 2) A.bad_syntax(form);
  Value specs = arg(A, form, 0);
  Value test_clause = arg(A, form, 1);
  Value body = cdr(cdr(cdr(form)));
  if (!is_pair(test_clause)) A.bad_syntax(form);
  Value loop = A.gensym("do-loop");
  RootedValues bindings(I.heap), steps(I.heap);
  for (Value l = specs; is_pair(l); l = cdr(l)) {
    Value sp = car(l);
    if (!is_pair(sp) || !is_pair(cdr(sp))) A.bad_syntax(form);
    bindings.push_back(I.list({car(sp), car(cdr(sp))}));
    steps.push_back(is_pair(cdr(cdr(sp))) ? car(cdr(cdr(sp))) : car(sp));
  }
  Value recur = I.heap.cons(loop, I.list_from(steps.vec().data(), steps.size()));
  Value result = cdr(test_clause).is_null() ? I.list({kw(A, "void")}) : I.heap.cons(kw(A, "begin"), cdr(test_clause));
  Value loop_body = I.heap.cons(kw(A, "begin"), I.list_from(nullptr, 0));
  {
    RootedValues b(I.heap);
    for (Value l = body; is_pair(l); l = cdr(l)) b.push_back(car(l));
    b.push_back(recur);
    loop_body = I.heap.cons(kw(A, "begin"), I.list_from(b.vec().data(), b.size()));
  }
  Value iff = I.list({kw(A, "if"), car(test_clause), result, loop_body});
  Value named = with_loc(I.list({kw(A, "let"), loop, I.list_from(bindings.vec().data(), bindings.size()), iff}), form);
  A.root(named);
  return A.analyze(named, s);
}

// (delay e) (delay-force e) (make-promise v)
Node* f_delay(Analyzer& A, Value form, Scope* s) {
  if (nargs(A, form) != 1) A.bad_syntax(form);
  auto thunk = A.analyze_lambda(kNull, cdr(form), s, Value(), form);
  return A.primitive_call("%make-lazy-promise", {thunk}, form);
}

// (define-syntax name transformer) / (define-syntax-rule (name . pat) tmpl) /
// (define-macro (name . args) body ...) at top level
Node* f_define_syntax(Analyzer& A, Value form, Scope* s) {
  auto [name, macro] = macro_definition(A.I, A, form, s);
  Value cell = A.I.symbols.global_cell(identifier_symbol(name));
  A.I.define_global_cell(cell, macro);
  return A.void_node();
}

// (let-syntax ((name transformer) ...) body ...) and letrec-syntax: the
// transformers' templates see the scope around the form (let-syntax) or the
// new macros too (letrec-syntax).
Node* let_syntax(Analyzer& A, Value form, Scope* s, bool recursive) {
  if (nargs(A, form) < 2) A.bad_syntax(form);
  Scope* ls = A.new_scope(s);
  Value l = arg(A, form, 0);
  for (; is_pair(l); l = cdr(l)) {
    Value b = car(l);
    if (!is_pair(b) || !is_identifier(car(b)) || !is_pair(cdr(b)) || !cdr(cdr(b)).is_null()) A.bad_syntax(form);
    Value def = A.root(A.I.list({A.I.intern("define-syntax"), car(b), car(cdr(b))}));
    auto [name, macro] = macro_definition(A.I, A, def, recursive ? ls : s);
    ls->bindings.push_back(Binding{A.root(name), nullptr, A.root(macro)});
  }
  if (!l.is_null()) A.bad_syntax(form);
  return A.analyze_body(cdr(cdr(form)), ls, form);
}
Node* f_let_syntax(Analyzer& A, Value form, Scope* s) { return let_syntax(A, form, s, false); }
Node* f_letrec_syntax(Analyzer& A, Value form, Scope* s) { return let_syntax(A, form, s, true); }

// (define-values (id ...) expr) at top level
Node* f_define_values(Analyzer& A, Value form, Scope* s) {
  if (!at_toplevel(A, s)) A.bad_syntax(form, "not allowed in an expression context");
  if (nargs(A, form) != 2) A.bad_syntax(form);
  Interp& I = A.I;
  // (call-with-values (lambda () e) (lambda (t ...) (define-global id t) ...))
  auto consumer = A.arena.make<LambdaNode>();
  consumer->parent = A.current_lambda;
  LambdaNode* saved = A.current_lambda;
  A.current_lambda = consumer;
  Scope* cs = A.new_scope(s, consumer);
  auto seq = A.arena.make<SeqNode>();
  std::vector<Var*> temps;
  for (Value l = arg(A, form, 0); is_pair(l); l = cdr(l)) {
    if (!is_identifier(car(l))) A.bad_syntax(form);
    Var* t = A.new_var(A.gensym("v"), cs);
    consumer->params.push_back(t);
    consumer->defaults.push_back(nullptr);
    ++consumer->nreq;
    Value cell = I.symbols.global_cell(identifier_symbol(car(l)));
    seq->body.push_back(A.arena.make<GlobalSetNode>(cell, A.local_ref(t, cs), true));
  }
  consumer->nslots += 2;
  seq->body.push_back(A.void_node());
  consumer->body = seq;
  auto producer = A.arena.make<LambdaNode>();
  producer->parent = saved;
  producer->nslots = 2;
  A.current_lambda = producer;
  Scope* ps = A.new_scope(s, producer);
  producer->body = A.analyze(arg(A, form, 1), ps);
  A.current_lambda = saved;
  return A.primitive_call("call-with-values", {producer, consumer}, form);
}

// (let-values ([(id ...) expr] ...) body ...+), let*-values
Node* let_values(Analyzer& A, Value form, Scope* s, bool sequential) {
  Interp& I = A.I;
  if (nargs(A, form) < 2) A.bad_syntax(form);
  // Rewrite into nested call-with-values lambdas; for plain let-values the
  // expressions must not see earlier bindings, so bind temporaries first.
  Value clauses = arg(A, form, 0);
  Value body = cdr(cdr(form));
  std::vector<Value> cl;
  for (Value l = clauses; is_pair(l); l = cdr(l)) cl.push_back(car(l));
  if (cl.empty()) return A.analyze_body(body, A.new_scope(s), form);
  Value inner = I.heap.cons(kw(A, "let"), I.heap.cons(kNull, body));
  if (!sequential) {
    // (let-values ([(a b) e1] [(c) e2]) body) =>
    // (call-with-values (lambda () e1) (lambda (t1 t2) (call-with-values (lambda () e2)
    //   (lambda (t3) (let ([a t1] [b t2] [c t3]) body)))))
    RootedValues lets(I.heap);
    std::vector<Value> tempsets;
    RootedValues all(I.heap);
    for (Value c : cl) {
      if (!is_pair(c) || !is_pair(cdr(c))) A.bad_syntax(form);
      RootedValues ts(I.heap);
      for (Value l = car(c); is_pair(l); l = cdr(l)) {
        Value t = A.gensym("lv");
        ts.push_back(t);
        lets.push_back(I.list({car(l), t}));
      }
      all.push_back(I.list_from(ts.vec().data(), ts.size()));
    }
    inner = I.heap.cons(kw(A, "let"), I.heap.cons(I.list_from(lets.vec().data(), lets.size()), body));
    for (size_t i = cl.size(); i-- > 0;) {
      Value producer = I.list({kw(A, "lambda"), kNull, car(cdr(cl[i]))});
      Value consumer = I.list({kw(A, "lambda"), all[i], inner});
      inner = I.list({kw(A, "call-with-values"), producer, consumer});
    }
  } else {
    for (size_t i = cl.size(); i-- > 0;) {
      Value c = cl[i];
      if (!is_pair(c) || !is_pair(cdr(c))) A.bad_syntax(form);
      Value producer = I.list({kw(A, "lambda"), kNull, car(cdr(c))});
      Value consumer = I.list({kw(A, "lambda"), car(c), inner});
      inner = I.list({kw(A, "call-with-values"), producer, consumer});
    }
  }
  A.root(inner);
  return A.analyze(with_loc(inner, form), s);
}
Node* f_let_values(Analyzer& A, Value form, Scope* s) { return let_values(A, form, s, false); }
Node* f_let_star_values(Analyzer& A, Value form, Scope* s) { return let_values(A, form, s, true); }

// (include "file" ...): the forms of the files, read relative to the
// directory of the including file.
Node* f_include(Analyzer& A, Value form, Scope* s) {
  Interp& I = A.I;
  Value forms = I.include_forms(form);
  A.root(forms);
  Value seq = I.heap.cons(kw(A, "begin"), forms);
  return A.analyze(with_loc(seq, form), s);
}

// (#%variable-reference) and friends are not supported; (void) is a call.

}  // namespace

void register_core_forms(Compiler& C) {
  C.define_special_form("quote", f_quote);
  C.define_special_form("quasiquote", f_quasiquote);
  C.define_special_form("lambda", f_lambda);
  C.define_special_form("λ", f_lambda);
  C.define_special_form("case-lambda", f_case_lambda);
  C.define_special_form("define", f_define);
  // One phase: what runs at expansion time is ordinary code.
  C.define_special_form("define-for-syntax", f_define);
  C.define_special_form("begin-for-syntax", f_begin);
  C.define_special_form("set!", f_set);
  C.define_special_form("if", f_if);
  C.define_special_form("begin", f_begin);
  C.define_special_form("begin0", f_begin0);
  C.define_special_form("let", f_let);
  C.define_special_form("let*", f_let_star);
  C.define_special_form("letrec", f_letrec);
  C.define_special_form("letrec*", f_letrec);
  C.define_special_form("and", f_and);
  C.define_special_form("or", f_or);
  C.define_special_form("when", f_when);
  C.define_special_form("unless", f_unless);
  C.define_special_form("cond", f_cond);
  C.define_special_form("case", f_case);
  C.define_special_form("do", f_do);
  C.define_special_form("delay", f_delay);
  C.define_special_form("lazy", f_delay);
  C.define_special_form("delay-force", f_delay);
  C.define_special_form("define-syntax", f_define_syntax);
  C.define_special_form("define-syntax-rule", f_define_syntax);
  C.define_special_form("define-macro", f_define_syntax);
  C.define_special_form("let-syntax", f_let_syntax);
  C.define_special_form("letrec-syntax", f_letrec_syntax);
  C.define_special_form("define-values", f_define_values);
  C.define_special_form("let-values", f_let_values);
  C.define_special_form("let*-values", f_let_star_values);
  C.define_special_form("include", f_include);
  register_for_forms(C);
  register_sequence_primitives(C.interp());
  register_expand_primitives(C.interp());
}

}  // namespace ergo
