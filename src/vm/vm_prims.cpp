// vm_prims.cpp — the primitives of the VM: apply, values, call/cc, case-lambda, the handler and winder stacks.
#include "vm/vm.hpp"

namespace ergo {

namespace {

// Placeholder of a primitive the VM carries out itself (PrimitiveInfo::vm_op).
Value p_vm_placeholder(Interp&, Value*, int) { return kVoid; }

// (%case-lambda clause-closure ...)
Value p_case_lambda(Interp& I, Value* a, int n) {
  Generic* g = I.heap.make_generic(Type::CaseLambda, uint32_t(n + 1), 0);
  g->vals[0] = kFalse;
  for (int i = 0; i < n; ++i) g->vals[1 + i] = a[i];
  return Value::object(g);
}

Value p_handlers(Interp& I, Value*, int) { return vm_of(I).handlers; }
Value p_set_handlers(Interp& I, Value* a, int) {
  vm_of(I).handlers = a[0];
  return kVoid;
}
Value p_winders(Interp& I, Value*, int) { return vm_of(I).winders; }
Value p_set_winders(Interp& I, Value* a, int) {
  vm_of(I).winders = a[0];
  return kVoid;
}
Value p_set_raise(Interp& I, Value* a, int) {
  vm_of(I).raise_proc = a[0];
  return kVoid;
}

// (%continuation-reachable? k): see Vm::continuation_reachable; call/cc's
// wrapper asks before it leaves the current dynamic extent.
Value p_continuation_reachable(Interp& I, Value* a, int) {
  if (!is_type(a[0], Type::Continuation)) throw_wrong_type(I, "%continuation-reachable?", "continuation?", a[0]);
  return Value::boolean(vm_of(I).continuation_reachable(a[0]));
}

[[noreturn]] Value p_uncaught(Interp& I, Value* a, int) {
  I.inflight.set(a[0]);
  throw UncaughtException{a[0]};
}

Value p_keyword_callee(Interp& I, Value* a, int) { return keyword_callee(I, a[0]); }

const PrimDef kVmPrims[] = {
    {"%keyword-callee", p_keyword_callee, 1, 1},
    {"%case-lambda", p_case_lambda, 0, -1},
    {"%handlers", p_handlers, 0, 0},
    {"%set-handlers!", p_set_handlers, 1, 1},
    {"%winders", p_winders, 0, 0},
    {"%set-winders!", p_set_winders, 1, 1},
    {"%set-raise-procedure!", p_set_raise, 1, 1},
    {"%uncaught", p_uncaught, 1, 1},
    {"%continuation-reachable?", p_continuation_reachable, 1, 1},
};

}  // namespace

void register_vm_primitives(Interp& I) {
  I.define_primitive("apply", p_vm_placeholder, 2, -1, kPrimKeywords, VM_APPLY);
  I.define_primitive("values", p_vm_placeholder, 0, -1, 0, VM_VALUES);
  I.define_primitive("%apply-values", p_vm_placeholder, 2, 2, 0, VM_APPLY_VALUES);
  I.define_primitive("%call/cc", p_vm_placeholder, 1, 1, 0, VM_CALLCC);
  I.define_primitives(kVmPrims);
}

}  // namespace ergo
