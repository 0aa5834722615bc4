// vm.hpp — the bytecode virtual machine of one interpreter thread.
#pragma once

#include <string>
#include <vector>

#include "core/code.hpp"
#include "core/interp.hpp"
#include "front/opcodes.hpp"
#include "vm/native_abi.hpp"

namespace ergo {

// Primitives that the VM itself carries out, because they call procedures
// or capture the stack (PrimitiveInfo::vm_op).
enum VmOp : uint16_t {
  VM_NONE = 0,
  VM_APPLY,          // (apply f a ... lst)
  VM_VALUES,         // (values v ...)
  VM_APPLY_VALUES,   // (%apply-values f vals): call f with the values of vals
  VM_CALLCC,         // (%call/cc f)
};

// The C++ exception that unwinds nested VM runs when a continuation captured
// in an outer run is invoked from an inner one.
struct ContinuationJump {
  Value continuation;
  Value value;
};

// Thrown by the default (outermost) exception handler: an exception nobody
// handled. The payload is also held in Interp::inflight.
struct UncaughtException {
  Value payload;
};

// A leaf (see Vm::leaf_value) of the commonest kinds, decoded once: a
// value from one operand, or one fixnum operation of two. Operands are
// constants, global cells and parameters (no free variables, so a plan
// holds for every closure of its code). A plan holds Values without being
// a root: its owner keeps the procedure it was made from, whose constants
// they are (the heap never moves objects). Zeroed memory is the plan of no
// leaf (kNone).
struct LeafPlan {
  enum Shape : uint8_t { kNone = 0, kOperand, kBinary };
  enum Kind : uint8_t { kConstant, kGlobal, kParameter };
  Shape shape;
  Op op;           // kBinary: the inline primitive
  uint16_t nreq;   // the procedure's parameters (a call with another count is an error)
  Kind kind[2];
  Value v[2];      // the constant, the global's cell, or the parameter's index (a fixnum)
  Value op_cell;   // kBinary: the global the primitive stands for
};

// Each interpreter thread owns one Vm. Its value stack is a reserved range
// of address space (pages are committed as the stack deepens), so Scheme
// recursion depth is bounded by memory, never by the C++ stack: a Scheme call
// never becomes a C++ call. A C++ primitive that calls back into Scheme
// (Interp::apply) nests a new run of the dispatch loop on the same stack.
//
// The collector scans [stack_base, sp) precisely. Invariant: the dispatch
// loop stores its sp into sp_ before anything that may allocate.
class Vm final : public Evaluator, public RootScanner {
 public:
  Vm(Interp& I, size_t stack_bytes);
  ~Vm() override;
  Vm(const Vm&) = delete;
  Vm& operator=(const Vm&) = delete;

  // Call proc with args from C++; returns its value (a Values object for
  // several values).
  Value apply(Value proc, const Value* args, int argc) override;

  void scan_roots(Heap& heap) override;

  // When calling the thunk would only read a global variable, a constant or
  // a captured variable that is never assigned (as in (:act a)), store that value in *out and return true (callers skip the VM entry).
  static bool trivial_thunk_value(Value thunk, Value* out);
  // When calling the thunk would only read one global variable, its cell;
  // otherwise an empty Value.
  static Value thunk_global_cell(Value thunk);
  // When calling proc with args would only run straight-line code (see
  // calls.cpp) computing a fixnum or a boolean from constants, globals,
  // parameters and free variables, store its value in *out and return true:
  // callers that make millions of such calls (the ERGO machine's tests and
  // effects) skip the VM entry. False whenever the call could do anything
  // else (an error, a bignum, a redefined operator): then make the call.
  bool leaf_value(Value proc, const Value* args, int argc, Value* out) const;
  // Decode proc into *plan when it is a leaf of a kind a LeafPlan holds;
  // false (and kNone) otherwise.
  static bool make_leaf_plan(Value proc, LeafPlan* plan);
  // What leaf_value would give for the procedure of plan: false when the
  // call must be made.
  bool run_leaf_plan(const LeafPlan& plan, const Value* args, int argc, Value* out) const {
    Value x, y;
    if (argc != plan.nreq || !plan_operand(plan, 0, args, argc, &x)) return false;
    if (plan.shape == LeafPlan::kOperand) {
      *out = x;
      return true;
    }
    if (plan.shape != LeafPlan::kBinary || !plan_operand(plan, 1, args, argc, &y) || !x.is_fixnum() ||
        !y.is_fixnum() || cell_value(plan.op_cell) != native_.inline_originals[plan.op])
      return false;
    return fixnum_operation(plan.op, x.as_fixnum(), y.as_fixnum(), out);
  }
  // The fixnum result of the inline primitive op (+ - < > <= >= =) on x
  // and y; false for another op or a result that is no fixnum.
  static bool fixnum_operation(Op op, int64_t x, int64_t y, Value* r) {
    switch (op) {
      case OP_P_ADD:
      case OP_P_SUB: {
        int64_t z = op == OP_P_ADD ? x + y : x - y;
        if (!Value::fits_fixnum(z)) return false;
        *r = Value::fixnum(z);
        return true;
      }
      case OP_P_LT: *r = Value::boolean(x < y); return true;
      case OP_P_GT: *r = Value::boolean(x > y); return true;
      case OP_P_LE: *r = Value::boolean(x <= y); return true;
      case OP_P_GE: *r = Value::boolean(x >= y); return true;
      case OP_P_NUMEQ: *r = Value::boolean(x == y); return true;
      default: return false;
    }
  }
  // A safe point (breaks, the step budget, other threads) for C++ loops
  // that run Scheme code without always entering the VM.
  void poll_safe_point() {
    if (__builtin_expect(attention_pending(), 0)) I.safe_point();
  }

  // Dynamic state of the thread.
  Value handlers = kNull;  // exception handler procedures, innermost first
  Value winders = kNull;   // dynamic-wind frames, innermost first
  Value raise_proc;        // the Scheme procedure that raises (set by the prelude)

  // Source location of the instruction running in the innermost frame, and
  // of every active call frame (innermost first) for error context.
  SrcLoc current_location() const;
  std::vector<SrcLoc> backtrace(size_t max_frames) const;

  size_t depth_slots() const { return size_t(sp_ - stack_base_); }
  int level() const { return level_; }
  // Whether calling the continuation k would reach the run that captured
  // it (this run, or an outer one still active); calling it otherwise is
  // a continuation barrier error.
  bool continuation_reachable(Value k) const;


 private:
  friend class Interp;
  friend struct NativeHelpers;  // src/jit: the helpers native code calls read and set the synchronised state

  static bool plan_operand(const LeafPlan& plan, int i, const Value* args, int argc, Value* v) {
    switch (plan.kind[i]) {
      case LeafPlan::kConstant: *v = plan.v[i]; return true;
      case LeafPlan::kGlobal: *v = cell_value(plan.v[i]); return !v->is_undefined();
      default:
        if (plan.v[i].as_fixnum() >= argc) return false;
        *v = args[plan.v[i].as_fixnum()];
        return true;
    }
  }

  // --- the call protocol (vm/calls.cpp) ---------------------------------------
  // The call being made: the callee at slot[0], its arguments at
  // slot[1..argc]. ret_fp and ret_pc (fixnums) name the frame and the pc that
  // receive its value (ret_pc < 0: the value ends the run). tail: the caller's
  // frame is already gone, so the value is delivered by returning through
  // ret_fp/ret_pc rather than pushed onto the running frame.
  struct Call {
    Value* slot;
    int argc;
    Value ret_fp;
    Value ret_pc;
    bool tail;
  };
  // What the dispatch loop does once call_other has run.
  enum class Then {
    Recall,   // the call was rewritten in place (apply, case-lambda, call/cc...): make it
    Deliver,  // the call's value is r
    Resume,   // a continuation was reinstated: deliver r through c.ret_fp/ret_pc from sp_
  };
  // A closure call that is not simple: check the stack, adapt the arguments
  // to the parameter slots, stop at a safe point if one is pending. The loop
  // sets up the frame afterwards.
  void prepare_closure_entry(const Call& c, const CodeInfo* ci);
  // A call of anything but a closure or a plain primitive.
  Then call_other(Call& c, Value& r);
  // Copy a continuation's stack segment back and aim c's return at its
  // frame; sp_ is then where the value goes.
  void reinstate(Value k, Call& c);
  // Whether a continuation captured in this very run can be reinstated here.
  bool captured_in_this_run(Value k) const;
  // The call (raise payload continuable?) that replaces an operation that
  // failed with a C++ error; at is where the operation's value would have gone.
  Call raise_call(const Call& at, Value payload, bool continuable);
  [[noreturn]] void throw_not_procedure(Value f, Value* args, int argc);
  void adapt_arguments(Value callee, Value code, Value* args, int argc);
  // Pending work for a safe point: another thread waits for the lock, a
  // break or a kill request.
  bool attention_pending() const {
    return (I.gil.waiting() | I.break_requested.load(std::memory_order_relaxed) |
            I.attention.load(std::memory_order_relaxed)) != 0;
  }

  // --- the stack (vm/stack.cpp) -------------------------------------------------
  void check_stack(Value* top);
  // After a stack overflow the limit is the hard one (see check_stack); once
  // the stack is back below the ordinary limit by the reserve's size, the
  // ordinary limit applies again.
  void rearm_stack_reserve(Value* top) {
    if (__builtin_expect(stack_limit_ != stack_normal_limit_, 0) &&
        top < stack_normal_limit_ - (stack_hard_limit_ - stack_normal_limit_)) {
      stack_limit_ = stack_normal_limit_;
    }
  }

  // --- the dispatch loop (vm/vm.cpp) --------------------------------------------
  Value run(Value* callee_slot, int argc);

  Interp& I;
  Value* stack_base_ = nullptr;
  Value* stack_limit_ = nullptr;         // the limit checked: normal, or hard while an overflow is handled
  Value* stack_normal_limit_ = nullptr;  // below it, ordinary execution
  Value* stack_hard_limit_ = nullptr;    // the end of the usable stack (normal + the overflow reserve)
  size_t stack_bytes_ = 0;

  // Synchronised state (see the class comment).
  Value* sp_ = nullptr;
  Value* fp_ = nullptr;
  const uint32_t* pc_ = nullptr;
  int level_ = 0;
  Value* level_base_ = nullptr;  // sp at the start of the innermost run
  // run_ids_[l] numbers the active run at level l, for l from 1 to level_
  // (the entries above level_ are stale; every run gets a new number): a
  // continuation captured in an outer run is jumped to only while that very
  // run is active.
  std::vector<uint64_t> run_ids_;
  uint64_t runs_started_ = 0;
  // While a primitive (or anything but a closure) called in tail position
  // runs, the call site in the frame it replaced, and that frame's return
  // (tail_site_code_ is null otherwise): current_location and backtrace
  // start there, so its errors name the call. Saved and cleared by a nested
  // run (apply).
  const CodeInfo* tail_site_code_ = nullptr;
  const uint32_t* tail_site_pc_ = nullptr;
  Value tail_site_ret_fp_, tail_site_ret_pc_;

  // Shared with native code (vm/native_abi.hpp).
  NativeContext native_;
  std::exception_ptr native_error_;  // the exception of a NativeExit::Throw
  // apply ran native code that exited: run() starts by handling that exit.
  bool resume_native_ = false;
  NativeExit resume_native_exit_ = NativeExit::Return;
};

// The VM of a thread, and of the thread running now.
inline Vm& vm_of(ThreadContext& t) { return static_cast<Vm&>(*t.evaluator); }
inline Vm& vm_of(Interp& I) { return vm_of(I.current_thread()); }

// The VM layer's families (the installer table, core/install.hpp).
// install_machine: the main thread's Vm (stack size from ERGO_STACK_MB), and
// the exn annotator that records where an exn was raised.
void install_machine(Interp& I);
// apply, values, call/cc, case-lambda, and the handler and winder stacks.
void register_vm_primitives(Interp& I);

// Message and location of an uncaught raised value, as the top level prints it.
std::string describe_uncaught(Interp& I, Value payload);

// (%keyword-callee f): the operator of a call with #:keyword arguments, as
// the call is to use it (the analyzer wraps such operators). f itself when it
// may take keywords; for a closure without keyword parameters, a procedure
// that raises Racket's "procedure does not accept keyword arguments" with
// the arguments it is given. Primitives check their keywords themselves.
Value keyword_callee(Interp& I, Value f);

}  // namespace ergo
