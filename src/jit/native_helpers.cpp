// native_helpers.cpp — what native code calls: primitives, slow paths of inline primitives, allocation, set!.
#include "front/compiler.hpp"
#include "core/asan_stack.hpp"
#include "jit/native_helpers.hpp"

#include <exception>

#include "core/code.hpp"
#include "data/equal.hpp"
#include "data/numbers.hpp"
#include "vm/vm.hpp"

namespace ergo {

namespace {

const CodeInfo* frame_code(Value* fp) { return code_info(closure_code(fp[-1])); }

int inline_arity(Op op) {
  for (const InlinePrim& p : kInlinePrims)
    if (p.op == op) return p.nargs;
  return 0;
}

// Runs f, turning a C++ exception into kHelperThrew.
template <class F>
uint64_t guarded(NativeContext* ctx, F&& f) {
  try {
    return f();
  } catch (...) {
    forget_unwound_frames();
    *ctx->error = std::current_exception();
    return kHelperThrew;
  }
}

}  // namespace

// The state the VM would have at this point of the frame: sp above the
// operands in use, and pc past the instruction at `pc`.
#define SYNC_VM(top, pc)                                             \
  Vm& vm = *ctx->vm;                                                 \
  vm.sp_ = (top);                                                    \
  vm.fp_ = ctx->fp;                                                  \
  vm.pc_ = frame_code(ctx->fp)->insns + (pc) + 1

uint64_t NativeHelpers::call_primitive(NativeContext* ctx, Value* slot, uint32_t argc, uint32_t pc) {
  Value f = slot[0];
  auto* info = reinterpret_cast<const PrimitiveInfo*>(as_generic(f)->raw());
  if (info->vm_op || int(argc) < info->min_args || (info->max_args >= 0 && int(argc) > info->max_args))
    return kHelperNeedsVm;
  Vm& vm = *ctx->vm;
  vm.sp_ = slot + 1 + argc;
  vm.fp_ = ctx->fp;
  vm.pc_ = frame_code(ctx->fp)->insns + pc;
  return guarded(ctx, [&] { return info->fn(*ctx->interp, slot + 1, int(argc)).bits(); });
}

uint64_t NativeHelpers::inline_slow(NativeContext* ctx, uint32_t pc, Value* a) {
  const CodeInfo* ci = frame_code(ctx->fp);
  uint32_t w = ci->insns[pc];
  Op op = insn_op(w);
  Interp& I = *ctx->interp;
  if (cell_value(ci->consts[insn_ua(w)]) != I.compiler().inline_originals()[op]) return kHelperNeedsVm;
  SYNC_VM(a + inline_arity(op), pc);
  (void)vm;
  return guarded(ctx, [&]() -> uint64_t {
    auto cxr = [&](const char* name, const char* contract, bool inner_car, bool outer_car) {
      Value x = a[0];
      if (!is_pair(x)) throw_wrong_type(I, name, contract, x);
      Value y = inner_car ? car(x) : cdr(x);
      if (!is_pair(y)) throw_wrong_type(I, name, contract, x);
      return (outer_car ? car(y) : cdr(y)).bits();
    };
    auto cmp = [&](const char* name) { return num::compare(I, a[0], a[1], name); };
    auto truth = [](bool b) { return Value::boolean(b).bits(); };
    switch (op) {
      case OP_P_CAR:
        if (!is_pair(a[0])) throw_wrong_type(I, "car", "pair?", a[0]);
        return car(a[0]).bits();
      case OP_P_CDR:
        if (!is_pair(a[0])) throw_wrong_type(I, "cdr", "pair?", a[0]);
        return cdr(a[0]).bits();
      case OP_P_CADR: return cxr("cadr", "(cons/c any/c pair?)", false, true);
      case OP_P_CDDR: return cxr("cddr", "(cons/c any/c pair?)", false, false);
      case OP_P_CAAR: return cxr("caar", "(cons/c pair? any/c)", true, true);
      case OP_P_CDAR: return cxr("cdar", "(cons/c pair? any/c)", true, false);
      case OP_P_CONS: return I.heap.cons(a[0], a[1]).bits();
      case OP_P_NULLP: return truth(a[0].is_null());
      case OP_P_PAIRP: return truth(is_pair(a[0]));
      case OP_P_SYMBOLP: return truth(is_symbol(a[0]));
      case OP_P_NOT: return truth(a[0].is_false());
      case OP_P_EQ: return truth(a[0] == a[1]);
      case OP_P_EQV: return truth(eqv(a[0], a[1]));
      case OP_P_EQUAL: return truth(equal(I, a[0], a[1]));
      case OP_P_ADD: return num::add(I, a[0], a[1]).bits();
      case OP_P_SUB: return num::sub(I, a[0], a[1]).bits();
      case OP_P_MUL: return num::mul(I, a[0], a[1]).bits();
      case OP_P_LT: { int c = cmp("<"); return truth(c != num::kUnordered && c < 0); }
      case OP_P_GT: { int c = cmp(">"); return truth(c != num::kUnordered && c > 0); }
      case OP_P_LE: { int c = cmp("<="); return truth(c != num::kUnordered && c <= 0); }
      case OP_P_GE: { int c = cmp(">="); return truth(c != num::kUnordered && c >= 0); }
      case OP_P_NUMEQ: { int c = cmp("="); return truth(c != num::kUnordered && c == 0); }
      case OP_P_ZEROP: return truth(num::is_zero(I, a[0]));
      case OP_P_ADD1: return num::add1(I, a[0]).bits();
      case OP_P_SUB1: return num::sub1(I, a[0]).bits();
      case OP_P_MIN:
      case OP_P_MAX: {
        // flonums and the rest: the builtin itself
        auto* info = reinterpret_cast<const PrimitiveInfo*>(as_generic(I.compiler().inline_originals()[op])->raw());
        return info->fn(I, a, 2).bits();
      }
      default:
        // vector-ref, vector-set!, unbox out of their fast paths: the
        // interpreter calls the builtin, which raises the right error
        return kHelperNeedsVm;
    }
  });
}

uint64_t NativeHelpers::make_closure(NativeContext* ctx, uint32_t pc, Value* args) {
  const CodeInfo* ci = frame_code(ctx->fp);
  Value code = ci->consts[insn_ua(ci->insns[pc])];
  uint32_t n = ci->insns[pc + 1];
  SYNC_VM(args + n, pc + 1);
  (void)vm;
  return guarded(ctx, [&] {
    Generic* c = ctx->interp->heap.make_generic(Type::Closure, 1 + n, 0);
    c->vals[0] = code;
    for (uint32_t i = 0; i < n; ++i) c->vals[1 + i] = args[i];
    return Value::object(c).bits();
  });
}

uint64_t NativeHelpers::make_box(NativeContext* ctx, uint32_t pc, Value* args) {
  // the frame's sp is above every slot of the frame: args is one of them
  const CodeInfo* ci = frame_code(ctx->fp);
  SYNC_VM(ctx->fp + ci->frame_slots, pc);
  (void)vm;
  return guarded(ctx, [&] { return ctx->interp->make_box(args[0]).bits(); });
}

uint64_t NativeHelpers::set_global(NativeContext* ctx, uint32_t pc, Value* args) {
  const CodeInfo* ci = frame_code(ctx->fp);
  Value cell = ci->consts[insn_ua(ci->insns[pc])];
  SYNC_VM(args + 1, pc);
  (void)vm;
  Interp& I = *ctx->interp;
  return guarded(ctx, [&] {
    if (cell_value(cell).is_undefined())
      throw_exn(I, ExnKind::Variable,
                std::string(symbol_name(cell_symbol(cell))) +
                    ": assignment disallowed;\n cannot set variable before its definition");
    I.set_global(cell, args[0]);
    return kVoid.bits();
  });
}

void NativeHelpers::remember(Heap* heap, Object* holder) { heap->write_barrier(holder); }

#undef SYNC_VM

}  // namespace ergo
