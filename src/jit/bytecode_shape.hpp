// bytecode_shape.hpp — what the native compiler must know of a Code's bytecode: depths, blocks, call sites.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace ergo {

// The shape of one Code's instructions, found by following every path from
// the first instruction. The operand stack depth before an instruction is
// the same on every path that reaches it (the code generator keeps it so);
// the native code relies on that to give every operand a fixed slot of the
// frame, fp[frame_slots + depth].
struct BytecodeShape {
  enum Flag : uint8_t {
    kInsn = 1,      // an instruction starts at this word
    kLeader = 2,    // a basic block starts here: a jump target, or after a jump or a call
    kJumpTarget = 4,
    kAfterCall = 8, // a call returns here (a native landing pad)
  };
  std::vector<int32_t> depth;  // per word: the depth before the instruction, -1 if none or unreachable
  std::vector<uint8_t> flags;  // per word, Flag bits
  int32_t max_depth = 0;
  bool has_halt = false;       // a top-level thunk (ends with P_HALT): never compiled
  std::string error;           // why the code cannot be compiled; empty if it can

  bool ok() const { return error.empty(); }
  bool is(uint32_t pc, Flag f) const { return pc < flags.size() && (flags[pc] & f); }
};

// How one instruction moves the stack and where control goes next.
struct InsnEffect {
  int width = 1;          // words, with the extra operand words
  int pops = 0;
  int pushes = 0;
  bool falls_through = true;
  int32_t jump = -1;      // the other successor (a word index), or -1
  int jump_pops = -1;     // pops on the jump edge when they differ (JUMPF_KEEP keeps the value), else -1
  bool is_call = false;   // CALL: control comes back to the next instruction
};

// The effect of the instruction at insns[pc]; width 0 for an unknown opcode.
InsnEffect insn_effect(const uint32_t* insns, uint32_t ninsns, uint32_t pc);

BytecodeShape analyze_bytecode(const uint32_t* insns, uint32_t ninsns);

}  // namespace ergo
