// native_helpers.hpp — the C++ functions that native code calls for what it does not inline.
#pragma once

#include <cstdint>

#include "core/value.hpp"
#include "vm/native_abi.hpp"

namespace ergo {

class Heap;
struct Object;

// Every helper is called with the frame's fp already stored in ctx->fp; it
// sets the VM's synchronised state (sp, fp, pc) before anything that may
// allocate or fail, and never lets a C++ exception out: an exception is kept
// in *ctx->error and the helper returns kHelperThrew, after which the native
// code exits with NativeExit::Throw. kHelperNeedsVm asks the native code to
// leave the operation to the interpreter.
constexpr uint64_t kHelperThrew = 0;
constexpr uint64_t kHelperNeedsVm = Value::imm(Value::Imm(15)).bits();

struct NativeHelpers {
  // A call of a primitive: callee at slot[0], argc arguments above it; pc is
  // the bytecode offset after the CALL. kHelperNeedsVm for primitives that
  // the VM itself carries out (apply, values, call/cc) and for wrong arity.
  static uint64_t call_primitive(NativeContext* ctx, Value* slot, uint32_t argc, uint32_t pc);
  // The slow path of the inline primitive at bytecode offset pc, whose
  // arguments are at args: generic arithmetic, errors, and the case where
  // the global no longer holds the builtin (kHelperNeedsVm).
  static uint64_t inline_slow(NativeContext* ctx, uint32_t pc, Value* args);
  // CLOSURE at pc: a closure of the code over the n values at args.
  static uint64_t make_closure(NativeContext* ctx, uint32_t pc, Value* args);
  // LBOX: a box holding *args.
  static uint64_t make_box(NativeContext* ctx, uint32_t pc, Value* args);
  // GSET at pc of the value *args.
  static uint64_t set_global(NativeContext* ctx, uint32_t pc, Value* args);
  // The write barrier's slow path (heap.hpp, invariant 2).
  static void remember(Heap* heap, Object* holder);
};

}  // namespace ergo
