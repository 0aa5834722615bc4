// x64_abi.hpp — registers and conventions of the native code on x86-64.
#pragma once

#include <asmjit/x86.h>

namespace ergo::x64 {

namespace x86 = asmjit::x86;

// Pinned for the whole time native code runs (all callee-saved in the
// System V ABI, so helpers written in C++ preserve them):
inline const x86::Gp kCtx = x86::rbx;        // NativeContext* of the running Vm
inline const x86::Gp kFp = x86::r12;         // the frame pointer (Value*), as the interpreter's fp
inline const x86::Gp kStackBase = x86::r13;  // NativeContext::stack_base
inline const x86::Gp kArenaBase = x86::r14;  // NativeContext::arena_base

// A call between native procedures: kFp is the callee's fp (its first
// argument), and
inline const x86::Gp kArgc = x86::edx;       // the number of arguments
inline const x86::Gp kRetFp = x86::rsi;      // the return slots to store in the callee's frame
inline const x86::Gp kRetPc = x86::rdi;
// A landing after a call (and every native return) receives the value in
inline const x86::Gp kValue = x86::rax;
// with kFp set back to the caller's frame.

// Registers that hold operands within a basic block. None of them is
// preserved across a helper call: every operand is written to its slot of
// the frame before one (so that the collector sees it, see heap.hpp).
inline const x86::Gp kOperandRegs[] = {x86::r8, x86::r9, x86::r10, x86::r11, x86::rsi, x86::rdi, x86::rcx};
constexpr int kNumOperandRegs = 7;
// Scratch registers of single instructions (r15 and rbp are callee-saved:
// the trampoline saves them for the whole time native code runs).
inline const x86::Gp kTmp = x86::rax;
inline const x86::Gp kTmp2 = x86::rdx;
inline const x86::Gp kTmp3 = x86::r15;
inline const x86::Gp kTmp4 = x86::rbp;

}  // namespace ergo::x64
