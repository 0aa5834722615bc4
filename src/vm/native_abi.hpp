// native_abi.hpp — how the VM and the native tier (src/jit) hand execution to each other.
#pragma once

#include <cstddef>
#include <cstdint>
#include <exception>

#include "core/value.hpp"

namespace ergo {

class Vm;
class Interp;

// Native code (machine code compiled from a Code's bytecode by src/jit) runs
// on the VM's own Scheme stack with exactly the interpreter's frame layout
// (vm/opcodes.hpp): parameters, the return slots, locals, then the operand
// stack, whose depth before each instruction is fixed, so that operand k
// lives at fp[frame_slots + k]. Hence either tier can run any frame: a frame
// started natively can be finished by the interpreter (the native code
// "exits to the interpreter" at a bytecode pc whenever it meets what it does
// not do itself), and a return into a frame of compiled code can land in
// its native code.
//
// The return slots of a frame: ret_fp is fixnum(slot offset of the caller's
// fp from the stack base); ret_pc is fixnum(-1) to end the run (return to
// C++), or fixnum(bytecode offset | native landing << 24), where the native
// landing is the offset from the start of the code arena of the machine code
// that continues after the call (0 when the caller is interpreted).
constexpr int kReturnPcBits = 24;
constexpr uint32_t kReturnPcMask = (1u << kReturnPcBits) - 1;
inline int64_t return_bytecode_offset(Value ret_pc) {
  int64_t n = ret_pc.as_fixnum();
  return n < 0 ? n : (n & kReturnPcMask);
}
inline uint64_t return_native_offset(Value ret_pc) {
  int64_t n = ret_pc.as_fixnum();
  return n < 0 ? 0 : uint64_t(n) >> kReturnPcBits;
}
inline Value make_return_pc(uint32_t bytecode_off, uint64_t native_off) {
  return Value::fixnum(int64_t(bytecode_off) | int64_t(native_off << kReturnPcBits));
}

// Why native code gave control back to the VM.
enum class NativeExit : uint32_t {
  // Go on interpreting the frame `fp` at bytecode offset `pc`; its operand
  // stack is in memory up to `sp`.
  Interpret,
  // Make the call at call_slot (the callee, then argc arguments); its value
  // returns through ret_fp / ret_pc (a tail call, as the VM sees it).
  Call,
  // Deliver `value` through ret_fp / ret_pc (an interpreted frame, or the
  // end of the run); `sp` is where the value goes.
  Return,
  // A C++ error in an operation of frame `fp` at bytecode offset `pc`
  // (already past the instruction); the VM rethrows `error` there, as if the
  // interpreter had failed at that instruction; the operation's value would
  // have gone to `sp`.
  Throw,
};

// The state shared by the VM and native code: one per Vm. Native code reads
// the first group through a register (see jit/x64_abi.hpp) and writes the
// second before it exits or calls a helper. A POD, so that native code can
// address its fields by offset.
struct NativeContext {
  // --- set up by the VM and the native tier ---
  Vm* vm = nullptr;
  Interp* interp = nullptr;
  Value* stack_base = nullptr;
  Value* const* stack_limit = nullptr;  // the VM's current limit (see Vm::check_stack)
  const void* arena_base = nullptr;     // native landings are offsets from here
  const Value* inline_originals = nullptr;  // the builtins that inline primitives stand for
  // --- the exit record, and the frame a helper is called from ---
  Value* fp = nullptr;
  Value* sp = nullptr;
  uint32_t pc = 0;
  int32_t argc = 0;
  Value* call_slot = nullptr;
  Value ret_fp;
  Value ret_pc;
  Value value;
  bool tail = false;                    // Throw: the operation was a tail call (see ret_fp / ret_pc)
  std::exception_ptr* error = nullptr;  // where helpers keep the exception of a Throw exit
};

// What the VM asks of the native tier.
class NativeTierApi {
 public:
  virtual ~NativeTierApi() = default;
  // Called when a Code has become hot; leaves it interpreted if it cannot be
  // compiled. Returns whether it now has native code.
  virtual bool compile(Value code) = 0;
  // Run native code at `target` (a body entry, with the frame at fp set up,
  // or a landing after a call, with `value` the call's value) until it exits.
  virtual NativeExit enter(NativeContext& ctx, const void* target, Value* fp, Value value) = 0;
  // The hotness at which the interpreter asks for a compilation.
  uint32_t threshold = 0;
};

}  // namespace ergo
