// bat_forms.cpp — the forms define-fluent, define-fluents, define-action, save-state-excursion.
#include "ergo/bat.hpp"
#include "front/compiler.hpp"
#include "front/macro_util.hpp"
#include "print/printer.hpp"

namespace ergo {

namespace {

[[noreturn]] void bat_error(Interp& I, const std::string& msg) { throw_exn(I, ExnKind::Fail, "BAT-ERROR: " + msg); }

bool is_reserved(Interp& I, Value v) {
  if (!is_keyword(v)) return false;
  std::string_view k = keyword_name(v);
  return k == "prereq" || k == "sensing" || k == "sequential?";
}

// (define-fluent sym val)
Value m_define_fluent(Interp& I, Value* a, int) {
  Value form = a[0];
  FormBuilder B(I, form);
  std::vector<Value> parts = list_elements(I, cdr(form), form);
  if (parts.size() != 2) I.compiler().syntax_error(form, "bad syntax");
  Value sym = identifier_symbol(parts[0]);
  if (is_reserved(I, parts[0])) bat_error(I, print_to_string(I, parts[0], PrintStyle::Display) + " is a reserved name");
  if (!is_symbol(sym)) bat_error(I, print_to_string(I, parts[0], PrintStyle::Display) + " is not a symbol");
  ergo_state(I).register_fluent(sym);
  return B.located(B.list({B.kw("define"), sym, parts[1]}));
}

// (define-fluents sym val ...)
Value m_define_fluents(Interp& I, Value* a, int) {
  Value form = a[0];
  FormBuilder B(I, form);
  std::vector<Value> parts = list_elements(I, cdr(form), form);
  if (parts.size() % 2 != 0) I.compiler().syntax_error(form, "bad syntax (a fluent without a value)");
  std::vector<Value> out{B.kw("begin"), B.list({B.kw("%ergo-reset-states")})};
  for (size_t i = 0; i < parts.size(); i += 2)
    out.push_back(B.located(B.list({B.kw("define-fluent"), parts[i], parts[i + 1]})));
  return B.located(B.list_from(out));
}

// (define-action name-or-pattern [#:prereq e] [#:sensing e] [#:sequential? e] fluent e ...)
Value m_define_action(Interp& I, Value* a, int) {
  Value form = a[0];
  FormBuilder B(I, form);
  ErgoState& E = ergo_state(I);
  std::vector<Value> parts = list_elements(I, cdr(form), form);
  if (parts.empty()) I.compiler().syntax_error(form, "bad syntax");
  Value pat = parts[0];
  Value name;
  Value params = kNull;
  if (is_identifier(pat)) {
    name = identifier_symbol(pat);
  } else {
    bool ok = is_pair(pat);
    for (Value l = pat; ok && is_pair(l); l = cdr(l)) ok = is_identifier(car(l));
    if (ok) {
      Value l = pat;
      for (; is_pair(l); l = cdr(l)) {}
      ok = l.is_null();
    }
    if (!ok) bat_error(I, "Improper action pattern " + print_to_string(I, strip_aliases(I, pat), PrintStyle::Display));
    name = identifier_symbol(car(pat));
    params = cdr(pat);
  }
  if ((parts.size() - 1) % 2 != 0) I.compiler().syntax_error(form, "bad syntax (a keyword or fluent without a value)");
  Value prereq = kFalse, sensing = kFalse;
  Value prereq_expr = kFalse, sensing_expr = kFalse;
  bool sequential = false;
  std::vector<Value> effects{B.kw("vector")};
  std::vector<Value> effect_exprs;
  for (size_t i = 1; i < parts.size(); i += 2) {
    Value key = parts[i], expr = parts[i + 1];
    if (is_keyword(key)) {
      std::string_view k = keyword_name(key);
      if (k == "prereq") {
        prereq = B.located_like(B.lambda(params, B.list({expr})), expr);  // #:why shows where it is
        prereq_expr = expr;
      } else if (k == "sensing") {
        sensing = B.lambda(params, B.list({expr}));
        sensing_expr = expr;
      } else if (k == "sequential?") {
        // as in the book's implementation, giving the keyword at all selects
        // sequential effects
        sequential = true;
      } else {
        I.compiler().syntax_error(form, "bad syntax (unknown keyword #:" + std::string(k) + ")");
      }
      continue;
    }
    Value fl = identifier_symbol(key);
    if (!E.is_fluent(fl)) bat_error(I, print_to_string(I, strip_aliases(I, key), PrintStyle::Display) + " is not defined as a fluent");
    effects.push_back(B.list({B.kw("%ergo-fluent-cell"), B.quote(fl)}));
    effects.push_back(B.lambda(params, B.list({expr})));
    effect_exprs.push_back(expr);
  }
  // The same parts over every state of a set S (bat.hpp): one procedure
  // call runs the whole loop, the expressions inline in it.
  Value S = B.keep(I.symbols.uninterned("states"));
  Value P = B.keep(I.symbols.uninterned("puts"));
  Value multi_prereq = kFalse, multi_sensing = kFalse;
  if (!prereq_expr.is_false())
    multi_prereq = B.lambda(B.cons(S, params), B.list({B.list({B.kw("%ergo-known-in"), S, prereq_expr})}));
  if (!sensing_expr.is_false())
    multi_sensing = B.lambda(B.cons(S, B.cons(P, params)),
                             B.list({B.list({B.kw("%ergo-each-state"), S,
                                             B.list({B.kw("%ergo-put!"), P, Value::fixnum(0), sensing_expr})})}));
  Value multi_body;
  if (sequential || effect_exprs.empty()) {
    std::vector<Value> loop{B.kw(sequential ? "%ergo-each-state-all" : "%ergo-each-state"), S};
    for (size_t j = 0; j < effect_exprs.size(); ++j)
      loop.push_back(B.list({B.kw(sequential ? "%ergo-put-seq!" : "%ergo-put!"), P, Value::fixnum(int64_t(j)), effect_exprs[j]}));
    multi_body = B.list_from(loop);
  } else {
    // (let ((sc (%ergo-scan S)))
    //   (when (%ergo-next! sc)
    //     (let loop () (%ergo-put! P 0 e0) ... (when (%ergo-put-next! P k ek sc) (loop)))))
    Value sc = B.keep(I.symbols.uninterned("scan"));
    Value loop = B.keep(I.symbols.uninterned("loop"));
    size_t k = effect_exprs.size() - 1;
    std::vector<Value> body{B.kw("let"), loop, kNull};
    for (size_t j = 0; j < k; ++j)
      body.push_back(B.list({B.kw("%ergo-put!"), P, Value::fixnum(int64_t(j)), effect_exprs[j]}));
    body.push_back(B.list({B.kw("when"),
                           B.list({B.kw("%ergo-put-next!"), P, Value::fixnum(int64_t(k)), effect_exprs[k], sc}),
                           B.list({loop})}));
    multi_body = B.list({B.kw("let"), B.list({B.list({sc, B.list({B.kw("%ergo-scan"), S})})}),
                         B.list({B.kw("when"), B.list({B.kw("%ergo-next!"), sc}), B.list_from(body)})});
  }
  Value multi_effects = B.lambda(B.cons(S, B.cons(P, params)), B.list({multi_body}));
  Value definer;
  if (is_identifier(pat)) {
    definer = B.list({B.kw("define"), name, B.quote(name)});
  } else {
    Value rest = B.sym("args");
    definer = B.list({B.kw("define"), B.cons(name, rest), B.list({B.kw("cons"), B.quote(name), rest})});
  }
  Value reg = B.list({B.kw("%ergo-define-action"), B.quote(name), prereq, sensing, Value::boolean(sequential),
                      B.located(B.list_from(effects)), multi_prereq, multi_sensing, multi_effects});
  return B.located(B.list({B.kw("begin"), B.located(definer), B.located(reg)}));
}

// (save-state-excursion body ...)
Value m_save_state_excursion(Interp& I, Value* a, int) {
  Value form = a[0];
  FormBuilder B(I, form);
  return B.located(B.list({B.kw("%save-state-excursion"), B.located(B.thunk_body(cdr(form)))}));
}

// (with-restore-to state-expr body ...)
Value m_with_restore_to(Interp& I, Value* a, int) {
  Value form = a[0];
  FormBuilder B(I, form);
  if (!is_pair(cdr(form))) I.compiler().syntax_error(form, "bad syntax");
  Value v = B.keep(I.symbols.uninterned("w"));
  Value body = B.cons(B.kw("begin"), cdr(cdr(form)));
  return B.located(B.list({B.kw("let"), B.list({B.list({v, car(cdr(form))})}),
                           B.list({B.kw("begin0"), body, B.list({B.kw("restore-state"), v})})}));
}

}  // namespace

void register_bat_forms(Interp& I) {
  Compiler& C = I.compiler();
  C.define_native_macro("define-fluent", m_define_fluent);
  C.define_native_macro("define-fluents", m_define_fluents);
  C.define_native_macro("define-action", m_define_action);
  C.define_native_macro("save-state-excursion", m_save_state_excursion);
  C.define_native_macro("with-restore-to", m_with_restore_to);
}

}  // namespace ergo
