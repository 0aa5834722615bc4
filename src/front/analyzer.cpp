// analyzer.cpp — identifier resolution, bodies with internal definitions, lambda lists.
#include "front/analyzer.hpp"

#include <unordered_set>

#include "front/eval.hpp"
#include "front/macros.hpp"
#include "print/printer.hpp"

namespace ergo {

bool is_identifier(Value v) { return is_symbol(v) || is_type(v, Type::Alias); }

Value identifier_symbol(Value id) {
  while (is_type(id, Type::Alias)) id = as_generic(id)->vals[0];
  return id;
}

// Does d hold an Alias? An iterative walk that visits each pair and vector
// once, so deep and circular data (datum labels) are fine.
static bool contains_alias(Value d) {
  std::vector<Value> todo{d};
  std::unordered_set<uint64_t> seen;
  while (!todo.empty()) {
    Value x = todo.back();
    todo.pop_back();
    if (is_type(x, Type::Alias)) return true;
    if (!is_pair(x) && !is_vector(x)) continue;
    if (!seen.insert(x.bits()).second) continue;
    if (is_pair(x)) {
      todo.push_back(cdr(x));
      todo.push_back(car(x));
    } else {
      for (size_t i = 0; i < vector_length(x); ++i) todo.push_back(vector_data(x)[i]);
    }
  }
  return false;
}

static Value strip_aliases_rec(Interp& I, Value d);

// Quoted data from source text hold no Alias and are returned as they are;
// only the (small) templates of macro expansions are copied.
Value strip_aliases(Interp& I, Value d) {
  if (!contains_alias(d)) return d;
  return strip_aliases_rec(I, d);
}

static Value strip_aliases_rec(Interp& I, Value d) {
  if (is_type(d, Type::Alias)) return identifier_symbol(d);
  if (is_pair(d)) {
    // iterative along the spine
    RootedValues items(I.heap);
    Value l = d;
    bool changed = false;
    while (is_pair(l)) {
      Value a = strip_aliases_rec(I, car(l));
      if (a != car(l)) changed = true;
      items.push_back(a);
      l = cdr(l);
    }
    Value tail = strip_aliases_rec(I, l);
    if (tail != l) changed = true;
    if (!changed) return d;
    Value r = I.list_from(items.vec().data(), items.size(), tail);
    if (as_pair(d)->has(kPairHasLoc)) {
      r.as_object()->set_payload(d.as_object()->payload());
      r.as_object()->set(kPairHasLoc);
    }
    return r;
  }
  if (is_vector(d)) {
    size_t n = vector_length(d);
    bool changed = false;
    for (size_t i = 0; i < n; ++i)
      if (is_type(vector_data(d)[i], Type::Alias) || is_pair(vector_data(d)[i])) changed = true;
    if (!changed) return d;
    Value v = I.make_vector(n, kFalse);
    for (size_t i = 0; i < n; ++i) {
      Value x = strip_aliases_rec(I, vector_data(d)[i]);  // may collect: v can be old by now
      I.heap.store(v.as_object(), &vector_data(v)[i], x);
    }
    return v;
  }
  return d;
}

Analyzer::Analyzer(Interp& interp, Compiler& comp) : I(interp), C(comp), roots_(interp.heap) {}

Scope* Analyzer::new_scope(Scope* parent, LambdaNode* lambda) {
  scopes_.push_back(std::make_unique<Scope>());
  Scope* s = scopes_.back().get();
  known_scopes_.insert(s);
  s->parent = parent;
  s->lambda = lambda ? lambda : (parent ? parent->lambda : nullptr);
  return s;
}

Scope* Analyzer::scope_of_token(Value token) const {
  auto s = reinterpret_cast<Scope*>(uintptr_t(token.as_fixnum()));
  return known_scopes_.count(s) ? s : nullptr;
}

Var* Analyzer::new_var(Value name, Scope* s) {
  root(name);
  Var* v = arena.var(name);
  v->owner = s->lambda;
  v->slot = s->lambda->nslots++;
  s->bindings.push_back(Binding{name, v, Value()});
  return v;
}

void Analyzer::bad_syntax(Value form, const std::string& what, Value at) {
  Value head = is_pair(form) ? car(form) : form;
  std::string name = is_identifier(head) ? std::string(symbol_name(identifier_symbol(head))) : "?";
  std::string msg = name + ": " + what;
  if (!at.is_empty_slot()) msg += "\n  at: " + print_to_string(I, strip_aliases(I, at), PrintStyle::Write);
  msg += "\n  in: " + print_to_string(I, strip_aliases(I, form), PrintStyle::Write);
  SrcLoc loc = Compiler::location_of(form);
  std::string where = I.format_srcloc(loc);
  throw_exn(I, ExnKind::Syntax, where.empty() ? msg : where + ": " + msg);
}

Value Analyzer::toplevel_keyword(const char* name) {
  Generic* g = I.heap.make_generic(Type::Alias, 2, 0);
  g->vals[0] = I.intern(name);
  g->vals[1] = kTrue;
  return root(Value::object(g));
}

Analyzer::DefineParts Analyzer::define_parts(Value f) {
  DefineParts d;
  if (!is_pair(cdr(f))) bad_syntax(f);
  Value target = car(cdr(f));
  Value body = cdr(cdr(f));
  if (proper_list_length(body) < 0) bad_syntax(f);
  if (is_identifier(target)) {
    if (body.is_null()) bad_syntax(f, "bad syntax (missing expression after identifier)");
    if (!cdr(body).is_null()) bad_syntax(f, "bad syntax (multiple expressions after identifier)");
    d.id = target;
    d.expr = car(body);
    return d;
  }
  if (!is_pair(target)) bad_syntax(f, "bad syntax", target);
  if (body.is_null()) bad_syntax(f, "bad syntax (no expressions for procedure body)");
  // curried: (define ((f a) b) e ...) is (define (f a) (lambda (b) e ...))
  while (is_pair(target) && is_pair(car(target))) {
    Value lam = root(I.heap.cons(toplevel_keyword("lambda"), I.heap.cons(cdr(target), body)));
    body = root(I.list({lam}));
    target = car(target);
  }
  if (!is_pair(target) || !is_identifier(car(target)))
    bad_syntax(f, "bad syntax (not an identifier for procedure name, and not a nested procedure form)",
               is_pair(target) ? car(target) : target);
  d.id = car(target);
  d.procedure = true;
  d.formals = cdr(target);
  d.body = body;
  return d;
}

long Analyzer::proper_list_length(Value l) {
  long n = 0;
  for (; is_pair(l); l = cdr(l)) ++n;
  return l.is_null() ? n : -1;
}

Value Analyzer::list_ref(Value lst, size_t i) {
  while (i-- > 0) lst = cdr(lst);
  return car(lst);
}

size_t Analyzer::list_length(Value lst, Value form) {
  size_t n = 0;
  for (; is_pair(lst); lst = cdr(lst)) ++n;
  if (!lst.is_null()) bad_syntax(form);
  return n;
}

Value Analyzer::gensym(const char* base) {
  return root(I.symbols.uninterned(std::string(base) + std::to_string(++C.alias_counter)));
}

Node* Analyzer::constant(Value v, Value where) {
  root(v);
  auto n = arena.make<ConstNode>(v);
  if (where.is_object()) n->loc = Compiler::location_of(where);
  return n;
}

Node* Analyzer::call(Node* fn, std::vector<Node*> args, Value where) {
  auto n = arena.make<CallNode>();
  n->fn = fn;
  n->args = std::move(args);
  if (where.is_object()) n->loc = Compiler::location_of(where);
  return n;
}

Node* Analyzer::call_global(std::string_view name, std::vector<Node*> args, Value where) {
  auto g = arena.make<GlobalRefNode>(I.global_cell(name));
  return call(g, std::move(args), where);
}

Node* Analyzer::primitive_call(std::string_view name, std::vector<Node*> args, Value where) {
  // The builtin itself, immune to user redefinition of the global; a
  // procedure of the Scheme libraries is called through its global.
  Value prim = I.builtin(name);
  if (prim.is_false()) return call_global(name, std::move(args), where);
  return call(constant(prim), std::move(args), where);
}

Node* Analyzer::local_ref(Var* v, Scope*) { return arena.make<LocalRefNode>(v); }

Resolution Analyzer::resolve(Value id, Scope* s) {
  for (Scope* sc = s; sc; sc = sc->parent) {
    if (Binding* b = sc->find_here(id)) {
      Resolution r;
      if (b->var) {
        r.kind = Resolution::Local;
        r.var = b->var;
      } else {
        r.kind = Resolution::LocalMacro;
        r.macro = b->macro;
      }
      return r;
    }
  }
  if (is_type(id, Type::Alias)) {
    // Not bound by its own expansion: the identifier it renames means what
    // it meant where the macro was defined (the top level, a local scope),
    // or at the use for an Alias without environment.
    Generic* a = as_generic(id);
    Value env = a->vals[1];
    Scope* where = s;
    if (env.is_fixnum()) where = scope_of_token(env);
    else if (env.is_true()) where = nullptr;
    return resolve(a->vals[0], where);
  }
  Resolution r;
  r.symbol = id;
  if (SpecialFormFn f = C.special_form(id)) {
    r.kind = Resolution::Special;
    r.special = f;
    return r;
  }
  r.cell = I.symbols.global_cell(id);
  Value v = cell_value(r.cell);
  if (is_type(v, Type::Macro)) {
    r.kind = Resolution::GlobalMacro;
    r.macro = v;
  } else {
    r.kind = Resolution::Global;
  }
  return r;
}

bool Analyzer::refers_to(Value id, Scope* s, Value sym) {
  if (!is_identifier(id)) return false;
  if (identifier_symbol(id) != sym) return false;
  Resolution r = resolve(id, s);
  return r.kind != Resolution::Local && r.kind != Resolution::LocalMacro;
}

Value Analyzer::expand_head(Value form, Scope* s, bool* expanded) {
  *expanded = false;
  if (!is_pair(form) || !is_identifier(car(form))) return form;
  Resolution r = resolve(car(form), s);
  if (r.kind != Resolution::LocalMacro && r.kind != Resolution::GlobalMacro) return form;
  *expanded = true;
  I.safe_point();
  if (++expansion_depth_ > I.limits.macro_expansion_depth) expansion_too_deep(form);
  Value out = expand_macro_use(I, r.macro, form);
  // Keep the use's location on the expansion when it has none.
  if (is_pair(out) && !out.as_object()->has(kPairHasLoc) && form.as_object()->has(kPairHasLoc)) {
    out.as_object()->set_payload(form.as_object()->payload());
    out.as_object()->set(kPairHasLoc);
  }
  return root(out);
}

void Analyzer::expansion_too_deep(Value form) {
  Value head = is_pair(form) ? car(form) : form;
  std::string name = is_identifier(head) ? std::string(symbol_name(identifier_symbol(head))) : "?";
  std::string msg = name + ": macro expansion too deep: more than " +
                    std::to_string(I.limits.macro_expansion_depth) +
                    " nested expansions (does the macro expand into a use of itself without end?)";
  std::string where = I.format_srcloc(Compiler::location_of(form));
  throw_exn(I, ExnKind::Syntax, where.empty() ? msg : where + ": " + msg);
}

void Analyzer::too_deeply_nested(Value form) {
  std::string msg = "compile: expression nested too deeply (the C++ stack is nearly used up)";
  std::string where = I.format_srcloc(Compiler::location_of(form));
  throw_exn(I, ExnKind::Syntax, where.empty() ? msg : where + ": " + msg);
}

Node* Analyzer::analyze(Value form, Scope* s) {
  struct RestoreDepth {
    size_t& depth;
    size_t saved;
    ~RestoreDepth() { depth = saved; }
  } restore{expansion_depth_, expansion_depth_};
  if (__builtin_expect(I.native_stack_low(), 0)) too_deeply_nested(form);
  for (;;) {
    if (is_identifier(form)) {
      Resolution r = resolve(form, s);
      switch (r.kind) {
        case Resolution::Local: {
          auto n = local_ref(r.var, s);
          return n;
        }
        case Resolution::Global: {
          auto n = arena.make<GlobalRefNode>(r.cell);
          return n;
        }
        default:
          bad_syntax(form, is_define_macro(r.macro) ? "bad form" : "bad syntax");
      }
    }
    if (is_pair(form)) {
      Value head = car(form);
      if (is_identifier(head)) {
        Resolution r = resolve(head, s);
        if (r.kind == Resolution::Special) {
          Node* n = r.special(*this, form, s);
          if (n->loc.file == 0) n->loc = Compiler::location_of(form);
          return n;
        }
        if (r.kind == Resolution::LocalMacro || r.kind == Resolution::GlobalMacro) {
          bool expanded;
          bool top = form == toplevel_form;
          form = expand_head(form, s, &expanded);
          if (top) toplevel_form = form;
          continue;
        }
      }
      return analyze_application(form, s);
    }
    if (form.is_null()) bad_syntax(form, "missing procedure expression; probably originally (), which is an illegal empty application");
    // a vector literal from a template may hold renamed identifiers
    return constant(is_vector(form) ? strip_aliases(I, form) : form);
  }
}

Node* Analyzer::analyze_application(Value form, Scope* s) {
  auto n = arena.make<CallNode>();
  n->loc = Compiler::location_of(form);
  n->fn = analyze(car(form), s);
  Value l = cdr(form);
  bool keyed = false;
  for (; is_pair(l); l = cdr(l)) {
    keyed |= is_keyword(car(l));
    n->args.push_back(analyze(car(l), s));
  }
  if (!l.is_null()) bad_syntax(form, "bad syntax (illegal use of `.`)");
  if (keyed) {
    // #:keyword arguments: the operator goes through %keyword-callee, which
    // refuses a closure that takes no keywords as Racket does.
    Value check = I.global_cell("%keyword-callee");
    if (!cell_value(check).is_undefined()) n->fn = call(arena.make<GlobalRefNode>(check), {n->fn}, Value());
    return n;
  }
  if (Node* r = array_ref_by_indices(n)) return r;
  return n;
}

// (array-ref a (list i ...)) with one to three indices, both names global:
// a call of (%array-ref/k a i ...) from lib/ergo/arrays.scm, which takes the
// indices as arguments, so that no index list is built (a board game reads
// its board so at every step). The arguments are evaluated in the same
// order; %array-ref/k makes the original call when array-ref or list no
// longer holds the library's procedure, so redefining either still works.
Node* Analyzer::array_ref_by_indices(CallNode* n) {
  if (n->fn->kind != NodeKind::GlobalRef || n->args.size() != 2 || n->args[1]->kind != NodeKind::Call) return nullptr;
  auto indices = static_cast<CallNode*>(n->args[1]);
  size_t k = indices->args.size();
  if (indices->fn->kind != NodeKind::GlobalRef || k < 1 || k > 3) return nullptr;
  if (static_cast<GlobalRefNode*>(n->fn)->cell != I.global_cell("array-ref") ||
      static_cast<GlobalRefNode*>(indices->fn)->cell != I.global_cell("list"))
    return nullptr;
  static const char* const kHelpers[] = {"%array-ref/1", "%array-ref/2", "%array-ref/3"};
  Value helper = I.global_cell(kHelpers[k - 1]);
  if (cell_value(helper).is_undefined()) return nullptr;  // arrays.scm not loaded (yet)
  std::vector<Node*> args{n->args[0]};
  args.insert(args.end(), indices->args.begin(), indices->args.end());
  auto r = call(arena.make<GlobalRefNode>(helper), std::move(args), Value());
  r->loc = n->loc;
  return r;
}

Node* Analyzer::analyze_seq(Value forms, Scope* s, Value whole) {
  if (forms.is_null()) return void_node();
  if (is_pair(forms) && cdr(forms).is_null()) return analyze(car(forms), s);
  auto seq = arena.make<SeqNode>();
  seq->loc = Compiler::location_of(whole);
  for (Value l = forms; is_pair(l); l = cdr(l)) seq->body.push_back(analyze(car(l), s));
  return seq;
}

// ---------------------------------------------------------------------------
// Bodies: internal definitions become a letrec* over the whole body.
// ---------------------------------------------------------------------------

namespace {
struct BodyItem {
  Var* var = nullptr;            // a definition's variable (or null: an expression)
  std::vector<Var*> vars;        // define-values
  Value form;                    // the expression (or definition's value form)
  bool is_values = false;
  bool is_lambda_def = false;    // (define (f ...) ...) or (define f (lambda ...))
  Value lambda_formals, lambda_body, whole;
  Value definition;              // the definition form itself
};
}  // namespace

Node* Analyzer::analyze_body(Value forms, Scope* outer, Value whole) {
  if (forms.is_null()) bad_syntax(whole);
  Scope* s = new_scope(outer);
  std::vector<BodyItem> items;
  RootedValues pending(I.heap);  // forms still to examine, in order (a stack, reversed)
  std::vector<size_t> pending_depth;  // expansion_depth_ at which each was found
  {
    std::vector<Value> fl;
    for (Value l = forms; is_pair(l); l = cdr(l)) fl.push_back(car(l));
    for (auto it = fl.rbegin(); it != fl.rend(); ++it) {
      pending.push_back(*it);
      pending_depth.push_back(expansion_depth_);
    }
  }
  const size_t body_depth = expansion_depth_;
  bool any_def = false;
  Value sym_define = I.sym.define;
  Value sym_begin = I.intern("begin");
  Value sym_include = I.intern("include");
  Value sym_define_values = I.intern("define-values");
  Value sym_define_syntax = I.intern("define-syntax");
  Value sym_define_syntax_rule = I.intern("define-syntax-rule");
  Value sym_define_macro = I.intern("define-macro");
  Value sym_lambda = I.sym.lambda;
  while (!pending.empty()) {
    Value f = pending.back();
    pending.pop_back();
    expansion_depth_ = pending_depth.back();
    pending_depth.pop_back();
    bool expanded = true;
    while (expanded) f = expand_head(f, s, &expanded);
    if (is_pair(f) && is_identifier(car(f))) {
      Value h = car(f);
      bool is_include = refers_to(h, s, sym_include);
      if (refers_to(h, s, sym_begin) || is_include) {
        // (begin form ...) and (include "file" ...) splice their forms into the body
        Value spliced = is_include ? root(include_forms(I, f)) : cdr(f);
        std::vector<Value> sub;
        for (Value l = spliced; is_pair(l); l = cdr(l)) sub.push_back(car(l));
        for (auto it = sub.rbegin(); it != sub.rend(); ++it) {
          pending.push_back(*it);
          pending_depth.push_back(expansion_depth_);
        }
        continue;
      }
      if (refers_to(h, s, sym_define)) {
        any_def = true;
        DefineParts d = define_parts(f);
        BodyItem item;
        item.whole = f;
        item.definition = f;
        item.var = new_var(d.id, s);
        if (d.procedure) {
          item.is_lambda_def = true;
          item.lambda_formals = d.formals;
          item.lambda_body = d.body;
        } else {
          item.form = d.expr;
          if (is_pair(item.form) && is_identifier(car(item.form)) && refers_to(car(item.form), s, sym_lambda) &&
              is_pair(cdr(item.form)) && is_pair(cdr(cdr(item.form)))) {
            item.is_lambda_def = true;
            item.lambda_formals = car(cdr(item.form));
            item.lambda_body = cdr(cdr(item.form));
            item.whole = item.form;
          }
        }
        item.var->letrec = true;
        items.push_back(item);
        continue;
      }
      if (refers_to(h, s, sym_define_values)) {
        any_def = true;
        if (list_length(f, f) != 3) bad_syntax(f);
        f = proper_define_values(*this, f);
        BodyItem item;
        item.is_values = true;
        item.whole = f;
        item.definition = f;
        for (Value l = car(cdr(f)); is_pair(l); l = cdr(l)) {
          Var* v = new_var(car(l), s);
          v->letrec = true;
          item.vars.push_back(v);
        }
        item.form = car(cdr(cdr(f)));
        items.push_back(item);
        continue;
      }
      if (refers_to(h, s, sym_define_syntax) || refers_to(h, s, sym_define_syntax_rule) ||
          refers_to(h, s, sym_define_macro)) {
        // Local macro: bind it in this body's scope.
        auto [name, macro] = macro_definition(I, *this, f, s);
        s->bindings.push_back(Binding{root(name), nullptr, root(macro)});
        continue;
      }
    }
    BodyItem item;
    item.form = root(f);
    items.push_back(item);
  }
  expansion_depth_ = body_depth;
  if (items.empty() || items.back().var || items.back().is_values) {
    // Racket: a body must end with an expression
    std::string msg = "begin (possibly implicit): the last form is not an expression";
    Value last = items.empty() ? kFalse : items.back().definition;
    if (items.empty())
      for (Value l = forms; is_pair(l); l = cdr(l)) last = car(l);
    msg += "\n  at: " + print_to_string(I, strip_aliases(I, last), PrintStyle::Write);
    msg += "\n  in: " + print_to_string(I, strip_aliases(I, I.heap.cons(I.intern("begin"), forms)), PrintStyle::Write);
    std::string where = I.format_srcloc(Compiler::location_of(whole));
    throw_exn(I, ExnKind::Syntax, where.empty() ? msg : where + ": " + msg);
  }
  if (!any_def) {
    if (items.size() == 1) return analyze(items[0].form, s);
    auto seq = arena.make<SeqNode>();
    seq->loc = Compiler::location_of(whole);
    for (auto& it : items) seq->body.push_back(analyze(it.form, s));
    return seq;
  }
  auto rec = arena.make<LetrecNode>();
  rec->loc = Compiler::location_of(whole);
  auto seq = arena.make<SeqNode>();
  for (auto& it : items) {
    if (it.var) rec->vars.push_back(it.var);
    for (Var* v : it.vars) rec->vars.push_back(v);
  }
  for (auto& it : items) {
    if (it.var) {
      Node* val;
      if (it.is_lambda_def) {
        val = analyze_lambda(it.lambda_formals, it.lambda_body, s, identifier_symbol(it.var->name), it.whole, it.var);
      } else if (it.form.is_empty_slot()) {
        val = constant(kUndefined);
      } else {
        val = analyze(it.form, s);
        if (val->kind == NodeKind::Lambda) {
          auto* ln = static_cast<LambdaNode*>(val);
          if (!ln->name.is_object()) ln->name = identifier_symbol(it.var->name);
        }
      }
      seq->body.push_back(arena.make<LocalSetNode>(it.var, val, true));
    } else if (it.is_values) {
      // (call-with-values (lambda () e) (lambda (t ...) (set! v t) ...))
      Scope* ts = new_scope(s);
      auto consumer = arena.make<LambdaNode>();
      consumer->parent = current_lambda;
      LambdaNode* saved = current_lambda;
      Scope* cs = new_scope(s, consumer);
      current_lambda = consumer;
      auto body = arena.make<SeqNode>();
      for (Var* v : it.vars) {
        Var* t = new_var(gensym("t"), cs);
        consumer->params.push_back(t);
        consumer->defaults.push_back(nullptr);
        ++consumer->nreq;
        body->body.push_back(arena.make<LocalSetNode>(v, local_ref(t, cs), true));
      }
      body->body.push_back(void_node());
      consumer->nslots += 2;  // frame info after the parameters
      consumer->body = body;
      current_lambda = saved;
      (void)ts;
      auto producer = arena.make<LambdaNode>();
      producer->parent = current_lambda;
      producer->nslots = 2;
      current_lambda = producer;
      Scope* ps = new_scope(s, producer);
      producer->body = analyze(it.form, ps);
      current_lambda = saved;
      seq->body.push_back(primitive_call("call-with-values", {producer, consumer}, it.whole));
    } else {
      seq->body.push_back(analyze(it.form, s));
    }
  }
  rec->body = seq;
  return rec;
}

// ---------------------------------------------------------------------------
// Lambda lists: required, [optional default], #:keyword id / [id default], . rest
// ---------------------------------------------------------------------------

LambdaNode* Analyzer::analyze_lambda(Value formals, Value body, Scope* s, Value name, Value whole, Var* self) {
  auto lam = arena.make<LambdaNode>();
  lam->loc = Compiler::location_of(whole);
  lam->parent = current_lambda;
  if (name.is_object()) lam->name = root(name);
  if (self) self->self_lambda = lam;
  LambdaNode* saved = current_lambda;
  current_lambda = lam;
  Scope* ps = new_scope(s, lam);

  // Racket's wording differs between (define (f ...) ...) and (lambda ...).
  bool in_define = is_pair(whole) && is_identifier(car(whole)) && identifier_symbol(car(whole)) == I.sym.define;
  const char* for_arg = in_define ? " for procedure argument" : "";
  Var* rest = nullptr;
  Value l = formals;
  bool seen_opt = false;
  std::vector<Value> param_names, keywords_seen;
  auto check_dup = [&](Value id) {
    for (Value p : param_names)
      if (p == id) bad_syntax(whole, in_define ? "duplicate argument identifier" : "duplicate argument name", id);
    param_names.push_back(id);
  };
  // First collect names so defaults can see earlier parameters: bind in order.
  std::vector<std::pair<Value, Value>> order;  // (id, default or empty) for req/opt
  struct KeySpec { Value kw, id, dflt; bool has_default; };
  std::vector<KeySpec> keyspecs;
  std::vector<int> kinds;  // 0 req, 1 opt
  auto is_id_with_default = [](Value p) {
    return is_pair(p) && is_identifier(car(p)) && is_pair(cdr(p)) && cdr(cdr(p)).is_null();
  };
  for (; is_pair(l); l = cdr(l)) {
    Value p = car(l);
    if (is_keyword(p)) {
      for (Value k : keywords_seen)
        if (k == p) bad_syntax(whole, "duplicate keyword for argument", p);
      keywords_seen.push_back(p);
      if (!is_pair(cdr(l))) bad_syntax(whole, "missing argument identifier after keyword", p);
      l = cdr(l);
      Value spec = car(l);
      if (is_identifier(spec)) {
        check_dup(spec);
        keyspecs.push_back({p, spec, Value(), false});
      } else if (is_id_with_default(spec)) {
        check_dup(car(spec));
        keyspecs.push_back({p, car(spec), car(cdr(spec)), true});
      } else {
        bad_syntax(whole, "after keyword, not an identifier or identifier with default", spec);
      }
      continue;
    }
    if (is_identifier(p)) {
      if (seen_opt) bad_syntax(whole, "default-value expression missing", p);
      check_dup(p);
      order.emplace_back(p, Value());
      kinds.push_back(0);
    } else if (is_id_with_default(p)) {
      seen_opt = true;
      check_dup(car(p));
      order.emplace_back(car(p), car(cdr(p)));
      kinds.push_back(1);
    } else {
      bad_syntax(whole, std::string("not an identifier, identifier with default, or keyword") + for_arg, p);
    }
  }
  Value rest_id;
  if (!l.is_null()) {
    if (!is_identifier(l)) bad_syntax(whole, in_define ? "not an identifier for procedure argument" : "bad argument sequence", l);
    check_dup(l);
    rest_id = l;
  }
  // Slots: required, optional, rest, keywords. Bind in that order; defaults
  // are analyzed with the parameters bound so far visible (Racket's rule is
  // that a default sees the earlier parameters).
  std::vector<Var*> vars;
  std::vector<Value> defaults;
  for (size_t i = 0; i < order.size(); ++i) {
    if (kinds[i] == 0) ++lam->nreq;
    else ++lam->nopt;
  }
  // Create all vars first (slots must be contiguous), but keep them out of
  // scope until their turn.
  for (auto& [id, d] : order) {
    Var* v = arena.var(root(id));
    v->owner = lam;
    v->slot = lam->nslots++;
    vars.push_back(v);
    defaults.push_back(d);
  }
  if (rest_id.is_object()) {
    rest = arena.var(root(rest_id));
    rest->owner = lam;
    rest->slot = lam->nslots++;
    lam->rest = true;
  }
  std::vector<Var*> keyvars;
  for (auto& k : keyspecs) {
    Var* v = arena.var(root(k.id));
    v->owner = lam;
    v->slot = lam->nslots++;
    keyvars.push_back(v);
    lam->keywords.push_back(k.kw);
    lam->key_required.push_back(!k.has_default);
  }
  // Frame info occupies two slots after the parameters.
  lam->nslots += 2;
  for (size_t i = 0; i < vars.size(); ++i) {
    lam->params.push_back(vars[i]);
    lam->defaults.push_back(defaults[i].is_empty_slot() ? nullptr : analyze(defaults[i], ps));
    ps->bindings.push_back(Binding{vars[i]->name, vars[i], Value()});
  }
  if (rest) {
    lam->params.push_back(rest);
    lam->defaults.push_back(nullptr);
    ps->bindings.push_back(Binding{rest->name, rest, Value()});
  }
  for (size_t i = 0; i < keyvars.size(); ++i) {
    lam->params.push_back(keyvars[i]);
    lam->defaults.push_back(keyspecs[i].has_default ? analyze(keyspecs[i].dflt, ps) : nullptr);
    ps->bindings.push_back(Binding{keyvars[i]->name, keyvars[i], Value()});
  }
  lam->body = analyze_body(body, ps, whole);
  current_lambda = saved;
  return lam;
}

LambdaNode* Analyzer::analyze_toplevel(Value form) {
  auto lam = arena.make<LambdaNode>();
  lam->loc = Compiler::location_of(form);
  lam->nslots = 2;
  lam->toplevel = true;
  current_lambda = lam;
  Scope* s = new_scope(nullptr, lam);
  toplevel_form = form;
  lam->body = analyze(form, s);
  current_lambda = nullptr;
  return lam;
}

}  // namespace ergo
