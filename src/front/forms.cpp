// forms.cpp — the core special forms: quote, lambda, define, if, let family, cond, case...
#include "front/analyzer.hpp"
#include "front/macro_util.hpp"
#include "front/eval.hpp"
#include "front/macros.hpp"
#include "print/printer.hpp"
#include "read/reader.hpp"
#include "data/port.hpp"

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

// Is form a top-level form (not inside an expression)?
bool at_toplevel(Analyzer& A, Value form, Scope* s) {
  return form == A.toplevel_form && s->parent == nullptr && A.current_lambda && !A.current_lambda->parent;
}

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
      if (is_tagged(A, x, s, A.I.sym.unquote) || is_tagged(A, x, s, A.I.sym.unquote_splicing))
        return qq_constant(A, x, depth, s);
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
  if (is_pair(x) && depth == 1)
    for (Value sym : {I.sym.unquote, I.sym.unquote_splicing})
      if (A.refers_to(car(x), s, sym) && !is_tagged(A, x, s, sym))
        named_syntax_error(I, std::string(symbol_name(sym)), form, "expects exactly one expression", x);
  if (qq_constant(A, x, depth, s)) return A.constant(strip_aliases(I, x));
  if (is_pair(x)) {
    if (is_tagged(A, x, s, I.sym.unquote)) {
      if (depth == 1) return A.analyze(car(cdr(x)), s);
      return A.primitive_call("list", {A.constant(I.sym.unquote), qq(A, car(cdr(x)), depth - 1, s, form)}, form);
    }
    if (is_tagged(A, x, s, I.sym.quasiquote)) {
      return A.primitive_call("list", {A.constant(I.sym.quasiquote), qq(A, car(cdr(x)), depth + 1, s, form)}, form);
    }
    if (depth == 1 && is_tagged(A, x, s, I.sym.unquote_splicing))
      named_syntax_error(I, "unquote-splicing", form, "invalid context within quasiquote", x);
    Value head = car(x);
    if (is_tagged(A, head, s, I.sym.unquote_splicing)) {
      // ,@e last in a list is the list's tail itself, as in Racket: `(1 ,@e) is (cons 1 e)
      if (depth == 1 && cdr(x).is_null()) return A.analyze(car(cdr(head)), s);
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

// unquote and unquote-splicing outside a quasiquote
Node* f_unquote(Analyzer& A, Value form, Scope*) { A.bad_syntax(form, "not in quasiquote"); }

// (lambda formals body ...+)
Node* f_lambda(Analyzer& A, Value form, Scope* s) {
  if (!is_pair(cdr(form)) || !is_pair(cdr(cdr(form)))) A.bad_syntax(form);
  return A.analyze_lambda(arg(A, form, 0), cdr(cdr(form)), s, Value(), form);
}

// (%named-lambda name formals body ...+): a lambda whose procedure is named
// by the symbol name (native macros name the procedures they make); #f
// names it as lambda does.
Node* f_named_lambda(Analyzer& A, Value form, Scope* s) {
  if (!is_pair(cdr(form)) || !is_pair(cdr(cdr(form))) || !is_pair(cdr(cdr(cdr(form))))) A.bad_syntax(form);
  Value name = arg(A, form, 0);
  return A.analyze_lambda(arg(A, form, 1), cdr(cdr(cdr(form))), s, is_symbol(name) ? name : Value(), form);
}

// (case-lambda [formals body ...+] ...): plain formals only, as in Racket
Node* f_case_lambda(Analyzer& A, Value form, Scope* s) {
  std::vector<Node*> clauses;
  Value l = cdr(form);
  for (; is_pair(l); l = cdr(l)) {
    Value c = car(l);
    if (!is_pair(c) || !is_pair(cdr(c)) || Analyzer::proper_list_length(c) < 0) A.bad_syntax(form);
    Value f = car(c);
    for (; is_pair(f); f = cdr(f))
      if (!is_identifier(car(f))) A.bad_syntax(form, "not an identifier", car(f));
    if (!f.is_null() && !is_identifier(f)) A.bad_syntax(form, "not an identifier", f);
    clauses.push_back(A.analyze_lambda(car(c), cdr(c), s, Value(), form));
  }
  if (!l.is_null()) A.bad_syntax(form);
  return A.primitive_call("%case-lambda", clauses, form);
}

// (define id expr) | (define (id . formals) body ...+) | curried; top level only here
Node* f_define(Analyzer& A, Value form, Scope* s) {
  if (!at_toplevel(A, form, s)) A.bad_syntax(form, "not allowed in an expression context");
  Analyzer::DefineParts d = A.define_parts(form);
  Interp& I = A.I;
  Value sym = identifier_symbol(d.id);
  Value cell = I.symbols.global_cell(sym);
  if (d.procedure) return A.arena.make<GlobalSetNode>(cell, A.analyze_lambda(d.formals, d.body, s, sym, form), true);
  Node* val = A.analyze(d.expr, s);
  if (val->kind == NodeKind::Lambda) {
    auto* ln = static_cast<LambdaNode*>(val);
    if (!ln->name.is_object()) ln->name = sym;
  }
  return A.arena.make<GlobalSetNode>(cell, val, true);
}

// (set! id expr)
Node* f_set(Analyzer& A, Value form, Scope* s) {
  if (nargs(A, form) != 2) A.bad_syntax(form);
  Value id = arg(A, form, 0);
  if (!is_identifier(id)) A.bad_syntax(form, "not an identifier", id);
  Resolution r = A.resolve(id, s);
  if (r.kind != Resolution::Local && r.kind != Resolution::Global)
    A.bad_syntax(form, "cannot mutate syntax identifier", id);
  Node* val = A.analyze(arg(A, form, 1), s);
  if (r.kind == Resolution::Local) {
    r.var->assigned = true;
    return A.arena.make<LocalSetNode>(r.var, val, false);
  }
  return A.arena.make<GlobalSetNode>(r.cell, val, false);
}

// (if test then [else]): Racket requires the else branch, R7RS does not;
// a missing one gives void.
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
  size_t n = A.list_length(cdr(form), form);
  if (!at_toplevel(A, form, s)) {
    if (n == 0) A.bad_syntax(form);
    return A.analyze_seq(cdr(form), s, form);
  }
  // a top-level begin: each form is a top-level form
  if (n == 0) return A.void_node();
  auto seq = A.arena.make<SeqNode>();
  seq->loc = Compiler::location_of(form);
  for (Value l = cdr(form); is_pair(l); l = cdr(l)) {
    A.toplevel_form = car(l);
    seq->body.push_back(A.analyze(car(l), s));
  }
  A.toplevel_form = form;
  return n == 1 ? seq->body[0] : seq;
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

// Parse ((id init) ...) bindings, Racket's way.
void parse_bindings(Analyzer& A, Value form, Value bindings, std::vector<Value>* ids, std::vector<Value>* inits,
                    bool distinct) {
  Value l = bindings;
  for (; is_pair(l); l = cdr(l)) {
    Value b = car(l);
    if (!is_pair(b) || !is_pair(cdr(b)) || !cdr(cdr(b)).is_null())
      A.bad_syntax(form, "bad syntax (not an identifier and expression for a binding)", b);
    if (!is_identifier(car(b))) A.bad_syntax(form, "bad syntax (not an identifier)", car(b));
    if (distinct)
      for (Value id : *ids)
        if (id == car(b)) A.bad_syntax(form, "duplicate identifier", car(b));
    ids->push_back(car(b));
    inits->push_back(car(cdr(b)));
  }
  if (!l.is_null()) A.bad_syntax(form, "bad syntax (not a sequence of identifier--expression bindings)", bindings);
}

// The name a lambda gets from the variable it is bound to.
void name_lambda(Node* n, Value id) {
  if (n->kind != NodeKind::Lambda) return;
  auto* ln = static_cast<LambdaNode*>(n);
  if (!ln->name.is_object()) ln->name = identifier_symbol(id);
}

// (let name ((v init) ...) body ...) is ((letrec ((name (lambda (v ...) body ...))) name) init ...)
Node* named_let(Analyzer& A, Value form, Scope* s) {
  Value name = arg(A, form, 0);
  Value rest = cdr(cdr(form));
  if (!is_pair(rest)) A.bad_syntax(form, "bad syntax (missing binding pairs or body)");
  if (!is_pair(cdr(rest))) A.bad_syntax(form, "bad syntax (missing body)");
  std::vector<Value> ids, inits;
  parse_bindings(A, form, car(rest), &ids, &inits, true);
  Interp& I = A.I;
  Value formals = A.root(I.list_from(ids.data(), ids.size()));
  std::vector<Node*> args;
  for (Value init : inits) args.push_back(A.analyze(init, s));
  auto rec = A.arena.make<LetrecNode>();
  Scope* rs = A.new_scope(s);
  Var* v = A.new_var(name, rs);
  v->letrec = true;
  rec->vars.push_back(v);
  Node* lam = A.analyze_lambda(formals, cdr(rest), rs, identifier_symbol(name), form, v);
  auto seq = A.arena.make<SeqNode>();
  seq->body.push_back(A.arena.make<LocalSetNode>(v, lam, true));
  seq->body.push_back(A.call(A.local_ref(v, rs), args, form));
  rec->body = seq;
  return rec;
}

// (let ((id init) ...) body ...+) | named let
Node* f_let(Analyzer& A, Value form, Scope* s) {
  if (Analyzer::proper_list_length(form) < 0) A.bad_syntax(form);
  if (!is_pair(cdr(form))) A.bad_syntax(form, "bad syntax (missing name or binding pairs)");
  if (is_identifier(arg(A, form, 0))) return named_let(A, form, s);
  if (!is_pair(cdr(cdr(form)))) A.bad_syntax(form, "bad syntax (missing binding pairs or body)");
  std::vector<Value> ids, inits;
  parse_bindings(A, form, arg(A, form, 0), &ids, &inits, true);
  auto let = A.arena.make<LetNode>();
  for (Value init : inits) let->inits.push_back(A.analyze(init, s));
  Scope* ls = A.new_scope(s);
  for (size_t i = 0; i < ids.size(); ++i) {
    let->vars.push_back(A.new_var(ids[i], ls));
    name_lambda(let->inits[i], ids[i]);
  }
  let->body = A.analyze_body(cdr(cdr(form)), ls, form);
  return let;
}

// (let* ((id init) ...) body ...+)
Node* f_let_star(Analyzer& A, Value form, Scope* s) {
  if (Analyzer::proper_list_length(form) < 0) A.bad_syntax(form);
  if (!is_pair(cdr(form))) A.bad_syntax(form, "bad syntax (missing binding pairs)");
  if (!is_pair(cdr(cdr(form)))) A.bad_syntax(form, "bad syntax (missing body)");
  std::vector<Value> ids, inits;
  parse_bindings(A, form, arg(A, form, 0), &ids, &inits, false);
  if (ids.empty()) return A.analyze_body(cdr(cdr(form)), A.new_scope(s), form);
  Scope* cur = s;
  LetNode* outer = nullptr;
  LetNode* last = nullptr;
  for (size_t i = 0; i < ids.size(); ++i) {
    auto let = A.arena.make<LetNode>();
    Node* init = A.analyze(inits[i], cur);
    name_lambda(init, ids[i]);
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
  if (Analyzer::proper_list_length(form) < 0) A.bad_syntax(form);
  if (!is_pair(cdr(form))) A.bad_syntax(form, "bad syntax (missing binding pairs)");
  if (!is_pair(cdr(cdr(form)))) A.bad_syntax(form, "bad syntax (missing body)");
  std::vector<Value> ids, inits;
  parse_bindings(A, form, arg(A, form, 0), &ids, &inits, true);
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
    if (is_pair(init) && A.refers_to(car(init), rs, A.I.sym.lambda) && is_pair(cdr(init)) && is_pair(cdr(cdr(init)))) {
      val = A.analyze_lambda(car(cdr(init)), cdr(cdr(init)), rs, identifier_symbol(ids[i]), init, vars[i]);
    } else {
      val = A.analyze(init, rs);
      name_lambda(val, ids[i]);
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

// (when test body ...+) / (unless test body ...+). As in Racket, the bodies of
// when, unless and the clauses of cond and case are internal-definition contexts.
Node* f_when(Analyzer& A, Value form, Scope* s) {
  if (nargs(A, form) < 2) A.bad_syntax(form);
  Node* c = A.analyze(arg(A, form, 0), s);
  Node* b = A.analyze_body(cdr(cdr(form)), A.new_scope(s), form);
  return A.arena.make<IfNode>(c, b, A.void_node());
}

Node* f_unless(Analyzer& A, Value form, Scope* s) {
  if (nargs(A, form) < 2) A.bad_syntax(form);
  Node* c = A.analyze(arg(A, form, 0), s);
  Node* b = A.analyze_body(cdr(cdr(form)), A.new_scope(s), form);
  return A.arena.make<IfNode>(c, A.void_node(), b);
}

// (cond [test body ...] [test => proc] [else body ...])
Node* f_cond(Analyzer& A, Value form, Scope* s) {
  std::vector<Value> clauses;
  A.list_length(cdr(form), form);
  for (Value l = cdr(form); is_pair(l); l = cdr(l)) clauses.push_back(car(l));
  Node* acc = A.void_node();
  Value else_sym = A.I.sym.else_, arrow = A.I.sym.arrow;
  for (size_t i = clauses.size(); i-- > 0;) {
    Value c = clauses[i];
    if (!is_pair(c) || Analyzer::proper_list_length(c) < 0)
      A.bad_syntax(form, "bad syntax (clause is not a test-value pair)", c);
    if (A.refers_to(car(c), s, else_sym)) {
      if (i != clauses.size() - 1) A.bad_syntax(form, "bad syntax (`else' clause must be last)", c);
      if (cdr(c).is_null()) A.bad_syntax(form, "missing expressions in `else' clause", c);
      acc = A.analyze_body(cdr(c), A.new_scope(s), c);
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
      if (!is_pair(cdr(cdr(c))) || !cdr(cdr(cdr(c))).is_null())
        A.bad_syntax(form, "bad syntax (bad clause form with =>)", c);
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
    acc = A.arena.make<IfNode>(A.analyze(car(c), s), A.analyze_body(cdr(c), A.new_scope(s), c), acc);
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
  const char* not_datums = "bad syntax (not a datum sequence)";
  for (size_t i = clauses.size(); i-- > 0;) {
    Value c = clauses[i];
    if (!is_pair(c)) A.bad_syntax(form, not_datums, c);
    if (Analyzer::proper_list_length(c) < 0) A.bad_syntax(form, "bad syntax (illegal use of `.' in clause)", c);
    bool is_else = A.refers_to(car(c), ls, A.I.sym.else_);
    if (is_else && i != clauses.size() - 1) A.bad_syntax(form, not_datums, car(c));
    if (!is_else && Analyzer::proper_list_length(car(c)) < 0) A.bad_syntax(form, not_datums, car(c));
    if (cdr(c).is_null())
      A.bad_syntax(form, is_else ? "bad syntax (missing expression after else)"
                                 : "bad syntax (missing expression after datum sequence)", c);
    Node* body;
    if (is_pair(cdr(c)) && A.refers_to(car(cdr(c)), ls, A.I.sym.arrow)) {
      body = A.call(A.analyze(car(cdr(cdr(c))), ls), {A.local_ref(t, ls)}, c);
    } else {
      body = A.analyze_body(cdr(c), A.new_scope(ls), c);
    }
    if (is_else) {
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
  if (!is_pair(test_clause) || Analyzer::proper_list_length(test_clause) < 0) A.bad_syntax(form);
  Value loop = A.gensym("do-loop");
  RootedValues bindings(I.heap), steps(I.heap);
  if (Analyzer::proper_list_length(specs) < 0) A.bad_syntax(form);
  for (Value l = specs; is_pair(l); l = cdr(l)) {
    Value sp = car(l);
    long n = Analyzer::proper_list_length(sp);
    if (n < 2) A.bad_syntax(form);
    if (n > 3 || !is_identifier(car(sp))) A.bad_syntax(form, "bad variable syntax");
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

// (delay body ...+), (lazy body ...+), (delay-force e): a promise of the body
Node* f_delay(Analyzer& A, Value form, Scope* s) {
  if (nargs(A, form) < 1) A.bad_syntax(form);
  auto thunk = A.analyze_lambda(kNull, cdr(form), s, Value(), form);
  return A.primitive_call("%make-lazy-promise", {thunk}, form);
}

// (define-syntax name transformer) / (define-syntax-rule (name . pat) tmpl) /
// (define-macro (name . args) body ...) at top level
Node* f_define_syntax(Analyzer& A, Value form, Scope* s) {
  if (!at_toplevel(A, form, s)) A.bad_syntax(form, "not allowed in an expression context");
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

// The identifiers of a define-values / let-values clause: formals as R7RS
// has them, (id ...), (id ... . rest) or rest, of distinct identifiers (also
// distinct from those in `seen`).
void check_value_ids(Analyzer& A, Value form, Value ids, std::vector<Value>& seen) {
  auto check = [&](Value id) {
    if (!is_identifier(id)) A.bad_syntax(form, "not an identifier", id);
    for (Value x : seen)
      if (x == id) A.bad_syntax(form, "duplicate binding name", id);
    seen.push_back(id);
  };
  Value l = ids;
  for (; is_pair(l); l = cdr(l)) check(car(l));
  if (!l.is_null()) check(l);
}

// The formals (a b . c) or c as the proper list (a b c).
Value formals_as_list(Interp& I, Value formals) {
  RootedValues ids(I.heap);
  Value l = formals;
  for (; is_pair(l); l = cdr(l)) ids.push_back(car(l));
  if (!l.is_null()) ids.push_back(l);
  return I.list_from(ids.vec().data(), ids.size());
}

// (define-values (id ...) expr) at top level
Node* f_define_values(Analyzer& A, Value form, Scope* s) {
  if (!at_toplevel(A, form, s)) A.bad_syntax(form, "not allowed in an expression context");
  if (nargs(A, form) != 2) A.bad_syntax(form);
  Interp& I = A.I;
  std::vector<Value> seen;
  check_value_ids(A, form, arg(A, form, 0), seen);
  Value proper = proper_define_values(A, form);
  if (proper != form) {
    A.toplevel_form = proper;  // still a top-level form
    return A.analyze(proper, s);
  }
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
  if (Analyzer::proper_list_length(clauses) < 0) A.bad_syntax(form);
  std::vector<Value> seen;
  for (Value l = clauses; is_pair(l); l = cdr(l)) {
    Value c = car(l);
    if (!is_pair(c) || !is_pair(cdr(c)) || !cdr(cdr(c)).is_null()) A.bad_syntax(form);
    if (sequential) seen.clear();
    check_value_ids(A, form, car(c), seen);
    cl.push_back(c);
  }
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
      Value l = car(c);
      for (; is_pair(l); l = cdr(l)) {
        Value t = A.gensym("lv");
        ts.push_back(t);
        lets.push_back(I.list({car(l), t}));
      }
      Value rest = kNull;  // the temporary of a rest identifier
      if (!l.is_null()) {
        rest = A.gensym("lv");
        lets.push_back(I.list({l, rest}));
      }
      all.push_back(I.list_from(ts.vec().data(), ts.size(), rest));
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
  Value forms = include_forms(I, form);
  A.root(forms);
  Value seq = with_loc(I.heap.cons(kw(A, "begin"), forms), form);
  if (at_toplevel(A, form, s)) A.toplevel_form = seq;  // the included forms are top-level forms
  return A.analyze(seq, s);
}

// (#%variable-reference) and friends are not supported; (void) is a call.

}  // namespace

// (define-values (a b . c) e), or with formals c: the same definition with
// a proper list of identifiers, (define-values (a b c) (call-with-values
// (lambda () e) (lambda (a b . c) (values a b c)))); other forms unchanged.
Value proper_define_values(Analyzer& A, Value form) {
  Interp& I = A.I;
  Value formals = arg(A, form, 0);
  if (Analyzer::proper_list_length(formals) >= 0) return form;
  Value ids = A.root(formals_as_list(I, formals));
  Value producer = I.list({kw(A, "lambda"), kNull, arg(A, form, 1)});
  Value consumer = I.list({kw(A, "lambda"), formals, I.heap.cons(kw(A, "values"), ids)});
  Value rewritten = I.list({car(form), ids, I.list({kw(A, "call-with-values"), producer, consumer})});
  return A.root(with_loc(rewritten, form));
}

void register_core_forms(Compiler& C) {
  C.define_special_form("quote", f_quote);
  C.define_special_form("quasiquote", f_quasiquote);
  C.define_special_form("unquote", f_unquote);
  C.define_special_form("unquote-splicing", f_unquote);
  C.define_special_form("lambda", f_lambda);
  C.define_special_form("%named-lambda", f_named_lambda);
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
}

}  // namespace ergo
