// control_prims.cpp — procedures of control: errors, parameters, promises, arity, exit, time.
#include <chrono>

#include "core/code.hpp"
#include "core/process_exit.hpp"
#include "print/printer.hpp"
#include "runtime/format.hpp"
#include "data/hash.hpp"
#include "data/procs.hpp"
#include "data/numbers.hpp"
#include "data/port.hpp"
#include "data/structs.hpp"

namespace ergo {

namespace {

Value p_void(Interp&, Value*, int) { return kVoid; }

bool is_procedure(Value v) {
  if (!v.is_object()) return false;
  switch (v.as_object()->type()) {
    case Type::Closure:
    case Type::Primitive:
    case Type::CaseLambda:
    case Type::Continuation:
    case Type::Parameter:
      return true;
    default:
      return false;
  }
}

Value p_procedure_p(Interp& I, Value* a, int) {
  if (is_type(a[0], Type::Struct)) return Value::boolean(!struct_procedure(a[0]).is_false());
  return Value::boolean(is_procedure(a[0]));
}

// (error 'who "fmt" v ...) | (error "message" irritant ...) | (error 'sym)
Value p_error(Interp& I, Value* a, int n) {
  if (is_symbol(a[0])) {
    if (n >= 2 && is_string(a[1])) {
      std::string msg = std::string(symbol_name(a[0])) + ": " + format_directives(I, "error", a[1], a + 2, n - 2);
      throw_exn(I, ExnKind::Fail, msg);
    }
    std::string msg = "error: " + std::string(symbol_name(a[0]));
    for (int i = 1; i < n; ++i) msg += " " + print_to_string(I, a[i], PrintStyle::Print);
    if (n == 1) msg = std::string(symbol_name(a[0]));
    throw_exn(I, ExnKind::Fail, msg);
  }
  if (is_string(a[0])) {
    std::string msg = string_utf8(a[0]);
    for (int i = 1; i < n; ++i) msg += " " + print_to_string(I, a[i], PrintStyle::Print);
    // R7RS error objects keep the message and the irritants apart
    // (error-object-message, lib/ergo/r7rs.scm).
    Value exn = I.make_exn(ExnKind::Fail, msg);
    Value note = I.global_value("%note-error-object");
    if (is_closure(note)) {
      Value args[3] = {exn, a[0], I.list_from(a + 1, size_t(n - 1))};
      I.apply(note, args, 3);
    }
    throw_raise(I, exn);
  }
  std::string msg = "error: " + print_to_string(I, a[0], PrintStyle::Print);
  throw_exn(I, ExnKind::Fail, msg);
}

// (raise-argument-error 'who "expected" v) or (raise-argument-error 'who "expected" k v ...)
Value p_raise_argument_error(Interp& I, Value* a, int n) {
  if (!is_symbol(a[0])) throw_wrong_type(I, "raise-argument-error", "symbol?", a[0]);
  if (!is_string(a[1])) throw_wrong_type(I, "raise-argument-error", "string?", a[1]);
  std::string who(symbol_name(a[0])), expected = string_utf8(a[1]);
  if (n == 3) throw_wrong_type(I, who, expected, a[2]);
  int64_t k;
  if (!num::to_int64(a[2], &k) || k < 0 || k + 3 >= n) throw_wrong_type(I, "raise-argument-error", "exact-nonnegative-integer?", a[2]);
  throw_wrong_type_at(I, who, expected, int(k), a + 3, n - 3);
}

Value p_raise_user_error(Interp& I, Value* a, int n) {
  if (is_symbol(a[0]) && n >= 2 && is_string(a[1])) {
    std::string msg = std::string(symbol_name(a[0])) + ": " + format_directives(I, "raise-user-error", a[1], a + 2, n - 2);
    throw_exn(I, ExnKind::User, msg);
  }
  if (is_string(a[0])) {
    std::string msg = string_utf8(a[0]);
    for (int i = 1; i < n; ++i) msg += " " + print_to_string(I, a[i], PrintStyle::Print);
    throw_exn(I, ExnKind::User, msg);
  }
  throw_exn(I, ExnKind::User, print_to_string(I, a[0], PrintStyle::Display));
}

// (make-parameter v [guard]): as in Racket, the guard converts the values
// given later (by a call or parameterize), not v itself (R7RS converts v
// too; Racket's meaning wins).
Value p_make_parameter(Interp& I, Value* a, int n) {
  Value v = a[0];
  Value guard = n > 1 ? a[1] : kFalse;
  Generic* g = I.heap.make_generic(Type::Parameter, 2, 0);
  g->vals[0] = v;
  g->vals[1] = guard;
  return Value::object(g);
}

Value p_parameter_guard(Interp&, Value* a, int) {
  if (!is_type(a[0], Type::Parameter)) return kFalse;
  return as_generic(a[0])->vals[1];
}

Value p_parameter_p(Interp&, Value* a, int) { return Value::boolean(is_type(a[0], Type::Parameter)); }

// (%parameter-set-raw! p v): store v in p without its guard (parameterize
// has converted it already).
Value p_parameter_set_raw(Interp& I, Value* a, int) {
  if (!is_type(a[0], Type::Parameter)) throw_wrong_type(I, "%parameter-set-raw!", "parameter?", a[0]);
  I.heap.store(a[0].as_object(), &as_generic(a[0])->vals[0], a[1]);
  return kVoid;
}

// Promises: vals [state, value-or-thunk]; state #t forced, #f pending.
Value p_make_lazy_promise(Interp& I, Value* a, int) {
  Generic* g = I.heap.make_generic(Type::Promise, 2, 0);
  g->vals[0] = kFalse;
  g->vals[1] = a[0];
  return Value::object(g);
}
Value p_make_promise(Interp& I, Value* a, int) {
  if (is_type(a[0], Type::Promise)) return a[0];
  Generic* g = I.heap.make_generic(Type::Promise, 2, 0);
  g->vals[0] = kTrue;
  g->vals[1] = a[0];
  return Value::object(g);
}
Value p_force(Interp& I, Value* a, int) {
  Value p = a[0];
  if (!is_type(p, Type::Promise)) return p;
  while (as_generic(p)->vals[0].is_false()) {
    Value thunk = as_generic(p)->vals[1];
    Value r = I.call0(thunk);
    if (as_generic(p)->vals[0].is_true()) break;  // forced re-entrantly
    if (is_type(r, Type::Promise)) {
      // delay-force chain: adopt the inner promise's state
      Generic* inner = as_generic(r);
      I.heap.store(p.as_object(), &as_generic(p)->vals[0], inner->vals[0]);
      I.heap.store(p.as_object(), &as_generic(p)->vals[1], inner->vals[1]);
      continue;
    }
    I.heap.store(p.as_object(), &as_generic(p)->vals[1], r);
    as_generic(p)->vals[0] = kTrue;
  }
  return as_generic(p)->vals[1];
}
Value p_promise_p(Interp&, Value* a, int) { return Value::boolean(is_type(a[0], Type::Promise)); }

Value p_procedure_arity(Interp& I, Value* a, int) {
  Value f = a[0];
  if (is_closure(f)) {
    const CodeInfo* ci = code_info(closure_code(f));
    if (ci->rest) return I.list({I.intern("arity-at-least"), Value::fixnum(ci->nreq)});
    if (ci->nopt) {
      RootedValues xs(I.heap);
      for (int k = ci->nreq; k <= ci->nreq + ci->nopt; ++k) xs.push_back(Value::fixnum(k));
      return I.list_from(xs.vec().data(), xs.size());
    }
    return Value::fixnum(ci->nreq);
  }
  if (is_primitive(f)) {
    auto* info = reinterpret_cast<const PrimitiveInfo*>(as_generic(f)->raw());
    if (info->max_args < 0) return I.list({I.intern("arity-at-least"), Value::fixnum(info->min_args)});
    if (info->max_args == info->min_args) return Value::fixnum(info->min_args);
    RootedValues xs(I.heap);
    for (int k = info->min_args; k <= info->max_args; ++k) xs.push_back(Value::fixnum(k));
    return I.list_from(xs.vec().data(), xs.size());
  }
  if (!is_procedure(f)) throw_wrong_type(I, "procedure-arity", "procedure?", f);
  return I.list({I.intern("arity-at-least"), Value::fixnum(0)});
}

Value p_procedure_arity_includes(Interp& I, Value* a, int) {
  Value f = a[0];
  int64_t k;
  if (!num::to_int64(a[1], &k)) throw_wrong_type(I, "procedure-arity-includes?", "exact-nonnegative-integer?", a[1]);
  if (is_closure(f)) {
    const CodeInfo* ci = code_info(closure_code(f));
    return Value::boolean(k >= ci->nreq && (ci->rest || k <= ci->nreq + ci->nopt));
  }
  if (is_primitive(f)) {
    auto* info = reinterpret_cast<const PrimitiveInfo*>(as_generic(f)->raw());
    return Value::boolean(k >= info->min_args && (info->max_args < 0 || k <= info->max_args));
  }
  if (is_type(f, Type::CaseLambda)) {
    auto g = as_generic(f);
    for (uint32_t i = 1; i < g->nvals; ++i) {
      const CodeInfo* ci = code_info(closure_code(g->vals[i]));
      if (k >= ci->nreq && (ci->rest || k <= ci->nreq + ci->nopt)) return kTrue;
    }
    return kFalse;
  }
  if (is_type(f, Type::Parameter)) return Value::boolean(k <= 1);
  if (!is_procedure(f)) throw_wrong_type(I, "procedure-arity-includes?", "procedure?", f);
  return kTrue;
}

// (exit [v]): Racket's default exit handler: the status is v when v is an
// exact integer from 1 to 255, and 0 for anything else.
Value p_exit(Interp& I, Value* a, int n) {
  int code = 0;
  int64_t c;
  if (n > 0 && a[0].is_fixnum() && num::to_int64(a[0], &c) && c >= 1 && c <= 255) code = int(c);
  flush_all_output_ports(I);
  exit_process(code);
}

Value p_gensym(Interp& I, Value* a, int n) {
  std::string base = "g";
  if (n > 0) {
    if (is_symbol(a[0])) base = std::string(symbol_name(a[0]));
    else if (is_string(a[0])) base = string_utf8(a[0]);
  }
  return I.symbols.uninterned(base + std::to_string(++I.gensym_counter));
}

// (%time-apply thunk) -> prints Racket's time line to current output, returns the values
Value p_time_thunk(Interp& I, Value* a, int) {
  using clock = std::chrono::steady_clock;
  auto t0 = clock::now();
  std::clock_t c0 = std::clock();
  double gc0 = I.heap.stats().gc_ms;
  Value r = I.call0(a[0]);
  double gc1 = I.heap.stats().gc_ms;
  auto t1 = clock::now();
  std::clock_t c1 = std::clock();
  long real = long(std::chrono::duration<double, std::milli>(t1 - t0).count());
  long cpu = long(double(c1 - c0) * 1000.0 / CLOCKS_PER_SEC);
  long gc = long(gc1 - gc0);
  output_port(I).write("cpu time: " + std::to_string(cpu) + " real time: " + std::to_string(real) +
                        " gc time: " + std::to_string(gc) + "\n");
  return r;
}

// The exn hierarchy (kExnTypes in core/error.hpp), each type bound as
// struct:NAME; predicates and accessors come from register_struct_primitives.
void define_exn_types(Interp& I) {
  Value names = I.list({I.intern("message"), I.intern("continuation-marks")});
  Value exn = make_struct_type(I, I.intern("exn"), kFalse, 2, true, false, names);
  I.roots.push_back(exn);
  I.define_global("struct:exn", exn);
  for (const ExnTypeDef& d : kExnTypes) {
    Value super = d.parent_is_exn ? exn : I.exn_type(d.parent);
    Value t = make_struct_type(I, I.intern(d.name), super, 0, true, false, kNull);
    I.roots.push_back(t);
    I.set_exn_type(d.kind, t);
    I.define_global(std::string("struct:") + d.name, t);
  }
}

const PrimDef kControlPrims[] = {
    {"void", p_void, 0, -1},
    {"procedure?", p_procedure_p, 1, 1},
    {"error", p_error, 1, -1},
    {"raise-argument-error", p_raise_argument_error, 3, -1},
    {"raise-user-error", p_raise_user_error, 1, -1},
    {"make-parameter", p_make_parameter, 1, 2},
    {"%parameter-guard", p_parameter_guard, 1, 1},
    {"parameter?", p_parameter_p, 1, 1},
    {"%parameter-set-raw!", p_parameter_set_raw, 2, 2},
    {"%make-lazy-promise", p_make_lazy_promise, 1, 1},
    {"make-promise", p_make_promise, 1, 1},
    {"force", p_force, 1, 1},
    {"promise?", p_promise_p, 1, 1},
    {"procedure-arity", p_procedure_arity, 1, 1},
    {"procedure-arity-includes?", p_procedure_arity_includes, 2, 2},
    {"exit", p_exit, 0, 1},
    {"gensym", p_gensym, 0, 1},
    {"%time-thunk", p_time_thunk, 1, 1},
};

}  // namespace

void register_control_primitives(Interp& I) {
  define_exn_types(I);
  I.define_primitives(kControlPrims);
}

}  // namespace ergo
