// macros.cpp — defining macros (define-syntax, define-syntax-rule, define-macro) and expanding their uses.
#include "front/macros.hpp"

#include "front/eval.hpp"
#include "front/analyzer.hpp"
#include "front/macro_util.hpp"
#include "front/syntax_rules.hpp"

namespace ergo {

namespace {

bool head_is(Value form, std::string_view name) {
  return is_pair(form) && is_identifier(car(form)) && symbol_name(identifier_symbol(car(form))) == name;
}

Value env_token(Scope* env) { return env == nullptr || env->parent == nullptr ? kTrue : Analyzer::scope_token(env); }

// (define-syntax-rule (name . pattern) template)
std::pair<Value, Value> syntax_rule_definition(Interp& I, Analyzer& A, Value form, Scope* env) {
  Value rest = cdr(form);
  if (!is_pair(rest)) macro_syntax_error(I, form, "bad syntax");
  Value pat = car(rest);
  if (!is_pair(pat) || !is_identifier(car(pat))) macro_syntax_error(I, form, "invalid pattern", pat);
  if (!is_pair(cdr(rest))) macro_syntax_error(I, form, "missing template");
  if (!cdr(cdr(rest)).is_null()) macro_syntax_error(I, form, "too many forms", car(cdr(cdr(rest))));
  Value tmpl = car(cdr(rest));
  Value rules = A.root(I.list({I.intern("syntax-rules"), kNull, I.list({pat, tmpl})}));
  Value spec = make_syntax_rules(I, rules, env_token(env));
  return {car(pat), I.compiler().make_macro(spec, MacroKind::SyntaxRules, car(pat))};
}

// (define-macro (name . formals) body ...) or (define-macro name procedure-expr):
// the procedure receives the operands of each use, as data.
std::pair<Value, Value> define_macro_definition(Interp& I, Analyzer& A, Value form) {
  Value rest = cdr(form);
  if (!is_pair(rest) || !is_pair(cdr(rest))) macro_syntax_error(I, form, "bad syntax");
  Value target = car(rest);
  Value name, proc_form;
  if (is_pair(target)) {
    name = car(target);
    if (!is_identifier(name)) macro_syntax_error(I, form, "expected an identifier for the macro name", name);
    proc_form = A.root(I.heap.cons(I.sym.lambda, I.heap.cons(cdr(target), cdr(rest))));
  } else {
    if (!is_identifier(target)) macro_syntax_error(I, form, "expected an identifier for the macro name", target);
    if (!cdr(cdr(rest)).is_null()) macro_syntax_error(I, form, "bad syntax");
    name = target;
    proc_form = car(cdr(rest));
  }
  Value proc = eval(I, strip_aliases(I, proc_form));
  return {name, I.compiler().make_macro(proc, MacroKind::Procedure, name)};
}

// (define-syntax name transformer) or (define-syntax (name form) body ...)
std::pair<Value, Value> define_syntax_definition(Interp& I, Analyzer& A, Value form, Scope* env) {
  Value rest = cdr(form);
  if (!is_pair(rest)) macro_syntax_error(I, form, "bad syntax");
  Value target = car(rest);
  Value name = target, rhs;
  if (is_pair(target)) {
    name = car(target);
    if (!is_identifier(name) || !is_pair(cdr(rest))) macro_syntax_error(I, form, "bad syntax");
    rhs = A.root(I.heap.cons(I.sym.lambda, I.heap.cons(cdr(target), cdr(rest))));
  } else {
    if (!is_identifier(target)) macro_syntax_error(I, form, "bad syntax", target);
    if (!is_pair(cdr(rest))) macro_syntax_error(I, form, "bad syntax (missing expression after identifier)");
    if (!cdr(cdr(rest)).is_null()) macro_syntax_error(I, form, "bad syntax (multiple expressions after identifier)");
    rhs = car(cdr(rest));
  }
  if (head_is(rhs, "syntax-rules")) {
    Value spec = make_syntax_rules(I, rhs, env_token(env));
    return {name, I.compiler().make_macro(spec, MacroKind::SyntaxRules, name)};
  }
  if (head_is(rhs, "er-macro-transformer") || head_is(rhs, "syntax-case") || head_is(rhs, "syntax-id-rules"))
    macro_syntax_error(I, form, "unsupported transformer (only syntax-rules and procedures of the form)", rhs);
  // A procedure of the whole form (a datum in, a datum out).
  Value proc = eval(I, strip_aliases(I, rhs));
  return {name, I.compiler().make_macro(proc, MacroKind::FormProcedure, name)};
}

}  // namespace

std::pair<Value, Value> macro_definition(Interp& I, Analyzer& A, Value form, Scope* env) {
  if (head_is(form, "define-syntax-rule")) return syntax_rule_definition(I, A, form, env);
  if (head_is(form, "define-macro")) return define_macro_definition(I, A, form);
  return define_syntax_definition(I, A, form, env);
}

Value expand_macro_use(Interp& I, Value macro, Value form) {
  Generic* m = as_generic(macro);
  Value transformer = m->vals[0];
  switch (MacroKind(m->vals[1].as_fixnum())) {
    case MacroKind::Procedure: {
      // define-macro: the operands, as data, must suit the procedure
      if (!is_pair(form) || proper_length(form) < 0) macro_syntax_error(I, form, "bad form");
      RootedValues args(I.heap);
      for (Value l = cdr(form); is_pair(l); l = cdr(l)) args.push_back(strip_aliases(I, car(l)));
      Value includes = I.call2(I.builtin("procedure-arity-includes?"), transformer,
                               Value::fixnum(int64_t(args.size())));
      if (includes.is_false()) macro_syntax_error(I, form, "bad form");
      return I.apply(transformer, args.vec().data(), int(args.size()));
    }
    case MacroKind::SyntaxRules: return expand_syntax_rules(I, transformer, form);
    case MacroKind::Native:
    case MacroKind::FormProcedure: return I.apply(transformer, &form, 1);
  }
  return form;
}

bool is_define_macro(Value macro) {
  return is_type(macro, Type::Macro) && MacroKind(as_generic(macro)->vals[1].as_fixnum()) == MacroKind::Procedure;
}

}  // namespace ergo
