// calls.cpp — the VM's call protocol: entering procedures of every kind, continuations, and raise.
//
// The dispatch loop (vm.cpp) makes the two common calls itself: a simple
// closure given exactly its parameters, and a plain primitive. Everything
// else about a call lives here, as Lua keeps it in ldo.c beside lvm.c:
// argument adaptation, the VM-level primitives (apply, values, call/cc),
// case-lambda, parameters, applicable structs, continuations, and turning
// a C++ error into a Scheme raise at the failing operation.
#include <cstring>

#include "data/procs.hpp"
#include "front/compiler.hpp"
#include "print/printer.hpp"
#include "runtime/keyword_args.hpp"
#include "vm/vm.hpp"

namespace ergo {

namespace {

inline Value fix(int64_t n) { return Value::fixnum(n); }

// A Continuation object: vals [saved stack segment (Vector)], raw ContInfo.
// The segment is the stack of the run that captured it, from the run's base
// up to the call of call/cc; reinstating it is only possible in that same run
// (same nesting level and base), reached directly or by unwinding inner runs
// with a ContinuationJump.
struct ContInfo {
  int level;
  int64_t level_base_off;  // offset of the run's base in the stack
  int64_t ret_fp;          // fixnum payloads of the return info
  int64_t ret_pc;
  uint64_t run_id;         // which run it was (Vm::run_ids_)
};

inline ContInfo* cont_info(Value k) { return reinterpret_cast<ContInfo*>(as_generic(k)->raw()); }

// A procedure as Racket's application errors name it: its object name, the
// inside of #<procedure:...>.
std::string procedure_label(Interp& I, Value f) {
  std::string s = print_to_string(I, f, PrintStyle::Print);
  if (s.rfind("#<procedure:", 0) == 0 && s.back() == '>') return s.substr(12, s.size() - 13);
  return s;
}

}  // namespace

// ---------------------------------------------------------------------------
// Entering from C++
// ---------------------------------------------------------------------------

Value Vm::apply(Value proc, const Value* args, int argc) {
  // A primitive that calls Scheme nests a run on the C++ stack: recursion
  // through such primitives is bounded by that stack, not the Scheme one.
  if (__builtin_expect(I.native_stack_low(), 0))
    throw_exn(I, ExnKind::OutOfMemory,
              "out of memory: Scheme recursion through primitives too deep (the C++ stack is nearly used up)");
  Value* base = sp_;
  rearm_stack_reserve(base);
  if (base + argc + 1 + 64 > stack_limit_) check_stack(base + argc + 1 + 64);
  base[0] = proc;
  for (int i = 0; i < argc; ++i) base[1 + i] = args[i];
  sp_ = base + 1 + argc;

  struct Restore {
    Vm& vm;
    Value* base;
    Value* fp;
    const uint32_t* pc;
    int level;
    Value* level_base;
    const CodeInfo* tail_site_code;
    const uint32_t* tail_site_pc;
    ~Restore() {
      vm.sp_ = base;
      vm.fp_ = fp;
      vm.pc_ = pc;
      vm.level_ = level;
      vm.level_base_ = level_base;
      vm.tail_site_code_ = tail_site_code;
      vm.tail_site_pc_ = tail_site_pc;
    }
  } restore{*this, base, fp_, pc_, level_, level_base_, tail_site_code_, tail_site_pc_};
  tail_site_code_ = nullptr;  // the nested run's errors are located in it

  ++level_;
  level_base_ = base;
  if (run_ids_.size() <= size_t(level_)) run_ids_.resize(size_t(level_) + 1);
  run_ids_[size_t(level_)] = ++runs_started_;
  if (I.native_tier && is_closure(proc)) {
    // A compiled procedure (the common case of the ERGO machine's thunks):
    // straight into its machine code; the dispatch loop only if it exits
    // otherwise than by returning its value.
    const CodeInfo* ci = code_info(closure_code(proc));
    Value* fp = base + 1;
    if (ci->native_body && ci->simple && argc == int(ci->nreq) &&
        fp + ci->frame_slots + ci->max_stack + 1 <= stack_limit_ && !attention_pending()) {
      uint32_t np = ci->nparams;
      fp[np] = Value::fixnum(0);
      fp[np + 1] = Value::fixnum(-1);
      for (uint32_t i = np + 2; i < ci->frame_slots; ++i) fp[i] = kUndefined;
      sp_ = fp + ci->frame_slots;
      fp_ = fp;
      pc_ = ci->insns;
      NativeExit ex = I.native_tier->enter(native_, ci->native_body, fp, kVoid);
      if (ex == NativeExit::Return && native_.ret_pc.as_fixnum() < 0) return native_.value;
      resume_native_exit_ = ex;
      resume_native_ = true;
    }
  }
  return run(base, argc);
}

// ---------------------------------------------------------------------------
// Closures
// ---------------------------------------------------------------------------

void Vm::prepare_closure_entry(const Call& c, const CodeInfo* ci) {
  Value f = c.slot[0];
  Value* nfp = c.slot + 1;
  Value* top = nfp + ci->frame_slots + ci->max_stack + 1;
  if (__builtin_expect(top > stack_limit_, 0)) check_stack(top);
  if (!(ci->simple && c.argc == ci->nreq)) adapt_arguments(f, closure_code(f), nfp, c.argc);
  if (__builtin_expect(attention_pending(), 0)) {
    sp_ = nfp + ci->nparams;
    I.safe_point();
  }
}

// Rewrite args[0..argc) into the parameter slots of a non-simple procedure:
// keyword arguments to their slots, missing optionals as kUnsupplied, the
// rest list. The caller has reserved frame_slots above args.
void Vm::adapt_arguments(Value callee, Value code, Value* a, int argc) {
  CodeInfo* ci = code_info(code);
  const int nreq = ci->nreq, nopt = ci->nopt, nkeys = ci->nkeys;
  Value kw[64];
  int npos = argc;
  if (nkeys) {
    Value kwnames = as_generic(code)->vals[kCodeKeywords];
    auto slot_of = [&](Value key) {
      int k = 0;
      while (k < nkeys && vector_data(kwnames)[k] != key) ++k;
      return k;
    };
    // Checked before anything moves, so that the message lists the
    // arguments as given.
    for (int i = 0; i < argc; ++i) {
      if (!is_keyword(a[i]) || i + 1 >= argc) continue;
      if (slot_of(a[i]) == nkeys) {
        std::string msg = "application: procedure does not expect an argument with given keyword\n  procedure: ";
        msg += procedure_label(I, callee);
        msg += "\n  given keyword: ";
        msg += print_to_string(I, a[i], PrintStyle::Write);
        msg += KeywordArgs::arguments_listing(I, a, argc);
        throw_exn(I, ExnKind::Contract, msg);
      }
      ++i;
    }
    // Then the number of positional arguments, as Racket checks it before
    // the required keywords.
    int given = 0;
    bool keyed = false;
    for (int i = 0; i < argc; ++i) {
      if (is_keyword(a[i]) && i + 1 < argc) keyed = true, ++i;
      else ++given;
    }
    if (given < nreq || (!ci->rest && given > nreq + nopt)) {
      std::string msg;
      if (keyed) {
        msg = "application: no case matching " + std::to_string(given) + " non-keyword argument";
        if (given != 1) msg += "s";
        msg += "\n  procedure: " + procedure_label(I, callee);
      } else {
        std::string name = procedure_name(callee);
        msg = (name.empty() ? "" : name + ": ") + "arity mismatch;";
        msg += "\n the expected number of arguments does not match the given number";
        msg += "\n  expected: " + I.arity_description(callee);
        msg += "\n  given: " + std::to_string(given);
      }
      if (argc > 0) msg += KeywordArgs::arguments_listing(I, a, argc);
      throw_exn(I, ExnKind::Arity, msg);
    }
    Value req = as_generic(code)->vals[kCodeKeyRequired];
    for (int k = 0; k < nkeys; ++k) {
      if (!vector_data(req)[k].is_true()) continue;
      bool given = false;
      for (int i = 0; i + 1 < argc && !given; ++i) {
        if (is_keyword(a[i])) given = a[i] == vector_data(kwnames)[k], ++i;
      }
      if (!given) {
        std::string msg = "application: required keyword argument not supplied\n  procedure: ";
        msg += procedure_label(I, callee);
        msg += "\n  required keyword: ";
        msg += print_to_string(I, vector_data(kwnames)[k], PrintStyle::Write);
        msg += KeywordArgs::arguments_listing(I, a, argc);
        throw_exn(I, ExnKind::Contract, msg);
      }
    }
    for (int k = 0; k < nkeys; ++k) kw[k] = kUnsupplied;
    int w = 0;
    for (int i = 0; i < argc; ++i) {
      if (is_keyword(a[i]) && i + 1 < argc) {
        kw[slot_of(a[i])] = a[i + 1];
        ++i;
      } else {
        a[w++] = a[i];
      }
    }
    npos = w;
  }
  if (npos < nreq || (!ci->rest && npos > nreq + nopt)) throw_arity(I, callee, a, npos);
  for (int i = npos; i < nreq + nopt; ++i) a[i] = kUnsupplied;
  int slot = nreq + nopt;
  if (ci->rest) {
    Value lst = kNull;
    for (int i = npos - 1; i >= nreq + nopt; --i) lst = I.heap.cons(a[i], lst);
    a[slot++] = lst;
  }
  for (int k = 0; k < nkeys; ++k) a[slot++] = kw[k];
}

// ---------------------------------------------------------------------------
// Every other callee
// ---------------------------------------------------------------------------

// On entry sp_ is c.slot + 1 + c.argc and the loop has recorded c as the
// point where an error raised here is delivered.
Vm::Then Vm::call_other(Call& c, Value& r) {
  Value* slot = c.slot;
  int argc = c.argc;
  Value f = slot[0];

  if (is_primitive(f)) {
    // Only VM-level primitives come here: the loop calls the others.
    auto* info = reinterpret_cast<const PrimitiveInfo*>(as_generic(f)->raw());
    switch (info->vm_op) {
      case VM_APPLY: {
        // (apply f a ... lst): spread lst over the call
        Value lst = slot[argc];
        size_t n = 0;
        Value l = lst;
        for (; is_pair(l); l = cdr(l)) ++n;
        if (!l.is_null()) throw_wrong_type(I, "apply", "list?", lst);
        if (slot + argc + n + 64 > stack_limit_) check_stack(slot + argc + n + 64);
        // shift f and the leading arguments down over "apply"
        for (int i = 0; i < argc - 1; ++i) slot[i] = slot[i + 1];
        Value* w = slot + argc - 1;
        for (Value x = lst; is_pair(x); x = cdr(x)) *w++ = car(x);
        c.argc = int(argc - 2 + n);
        return Then::Recall;
      }
      case VM_VALUES:
        r = argc == 1 ? slot[1] : I.make_values(slot + 1, size_t(argc));
        return Then::Deliver;
      case VM_APPLY_VALUES: {
        // (%apply-values g vals): call g with the values of vals
        Value g = slot[1];
        Value vals = slot[2];
        slot[0] = g;
        if (is_type(vals, Type::Values)) {
          auto gv = as_generic(vals);
          if (slot + gv->nvals + 64 > stack_limit_) check_stack(slot + gv->nvals + 64);
          for (uint32_t i = 0; i < gv->nvals; ++i) slot[1 + i] = gv->vals[i];
          c.argc = int(gv->nvals);
        } else {
          slot[1] = vals;
          c.argc = 1;
        }
        return Then::Recall;
      }
      case VM_CALLCC: {
        // (%call/cc g): the continuation returns into c.ret_fp/ret_pc with
        // the stack of this run up to slot.
        Value g = slot[1];
        size_t len = size_t(slot - level_base_);
        Generic* seg = I.heap.make_generic(Type::Vector, uint32_t(len), 0);
        std::memcpy(seg->vals, level_base_, len * sizeof(Value));
        Generic* k = I.heap.make_generic(Type::Continuation, 1, sizeof(ContInfo));
        k->vals[0] = Value::object(seg);
        auto* kinfo = reinterpret_cast<ContInfo*>(k->raw());
        kinfo->level = level_;
        kinfo->level_base_off = level_base_ - stack_base_;
        kinfo->run_id = size_t(level_) < run_ids_.size() ? run_ids_[size_t(level_)] : 0;
        kinfo->ret_fp = c.ret_fp.as_fixnum();
        kinfo->ret_pc = c.ret_pc.as_fixnum();
        slot[0] = g;
        slot[1] = Value::object(k);
        c.argc = 1;
        return Then::Recall;
      }
      default: break;
    }
    r = info->fn(I, slot + 1, argc);
    return Then::Deliver;
  }

  if (is_type(f, Type::CaseLambda)) {
    auto g = as_generic(f);
    for (uint32_t i = 1; i < g->nvals; ++i) {
      const CodeInfo* cci = code_info(closure_code(g->vals[i]));
      if (argc >= cci->nreq && (cci->rest || argc <= cci->nreq + cci->nopt)) {
        slot[0] = g->vals[i];
        return Then::Recall;
      }
    }
    throw_arity(I, f, slot + 1, argc);
  }

  if (is_type(f, Type::Continuation)) {
    r = argc == 1 ? slot[1] : I.make_values(slot + 1, size_t(argc));
    ContInfo* kinfo = cont_info(f);
    if (kinfo->level < level_ && continuation_reachable(f)) {
      // captured in an outer run that is still running: unwind the C++
      // frames of the inner runs
      I.inflight.set(r);
      throw ContinuationJump{f, r};
    }
    // Otherwise the run that captured it has returned: an error raised
    // here, where the handlers of this run see it.
    if (!captured_in_this_run(f))
      throw_exn(I, ExnKind::Contract, "continuation application: attempt to cross a continuation barrier");
    reinstate(f, c);
    return Then::Resume;
  }

  if (is_type(f, Type::Parameter)) {
    auto g = as_generic(f);
    if (argc == 0) {
      r = g->vals[0];
    } else if (argc == 1) {
      Value v = slot[1];
      if (!g->vals[1].is_false()) v = I.call1(g->vals[1], v);  // the guard converts (and checks) it
      I.heap.store(g, &g->vals[0], v);
      r = kVoid;
    } else {
      throw_arity(I, f, slot + 1, argc);
    }
    return Then::Deliver;
  }

  if (is_type(f, Type::Struct)) {
    Value proc = struct_procedure(f);
    if (!proc.is_false()) {
      // call (proc f args...) or the field's procedure
      if (slot + argc + 64 > stack_limit_) check_stack(slot + argc + 64);
      if (is_closure(proc) || is_primitive(proc) || is_type(proc, Type::CaseLambda)) {
        for (int i = argc; i >= 0; --i) slot[i + 1] = slot[i];
        slot[0] = proc;
        c.argc = argc + 1;
      }
      return Then::Recall;
    }
  }

  throw_not_procedure(f, slot + 1, argc);
}

void Vm::throw_not_procedure(Value f, Value* args, int argc) {
  (void)args;
  (void)argc;
  std::string msg = "application: not a procedure;\n expected a procedure that can be applied to arguments\n  given: ";
  msg += print_to_string(I, f, PrintStyle::Print);
  throw_exn(I, ExnKind::Contract, msg);
}

Value keyword_callee(Interp& I, Value f) {
  if (!is_closure(f) || code_info(closure_code(f))->nkeys > 0) return f;
  return I.make_primitive_with_data(
      "keyword-application",
      [](Interp& I2, Value* a, int n) -> Value {
        std::string msg = "application: procedure does not accept keyword arguments\n  procedure: ";
        msg += procedure_label(I2, primitive_data(a, 0));
        msg += KeywordArgs::arguments_listing(I2, a, n);
        throw_exn(I2, ExnKind::Contract, msg);
      },
      0, -1, {f});
}

// ---------------------------------------------------------------------------
// Names, and calls that need no run
// ---------------------------------------------------------------------------

bool Vm::trivial_thunk_value(Value thunk, Value* out) {
  if (!is_closure(thunk)) return false;
  const CodeInfo* ci = code_info(closure_code(thunk));
  if (ci->ninsns != 2 || !ci->simple || ci->nreq != 0 || insn_op(ci->insns[1]) != OP_RETURN) return false;
  uint32_t w = ci->insns[0];
  switch (insn_op(w)) {
    case OP_GREF: {
      Value v = cell_value(ci->consts[insn_ua(w)]);
      if (v.is_undefined()) return false;  // let the call raise the error
      *out = v;
      return true;
    }
    case OP_CONST: *out = ci->consts[insn_ua(w)]; return true;
    case OP_FREF: *out = closure_free(thunk)[insn_ua(w)]; return true;  // a captured variable never set!
    case OP_FIXNUM: *out = Value::fixnum(insn_a(w)); return true;
    case OP_TRUE: *out = kTrue; return true;
    case OP_FALSE: *out = kFalse; return true;
    case OP_NIL: *out = kNull; return true;
    case OP_VOID: *out = kVoid; return true;
    default: return false;
  }
}

// A leaf: at most kLeafWords instruction words without calls or backward
// jumps, each pushing an operand (a constant, a global, a parameter, a free
// variable), applying an inline fixnum primitive to the top, jumping
// forward (JUMP, JUMPF), or returning the one value on the stack. So a
// leaf always ends, within kLeafWords steps. Only fixnum arithmetic that
// stays a fixnum and comparisons of fixnums are done here; an inline
// primitive whose global no longer holds the builtin, an unbound global or
// any other operand makes it no leaf (the call then does the general thing,
// errors included). Evaluating a leaf has no effect, so giving up half-way
// is safe.
namespace {
constexpr uint32_t kLeafWords = 8;

// The value an operand instruction pushes (a global, a fixnum, a constant,
// a parameter, a free variable); false for any other instruction.
inline bool leaf_operand(uint32_t w, const Value* K, Value proc, const Value* args, int argc, Value* v) {
  switch (insn_op(w)) {
    case OP_GREF: *v = cell_value(K[insn_ua(w)]); return !v->is_undefined();
    case OP_FIXNUM: *v = Value::fixnum(insn_a(w)); return true;
    case OP_CONST: *v = K[insn_ua(w)]; return true;
    case OP_LREF:
      if (insn_ua(w) >= uint32_t(argc)) return false;
      *v = args[insn_ua(w)];
      return true;
    case OP_FREF: *v = closure_free(proc)[insn_ua(w)]; return true;
    case OP_TRUE: *v = kTrue; return true;
    case OP_FALSE: *v = kFalse; return true;
    case OP_NIL: *v = kNull; return true;
    case OP_VOID: *v = kVoid; return true;
    default: return false;
  }
}
}  // namespace

bool Vm::leaf_value(Value proc, const Value* args, int argc, Value* out) const {
  if (!is_closure(proc)) return false;
  const CodeInfo* ci = code_info(closure_code(proc));
  if (ci->ninsns > kLeafWords || !ci->simple || argc != int(ci->nreq)) return false;
  const Value* K = ci->consts;
  const uint32_t* pc = ci->insns;
  // the commonest leaves straight: an operand, and (op a b)
  if (ci->ninsns == 2 && insn_op(pc[1]) == OP_RETURN) return leaf_operand(pc[0], K, proc, args, argc, out);
  if (ci->ninsns == 4 && insn_op(pc[3]) == OP_RETURN) {
    Op op = insn_op(pc[2]);
    Value a, b;
    if (op >= OP_P_ADD && op <= OP_P_NUMEQ && leaf_operand(pc[0], K, proc, args, argc, &a) &&
        leaf_operand(pc[1], K, proc, args, argc, &b) && a.is_fixnum() && b.is_fixnum() &&
        cell_value(K[insn_ua(pc[2])]) == I.compiler().inline_originals()[op])
      return Vm::fixnum_operation(op, a.as_fixnum(), b.as_fixnum(), out);
  }
  const uint32_t* end = pc + ci->ninsns;
  Value st[kLeafWords];
  int n = 0;
  while (pc < end) {
    uint32_t w = *pc++;
    Op op = insn_op(w);
    switch (op) {
      case OP_GREF:
      case OP_FIXNUM:
      case OP_CONST:
      case OP_LREF:
      case OP_FREF:
      case OP_TRUE:
      case OP_FALSE:
      case OP_NIL:
      case OP_VOID:
        if (!leaf_operand(w, K, proc, args, argc, &st[n++])) return false;
        continue;
      case OP_JUMP:
      case OP_JUMPF:
        if (insn_a(w) < 0 || (op == OP_JUMPF && n < 1)) return false;
        if (op == OP_JUMP || st[--n].is_false()) pc += insn_a(w);
        continue;
      case OP_RETURN:
        if (n != 1) return false;
        *out = st[0];
        return true;
      default: break;
    }
    // an inline primitive of fixnums
    if (op < OP_P_CAR || op >= OP_P_HALT || cell_value(K[insn_ua(w)]) != I.compiler().inline_originals()[op])
      return false;
    if (op == OP_P_ADD1 || op == OP_P_SUB1 || op == OP_P_ZEROP) {
      if (n < 1 || !st[n - 1].is_fixnum()) return false;
      int64_t x = st[n - 1].as_fixnum();
      if (op == OP_P_ZEROP) st[n - 1] = Value::boolean(x == 0);
      else if (op == OP_P_ADD1 ? x >= Value::kFixMax : x <= Value::kFixMin) return false;
      else st[n - 1] = Value::fixnum(op == OP_P_ADD1 ? x + 1 : x - 1);
      continue;
    }
    if (n < 2 || !st[n - 1].is_fixnum() || !st[n - 2].is_fixnum()) return false;
    Value r;
    if (!Vm::fixnum_operation(op, st[n - 2].as_fixnum(), st[n - 1].as_fixnum(), &r)) return false;
    st[--n - 1] = r;
  }
  return false;
}

bool Vm::make_leaf_plan(Value proc, LeafPlan* plan) {
  *plan = LeafPlan{};
  if (!is_closure(proc)) return false;
  const CodeInfo* ci = code_info(closure_code(proc));
  const uint32_t* pc = ci->insns;
  if (!ci->simple || (ci->ninsns != 2 && ci->ninsns != 4) || insn_op(pc[ci->ninsns - 1]) != OP_RETURN) return false;
  auto operand = [&](uint32_t w, int i) {
    switch (insn_op(w)) {
      case OP_GREF: plan->kind[i] = LeafPlan::kGlobal; plan->v[i] = ci->consts[insn_ua(w)]; return true;
      case OP_LREF:
        if (insn_ua(w) >= ci->nreq) return false;
        plan->kind[i] = LeafPlan::kParameter;
        plan->v[i] = Value::fixnum(insn_ua(w));
        return true;
      case OP_FREF: return false;
      default:
        // the constants, as leaf_operand pushes them
        plan->kind[i] = LeafPlan::kConstant;
        return leaf_operand(w, ci->consts, proc, nullptr, 0, &plan->v[i]);
    }
  };
  plan->nreq = ci->nreq;
  bool ok;
  if (ci->ninsns == 2) {
    ok = operand(pc[0], 0);
    plan->shape = LeafPlan::kOperand;
  } else {
    Op op = insn_op(pc[2]);
    ok = op >= OP_P_ADD && op <= OP_P_NUMEQ && op != OP_P_MUL && operand(pc[0], 0) && operand(pc[1], 1);
    plan->shape = LeafPlan::kBinary;
    plan->op = op;
    plan->op_cell = ci->consts[insn_ua(pc[2])];
  }
  if (!ok) *plan = LeafPlan{};
  return ok;
}

Value Vm::thunk_global_cell(Value thunk) {
  if (!is_closure(thunk)) return Value();
  const CodeInfo* ci = code_info(closure_code(thunk));
  if (ci->ninsns != 2 || !ci->simple || ci->nreq != 0 || insn_op(ci->insns[1]) != OP_RETURN) return Value();
  uint32_t w = ci->insns[0];
  if (insn_op(w) != OP_GREF) return Value();
  return ci->consts[insn_ua(w)];
}

// ---------------------------------------------------------------------------
// Continuations
// ---------------------------------------------------------------------------

bool Vm::continuation_reachable(Value k) const {
  const ContInfo* kinfo = cont_info(k);
  if (kinfo->level < level_) return run_ids_[size_t(kinfo->level)] == kinfo->run_id;
  return captured_in_this_run(k);
}

bool Vm::captured_in_this_run(Value k) const {
  const ContInfo* kinfo = cont_info(k);
  return kinfo->level == level_ && kinfo->level_base_off == level_base_ - stack_base_;
}

void Vm::reinstate(Value k, Call& c) {
  const ContInfo* kinfo = cont_info(k);
  Value seg = as_generic(k)->vals[0];
  size_t len = vector_length(seg);
  std::memcpy(level_base_, vector_data(seg), len * sizeof(Value));
  sp_ = level_base_ + len;
  rearm_stack_reserve(sp_);
  c.ret_fp = fix(kinfo->ret_fp);
  c.ret_pc = fix(kinfo->ret_pc);
  c.tail = true;
}

// ---------------------------------------------------------------------------
// Raise
// ---------------------------------------------------------------------------

// The registers fp_ and pc_ are those of the failing operation (the loop
// synchronises them before anything can throw).
Vm::Call Vm::raise_call(const Call& at, Value payload, bool continuable) {
  I.inflight.set(payload);
  I.annotate_exn(payload);
  if (!raise_proc.is_object()) throw UncaughtException{payload};
  Call c{at.slot, 2, at.ret_fp, at.ret_pc, at.tail};
  if (!at.tail) {
    // the value of raise (when continuable) goes where the operation's would
    c.ret_fp = fix(fp_ - stack_base_);
    c.ret_pc = fix(pc_ - code_info(closure_code(fp_[-1]))->insns);
  }
  c.slot[0] = raise_proc;
  c.slot[1] = payload;
  c.slot[2] = Value::boolean(continuable);
  sp_ = c.slot + 3;
  return c;
}

}  // namespace ergo
