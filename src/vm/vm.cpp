// vm.cpp — the dispatch loop: calls, returns, tail calls, inline primitives, errors.
#include "vm/vm.hpp"

#include <sys/mman.h>

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "read/printer.hpp"
#include "runtime/equal.hpp"
#include "runtime/numbers.hpp"

namespace ergo {

namespace {

inline Value fix(int64_t n) { return Value::fixnum(n); }

// A Continuation object: vals [saved stack segment (Vector)], raw ContInfo.
struct ContInfo {
  int level;
  int64_t level_base_off;  // offset of the run's base in the stack
  int64_t ret_fp;          // fixnum payloads of the return info
  int64_t ret_pc;
};

inline ContInfo* cont_info(Value k) { return reinterpret_cast<ContInfo*>(as_generic(k)->raw()); }

}  // namespace

Vm::Vm(Interp& interp, size_t stack_bytes) : I(interp) {
  stack_bytes_ = stack_bytes;
  void* p = mmap(nullptr, stack_bytes_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (p == MAP_FAILED) {
    std::fprintf(stderr, "ergo: cannot reserve the Scheme stack\n");
    std::abort();
  }
  stack_base_ = static_cast<Value*>(p);
  // Keep a margin so that primitives spreading arguments have room, and an
  // overflow reserve (see check_stack) above the ordinary limit.
  size_t slots = stack_bytes_ / sizeof(Value);
  size_t reserve = slots / 16;
  stack_hard_limit_ = stack_base_ + slots - 4096;
  stack_normal_limit_ = stack_hard_limit_ - reserve;
  stack_limit_ = stack_normal_limit_;
  sp_ = stack_base_;
  level_base_ = stack_base_;
  raise_proc = kFalse;
  native_.vm = this;
  native_.interp = &I;
  native_.stack_base = stack_base_;
  native_.stack_limit = &stack_limit_;
  native_.inline_originals = I.inline_originals();
  native_.error = &native_error_;
  I.heap.add_root_scanner(this);
}

Vm::~Vm() {
  I.heap.remove_root_scanner(this);
  munmap(stack_base_, stack_bytes_);
}

void Vm::scan_roots(Heap& heap) {
  heap.mark_range(stack_base_, sp_);
  heap.mark_value(handlers);
  heap.mark_value(winders);
  heap.mark_value(raise_proc);
}

std::string Vm::procedure_name(Value f) {
  if (is_closure(f)) {
    Value n = code_name(closure_code(f));
    if (is_symbol(n)) return std::string(symbol_name(n));
    return {};
  }
  if (is_primitive(f) || is_type(f, Type::CaseLambda)) {
    Value n = as_generic(f)->vals[0];
    if (is_symbol(n)) return std::string(symbol_name(n));
  }
  return {};
}

namespace {
SrcLoc lookup_srcloc(const CodeInfo* ci, const uint32_t* pc) {
  if (!ci->nsrcmap || !pc) return ci->loc;
  uint64_t off = uint64_t(pc - ci->insns);
  SrcLoc best = ci->loc;
  for (uint32_t i = 0; i < ci->nsrcmap; ++i) {
    if (ci->srcmap[2 * i] < off) best = SrcLoc::unpack(ci->srcmap[2 * i + 1]);
    else break;
  }
  return best;
}
}  // namespace

SrcLoc Vm::current_location() const {
  if (!fp_ || fp_ <= stack_base_ || fp_ > sp_) return {};
  Value f = fp_[-1];
  if (!is_closure(f)) return {};
  const CodeInfo* ci = code_info(closure_code(f));
  if (pc_ < ci->insns || pc_ > ci->insns + ci->ninsns) return ci->loc;
  return lookup_srcloc(ci, pc_);
}

std::vector<SrcLoc> Vm::backtrace(size_t max_frames) const {
  std::vector<SrcLoc> out;
  const Value* fp = fp_;
  const uint32_t* pc = pc_;
  while (fp && fp > stack_base_ && fp <= sp_ && out.size() < max_frames) {
    Value f = fp[-1];
    if (!is_closure(f)) break;
    const CodeInfo* ci = code_info(closure_code(f));
    SrcLoc l = (pc >= ci->insns && pc <= ci->insns + ci->ninsns) ? lookup_srcloc(ci, pc) : ci->loc;
    if (l.known()) out.push_back(l);
    Value rfp = fp[ci->nparams], rpc = fp[ci->nparams + 1];
    if (!rfp.is_fixnum() || !rpc.is_fixnum() || rpc.as_fixnum() < 0) break;
    fp = stack_base_ + rfp.as_fixnum();
    Value cf = fp[-1];
    if (!is_closure(cf)) break;
    pc = code_info(closure_code(cf))->insns + return_bytecode_offset(rpc);
  }
  return out;
}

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
    case OP_FIXNUM: *out = Value::fixnum(insn_a(w)); return true;
    case OP_TRUE: *out = kTrue; return true;
    case OP_FALSE: *out = kFalse; return true;
    case OP_NIL: *out = kNull; return true;
    case OP_VOID: *out = kVoid; return true;
    default: return false;
  }
}

Value Vm::thunk_global_cell(Value thunk) {
  if (!is_closure(thunk)) return Value();
  const CodeInfo* ci = code_info(closure_code(thunk));
  if (ci->ninsns != 2 || !ci->simple || ci->nreq != 0 || insn_op(ci->insns[1]) != OP_RETURN) return Value();
  uint32_t w = ci->insns[0];
  if (insn_op(w) != OP_GREF) return Value();
  return ci->consts[insn_ua(w)];
}

void Vm::throw_not_procedure(Value f, Value* args, int argc) {
  (void)args;
  (void)argc;
  std::string msg = "application: not a procedure;\n expected a procedure that can be applied to arguments\n  given: ";
  msg += print_to_string(I, f, PrintStyle::Print);
  throw_exn(I, ExnKind::Contract, msg);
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
    for (int k = 0; k < nkeys; ++k) kw[k] = kUnsupplied;
    int w = 0;
    for (int i = 0; i < argc; ++i) {
      if (is_keyword(a[i]) && i + 1 < argc) {
        int k = 0;
        while (k < nkeys && vector_data(kwnames)[k] != a[i]) ++k;
        if (k == nkeys) {
          std::string msg = "application: procedure does not expect an argument with given keyword\n  procedure: ";
          msg += print_to_string(I, callee, PrintStyle::Print);
          msg += "\n  given keyword: ";
          msg += print_to_string(I, a[i], PrintStyle::Print);
          throw_exn(I, ExnKind::Contract, msg);
        }
        kw[k] = a[i + 1];
        ++i;
      } else {
        a[w++] = a[i];
      }
    }
    npos = w;
    Value req = as_generic(code)->vals[kCodeKeyRequired];
    for (int k = 0; k < nkeys; ++k) {
      if (kw[k].is_unsupplied() && vector_data(req)[k].is_true()) {
        std::string msg = "application: required keyword argument not supplied\n  procedure: ";
        msg += print_to_string(I, callee, PrintStyle::Print);
        msg += "\n  required keyword: ";
        msg += print_to_string(I, vector_data(kwnames)[k], PrintStyle::Print);
        throw_exn(I, ExnKind::Contract, msg);
      }
    }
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

Value Vm::apply(Value proc, const Value* args, int argc) {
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
    ~Restore() {
      vm.sp_ = base;
      vm.fp_ = fp;
      vm.pc_ = pc;
      vm.level_ = level;
      vm.level_base_ = level_base;
    }
  } restore{*this, base, fp_, pc_, level_, level_base_};

  ++level_;
  level_base_ = base;
  return run(base, argc);
}

// A stack overflow raises a Scheme exception, and the handlers of that
// exception run on top of the full stack: so the first overflow opens the
// reserve for them. The reserve is re-armed once the stack is back well
// below the ordinary limit (checked in apply, which the REPL and the loader
// go through for every form, and when a continuation is invoked, which is how
// a handler escapes). Overflowing the reserve too means the handlers
// themselves recurse without end: that is reported and the process exits.
void Vm::check_stack(Value* top) {
  if (top > stack_limit_) {
    if (stack_limit_ == stack_hard_limit_) {
      std::fprintf(stderr, "ergo: out of memory: the Scheme stack is exhausted while handling a stack overflow\n");
      std::fflush(stderr);
      std::_Exit(70);
    }
    stack_limit_ = stack_hard_limit_;
    throw_exn(I, ExnKind::OutOfMemory,
              "out of memory: Scheme recursion too deep (the stack limit of " +
                  std::to_string(stack_bytes_ >> 20) + " MB is reached)");
  }
}

Value Vm::capture_continuation(Value* sp_after, Value* fp, int pc_off) {
  (void)sp_after;
  (void)fp;
  (void)pc_off;
  return kFalse;
}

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

  enum class Resume { Call, Return, Dispatch } resume = Resume::Call;
  Value pending_raise;  // set by the catch clauses below (a C++ error to raise)
  bool pending_continuable = false;

  const Value* orig = I.inline_originals();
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
      }

    do_call: {
      Value f = call_slot[0];
      if (is_closure(f)) {
        Value code = closure_code(f);
        const CodeInfo* nci = code_info(code);
        Value* nfp = call_slot + 1;
        Value* top = nfp + nci->frame_slots + nci->max_stack + 1;
        if (__builtin_expect(top > stack_limit_, 0)) {
          e_base = call_slot; e_tail = tail; e_ret_fp = ret_fp; e_ret_pc = ret_pc;
          sp = nfp + argc;
          SYNC();
          check_stack(top);
        }
        if (!(nci->simple && argc == nci->nreq)) {
          e_base = call_slot; e_tail = tail; e_ret_fp = ret_fp; e_ret_pc = ret_pc;
          sp = nfp + argc;
          SYNC();
          adapt_arguments(f, code, nfp, argc);
        }
        if (__builtin_expect(I.gil.waiting() | I.break_requested.load(std::memory_order_relaxed) |
                                 I.attention.load(std::memory_order_relaxed), 0)) {
          // a safe point: another thread waits for the lock, or a break
          e_base = call_slot; e_tail = tail; e_ret_fp = ret_fp; e_ret_pc = ret_pc;
          sp = nfp + nci->nparams;
          SYNC();
          I.safe_point();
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
        if (tier && (nci->native_body || becomes_native(code))) {
          native_target = nci->native_body;
          native_value = kVoid;
          goto enter_native;
        }
        NEXT();
      }
      if (is_primitive(f)) {
        auto* info = reinterpret_cast<const PrimitiveInfo*>(as_generic(f)->raw());
        if (__builtin_expect(argc < info->min_args || (info->max_args >= 0 && argc > info->max_args), 0)) {
          e_base = call_slot; e_tail = tail; e_ret_fp = ret_fp; e_ret_pc = ret_pc;
          sp = call_slot + 1 + argc;
          SYNC();
          throw_arity(I, f, call_slot + 1, argc);
        }
        if (info->vm_op) {
          switch (info->vm_op) {
            case VM_APPLY: {
              // call_slot: apply f a ... lst
              Value lst = call_slot[argc];
              size_t n = 0;
              for (Value l = lst; is_pair(l); l = cdr(l)) ++n;
              Value l = lst;
              for (; is_pair(l); l = cdr(l)) {}
              if (!l.is_null()) {
                e_base = call_slot; e_tail = tail; e_ret_fp = ret_fp; e_ret_pc = ret_pc;
                sp = call_slot + 1 + argc;
                SYNC();
                throw_wrong_type(I, "apply", "list?", lst);
              }
              if (call_slot + argc + n + 64 > stack_limit_) {
                e_base = call_slot; e_tail = tail; e_ret_fp = ret_fp; e_ret_pc = ret_pc;
                sp = call_slot + 1 + argc;
                SYNC();
                check_stack(call_slot + argc + n + 64);
              }
              // shift f and the leading arguments down over "apply"
              for (int i = 0; i < argc - 1; ++i) call_slot[i] = call_slot[i + 1];
              Value* w = call_slot + argc - 1;
              for (Value x = lst; is_pair(x); x = cdr(x)) *w++ = car(x);
              argc = int(argc - 2 + n);
              goto do_call;
            }
            case VM_VALUES: {
              if (argc == 1) {
                r = call_slot[1];
              } else {
                sp = call_slot + 1 + argc;
                SYNC();
                r = I.make_values(call_slot + 1, size_t(argc));
              }
              sp = call_slot;
              if (!tail) { PUSH(r); NEXT(); }
              goto do_return;
            }
            case VM_APPLY_VALUES: {
              Value g = call_slot[1];
              Value vals = call_slot[2];
              call_slot[0] = g;
              if (is_type(vals, Type::Values)) {
                auto gv = as_generic(vals);
                if (call_slot + gv->nvals + 64 > stack_limit_) {
                  sp = call_slot + 3;
                  SYNC();
                  check_stack(call_slot + gv->nvals + 64);
                }
                for (uint32_t i = 0; i < gv->nvals; ++i) call_slot[1 + i] = gv->vals[i];
                argc = int(gv->nvals);
              } else {
                call_slot[1] = vals;
                argc = 1;
              }
              goto do_call;
            }
            case VM_CALLCC: {
              Value g = call_slot[1];
              sp = call_slot + 2;
              SYNC();
              // The continuation: return into (ret_fp, ret_pc) with the
              // stack of this run up to call_slot.
              size_t len = size_t(call_slot - level_base_);
              Generic* seg = I.heap.make_generic(Type::Vector, uint32_t(len), 0);
              std::memcpy(seg->vals, level_base_, len * sizeof(Value));
              Generic* k = I.heap.make_generic(Type::Continuation, 1, sizeof(ContInfo));
              k->vals[0] = Value::object(seg);
              auto* kinfo = reinterpret_cast<ContInfo*>(k->raw());
              kinfo->level = level_;
              kinfo->level_base_off = level_base_ - stack_base_;
              if (tail) {
                kinfo->ret_fp = ret_fp.as_fixnum();
                kinfo->ret_pc = ret_pc.as_fixnum();
              } else {
                kinfo->ret_fp = fp - stack_base_;
                kinfo->ret_pc = pc - ci->insns;
              }
              call_slot[0] = g;
              call_slot[1] = Value::object(k);
              argc = 1;
              goto do_call;
            }
            default: break;
          }
        }
        sp = call_slot + 1 + argc;
        e_base = call_slot; e_tail = tail; e_ret_fp = ret_fp; e_ret_pc = ret_pc;
        SYNC();
        r = info->fn(I, call_slot + 1, argc);
        sp = call_slot;
        if (!tail) { PUSH(r); NEXT(); }
        goto do_return;
      }
      if (is_type(f, Type::CaseLambda)) {
        auto g = as_generic(f);
        for (uint32_t i = 1; i < g->nvals; ++i) {
          const CodeInfo* cci = code_info(closure_code(g->vals[i]));
          if (argc >= cci->nreq && (cci->rest || argc <= cci->nreq + cci->nopt)) {
            call_slot[0] = g->vals[i];
            goto do_call;
          }
        }
        e_base = call_slot; e_tail = tail; e_ret_fp = ret_fp; e_ret_pc = ret_pc;
        sp = call_slot + 1 + argc;
        SYNC();
        throw_arity(I, f, call_slot + 1, argc);
      }
      if (is_type(f, Type::Continuation)) {
        if (argc == 1) {
          r = call_slot[1];
        } else {
          sp = call_slot + 1 + argc;
          SYNC();
          r = I.make_values(call_slot + 1, size_t(argc));
        }
        ContInfo* kinfo = cont_info(f);
        if (kinfo->level < level_) {
          sp = call_slot + 1 + argc;
          SYNC();
          I.inflight.set(r);
          throw ContinuationJump{f, r};
        }
        if (kinfo->level > level_ || kinfo->level_base_off != level_base_ - stack_base_) {
          e_base = call_slot; e_tail = tail; e_ret_fp = ret_fp; e_ret_pc = ret_pc;
          sp = call_slot + 1 + argc;
          SYNC();
          throw_exn(I, ExnKind::Contract, "continuation application: attempt to cross a continuation barrier");
        }
        {
          Value seg = as_generic(f)->vals[0];
          size_t len = vector_length(seg);
          std::memcpy(level_base_, vector_data(seg), len * sizeof(Value));
          sp = level_base_ + len;
          rearm_stack_reserve(sp);
          ret_fp = fix(kinfo->ret_fp);
          ret_pc = fix(kinfo->ret_pc);
          goto do_return;
        }
      }
      if (is_type(f, Type::Parameter)) {
        auto g = as_generic(f);
        if (argc == 0) {
          r = g->vals[0];
        } else if (argc == 1) {
          Value v = call_slot[1];
          if (!g->vals[1].is_false()) {
            // the guard converts (and checks) the new value
            e_base = call_slot; e_tail = tail; e_ret_fp = ret_fp; e_ret_pc = ret_pc;
            sp = call_slot + 2;
            SYNC();
            v = I.call1(g->vals[1], v);
          }
          I.heap.store(g, &g->vals[0], v);
          r = kVoid;
        } else {
          e_base = call_slot; e_tail = tail; e_ret_fp = ret_fp; e_ret_pc = ret_pc;
          sp = call_slot + 1 + argc;
          SYNC();
          throw_arity(I, f, call_slot + 1, argc);
        }
        sp = call_slot;
        if (!tail) { PUSH(r); NEXT(); }
        goto do_return;
      }
      if (is_type(f, Type::Struct)) {
        Value proc = I.struct_procedure(f);
        if (!proc.is_false()) {
          // call (proc f args...) or the field's procedure
          if (call_slot + argc + 64 > stack_limit_) {
            sp = call_slot + 1 + argc;
            SYNC();
            check_stack(call_slot + argc + 64);
          }
          if (is_closure(proc) || is_primitive(proc) || is_type(proc, Type::CaseLambda)) {
            for (int i = argc; i >= 0; --i) call_slot[i + 1] = call_slot[i];
            call_slot[0] = proc;
            argc += 1;
          }
          goto do_call;
        }
      }
      e_base = call_slot; e_tail = tail; e_ret_fp = ret_fp; e_ret_pc = ret_pc;
      sp = call_slot + 1 + argc;
      SYNC();
      throw_not_procedure(f, call_slot + 1, argc);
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
      NativeExit ex = tier->enter(native_, native_target, fp, native_value);
      switch (ex) {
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
    L_LREF_CHECK: {
      Value v = fp[insn_ua(*pc)];
      if (__builtin_expect(v.is_undefined(), 0)) {
        Value name = K[pc[1]];
        pc += 2;
        e_base = sp; e_tail = false;
        SYNC();
        throw_exn(I, ExnKind::Variable,
                  std::string(symbol_name(name)) + ": undefined;\n cannot use before initialization");
      }
      PUSH(v);
      pc += 2;
      NEXT();
    }
    L_LREF_UNBOX:
      PUSH(box_value(fp[insn_ua(*pc)]));
      ++pc;
      NEXT();
    L_LREF_UNBOX_CHECK: {
      Value v = box_value(fp[insn_ua(*pc)]);
      if (__builtin_expect(v.is_undefined(), 0)) {
        Value name = K[pc[1]];
        pc += 2;
        e_base = sp; e_tail = false;
        SYNC();
        throw_exn(I, ExnKind::Variable,
                  std::string(symbol_name(name)) + ": undefined;\n cannot use before initialization");
      }
      PUSH(v);
      pc += 2;
      NEXT();
    }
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
    L_FREF_UNBOX_CHECK: {
      Value v = box_value(closure_free(fp[-1])[insn_ua(*pc)]);
      if (__builtin_expect(v.is_undefined(), 0)) {
        Value name = K[pc[1]];
        pc += 2;
        e_base = sp; e_tail = false;
        SYNC();
        throw_exn(I, ExnKind::Variable,
                  std::string(symbol_name(name)) + ": undefined;\n cannot use before initialization");
      }
      PUSH(v);
      pc += 2;
      NEXT();
    }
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
      if (__builtin_expect(I.gil.waiting() | I.break_requested.load(std::memory_order_relaxed) |
                               I.attention.load(std::memory_order_relaxed), 0)) {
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
      pending_raise = e.payload;
      pending_continuable = e.continuable;
    } catch (OutOfMemory&) {
      pending_raise = I.make_exn(ExnKind::OutOfMemory, "out of memory");
      pending_continuable = false;
    } catch (ContinuationJump& j) {
      ContInfo* kinfo = cont_info(j.continuation);
      if (kinfo->level != level_) throw;
      if (kinfo->level_base_off != level_base_ - stack_base_) throw;
      Value seg = as_generic(j.continuation)->vals[0];
      size_t len = vector_length(seg);
      std::memcpy(level_base_, vector_data(seg), len * sizeof(Value));
      sp = level_base_ + len;
      rearm_stack_reserve(sp);
      ret_fp = fix(kinfo->ret_fp);
      ret_pc = fix(kinfo->ret_pc);
      r = j.value;
      resume = Resume::Return;
    }
    if (!pending_raise.is_empty_slot()) {
      // A C++ error: replace the failing operation by (raise payload
      // continuable?), at the point recorded in e_base / e_tail.
      Value payload = pending_raise;
      pending_raise = Value();
      I.inflight.set(payload);
      I.annotate_exn(payload);
      if (!raise_proc.is_object()) throw UncaughtException{payload};
      sp = e_base;
      fp = fp_;
      pc = pc_;
      if (fp && fp > stack_base_ && is_closure(fp[-1])) {
        ci = code_info(closure_code(fp[-1]));
        K = ci->consts;
      }
      call_slot = sp;
      call_slot[0] = raise_proc;
      call_slot[1] = payload;
      call_slot[2] = Value::boolean(pending_continuable);
      argc = 2;
      sp = call_slot + 3;
      tail = e_tail;
      if (e_tail) {
        ret_fp = e_ret_fp;
        ret_pc = e_ret_pc;
      } else {
        ret_fp = fix(fp - stack_base_);
        ret_pc = fix(pc - ci->insns);
      }
      resume = Resume::Call;
    }
  }
#undef SYNC
#undef PUSH
#undef POP
#undef TOP
#undef NEXT
}

}  // namespace ergo
