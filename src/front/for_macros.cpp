// for_macros.cpp — the Racket `for` family (and the book's for/append, for/only) as native macros.
//
// Every form expands into nested named-let loops, one loop per group of
// parallel sequence clauses, in continuation-passing style: the innermost
// body tail-calls the innermost loop with the new accumulator values, an
// exhausted inner loop tail-calls the loop around it, and stopping early
// (for/or, for/first, #:break) simply returns. Accumulators are loop
// arguments, so no form allocates beyond what its result needs and no
// multiple values cross loop levels.
//
// A clause whose sequence is syntactically known (in-range, in-list,
// in-naturals, in-vector, in-string, in-hash..., a literal count, list,
// vector or string) iterates directly. Any other expression is dispatched
// at run time (sequences.hpp): when the rest of the code is small, the loop
// is built twice, over a list and over an indexed sequence (counts inline),
// and the kind chooses one at each entry; otherwise a single loop takes list
// elements inline and steps through other sequences with %for-step.
//
// Hygiene: names the expansion introduces are fresh uninterned symbols;
// references to core forms and primitives are top-level aliases or the
// builtin procedures themselves (FormBuilder).
#include "front/for_macros.hpp"

#include <vector>

#include "front/compiler.hpp"
#include "front/macro_util.hpp"
#include "data/numbers.hpp"

namespace ergo {

namespace {

enum class ForKind {
  For, List, Vector, Sum, Product, And, Or, First, Last, Fold, Foldr, Lists, Hash, HashEq, HashEqv, Append, Only
};

// One item of the clause list. The Values are parts of the macro use, or
// kept by the FormBuilder.
struct Clause {
  enum Kind { Bind, When, Unless, Break, Final, Do } kind;
  Value ids;   // Bind: the list of identifiers
  Value expr;  // Bind: the sequence; guards: the expression; Do: the list of forms
};

class ForExpander {
 public:
  ForExpander(Interp& I, Value form, ForKind kind, bool star)
      : I(I), B(I), form(form), kind(kind), star(star), acc_ids(I.heap), acc_inits(I.heap), level_loops(I.heap),
        level_nexts(I.heap), finals(I.heap) {}

  Value expand();

 private:
  // --- parsing -------------------------------------------------------------
  [[noreturn]] void fail(const std::string& what, Value at = Value()) { macro_syntax_error(I, form, what, at); }
  Value parse_options(Value rest);
  Value parse_accumulators(Value rest);
  Value parse_lists_ids(Value rest);
  void parse_clauses(Value clauses);
  void check_body(Value body);

  // --- generation ------------------------------------------------------------
  Value K(const char* name) { return B.keyword(name); }
  Value L(std::initializer_list<Value> xs) { return B.list(xs); }
  Value acc_list() { return B.list_from(acc_ids.vec().data(), acc_ids.size()); }
  std::vector<Value> accs() { return std::vector<Value>(acc_ids.vec().begin(), acc_ids.vec().end()); }
  Value finish(const std::vector<Value>& exprs);
  Value continue_with(const std::vector<Value>& exprs);
  Value gen(size_t i);
  Value gen_group(size_t from, size_t to);
  bool small_rest(size_t from);
  Value gen_body(Value forms);  // the body forms from `forms` on
  Value handle(Value body);
  Value post(Value loop);
  Value bind_accs(Value inner);
  Value expand_foldr(Value clauses, Value body);

  // The code of one group of parallel clauses, accumulated clause by clause.
  struct Group {
    explicit Group(Heap& h) : setup(h), params(h), pre(h), tests(h), elems(h), nexts(h) {}
    bool allow_split = false;  // may one generic clause get a loop per kind?
    Value split_seq, split_id;  // that clause: its normalised sequence and identifier
    RootedValues setup;   // (var expr), evaluated once per entry, in order
    RootedValues params;  // (pos init), loop variables besides the accumulators
    RootedValues pre;     // (var expr), bound at each step before the tests
    RootedValues tests;   // all must hold to take an element
    RootedValues elems;   // (id expr), bound in order for each element
    RootedValues nexts;   // the next value of each param
  };
  void emit_clause(const Clause& c, Group& g);
  bool names_builtin(Value id);
  Value build_loop(Group& g, size_t to, bool was_bound);
  void emit_generic(Value id, Value expr, Group& g);
  void emit_rows(Value ids, Value expr, Group& g);
  void emit_range(Value id, Value start, Value end, Value step, bool checked, Group& g);
  void emit_list(Value id, Value init, Group& g);
  void emit_indexed(Value id, Value expr, bool vector, bool checked, Group& g);
  void emit_hash(Value ids, Value expr, int mode, const char* who, Group& g);
  Value bind_or_literal(Value expr, Group& g, const char* base);

  Interp& I;
  FormBuilder B;
  Value form;
  ForKind kind;
  bool star;
  std::vector<Clause> clauses;
  RootedValues acc_ids, acc_inits;
  Value result_expr;            // for/fold, for/lists: the #:result expression
  Value user_list_ids;          // for/lists: the user's identifiers
  Value vector_length_expr;     // for/vector #:length
  Value vector_fill_expr;       // for/vector #:fill
  Value vec_var, vec_len_var;   // for/vector #:length: the vector and its length
  Value only_id;                // for/only: the identifier whose values are kept
  Value body;                   // the body forms (with #:break / #:final among them)
  bool accs_bound = false;
  RootedValues level_loops, level_nexts;  // enclosing loops, innermost last
  RootedValues finals;                    // #:final flags in scope
};

// --- parsing ---------------------------------------------------------------------

bool is_kw(Interp&, Value v, const char* name) { return is_keyword(v) && keyword_name(v) == name; }

Value ForExpander::parse_options(Value rest) {
  // for/vector: #:length n [#:fill v]
  while (is_pair(rest) && is_keyword(car(rest))) {
    Value k = car(rest);
    if (!is_pair(cdr(rest)) || !is_pair(cdr(cdr(rest)))) fail("bad syntax");
    if (is_kw(I, k, "length")) vector_length_expr = car(cdr(rest));
    else if (is_kw(I, k, "fill")) vector_fill_expr = car(cdr(rest));
    else fail("bad syntax");
    rest = cdr(cdr(rest));
  }
  if (!vector_fill_expr.is_empty_slot() && vector_length_expr.is_empty_slot()) fail("bad syntax");
  return rest;
}

Value ForExpander::parse_accumulators(Value rest) {
  if (!is_pair(rest)) fail("bad syntax");
  Value spec = car(rest);
  Value l = spec;
  for (; is_pair(l); l = cdr(l)) {
    Value b = car(l);
    if (is_kw(I, b, "result")) {
      if (!is_pair(cdr(l))) fail("expected expression for #:result option", cdr(l));
      if (!cdr(cdr(l)).is_null()) fail("invalid accumulator binding clause(s)", spec);
      result_expr = car(cdr(l));
      l = kNull;
      break;
    }
    if (!is_pair(b) || !is_identifier(car(b)) || !is_pair(cdr(b)) || !cdr(cdr(b)).is_null())
      fail("invalid accumulator binding clause(s)", spec);
    acc_ids.push_back(car(b));
    acc_inits.push_back(car(cdr(b)));
  }
  if (!l.is_null()) fail("invalid accumulator binding clause(s)", is_pair(spec) ? l : spec);
  return cdr(rest);
}

Value ForExpander::parse_lists_ids(Value rest) {
  if (!is_pair(rest)) fail("bad syntax");
  Value spec = car(rest);
  Value l = spec;
  RootedValues ids(I.heap);
  for (; is_pair(l); l = cdr(l)) {
    Value id = car(l);
    if (is_kw(I, id, "result") && is_pair(cdr(l)) && cdr(cdr(l)).is_null()) {
      result_expr = car(cdr(l));
      l = kNull;
      break;
    }
    if (!is_identifier(id)) fail("not an identifier", id);
    ids.push_back(id);
    acc_ids.push_back(B.fresh("acc"));
    acc_inits.push_back(B.quote(kNull));
  }
  if (!l.is_null()) fail("bad syntax");
  user_list_ids = B.list_from(ids.vec().data(), ids.size());
  return cdr(rest);
}

void ForExpander::parse_clauses(Value cl) {
  if (proper_length(cl) < 0) {
    Value tail = cl;
    while (is_pair(tail)) tail = cdr(tail);
    fail("bad sequence binding clauses", is_pair(cl) ? tail : cl);
  }
  for (Value l = cl; is_pair(l); l = cdr(l)) {
    Value c = car(l);
    if (is_keyword(c)) {
      Clause::Kind k;
      if (is_kw(I, c, "when")) k = Clause::When;
      else if (is_kw(I, c, "unless")) k = Clause::Unless;
      else if (is_kw(I, c, "break")) k = Clause::Break;
      else if (is_kw(I, c, "final")) k = Clause::Final;
      else if (is_kw(I, c, "do")) k = Clause::Do;
      else fail("bad sequence binding clause", c);
      if (!is_pair(cdr(l))) {
        if (k == Clause::Break || k == Clause::Final)
          fail("missing expression after " + std::string("#:") + std::string(keyword_name(c)), c);
        fail("bad sequence binding clause", c);
      }
      l = cdr(l);
      if (k == Clause::Do && proper_length(car(l)) < 0) fail("expected parenthesized sequence after `#:do`", car(l));
      clauses.push_back({k, Value(), car(l)});
      continue;
    }
    // [id expr] or [(id ...) expr]
    if (!is_pair(c) || !is_pair(cdr(c)) || !cdr(cdr(c)).is_null()) fail("bad sequence binding clause", c);
    Value target = car(c);
    Value ids;
    if (is_identifier(target)) {
      ids = B.list({target});
    } else {
      long n = proper_length(target);
      if (n < 0) fail("bad sequence binding clause", c);
      for (Value t = target; is_pair(t); t = cdr(t))
        if (!is_identifier(car(t))) fail("bad sequence binding clause", c);
      ids = target;
    }
    clauses.push_back({Clause::Bind, ids, car(cdr(c))});
  }
  // identifiers bound together must differ
  for (size_t i = 0; i < clauses.size(); ++i) {
    if (clauses[i].kind != Clause::Bind) continue;
    for (Value a = clauses[i].ids; is_pair(a); a = cdr(a)) {
      for (Value b = cdr(a); is_pair(b); b = cdr(b))
        if (car(a) == car(b)) fail("duplicate binding name", car(a));
      for (size_t j = i + 1; j < clauses.size() && clauses[j].kind == Clause::Bind && !star; ++j)
        for (Value b = clauses[j].ids; is_pair(b); b = cdr(b))
          if (car(a) == car(b)) fail("duplicate binding name", car(a));
    }
  }
}

void ForExpander::check_body(Value body) {
  if (!body.is_null() && proper_length(body) < 0) fail("bad syntax (illegal use of `.') after sequence bindings");
  if (!is_pair(body)) fail("missing body expression after sequence bindings");
  for (Value l = body; is_pair(l); l = cdr(l)) {
    Value x = car(l);
    if (is_kw(I, x, "break") || is_kw(I, x, "final")) {
      if (!is_pair(cdr(l))) fail("missing expression after #:" + std::string(keyword_name(x)), x);
      l = cdr(l);
      if (cdr(l).is_null()) fail("missing body form after #:" + std::string(keyword_name(x)) + " clause", x);
    }
  }
}

// --- generation --------------------------------------------------------------------

Value ForExpander::finish(const std::vector<Value>& exprs) {
  if (exprs.size() == 1) return exprs[0];
  if (exprs.empty() && kind == ForKind::For) return L({B.builtin("void")});
  if (exprs.empty() && (kind == ForKind::Or || kind == ForKind::First)) return kFalse;
  RootedValues call(I.heap);
  call.push_back(B.builtin("values"));
  for (Value e : exprs) call.push_back(e);
  return B.list_from(call.vec().data(), call.size());
}

// The form that goes on with the next element of the innermost loop, the
// accumulators having the values of exprs (or stops, when a #:final flag in
// scope is set, or when there is no loop).
Value ForExpander::continue_with(const std::vector<Value>& exprs) {
  if (level_loops.empty()) return finish(exprs);
  auto call = [&](const std::vector<Value>& args) {
    RootedValues c(I.heap);
    c.push_back(level_loops.back());
    for (Value a : args) c.push_back(a);
    for (Value n = level_nexts.back(); is_pair(n); n = cdr(n)) c.push_back(car(n));
    return B.list_from(c.vec().data(), c.size());
  };
  if (finals.empty()) return call(exprs);
  // (let ((t e) ...) (if (or fin ...) finish (loop t ... nexts ...)))
  RootedValues binds(I.heap), temps(I.heap), flags(I.heap);
  for (Value e : exprs) {
    if (is_identifier(e)) {
      temps.push_back(e);
    } else {
      Value t = B.fresh("t");
      temps.push_back(t);
      binds.push_back(L({t, e}));
    }
  }
  flags.push_back(K("or"));
  for (Value f : finals) flags.push_back(f);
  std::vector<Value> ts(temps.vec().begin(), temps.vec().end());
  Value test = B.list_from(flags.vec().data(), flags.size());
  Value body = L({K("if"), test, finish(ts), call(ts)});
  if (binds.empty()) return body;
  return L({K("let"), B.list_from(binds.vec().data(), binds.size()), body});
}

Value ForExpander::bind_accs(Value inner) {
  RootedValues binds(I.heap);
  for (size_t i = 0; i < acc_ids.size(); ++i) binds.push_back(L({acc_ids[i], acc_inits[i]}));
  return L({K("let"), B.list_from(binds.vec().data(), binds.size()), inner});
}

Value ForExpander::gen(size_t i) {
  if (i == clauses.size() || clauses[i].kind != Clause::Bind) {
    if (!accs_bound) {
      accs_bound = true;
      return bind_accs(gen(i));
    }
  }
  if (i == clauses.size()) return gen_body(body);
  const Clause& c = clauses[i];
  switch (c.kind) {
    case Clause::When: {
      Value rest = gen(i + 1);
      return L({K("if"), c.expr, rest, continue_with(accs())});
    }
    case Clause::Unless: {
      Value rest = gen(i + 1);
      return L({K("if"), c.expr, continue_with(accs()), rest});
    }
    case Clause::Break: {
      Value rest = gen(i + 1);
      return L({K("if"), c.expr, finish(accs()), rest});
    }
    case Clause::Final: {
      Value flag = B.fresh("final");
      finals.push_back(flag);
      Value rest = gen(i + 1);
      finals.pop_back();
      return L({K("let"), L({L({flag, c.expr})}), rest});
    }
    case Clause::Do: {
      Value rest = gen(i + 1);
      RootedValues let(I.heap);
      let.push_back(K("let"));
      let.push_back(kNull);
      for (Value f = c.expr; is_pair(f); f = cdr(f)) let.push_back(car(f));
      let.push_back(rest);
      return B.list_from(let.vec().data(), let.size());
    }
    case Clause::Bind: {
      size_t j = i + 1;
      if (!star)
        while (j < clauses.size() && clauses[j].kind == Clause::Bind) ++j;
      return gen_group(i, j);
    }
  }
  return Value();
}

// Is the code from clause `from` on (clauses and body) small enough, and
// free of nested loop forms, to be instantiated twice (see gen_group)?
bool ForExpander::small_rest(size_t from) {
  long budget = 64;
  RootedValues todo(I.heap);
  for (size_t k = from; k < clauses.size(); ++k) todo.push_back(clauses[k].expr);
  todo.push_back(body);
  while (!todo.empty()) {
    Value x = todo.back();
    todo.pop_back();
    if (is_vector(x)) {
      for (size_t i = 0; i < vector_length(x); ++i) todo.push_back(vector_data(x)[i]);
      continue;
    }
    if (!is_pair(x)) continue;
    if (--budget < 0) return false;
    Value h = car(x);
    if (is_identifier(h) && symbol_name(identifier_symbol(h)).substr(0, 3) == "for") return false;
    todo.push_back(car(x));
    todo.push_back(cdr(x));
  }
  return true;
}

// One named-let loop over the group's clauses, whose body is the rest of
// the clauses and the body.
Value ForExpander::build_loop(Group& g, size_t to, bool was_bound) {
  Value loop = B.fresh("for-loop");
  level_loops.push_back(loop);
  level_nexts.push_back(B.list_from(g.nexts.vec().data(), g.nexts.size()));
  Value inner = gen(to);
  level_loops.pop_back();
  level_nexts.pop_back();
  Value exhausted = continue_with(accs());
  Value body = g.elems.empty() ? inner : L({K("let*"), B.list_from(g.elems.vec().data(), g.elems.size()), inner});
  if (!g.tests.empty()) {
    Value test;
    if (g.tests.size() == 1) {
      test = g.tests[0];
    } else {
      RootedValues t(I.heap);
      t.push_back(K("and"));
      for (Value x : g.tests) t.push_back(x);
      test = B.list_from(t.vec().data(), t.size());
    }
    body = L({K("if"), test, body, exhausted});
  }
  if (!g.pre.empty()) body = L({K("let*"), B.list_from(g.pre.vec().data(), g.pre.size()), body});
  RootedValues params(I.heap);
  for (size_t k = 0; k < acc_ids.size(); ++k) params.push_back(L({acc_ids[k], was_bound ? acc_ids[k] : acc_inits[k]}));
  for (Value p : g.params) params.push_back(p);
  return L({K("let"), loop, B.list_from(params.vec().data(), params.size()), body});
}

// A group of parallel clauses. When one clause's sequence kind is known only
// at run time and the rest of the code is small, the loop is made twice:
// one iterating a list directly, one stepping through an indexed sequence,
// chosen once per entry; otherwise the generic step serves every kind.
Value ForExpander::gen_group(size_t from, size_t to) {
  Group g(I.heap);
  g.allow_split = small_rest(to);
  for (size_t k = from; k < to; ++k) emit_clause(clauses[k], g);
  bool was_bound = accs_bound;
  accs_bound = true;
  Value code;
  if (g.split_seq.is_empty_slot()) {
    code = build_loop(g, to, was_bound);
  } else {
    Value s = g.split_seq, id = g.split_id;
    Group on_list = g;
    Value lst = B.fresh("lst");
    on_list.params.push_back(L({lst, s}));
    on_list.tests.push_back(L({K("pair?"), lst}));
    on_list.elems.push_back(L({id, L({K("car"), lst})}));
    on_list.nexts.push_back(L({K("cdr"), lst}));
    Value list_loop = build_loop(on_list, to, was_bound);
    Group indexed = g;
    Value lim = B.fresh("lim"), i = B.fresh("i");
    indexed.params.push_back(L({i, Value::fixnum(0)}));
    indexed.tests.push_back(L({K("<"), i, lim}));
    indexed.elems.push_back(L({id, L({K("if"), L({K("eq?"), s, lim}), i, L({B.builtin("%for-ref"), s, i})})}));
    indexed.nexts.push_back(L({K("+"), i, Value::fixnum(1)}));
    Value indexed_loop = build_loop(indexed, to, was_bound);
    code = L({K("if"), L({K("if"), L({K("pair?"), s}), kTrue, L({K("null?"), s})}), list_loop,
              L({K("let"), L({L({lim, L({B.builtin("%for-limit"), s})})}), indexed_loop})});
  }
  if (g.setup.empty()) return code;
  return L({K("let*"), B.list_from(g.setup.vec().data(), g.setup.size()), code});
}

// The body: forms up to a #:break or #:final run first (for effect), the
// guard decides, then the rest; the last forms give the iteration's value.
Value ForExpander::gen_body(Value forms) {
  RootedValues seg(I.heap);
  seg.push_back(K("let"));
  seg.push_back(kNull);
  Value l = forms;
  for (; is_pair(l); l = cdr(l)) {
    Value x = car(l);
    if (is_kw(I, x, "break") || is_kw(I, x, "final")) break;
    seg.push_back(x);
  }
  if (l.is_null()) return handle(B.list_from(seg.vec().data(), seg.size()));
  Value guard_kw = car(l), guard = car(cdr(l)), rest_forms = cdr(cdr(l));
  Value rest;
  if (is_kw(I, guard_kw, "break")) {
    rest = L({K("if"), guard, finish(accs()), gen_body(rest_forms)});
  } else {
    Value flag = B.fresh("final");
    finals.push_back(flag);
    Value after = gen_body(rest_forms);
    finals.pop_back();
    rest = L({K("let"), L({L({flag, guard})}), after});
  }
  if (seg.size() == 2) return rest;
  seg.push_back(rest);
  return B.list_from(seg.vec().data(), seg.size());
}

// What one iteration does with the value of the body.
Value ForExpander::handle(Value b) {
  Value a = acc_ids.empty() ? Value() : acc_ids[0];
  switch (kind) {
    case ForKind::For: return L({K("begin"), b, continue_with({})});
    case ForKind::List:
    case ForKind::Append:
      return continue_with({L({K("cons"), b, a})});
    case ForKind::Vector:
      if (vector_length_expr.is_empty_slot()) return continue_with({L({K("cons"), b, a})});
      {
        Value next = B.fresh("i");
        Value step = L({K("if"), L({K("<"), next, vec_len_var}), continue_with({next}), finish({next})});
        return L({K("begin"), L({K("vector-set!"), vec_var, a, b}),
                  L({K("let"), L({L({next, L({K("+"), a, Value::fixnum(1)})})}), step})});
      }
    case ForKind::Sum: return continue_with({L({K("+"), a, b})});
    case ForKind::Product: return continue_with({L({K("*"), a, b})});
    case ForKind::And: {
      Value r = B.fresh("r");
      return L({K("let"), L({L({r, b})}), L({K("if"), r, continue_with({r}), kFalse})});
    }
    case ForKind::Or: {
      Value r = B.fresh("r");
      return L({K("let"), L({L({r, b})}), L({K("if"), r, r, continue_with({})})});
    }
    case ForKind::First: return finish({b});
    case ForKind::Last: return continue_with({b});
    case ForKind::Fold:
      if (acc_ids.size() == 1) return continue_with({b});
      {
        RootedValues temps(I.heap);
        for (size_t k = 0; k < acc_ids.size(); ++k) temps.push_back(B.fresh("v"));
        std::vector<Value> ts(temps.vec().begin(), temps.vec().end());
        return L({B.builtin("call-with-values"), L({K("lambda"), kNull, b}),
                  L({K("lambda"), B.list_from(temps.vec().data(), temps.size()), continue_with(ts)})});
      }
    case ForKind::Lists: {
      // the user's identifiers see the lists accumulated so far
      RootedValues binds(I.heap);
      size_t k = 0;
      for (Value u = user_list_ids; is_pair(u); u = cdr(u), ++k) binds.push_back(L({car(u), acc_ids[k]}));
      Value body = L({K("let"), B.list_from(binds.vec().data(), binds.size()), b});
      if (acc_ids.size() == 1) return continue_with({L({K("cons"), body, a})});
      RootedValues temps(I.heap);
      std::vector<Value> conses;
      for (size_t j = 0; j < acc_ids.size(); ++j) {
        Value t = B.fresh("v");
        temps.push_back(t);
        conses.push_back(L({K("cons"), t, acc_ids[j]}));
      }
      return L({B.builtin("call-with-values"), L({K("lambda"), kNull, body}),
                L({K("lambda"), B.list_from(temps.vec().data(), temps.size()), continue_with(conses)})});
    }
    case ForKind::Hash:
    case ForKind::HashEq:
    case ForKind::HashEqv: {
      Value k = B.fresh("k"), v = B.fresh("v");
      return L({B.builtin("call-with-values"), L({K("lambda"), kNull, b}),
                L({K("lambda"), L({k, v}), continue_with({L({B.builtin("hash-set"), a, k, v})})})});
    }
    case ForKind::Only:
      return L({K("if"), b, continue_with({L({K("cons"), only_id, a})}), continue_with({a})});
    case ForKind::Foldr: break;
  }
  return b;
}

// The result of the whole form from the value of its loops.
Value ForExpander::post(Value loop) {
  switch (kind) {
    case ForKind::List:
    case ForKind::Only:
      return L({B.builtin("reverse"), loop});
    case ForKind::Append: return L({B.builtin("%for-append-reversed"), loop});
    case ForKind::Vector:
      if (vector_length_expr.is_empty_slot()) return L({B.builtin("list->vector"), L({B.builtin("reverse"), loop})});
      return L({K("let*"),
                L({L({vec_len_var, L({B.builtin("%for-check-length"), vector_length_expr, B.quote(car(form))})}),
                   L({vec_var, L({B.builtin("make-vector"), vec_len_var,
                                  vector_fill_expr.is_empty_slot() ? Value::fixnum(0) : vector_fill_expr})})}),
                L({K("if"), L({K("<"), Value::fixnum(0), vec_len_var}), loop, L({B.builtin("void")})}), vec_var});
    case ForKind::Fold:
      if (result_expr.is_empty_slot()) return loop;
      if (acc_ids.size() == 1) return L({K("let"), L({L({acc_ids[0], loop})}), result_expr});
      return L({K("let-values"), L({L({acc_list(), loop})}), result_expr});
    case ForKind::Lists: {
      RootedValues temps(I.heap), reversed(I.heap), binds(I.heap);
      size_t k = 0;
      for (Value u = user_list_ids; is_pair(u); u = cdr(u), ++k) {
        Value rev = L({B.builtin("reverse"), acc_ids[k]});
        reversed.push_back(rev);
        binds.push_back(L({car(u), rev}));
      }
      Value result;
      if (result_expr.is_empty_slot()) {
        if (acc_ids.size() == 1) return L({B.builtin("reverse"), loop});
        RootedValues call(I.heap);
        call.push_back(B.builtin("values"));
        for (Value r : reversed) call.push_back(r);
        result = B.list_from(call.vec().data(), call.size());
      } else {
        result = L({K("let"), B.list_from(binds.vec().data(), binds.size()), result_expr});
      }
      if (acc_ids.size() == 1) return L({K("let"), L({L({acc_ids[0], loop})}), result});
      return L({K("let-values"), L({L({acc_list(), loop})}), result});
    }
    default: return loop;
  }
}

// --- clauses ---------------------------------------------------------------------------

bool is_number_literal(Value v) { return num::is_number(v) && num::is_real(v); }

// A literal stays in place; anything else is evaluated once into a variable.
Value ForExpander::bind_or_literal(Value expr, Group& g, const char* base) {
  if (is_number_literal(expr)) return expr;
  Value v = B.fresh(base);
  g.setup.push_back(L({v, expr}));
  return v;
}

// (in-range start end step): counts by repeated addition while below end
// (above it for a negative step), as Racket does.
void ForExpander::emit_range(Value id, Value start, Value end, Value step, bool checked, Group& g) {
  Value s = bind_or_literal(start, g, "start");
  Value e = bind_or_literal(end, g, "end");
  Value st = bind_or_literal(step, g, "step");
  if (!checked && !(is_number_literal(s) && is_number_literal(e) && is_number_literal(st)))
    g.setup.push_back(L({B.fresh("_"), L({B.builtin("%for-check-range"), s, e, st})}));
  Value p = B.fresh("i");
  g.params.push_back(L({p, s}));
  if (is_number_literal(st)) {
    bool down = num::sign(I, st, "in-range") < 0;
    g.tests.push_back(L({K(down ? ">" : "<"), p, e}));
  } else {
    Value up = B.fresh("up");
    g.setup.push_back(L({up, L({K(">="), st, Value::fixnum(0)})}));
    g.tests.push_back(L({K("if"), up, L({K("<"), p, e}), L({K(">"), p, e})}));
  }
  g.elems.push_back(L({id, p}));
  g.nexts.push_back(L({K("+"), p, st}));
}

void ForExpander::emit_list(Value id, Value init, Group& g) {
  Value p = B.fresh("lst");
  g.params.push_back(L({p, init}));
  g.tests.push_back(L({K("pair?"), p}));
  g.elems.push_back(L({id, L({K("car"), p})}));
  g.nexts.push_back(L({K("cdr"), p}));
}

void ForExpander::emit_indexed(Value id, Value expr, bool vector, bool checked, Group& g) {
  Value v = B.fresh(vector ? "vec" : "str");
  g.setup.push_back(L({v, checked ? expr : L({B.builtin(vector ? "%for-check-vector" : "%for-check-string"), expr})}));
  Value n = B.fresh("len");
  g.setup.push_back(L({n, L({B.builtin(vector ? "vector-length" : "string-length"), v})}));
  Value p = B.fresh("i");
  g.params.push_back(L({p, Value::fixnum(0)}));
  g.tests.push_back(L({K("<"), p, n}));
  g.elems.push_back(L({id, vector ? L({K("vector-ref"), v, p}) : L({B.builtin("string-ref"), v, p})}));
  g.nexts.push_back(L({K("+"), p, Value::fixnum(1)}));
}

void ForExpander::emit_hash(Value ids, Value expr, int mode, const char* who, Group& g) {
  Value rows = B.fresh("rows");
  g.setup.push_back(L({rows, L({B.builtin("%for-hash-rows"), expr, Value::fixnum(mode), B.quote(I.intern(who))})}));
  Value p = B.fresh("lst");
  g.params.push_back(L({p, rows}));
  g.tests.push_back(L({K("pair?"), p}));
  if (is_pair(cdr(ids))) {
    Value r = B.fresh("row");
    g.elems.push_back(L({r, L({K("car"), p})}));
    g.elems.push_back(L({car(ids), L({K("car"), r})}));
    g.elems.push_back(L({car(cdr(ids)), L({K("cdr"), r})}));
  } else {
    g.elems.push_back(L({car(ids), L({K("car"), p})}));
  }
  g.nexts.push_back(L({K("cdr"), p}));
}

// Any sequence, its kind known only at run time (see sequences.hpp). The
// position is the rest of the list for a list, so a list element costs one
// pair? test; other sequences step through (%for-step s pos lim), which
// gives (element . next-position), or #f at the end.
void ForExpander::emit_generic(Value id, Value expr, Group& g) {
  Value s = B.fresh("seq"), lim = B.fresh("lim"), p = B.fresh("pos"), cell = B.fresh("cell");
  g.setup.push_back(L({s, L({B.builtin("%for-seq"), expr, B.quote(identifier_symbol(id))})}));
  g.setup.push_back(L({lim, L({K("if"), L({K("pair?"), s}), kFalse, L({B.builtin("%for-limit"), s})})}));
  g.params.push_back(L({p, L({K("if"), lim, Value::fixnum(0), s})}));
  g.pre.push_back(L({cell, L({K("if"), L({K("pair?"), p}), p, L({B.builtin("%for-step"), s, p, lim})})}));
  g.tests.push_back(cell);
  g.elems.push_back(L({id, L({K("car"), cell})}));
  g.nexts.push_back(L({K("cdr"), cell}));
}

// Several identifiers over a sequence of multiple-valued elements.
void ForExpander::emit_rows(Value ids, Value expr, Group& g) {
  long n = proper_length(ids);
  Value rows = B.fresh("rows");
  g.setup.push_back(L({rows, L({B.builtin("%for-seq-rows"), expr, Value::fixnum(n), B.quote(strip_aliases(I, ids))})}));
  Value p = B.fresh("lst");
  g.params.push_back(L({p, rows}));
  g.tests.push_back(L({K("pair?"), p}));
  Value r = B.fresh("row");
  g.elems.push_back(L({r, L({K("car"), p})}));
  if (n == 2) {
    g.elems.push_back(L({car(ids), L({K("car"), r})}));
    g.elems.push_back(L({car(cdr(ids)), L({K("cdr"), r})}));
  } else {
    Value path = r;
    for (Value l = ids; is_pair(l); l = cdr(l)) {
      g.elems.push_back(L({car(l), L({K("car"), path})}));
      path = L({K("cdr"), path});
    }
  }
  g.nexts.push_back(L({K("cdr"), p}));
}

// Does the head of a sequence expression still name the builtin in-range,
// in-list, ...? (A program may redefine them at top level; `quote` is a
// special form.)
bool ForExpander::names_builtin(Value id) {
  Value sym = identifier_symbol(id);
  std::string name(symbol_name(sym));
  if (name == "quote") return true;
  Value b = I.builtin(name);
  return !b.is_false() && cell_value(I.symbols.global_cell(sym)) == b;
}

void ForExpander::emit_clause(const Clause& c, Group& g) {
  Value ids = c.ids, expr = c.expr;
  long nids = proper_length(ids);
  if (nids == 0) return emit_rows(ids, expr, g);  // zero-valued elements: an arity error at run time
  Value id = car(ids);
  if (nids == 1) {
    if (expr.is_fixnum() && expr.as_fixnum() >= 0) return emit_range(id, Value::fixnum(0), expr, Value::fixnum(1), true, g);
    if (is_vector(expr)) return emit_indexed(id, expr, true, true, g);
    if (is_string(expr)) return emit_indexed(id, expr, false, true, g);
  }
  if (is_pair(expr) && is_identifier(car(expr)) && names_builtin(car(expr))) {
    std::string_view h = symbol_name(identifier_symbol(car(expr)));
    Value args = cdr(expr);
    long nargs = proper_length(args);
    Value a0 = nargs >= 1 ? car(args) : Value();
    if (nids == 1) {
      if (h == "quote" && nargs == 1 && proper_length(a0) >= 0) return emit_list(id, expr, g);
      if (h == "in-range" && nargs >= 1 && nargs <= 3) {
        if (nargs == 1) return emit_range(id, Value::fixnum(0), a0, Value::fixnum(1), false, g);
        Value a1 = car(cdr(args));
        return emit_range(id, a0, a1, nargs == 3 ? car(cdr(cdr(args))) : Value::fixnum(1), false, g);
      }
      if (h == "in-naturals" && nargs <= 1) {
        Value p = B.fresh("i");
        Value start = Value::fixnum(0);
        if (nargs == 1) {
          if (a0.is_fixnum() && a0.as_fixnum() >= 0) {
            start = a0;
          } else {
            start = B.fresh("start");
            g.setup.push_back(L({start, L({B.builtin("%for-check-naturals"), a0})}));
          }
        }
        g.params.push_back(L({p, start}));
        g.elems.push_back(L({id, p}));
        g.nexts.push_back(L({K("+"), p, Value::fixnum(1)}));
        return;
      }
      if (h == "in-list" && nargs == 1) {
        Value l = B.fresh("l");
        g.setup.push_back(L({l, L({B.builtin("%for-check-list"), a0})}));
        return emit_list(id, l, g);
      }
      if (h == "in-vector" && nargs == 1) return emit_indexed(id, a0, true, false, g);
      if (h == "in-string" && nargs == 1) return emit_indexed(id, a0, false, false, g);
      if (h == "in-hash-keys" && nargs == 1) return emit_hash(ids, a0, 1, "in-hash-keys", g);
      if (h == "in-hash-values" && nargs == 1) return emit_hash(ids, a0, 2, "in-hash-values", g);
      if (h == "in-hash-pairs" && nargs == 1) return emit_hash(ids, a0, 3, "in-hash-pairs", g);
      if (h == "in-value" && nargs == 1) {
        Value v = B.fresh("v"), p = B.fresh("more");
        g.setup.push_back(L({v, a0}));
        g.params.push_back(L({p, kTrue}));
        g.tests.push_back(p);
        g.elems.push_back(L({id, v}));
        g.nexts.push_back(kFalse);
        return;
      }
    }
    if (nids == 2) {
      if (h == "in-hash" && nargs == 1) return emit_hash(ids, a0, 0, "in-hash", g);
      if (h == "in-indexed" && nargs == 1) {
        emit_generic(id, a0, g);
        Value k = B.fresh("k");
        g.params.push_back(L({k, Value::fixnum(0)}));
        g.elems.push_back(L({car(cdr(ids)), k}));
        g.nexts.push_back(L({K("+"), k, Value::fixnum(1)}));
        return;
      }
    }
  }
  if (nids == 1 && g.allow_split && g.split_seq.is_empty_slot()) {
    // the loop is built twice by gen_group; only the sequence is set up here
    Value seq = B.fresh("seq");
    g.setup.push_back(L({seq, L({B.builtin("%for-seq"), expr, B.quote(identifier_symbol(id))})}));
    g.split_seq = seq;
    g.split_id = id;
    return;
  }
  if (nids == 1) return emit_generic(id, expr, g);
  emit_rows(ids, expr, g);
}

// --- for/foldr ---------------------------------------------------------------------------

// (for/foldr ((acc init) ...) clauses body ...): the iterations, in order,
// as procedures of the accumulators, applied from the last one back.
Value ForExpander::expand_foldr(Value cls, Value body_forms) {
  for (Value l = body_forms; is_pair(l); l = cdr(l))
    if (is_keyword(car(l))) fail("bad syntax", car(l));
  Value procs = B.fresh("iterations"), loop = B.fresh("foldr"), ks = B.fresh("ks");
  Value lam = B.cons(K("lambda"), B.cons(acc_list(), body_forms));
  Value collect_form = L({K(star ? "for*/list" : "for/list"), cls, lam});
  Value rest_call = L({loop, L({K("cdr"), ks})});
  Value step;
  Value base = finish(std::vector<Value>(acc_inits.vec().begin(), acc_inits.vec().end()));
  if (acc_ids.size() == 1) step = L({L({K("car"), ks}), rest_call});
  else step = L({B.builtin("call-with-values"), L({K("lambda"), kNull, rest_call}), L({K("car"), ks})});
  Value run = L({K("let"), loop, L({L({ks, procs})}), L({K("if"), L({K("null?"), ks}), base, step})});
  Value all = L({K("let"), L({L({procs, collect_form})}), run});
  if (result_expr.is_empty_slot()) return all;
  if (acc_ids.size() == 1) return L({K("let"), L({L({acc_ids[0], all})}), result_expr});
  return L({K("let-values"), L({L({acc_list(), all})}), result_expr});
}

Value ForExpander::expand() {
  Value rest = cdr(form);
  if (!is_pair(rest)) fail("bad syntax");
  switch (kind) {
    case ForKind::Vector: rest = parse_options(rest); break;
    case ForKind::Fold:
    case ForKind::Foldr: rest = parse_accumulators(rest); break;
    case ForKind::Lists: rest = parse_lists_ids(rest); break;
    default: break;
  }
  if (!is_pair(rest)) fail("bad syntax");
  Value cls = car(rest);
  body = cdr(rest);
  parse_clauses(cls);
  check_body(body);
  if (kind == ForKind::Foldr) return expand_foldr(cls, body);
  auto acc = [&](Value init) {
    acc_ids.push_back(B.fresh("acc"));
    acc_inits.push_back(init);
  };
  switch (kind) {
    case ForKind::For: break;
    case ForKind::List:
    case ForKind::Append:
    case ForKind::Only: acc(B.quote(kNull)); break;
    case ForKind::Vector:
      if (vector_length_expr.is_empty_slot()) {
        acc(B.quote(kNull));
      } else {
        acc(Value::fixnum(0));
        vec_var = B.fresh("vec");
        vec_len_var = B.fresh("n");
      }
      break;
    case ForKind::Sum: acc(Value::fixnum(0)); break;
    case ForKind::Product: acc(Value::fixnum(1)); break;
    case ForKind::And: acc(kTrue); break;
    case ForKind::Or:
    case ForKind::First: break;  // no accumulator: the result is returned when found
    case ForKind::Last: acc(kFalse); break;
    case ForKind::Hash: acc(L({B.builtin("hash")})); break;
    case ForKind::HashEq: acc(L({B.builtin("hasheq")})); break;
    case ForKind::HashEqv: acc(L({B.builtin("hasheqv")})); break;
    default: break;
  }
  if (kind == ForKind::Only) {
    size_t k = 0;
    while (k < clauses.size() && clauses[k].kind != Clause::Bind) ++k;
    if (k == clauses.size()) fail("bad syntax");
    only_id = car(clauses[k].ids);
  }
  return post(gen(0));
}

template <ForKind Kind, bool Star>
Value expand_for(Interp& I, Value* args, int) {
  ForExpander e(I, args[0], Kind, Star);
  return e.expand();
}

struct ForForm {
  const char* name;
  PrimFn fn;
};

const ForForm kForForms[] = {
    {"for", expand_for<ForKind::For, false>},
    {"for*", expand_for<ForKind::For, true>},
    {"for/list", expand_for<ForKind::List, false>},
    {"for*/list", expand_for<ForKind::List, true>},
    {"for/vector", expand_for<ForKind::Vector, false>},
    {"for*/vector", expand_for<ForKind::Vector, true>},
    {"for/sum", expand_for<ForKind::Sum, false>},
    {"for*/sum", expand_for<ForKind::Sum, true>},
    {"for/product", expand_for<ForKind::Product, false>},
    {"for*/product", expand_for<ForKind::Product, true>},
    {"for/and", expand_for<ForKind::And, false>},
    {"for*/and", expand_for<ForKind::And, true>},
    {"for/or", expand_for<ForKind::Or, false>},
    {"for*/or", expand_for<ForKind::Or, true>},
    {"for/first", expand_for<ForKind::First, false>},
    {"for*/first", expand_for<ForKind::First, true>},
    {"for/last", expand_for<ForKind::Last, false>},
    {"for*/last", expand_for<ForKind::Last, true>},
    {"for/fold", expand_for<ForKind::Fold, false>},
    {"for*/fold", expand_for<ForKind::Fold, true>},
    {"for/foldr", expand_for<ForKind::Foldr, false>},
    {"for*/foldr", expand_for<ForKind::Foldr, true>},
    {"for/lists", expand_for<ForKind::Lists, false>},
    {"for*/lists", expand_for<ForKind::Lists, true>},
    {"for/hash", expand_for<ForKind::Hash, false>},
    {"for*/hash", expand_for<ForKind::Hash, true>},
    {"for/hasheq", expand_for<ForKind::HashEq, false>},
    {"for*/hasheq", expand_for<ForKind::HashEq, true>},
    {"for/hasheqv", expand_for<ForKind::HashEqv, false>},
    {"for*/hasheqv", expand_for<ForKind::HashEqv, true>},
    {"for/append", expand_for<ForKind::Append, false>},
    {"for*/append", expand_for<ForKind::Append, true>},
    {"for/only", expand_for<ForKind::Only, false>},
    {"for*/only", expand_for<ForKind::Only, true>},
};

}  // namespace

void register_for_forms(Compiler& C) {
  for (const ForForm& f : kForForms) C.define_native_macro(f.name, f.fn);
}

}  // namespace ergo
