// program_forms.cpp — the program forms (:act :test :begin :choose :conc ...) as native macros.
#include "front/compiler.hpp"
#include "front/macro_util.hpp"
#include "ergo/program.hpp"

namespace ergo {

namespace {

// The name a program prints with: the location of the form that built it,
// as Racket names a procedure made at a source location.
// An uninterned symbol, so that the procedure a form makes can be named by
// the very symbol of its node (see make_program1); #f where the form has no
// location.
Value location_name(FormBuilder& B, Value form) {
  SrcLoc loc = Compiler::location_of(form);
  if (!loc.known()) return kFalse;
  const std::string& file = B.I.file_name(loc.file);
  if (file.empty()) return kFalse;
  size_t slash = file.rfind('/');
  std::string base = slash == std::string::npos ? file : file.substr(slash + 1);
  return B.keep(B.I.symbols.uninterned(".../" + base + ":" + std::to_string(loc.line) + ":" + std::to_string(loc.col)));
}

// (%named-lambda name formals body ...): the procedure of a one-procedure
// node, named by the node's name; and the name as the constructor's argument.
Value node_lambda(FormBuilder& B, Value name, Value formals, Value body_list) {
  return B.located(B.cons(B.kw("%named-lambda"), B.cons(name, B.cons(formals, body_list))));
}
Value name_arg(FormBuilder& B, Value name) { return name.is_false() ? kFalse : B.quote(name); }

Value args_of(Value form) { return cdr(form); }

std::vector<Value> parts(Interp& I, Value form) { return list_elements(I, cdr(form), form); }

void need(Interp& I, Value form, bool ok) {
  if (!ok) I.compiler().syntax_error(form, "bad syntax");
}

// (begin-form p ...) as data: (:begin p ...) with this form's location
Value begin_of(FormBuilder& B, Value body_list) { return B.located(B.cons(B.kw(":begin"), body_list)); }

// (:test e) (:act e) (:>> e ...) (:<< e ...)
Value one_thunk(Interp& I, Value form, const char* ctor, bool single) {
  FormBuilder B(I, form);
  auto ps = parts(I, form);
  if (single) need(I, form, ps.size() == 1);
  Value name = location_name(B, form);
  Value th = node_lambda(B, name, kNull, args_of(form));
  return B.located(B.list({B.kw(ctor), th, name_arg(B, name)}));
}
Value m_test(Interp& I, Value* a, int) { return one_thunk(I, a[0], "%p-test", true); }
Value m_act(Interp& I, Value* a, int) { return one_thunk(I, a[0], "%p-act", true); }
Value m_pre(Interp& I, Value* a, int) { return one_thunk(I, a[0], "%p-pre", false); }
Value m_post(Interp& I, Value* a, int) { return one_thunk(I, a[0], "%p-post", false); }

// The condition of a node and the program it selects are evaluated at the
// same moment (the program's parts when the condition has chosen them), so
// one procedure of no arguments does both: the machine makes one call per
// :if, :when, :unless or :while step, and the node is that one closure.
// (lambda () (if c p q)); for :when and the others, the branch that runs
// nothing is #f, which no program expression gives (a body is a :begin,
// which checks its parts are programs).
Value chooser(FormBuilder& B, Value name, Value c, Value then, Value otherwise) {
  return node_lambda(B, name, kNull, B.list({B.list({B.kw("if"), c, then, otherwise})}));
}

// (:if c p q): the chooser gives p or q
Value m_if(Interp& I, Value* a, int) {
  Value form = a[0];
  FormBuilder B(I, form);
  auto ps = parts(I, form);
  need(I, form, ps.size() == 3);
  Value name = location_name(B, form);
  return B.located(B.list({B.kw("%p-if"), chooser(B, name, ps[0], ps[1], ps[2]), name_arg(B, name)}));
}

// The body of a chooser: (:begin p ...), or for several parts (%p-then
// name p ...), which the machine takes apart without a sequence node
// (ErgoState::then_slot).
Value chooser_body(FormBuilder& B, Value body_list) {
  if (!is_pair(body_list) || !is_pair(cdr(body_list))) return begin_of(B, body_list);
  Value name = location_name(B, B.located(B.cons(B.kw(":begin"), body_list)));
  return B.located(B.cons(B.kw("%p-then"), B.cons(name_arg(B, name), body_list)));
}

// (:when c p ...) (:unless c p ...): the chooser gives the body, or #f
Value when_unless(Interp& I, Value form, const char* ctor, bool when) {
  FormBuilder B(I, form);
  auto ps = parts(I, form);
  need(I, form, ps.size() >= 1);
  Value body = chooser_body(B, cdr(cdr(form)));
  Value name = location_name(B, form);
  Value sel = when ? chooser(B, name, ps[0], body, kFalse) : chooser(B, name, ps[0], kFalse, body);
  return B.located(B.list({B.kw(ctor), sel, name_arg(B, name)}));
}
Value m_when(Interp& I, Value* a, int) { return when_unless(I, a[0], "%p-when", true); }
Value m_unless(Interp& I, Value* a, int) { return when_unless(I, a[0], "%p-unless", false); }

// (:let ((v e) ...) p ...) and (:let name ((v e) ...) p ...)
Value m_let(Interp& I, Value* a, int) {
  Value form = a[0];
  FormBuilder B(I, form);
  auto ps = parts(I, form);
  need(I, form, ps.size() >= 1);
  Value let_form;
  if (is_identifier(ps[0])) {
    need(I, form, ps.size() >= 2);
    Value body = begin_of(B, cdr(cdr(cdr(form))));
    let_form = B.located(B.list({B.kw("let"), ps[0], ps[1], body}));
  } else {
    Value body = begin_of(B, cdr(cdr(form)));
    let_form = B.located(B.list({B.kw("let"), ps[0], body}));
  }
  Value name = location_name(B, form);
  return B.located(B.list({B.kw("%p-delay"), node_lambda(B, name, kNull, B.list({let_form})), name_arg(B, name)}));
}

// (:begin p ...) (:atomic p ...): the parts are evaluated now. (:begin p)
// is p itself and (:begin) is :nil, as in the book's implementation; the
// constructor still checks that p is a program.
Value sequence(Interp& I, Value form, const char* ctor) {
  FormBuilder B(I, form);
  auto ps = parts(I, form);
  if (std::string_view(ctor) == "%p-begin") {
    if (ps.empty()) return B.kw(":nil");
    if (ps.size() == 1) return B.located(B.list({B.kw("%p-check-program"), ps[0]}));
  }
  return B.located(B.cons(B.kw(ctor), B.cons(name_arg(B, location_name(B, form)), cdr(form))));
}
Value m_begin(Interp& I, Value* a, int) { return sequence(I, a[0], "%p-begin"); }
Value m_atomic(Interp& I, Value* a, int) { return sequence(I, a[0], "%p-atomic"); }

// (:choose p ...) (:conc p ...) (:monitor p ...): each part as a thunk
Value thunks(Interp& I, Value form, const char* ctor) {
  FormBuilder B(I, form);
  auto ps = parts(I, form);
  std::vector<Value> out{B.kw(ctor), name_arg(B, location_name(B, form))};
  for (Value p : ps) out.push_back(B.located(B.thunk(p)));
  return B.located(B.list_from(out));
}
Value m_choose(Interp& I, Value* a, int) { return thunks(I, a[0], "%p-choose"); }
Value m_conc(Interp& I, Value* a, int) { return thunks(I, a[0], "%p-conc"); }
Value m_monitor(Interp& I, Value* a, int) { return thunks(I, a[0], "%p-monitor"); }

// (:for-all v e p ...) (:for-some v e p ...)
Value for_form(Interp& I, Value form, const char* ctor) {
  FormBuilder B(I, form);
  auto ps = parts(I, form);
  need(I, form, ps.size() >= 2 && is_identifier(ps[0]));
  Value body = begin_of(B, cdr(cdr(cdr(form))));
  Value proc = B.located(B.lambda(B.list({ps[0]}), B.list({body})));
  return B.located(B.list({B.kw(ctor), B.located(B.thunk(ps[1])), proc, name_arg(B, location_name(B, form))}));
}
Value m_for_all(Interp& I, Value* a, int) { return for_form(I, a[0], "%p-for-all"); }
// (:for-some v e (:act v)) (plain symbols, as written) is marked for the
// machine, which then takes each element as the action without building
// the body's program
Value m_for_some(Interp& I, Value* a, int) {
  Value form = a[0], rest = cdr(form);
  bool acts = false;
  if (is_pair(rest) && is_pair(cdr(rest)) && is_pair(cdr(cdr(rest))) && cdr(cdr(cdr(rest))).is_null()) {
    Value v = car(rest), body = car(cdr(cdr(rest)));
    acts = is_symbol(v) && is_pair(body) && car(body) == I.intern(":act") && is_pair(cdr(body)) &&
           car(cdr(body)) == v && cdr(cdr(body)).is_null();
  }
  return for_form(I, form, acts ? "%p-for-some-act" : "%p-for-some");
}

// (:while c p ...) (:until c p ...): the chooser gives the body of the next
// round, or #f when the loop ends
Value loop_form(Interp& I, Value form, bool until) {
  FormBuilder B(I, form);
  auto ps = parts(I, form);
  need(I, form, ps.size() >= 1);
  Value body = chooser_body(B, cdr(cdr(form)));
  Value name = location_name(B, form);
  Value sel = until ? chooser(B, kFalse, ps[0], kFalse, body) : chooser(B, kFalse, ps[0], body, kFalse);
  return B.located(B.list({B.kw("%p-while"), sel, Value::boolean(until), name_arg(B, name)}));
}
Value m_while(Interp& I, Value* a, int) { return loop_form(I, a[0], false); }
Value m_until(Interp& I, Value* a, int) { return loop_form(I, a[0], true); }

// (:star p ...) (:search p ...)
Value body_thunk_form(Interp& I, Value form, const char* ctor) {
  FormBuilder B(I, form);
  parts(I, form);
  Value body = begin_of(B, cdr(form));
  Value name = location_name(B, form);
  return B.located(B.list({B.kw(ctor), node_lambda(B, name, kNull, B.list({body})), name_arg(B, name)}));
}
Value m_star(Interp& I, Value* a, int) { return body_thunk_form(I, a[0], "%p-star"); }
Value m_search(Interp& I, Value* a, int) { return body_thunk_form(I, a[0], "%p-search"); }

// (:wait) (:wait seconds)
Value m_wait(Interp& I, Value* a, int) {
  Value form = a[0];
  FormBuilder B(I, form);
  auto ps = parts(I, form);
  need(I, form, ps.size() <= 1);
  Value secs = ps.empty() ? kFalse : B.located(B.thunk(ps[0]));
  return B.located(B.list({B.kw("%p-wait"), secs, name_arg(B, location_name(B, form))}));
}

// (::act e): :act with messages on standard error on success and failure
Value m_trace_act(Interp& I, Value* a, int) {
  Value form = a[0];
  FormBuilder B(I, form);
  auto ps = parts(I, form);
  need(I, form, ps.size() == 1);
  Value e = ps[0];
  Value post = B.located(B.list({B.kw(":<<"), B.list({B.kw("eprintf"), B.str("Failure at action ~a\n"), e})}));
  Value act = B.located(B.list({B.kw(":act"), e}));
  Value pre = B.located(B.list({B.kw(":>>"), B.list({B.kw("eprintf"), B.str("Success at action ~a\n"), e})}));
  return B.located(B.list({B.kw(":begin"), post, act, pre}));
}

// (::test c): :test with messages naming the condition
Value m_trace_test(Interp& I, Value* a, int) {
  Value form = a[0];
  FormBuilder B(I, form);
  auto ps = parts(I, form);
  need(I, form, ps.size() == 1);
  Value c = ps[0];
  Value qc = B.quote(strip_aliases(I, c));
  Value post = B.located(B.list({B.kw(":<<"), B.list({B.kw("eprintf"), B.str("Failure at test of ~a\n"), qc})}));
  Value test = B.located(B.list({B.kw(":test"), c}));
  Value pre = B.located(B.list({B.kw(":>>"), B.list({B.kw("eprintf"), B.str("Success at test of ~a\n"), qc})}));
  return B.located(B.list({B.kw(":begin"), post, test, pre}));
}

}  // namespace

void register_program_forms(Interp& I) {
  Compiler& C = I.compiler();
  C.define_native_macro(":test", m_test);
  C.define_native_macro(":act", m_act);
  C.define_native_macro(":>>", m_pre);
  C.define_native_macro(":<<", m_post);
  C.define_native_macro(":if", m_if);
  C.define_native_macro(":when", m_when);
  C.define_native_macro(":unless", m_unless);
  C.define_native_macro(":let", m_let);
  C.define_native_macro(":begin", m_begin);
  C.define_native_macro(":atomic", m_atomic);
  C.define_native_macro(":choose", m_choose);
  C.define_native_macro(":conc", m_conc);
  C.define_native_macro(":monitor", m_monitor);
  C.define_native_macro(":for-all", m_for_all);
  C.define_native_macro(":for-some", m_for_some);
  C.define_native_macro(":while", m_while);
  C.define_native_macro(":until", m_until);
  C.define_native_macro(":star", m_star);
  C.define_native_macro(":search", m_search);
  C.define_native_macro(":wait", m_wait);
  C.define_native_macro("::act", m_trace_act);
  C.define_native_macro("::test", m_trace_test);
}

}  // namespace ergo
