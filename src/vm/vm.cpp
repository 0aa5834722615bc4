// vm.cpp — the dispatch loop: instructions, the two common calls, returns, inline primitives.
#include "vm/vm.hpp"
#include "core/asan_stack.hpp"

#include "front/compiler.hpp"
#include "data/equal.hpp"
#include "data/numbers.hpp"

namespace ergo {

namespace {
inline Value fix(int64_t n) { return Value::fixnum(n); }

[[noreturn, gnu::noinline, gnu::cold]] void throw_used_before_initialization(Interp& I, Value name) {
  throw_exn(I, ExnKind::Variable,
            std::string(symbol_name(name)) + ": undefined;\n cannot use before initialization");
}
}  // namespace

// ---------------------------------------------------------------------------
// The dispatch loop
// ---------------------------------------------------------------------------

Value Vm::run(Value* entry_slot, int entry_argc) {
  // Registers of the running frame.
  Value* sp = entry_slot + 1 + entry_argc;
  Value* fp = fp_;
  const uint32_t* pc = pc_;
  const CodeInfo* ci = nullptr;
  Value* K = nullptr;

  // The call being made (shared by CALL, TCALL, apply, errors).
  Value* call_slot = entry_slot;
  int argc = entry_argc;
  Value ret_fp = fix(0);
  Value ret_pc = fix(-1);
  bool tail = true;

  // Where a failing operation's result would have gone, for turning a C++
  // exception into a Scheme raise at that point.
  Value* e_base = entry_slot;
  bool e_tail = true;
  Value e_ret_fp = ret_fp, e_ret_pc = ret_pc;

  // Return in progress (continuation invocation).
  Value r = kVoid;

  enum class Resume { Call, Return, Dispatch, NativeExit } resume = Resume::Call;
  ::ergo::NativeExit native_exit = resume_native_exit_;
  if (resume_native_) {
    resume_native_ = false;
    resume = Resume::NativeExit;
  }
  Value pending_raise;  // set by the catch clauses below (a C++ error to raise)
  bool pending_continuable = false;

  const Value* orig = I.compiler().inline_originals();
  uint32_t fb_word = 0;  // the inline-primitive instruction being turned into a call

  // The native tier (null when off): where to enter it, and the value a
  // landing receives.
  NativeTierApi* tier = I.native_tier;
  const void* native_target = nullptr;
  Value native_value;
  // Count a use of code; at the threshold, compile it. True when it has
  // native code now.
  auto becomes_native = [&](Value code) {
    CodeInfo* c = code_info(code);
    if (c->native_state != kNativeNone) return false;
    if (++c->hotness < tier->threshold) return false;
    return tier->compile(code);
  };

#define SYNC() (sp_ = sp, fp_ = fp, pc_ = pc)
#define PUSH(v) (*sp++ = (v))
#define POP() (*--sp)
#define TOP() (sp[-1])
#define NEXT() goto* dispatch[insn_op(*pc)]
#define A_OPERAND() insn_a(pc[-1])
  // The *_CHECK references: push a variable's value, or raise the error of a
  // letrec variable used before its initialization (the name is operand 2).
#define PUSH_INITIALIZED(expr)                                  \
  do {                                                          \
    Value v_ = (expr);                                          \
    if (__builtin_expect(v_.is_undefined(), 0)) {               \
      Value name_ = K[pc[1]];                                   \
      pc += 2;                                                  \
      e_base = sp; e_tail = false;                              \
      SYNC();                                                   \
      throw_used_before_initialization(I, name_);               \
    }                                                           \
    PUSH(v_);                                                   \
    pc += 2;                                                    \
    NEXT();                                                     \
  } while (0)
  // An error raised from here on is delivered where the call's value would go.
#define MARK_CALL_FAILPOINT() (e_base = call_slot, e_tail = tail, e_ret_fp = ret_fp, e_ret_pc = ret_pc)

  static void* dispatch[] = {
#define ERGO_OP_LABEL(name, extra, desc) &&L_##name,
      ERGO_OPCODES(ERGO_OP_LABEL)
#undef ERGO_OP_LABEL
  };

  for (;;) {
    try {
      switch (resume) {
        case Resume::Call: goto do_call;
        case Resume::Return: goto do_return;
        case Resume::Dispatch: NEXT();
        case Resume::NativeExit: goto native_exit;
      }

    do_call: {
      // A simple closure given exactly its parameters and a plain primitive
      // are called here; every other call goes through the call protocol
      // of calls.cpp.
      Value f = call_slot[0];
      if (is_closure(f)) {
        const CodeInfo* nci = code_info(closure_code(f));
        Value* nfp = call_slot + 1;
        if (__builtin_expect(!(nci->simple && argc == nci->nreq) ||
                                 nfp + nci->frame_slots + nci->max_stack + 1 > stack_limit_ || attention_pending(),
                             0)) {
          MARK_CALL_FAILPOINT();
          sp = nfp + argc;
          SYNC();
          prepare_closure_entry(Call{call_slot, argc, ret_fp, ret_pc, tail}, nci);
        }
        uint32_t np = nci->nparams;
        nfp[np] = ret_fp;
        nfp[np + 1] = ret_pc;
        for (uint32_t i = np + 2; i < nci->frame_slots; ++i) nfp[i] = kUndefined;
        fp = nfp;
        sp = fp + nci->frame_slots;
        ci = nci;
        K = nci->consts;
        pc = nci->insns;
        if (tier && (nci->native_body || becomes_native(closure_code(f)))) {
          native_target = nci->native_body;
          native_value = kVoid;
          goto enter_native;
        }
        NEXT();
      }
      MARK_CALL_FAILPOINT();
      sp = call_slot + 1 + argc;
      SYNC();
      if (is_primitive(f)) {
        auto* info = reinterpret_cast<const PrimitiveInfo*>(as_generic(f)->raw());
        if (__builtin_expect(argc < info->min_args || (info->max_args >= 0 && argc > info->max_args), 0))
          throw_arity(I, f, call_slot + 1, argc);
        if (!info->vm_op) {
          // In tail position the caller's frame is already replaced: keep its
          // call site for the location of the primitive's errors.
          if (tail) tail_site_code_ = ci, tail_site_pc_ = pc, tail_site_ret_fp_ = ret_fp, tail_site_ret_pc_ = ret_pc;
          r = info->fn(I, call_slot + 1, argc);
          tail_site_code_ = nullptr;
          sp = call_slot;
          if (!tail) { PUSH(r); NEXT(); }
          goto do_return;
        }
      }
      Call c{call_slot, argc, ret_fp, ret_pc, tail};
      if (tail) tail_site_code_ = ci, tail_site_pc_ = pc, tail_site_ret_fp_ = ret_fp, tail_site_ret_pc_ = ret_pc;
      Then then = call_other(c, r);
      tail_site_code_ = nullptr;
      switch (then) {
        case Then::Recall:
          argc = c.argc;
          goto do_call;
        case Then::Deliver:
          sp = call_slot;
          if (!tail) { PUSH(r); NEXT(); }
          goto do_return;
        case Then::Resume:
          sp = sp_;
          ret_fp = c.ret_fp;
          ret_pc = c.ret_pc;
          goto do_return;
      }
    }

    do_return:
      // r is the value; sp is where it goes; ret_fp/ret_pc the frame to resume.
      if (ret_pc.as_fixnum() < 0) {
        sp_ = sp;
        return r;
      }
      fp = stack_base_ + ret_fp.as_fixnum();
      if (uint64_t landing = return_native_offset(ret_pc)) {
        // the caller is native code: its landing takes the value
        native_target = static_cast<const char*>(native_.arena_base) + landing;
        native_value = r;
        goto enter_native;
      }
      ci = code_info(closure_code(fp[-1]));
      K = ci->consts;
      pc = ci->insns + ret_pc.as_fixnum();
      PUSH(r);
      NEXT();

    enter_native: {
      // Run native code until it gives control back (vm/native_abi.hpp).
      SYNC();
      native_exit = tier->enter(native_, native_target, fp, native_value);
    }
    native_exit: {
      switch (native_exit) {
        case NativeExit::Interpret:
          fp = native_.fp;
          ci = code_info(closure_code(fp[-1]));
          K = ci->consts;
          pc = ci->insns + native_.pc;
          sp = native_.sp;
          NEXT();
        case NativeExit::Call:
          call_slot = native_.call_slot;
          argc = native_.argc;
          ret_fp = native_.ret_fp;
          ret_pc = native_.ret_pc;
          tail = true;
          goto do_call;
        case NativeExit::Return:
          r = native_.value;
          sp = native_.sp;
          ret_fp = native_.ret_fp;
          ret_pc = native_.ret_pc;
          goto do_return;
        case NativeExit::Throw: {
          // fail as the interpreter would have failed at that instruction
          fp = native_.fp;
          ci = code_info(closure_code(fp[-1]));
          K = ci->consts;
          pc = ci->insns + native_.pc;
          sp = native_.sp;
          e_base = sp;
          e_tail = native_.tail;
          e_ret_fp = native_.ret_fp;
          e_ret_pc = native_.ret_pc;
          SYNC();
          std::exception_ptr err = native_error_;
          native_error_ = nullptr;
          std::rethrow_exception(err);
        }
      }
      NEXT();
    }

    L_NOP:
      ++pc;
      NEXT();
    L_CONST:
      PUSH(K[insn_ua(*pc)]);
      ++pc;
      NEXT();
    L_FIXNUM:
      PUSH(fix(insn_a(*pc)));
      ++pc;
      NEXT();
    L_TRUE:
      PUSH(kTrue);
      ++pc;
      NEXT();
    L_FALSE:
      PUSH(kFalse);
      ++pc;
      NEXT();
    L_NIL:
      PUSH(kNull);
      ++pc;
      NEXT();
    L_VOID:
      PUSH(kVoid);
      ++pc;
      NEXT();
    L_LREF:
      PUSH(fp[insn_ua(*pc)]);
      ++pc;
      NEXT();
    L_LREF_CHECK:
      PUSH_INITIALIZED(fp[insn_ua(*pc)]);
    L_LREF_UNBOX:
      PUSH(box_value(fp[insn_ua(*pc)]));
      ++pc;
      NEXT();
    L_LREF_UNBOX_CHECK:
      PUSH_INITIALIZED(box_value(fp[insn_ua(*pc)]));
    L_LSET:
      fp[insn_ua(*pc)] = POP();
      ++pc;
      NEXT();
    L_LSET_BOX: {
      Value b = fp[insn_ua(*pc)];
      I.heap.store(b.as_object(), &box_value(b), POP());
      ++pc;
      NEXT();
    }
    L_LBOX: {
      ++pc;
      SYNC();
      Value b = I.make_box(fp[insn_ua(pc[-1])]);
      fp[insn_ua(pc[-1])] = b;
      NEXT();
    }
    L_FREF:
      PUSH(closure_free(fp[-1])[insn_ua(*pc)]);
      ++pc;
      NEXT();
    L_FREF_UNBOX:
      PUSH(box_value(closure_free(fp[-1])[insn_ua(*pc)]));
      ++pc;
      NEXT();
    L_FREF_UNBOX_CHECK:
      PUSH_INITIALIZED(box_value(closure_free(fp[-1])[insn_ua(*pc)]));
    L_FSET_BOX: {
      Value b = closure_free(fp[-1])[insn_ua(*pc)];
      I.heap.store(b.as_object(), &box_value(b), POP());
      ++pc;
      NEXT();
    }
    L_SELF:
      PUSH(fp[-1]);
      ++pc;
      NEXT();
    L_GREF: {
      Value v = cell_value(K[insn_ua(*pc)]);
      ++pc;
      if (__builtin_expect(v.is_undefined(), 0)) {
        e_base = sp; e_tail = false;
        SYNC();
        I.throw_undefined_global(cell_symbol(K[insn_ua(pc[-1])]));
      }
      PUSH(v);
      NEXT();
    }
    L_GSET: {
      Value cell = K[insn_ua(*pc)];
      ++pc;
      if (__builtin_expect(cell_value(cell).is_undefined(), 0)) {
        e_base = sp - 1; e_tail = false;
        SYNC();
        throw_exn(I, ExnKind::Variable,
                  std::string(symbol_name(cell_symbol(cell))) +
                      ": assignment disallowed;\n cannot set variable before its definition");
      }
      I.set_global(cell, POP());
      NEXT();
    }
    L_GDEF: {
      Value cell = K[insn_ua(*pc)];
      ++pc;
      SYNC();
      I.define_global_cell(cell, TOP());
      --sp;
      NEXT();
    }
    L_POP:
      --sp;
      ++pc;
      NEXT();
    L_JUMP:
      pc += 1 + insn_a(*pc);
      NEXT();
    L_JUMPF: {
      Value v = POP();
      if (v.is_false()) pc += 1 + insn_a(*pc);
      else ++pc;
      NEXT();
    }
    L_LOOP:
      // as SELF_TCALL: a safe point, and the native code of a hot procedure
      // entered at the loop head
      pc += 1 + insn_a(*pc);
      if (__builtin_expect(attention_pending(), 0)) {
        e_base = sp; e_tail = false;
        SYNC();
        I.safe_point();
      }
      if (tier && (ci->native_body || becomes_native(closure_code(fp[-1])))) {
        if (const uint64_t* t = ci->native_loops) {
          uint64_t off = uint64_t(pc - ci->insns);
          for (uint64_t i = 0; i < t[0]; ++i)
            if (t[1 + 2 * i] == off) {
              native_target = reinterpret_cast<const void*>(t[2 + 2 * i]);
              native_value = kVoid;
              goto enter_native;
            }
        }
      }
      NEXT();
    L_JUMPT: {
      Value v = POP();
      if (v.is_true()) pc += 1 + insn_a(*pc);
      else ++pc;
      NEXT();
    }
    L_GUARD_CALLEE:
      if (sp[-int(insn_ua(*pc)) - 1] != K[pc[1]]) pc += 3 + int32_t(pc[2]);
      else pc += 3;
      NEXT();
    L_JUMPF_KEEP:
      if (TOP().is_false()) {
        pc += 1 + insn_a(*pc);
      } else {
        --sp;
        ++pc;
      }
      NEXT();
    L_JUMPT_KEEP:
      if (TOP().is_true()) {
        pc += 1 + insn_a(*pc);
      } else {
        --sp;
        ++pc;
      }
      NEXT();
    L_JUMP_IF_SUPPLIED:
      if (!fp[insn_ua(*pc)].is_unsupplied()) pc += 2 + int32_t(pc[1]);
      else pc += 2;
      NEXT();
    L_CLOSURE: {
      Value code = K[insn_ua(*pc)];
      uint32_t n = pc[1];
      pc += 2;
      SYNC();
      Generic* c = I.heap.make_generic(Type::Closure, 1 + n, 0);
      c->vals[0] = code;
      for (uint32_t i = 0; i < n; ++i) c->vals[1 + i] = sp[int(i) - int(n)];
      sp -= n;
      PUSH(Value::object(c));
      NEXT();
    }
    L_CALL:
      argc = int(insn_ua(*pc));
      ++pc;
      call_slot = sp - argc - 1;
      ret_fp = fix(fp - stack_base_);
      ret_pc = fix(pc - ci->insns);
      tail = false;
      goto do_call;
    L_TCALL: {
      argc = int(insn_ua(*pc));
      ++pc;
      ret_fp = fp[ci->nparams];
      ret_pc = fp[ci->nparams + 1];
      Value* src = sp - argc - 1;
      Value* dst = fp - 1;
      for (int i = 0; i <= argc; ++i) dst[i] = src[i];
      call_slot = dst;
      sp = dst + argc + 1;
      tail = true;
      goto do_call;
    }
    L_SELF_TCALL: {
      // A loop: the arguments become the parameters of the running frame
      // and execution restarts at its first instruction. The frame's locals
      // keep stale values, which is safe: every local is initialised before
      // it is read (letrec resets its variables explicitly).
      argc = int(insn_ua(*pc));
      Value* src = sp - argc;
      for (int i = 0; i < argc; ++i) fp[i] = src[i];
      sp = fp + ci->frame_slots;
      pc = ci->insns;
      if (__builtin_expect(attention_pending(), 0)) {
        e_base = sp; e_tail = false;
        SYNC();
        I.safe_point();
      }
      if (tier && (ci->native_body || becomes_native(closure_code(fp[-1])))) {
        native_target = ci->native_body;
        native_value = kVoid;
        goto enter_native;
      }
      NEXT();
    }
    L_RETURN:
      r = TOP();
      ret_fp = fp[ci->nparams];
      ret_pc = fp[ci->nparams + 1];
      sp = fp - 1;
      goto do_return;

      // --- inline primitives -------------------------------------------------
      // Each starts with GUARD, which consumes the instruction word; when the
      // global no longer holds the builtin, the instruction becomes a call.
#define GUARD(OPC)                                          \
  uint32_t w_ = *pc++;                                      \
  if (__builtin_expect(cell_value(K[insn_ua(w_)]) != orig[OPC], 0)) { \
    fb_word = w_;                                           \
    goto inline_fallback;                                   \
  }
#define FAIL_AT(nargs)  \
  do {                  \
    e_base = sp - (nargs); \
    e_tail = false;     \
    SYNC();             \
  } while (0)
#define INLINE_FAIL(nargs, who, expected, v) \
  do {                                       \
    FAIL_AT(nargs);                          \
    throw_wrong_type(I, who, expected, v);   \
  } while (0)

    L_P_CAR: {
      GUARD(OP_P_CAR);
      Value x = TOP();
      if (__builtin_expect(!is_pair(x), 0)) INLINE_FAIL(1, "car", "pair?", x);
      TOP() = car(x);
      NEXT();
    }
    L_P_CDR: {
      GUARD(OP_P_CDR);
      Value x = TOP();
      if (__builtin_expect(!is_pair(x), 0)) INLINE_FAIL(1, "cdr", "pair?", x);
      TOP() = cdr(x);
      NEXT();
    }
    // Two-level accessors: inner is applied first, then outer; the contract
    // names the shape the argument must have, as Racket words it.
#define CXR2(OPC, NAME, CONTRACT, INNER, OUTER)                                        \
  {                                                                                    \
    GUARD(OPC);                                                                        \
    Value x = TOP();                                                                   \
    if (__builtin_expect(!is_pair(x) || !is_pair(INNER(x)), 0)) INLINE_FAIL(1, NAME, CONTRACT, x); \
    TOP() = OUTER(INNER(x));                                                           \
    NEXT();                                                                            \
  }
    L_P_CADR: CXR2(OP_P_CADR, "cadr", "(cons/c any/c pair?)", cdr, car)
    L_P_CDDR: CXR2(OP_P_CDDR, "cddr", "(cons/c any/c pair?)", cdr, cdr)
    L_P_CAAR: CXR2(OP_P_CAAR, "caar", "(cons/c pair? any/c)", car, car)
    L_P_CDAR: CXR2(OP_P_CDAR, "cdar", "(cons/c pair? any/c)", car, cdr)
#undef CXR2
    L_P_CONS: {
      GUARD(OP_P_CONS);
      SYNC();
      Value d = sp[-1], a = sp[-2];
      Value p = I.heap.cons(a, d);
      --sp;
      TOP() = p;
      NEXT();
    }
    L_P_NULLP: {
      GUARD(OP_P_NULLP);
      TOP() = Value::boolean(TOP().is_null());
      NEXT();
    }
    L_P_PAIRP: {
      GUARD(OP_P_PAIRP);
      TOP() = Value::boolean(is_pair(TOP()));
      NEXT();
    }
    L_P_SYMBOLP: {
      GUARD(OP_P_SYMBOLP);
      TOP() = Value::boolean(is_symbol(TOP()));
      NEXT();
    }
    L_P_NOT: {
      GUARD(OP_P_NOT);
      TOP() = Value::boolean(TOP().is_false());
      NEXT();
    }
    L_P_EQ: {
      GUARD(OP_P_EQ);
      Value b = POP();
      TOP() = Value::boolean(TOP() == b);
      NEXT();
    }
    L_P_EQV: {
      GUARD(OP_P_EQV);
      Value b = POP();
      TOP() = Value::boolean(eqv(TOP(), b));
      NEXT();
    }
    L_P_EQUAL: {
      GUARD(OP_P_EQUAL);
      Value b = sp[-1], a = sp[-2];
      FAIL_AT(2);
      bool eq = equal(I, a, b);
      --sp;
      TOP() = Value::boolean(eq);
      NEXT();
    }
#define ARITH2(OPC, fixexpr, slowfn)                            \
  {                                                             \
    GUARD(OPC);                                                 \
    Value b = sp[-1], a = sp[-2];                               \
    if (__builtin_expect(a.is_fixnum() && b.is_fixnum(), 1)) {  \
      int64_t x = a.as_fixnum(), y = b.as_fixnum();             \
      fixexpr;                                                  \
    }                                                           \
    FAIL_AT(2);                                                 \
    Value res = slowfn;                                         \
    --sp;                                                       \
    TOP() = res;                                                \
    NEXT();                                                     \
  }
    L_P_ADD:
      ARITH2(OP_P_ADD, {
        int64_t z = x + y;
        if (Value::fits_fixnum(z)) { --sp; TOP() = fix(z); NEXT(); }
      }, num::add(I, a, b))
    L_P_SUB:
      ARITH2(OP_P_SUB, {
        int64_t z = x - y;
        if (Value::fits_fixnum(z)) { --sp; TOP() = fix(z); NEXT(); }
      }, num::sub(I, a, b))
    L_P_MUL:
      ARITH2(OP_P_MUL, {
        int64_t z;
        if (!__builtin_mul_overflow(x, y, &z) && Value::fits_fixnum(z)) { --sp; TOP() = fix(z); NEXT(); }
      }, num::mul(I, a, b))
#define CMP2(OPC, name, op)                                      \
  {                                                              \
    GUARD(OPC);                                                  \
    Value b = sp[-1], a = sp[-2];                                \
    bool res;                                                    \
    if (__builtin_expect(a.is_fixnum() && b.is_fixnum(), 1)) {   \
      res = a.as_fixnum() op b.as_fixnum();                      \
    } else {                                                     \
      FAIL_AT(2);                                                \
      int c = num::compare(I, a, b, name);                       \
      res = c != num::kUnordered && (c op 0);                    \
    }                                                            \
    --sp;                                                        \
    TOP() = Value::boolean(res);                                 \
    NEXT();                                                      \
  }
    L_P_LT:
      CMP2(OP_P_LT, "<", <)
    L_P_GT:
      CMP2(OP_P_GT, ">", >)
    L_P_LE:
      CMP2(OP_P_LE, "<=", <=)
    L_P_GE:
      CMP2(OP_P_GE, ">=", >=)
    L_P_NUMEQ:
      CMP2(OP_P_NUMEQ, "=", ==)
    L_P_ZEROP: {
      GUARD(OP_P_ZEROP);
      Value a = TOP();
      if (a.is_fixnum()) {
        TOP() = Value::boolean(a.as_fixnum() == 0);
      } else {
        FAIL_AT(1);
        TOP() = Value::boolean(num::is_zero(I, a));
      }
      NEXT();
    }
    L_P_ADD1: {
      GUARD(OP_P_ADD1);
      Value a = TOP();
      if (a.is_fixnum() && a.as_fixnum() < Value::kFixMax) {
        TOP() = fix(a.as_fixnum() + 1);
      } else {
        FAIL_AT(1);
        TOP() = num::add1(I, a);
      }
      NEXT();
    }
    L_P_SUB1: {
      GUARD(OP_P_SUB1);
      Value a = TOP();
      if (a.is_fixnum() && a.as_fixnum() > Value::kFixMin) {
        TOP() = fix(a.as_fixnum() - 1);
      } else {
        FAIL_AT(1);
        TOP() = num::sub1(I, a);
      }
      NEXT();
    }
    L_P_MIN:
    L_P_MAX: {
      // two fixnums here; anything else is the builtin's (exactness, NaN, errors)
      Op op = insn_op(*pc);
      GUARD(op);
      Value b = sp[-1], a = sp[-2];
      if (__builtin_expect(a.is_fixnum() && b.is_fixnum(), 1)) {
        bool a_wins = op == OP_P_MIN ? a.as_fixnum() <= b.as_fixnum() : a.as_fixnum() >= b.as_fixnum();
        --sp;
        TOP() = a_wins ? a : b;
        NEXT();
      }
      fb_word = w_;
      goto inline_fallback;
    }
    L_P_VECTOR_REF: {
      GUARD(OP_P_VECTOR_REF);
      Value i = sp[-1], v = sp[-2];
      if (__builtin_expect(is_vector(v) && i.is_fixnum() && i.as_fixnum() >= 0 &&
                               size_t(i.as_fixnum()) < vector_length(v), 1)) {
        --sp;
        TOP() = vector_data(v)[i.as_fixnum()];
        NEXT();
      }
      fb_word = w_;
      goto inline_fallback;
    }
    L_P_VECTOR_SET: {
      GUARD(OP_P_VECTOR_SET);
      Value x = sp[-1], i = sp[-2], v = sp[-3];
      if (__builtin_expect(is_vector(v) && !as_generic(v)->has(kVectorImmutable) && i.is_fixnum() &&
                               i.as_fixnum() >= 0 && size_t(i.as_fixnum()) < vector_length(v), 1)) {
        I.heap.store(v.as_object(), &vector_data(v)[i.as_fixnum()], x);
        sp -= 2;
        TOP() = kVoid;
        NEXT();
      }
      fb_word = w_;
      goto inline_fallback;
    }
    L_P_BOX_UNBOX: {
      GUARD(OP_P_BOX_UNBOX);
      Value b = TOP();
      if (is_type(b, Type::Box)) {
        TOP() = box_value(b);
        NEXT();
      }
      fb_word = w_;
      goto inline_fallback;
    }
    L_P_HALT:
      r = TOP();
      sp_ = sp;
      return r;

    inline_fallback: {
      // Call the current value of the global as an ordinary procedure; pc is
      // already past the instruction.
      Op op = insn_op(fb_word);
      int n = 0;
      for (auto& ip : kInlinePrims)
        if (ip.op == op) n = ip.nargs;
      Value f = cell_value(K[insn_ua(fb_word)]);
      for (int i = 0; i < n; ++i) sp[-i] = sp[-i - 1];
      sp[-n] = f;
      ++sp;
      if (f.is_undefined()) {
        e_base = sp - n - 1;
        e_tail = false;
        SYNC();
        I.throw_undefined_global(cell_symbol(K[insn_ua(fb_word)]));
      }
      argc = n;
      call_slot = sp - n - 1;
      ret_fp = fix(fp - stack_base_);
      ret_pc = fix(pc - ci->insns);
      tail = false;
      goto do_call;
    }
    } catch (SchemeError& e) {
      forget_unwound_frames();
      pending_raise = e.payload;
      pending_continuable = e.continuable;
    } catch (OutOfMemory&) {
      forget_unwound_frames();
      pending_raise = I.make_exn(ExnKind::OutOfMemory, "out of memory");
      pending_continuable = false;
    } catch (ContinuationJump& j) {
      // a continuation invoked in an inner run, captured in this one
      if (!captured_in_this_run(j.continuation)) throw;
      forget_unwound_frames();
      Call c{};
      reinstate(j.continuation, c);
      sp = sp_;
      ret_fp = c.ret_fp;
      ret_pc = c.ret_pc;
      r = j.value;
      resume = Resume::Return;
    }
    if (!pending_raise.is_empty_slot()) {
      // A C++ error: replace the failing operation by (raise payload
      // continuable?), at the point recorded in e_base / e_tail.
      Value payload = pending_raise;
      pending_raise = Value();
      Call c = raise_call(Call{e_base, 0, e_ret_fp, e_ret_pc, e_tail}, payload, pending_continuable);
      tail_site_code_ = nullptr;
      fp = fp_;
      pc = pc_;
      if (fp && fp > stack_base_ && is_closure(fp[-1])) {
        ci = code_info(closure_code(fp[-1]));
        K = ci->consts;
      }
      sp = sp_;
      call_slot = c.slot;
      argc = c.argc;
      ret_fp = c.ret_fp;
      ret_pc = c.ret_pc;
      tail = c.tail;
      resume = Resume::Call;
    }
  }
#undef SYNC
#undef MARK_CALL_FAILPOINT
#undef PUSH
#undef POP
#undef TOP
#undef NEXT
}

}  // namespace ergo
