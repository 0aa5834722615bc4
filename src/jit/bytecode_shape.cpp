// bytecode_shape.cpp — stack depths and basic blocks of a Code's bytecode, by following its control flow.
#include "jit/bytecode_shape.hpp"

#include "front/opcodes.hpp"

namespace ergo {

namespace {

int inline_prim_args(Op op) {
  for (const InlinePrim& p : kInlinePrims)
    if (p.op == op) return p.nargs;
  return -1;
}

}  // namespace

InsnEffect insn_effect(const uint32_t* insns, uint32_t ninsns, uint32_t pc) {
  InsnEffect e;
  uint32_t w = insns[pc];
  Op op = insn_op(w);
  if (op >= OP_COUNT) {
    e.width = 0;
    return e;
  }
  e.width = 1 + op_info(op).extra;
  if (pc + uint32_t(e.width) > ninsns) {
    e.width = 0;
    return e;
  }
  int32_t after = int32_t(pc) + e.width;
  switch (op) {
    case OP_NOP:
    case OP_LBOX:
      break;
    case OP_CONST: case OP_FIXNUM: case OP_TRUE: case OP_FALSE: case OP_NIL: case OP_VOID:
    case OP_LREF: case OP_LREF_CHECK: case OP_LREF_UNBOX: case OP_LREF_UNBOX_CHECK:
    case OP_FREF: case OP_FREF_UNBOX: case OP_FREF_UNBOX_CHECK: case OP_SELF: case OP_GREF:
      e.pushes = 1;
      break;
    case OP_LSET: case OP_LSET_BOX: case OP_FSET_BOX: case OP_GSET: case OP_GDEF: case OP_POP:
      e.pops = 1;
      break;
    case OP_JUMP:
    case OP_LOOP:
      e.falls_through = false;
      e.jump = after + insn_a(w);
      break;
    case OP_JUMPF:
    case OP_JUMPT:
      e.pops = 1;
      e.jump = after + insn_a(w);
      break;
    case OP_GUARD_CALLEE:
      e.jump = after + int32_t(insns[pc + 2]);
      break;
    case OP_JUMPF_KEEP:
    case OP_JUMPT_KEEP:
      e.pops = 1;  // on the fall-through edge
      e.jump = after + insn_a(w);
      e.jump_pops = 0;
      break;
    case OP_JUMP_IF_SUPPLIED:
      e.jump = after + int32_t(insns[pc + 1]);
      break;
    case OP_CLOSURE:
      e.pops = int(insns[pc + 1]);
      e.pushes = 1;
      break;
    case OP_CALL:
      e.pops = int(insn_ua(w)) + 1;
      e.pushes = 1;
      e.is_call = true;
      break;
    case OP_TCALL:
      e.pops = int(insn_ua(w)) + 1;
      e.falls_through = false;
      break;
    case OP_SELF_TCALL:
      e.pops = int(insn_ua(w));
      e.falls_through = false;
      break;
    case OP_RETURN:
    case OP_P_HALT:
      e.pops = 1;
      e.falls_through = false;
      break;
    default: {
      int n = inline_prim_args(op);
      if (n < 0) {
        e.width = 0;
        return e;
      }
      // the fallback call needs the procedure slot below the arguments
      e.pops = n;
      e.pushes = 1;
      break;
    }
  }
  return e;
}

BytecodeShape analyze_bytecode(const uint32_t* insns, uint32_t ninsns) {
  BytecodeShape s;
  s.depth.assign(ninsns, -1);
  s.flags.assign(ninsns, 0);
  if (ninsns == 0) {
    s.error = "no instructions";
    return s;
  }
  std::vector<uint32_t> work;
  auto reach = [&](int32_t pc, int32_t depth, bool leader) {
    if (!s.error.empty()) return;
    if (pc < 0 || uint32_t(pc) >= ninsns) {
      s.error = "a jump leaves the code";
      return;
    }
    if (leader) s.flags[pc] |= BytecodeShape::kLeader;
    if (s.depth[pc] == -1) {
      s.depth[pc] = depth;
      work.push_back(uint32_t(pc));
    } else if (s.depth[pc] != depth) {
      s.error = "the stack depth differs between paths at word " + std::to_string(pc);
    }
  };
  reach(0, 0, true);
  while (!work.empty() && s.error.empty()) {
    uint32_t pc = work.back();
    work.pop_back();
    InsnEffect e = insn_effect(insns, ninsns, pc);
    if (e.width == 0) {
      s.error = "unknown instruction at word " + std::to_string(pc);
      break;
    }
    s.flags[pc] |= BytecodeShape::kInsn;
    if (insn_op(insns[pc]) == OP_P_HALT) s.has_halt = true;
    int32_t d = s.depth[pc];
    if (d - e.pops < 0) {
      s.error = "the stack underflows at word " + std::to_string(pc);
      break;
    }
    int32_t top = d - e.pops + e.pushes;
    // room for the procedure slot of an inline primitive's fallback call
    int32_t peak = std::max(d + 1, top);
    if (peak > s.max_depth) s.max_depth = peak;
    int32_t next = int32_t(pc) + e.width;
    if (e.jump >= 0) {
      int32_t jd = e.jump_pops >= 0 ? d - e.jump_pops : top;
      reach(e.jump, jd, true);
      if (s.error.empty()) s.flags[e.jump] |= BytecodeShape::kJumpTarget;
    }
    if (e.falls_through) {
      // (the body after an inlined call's guard goes on in the same block)
      bool leader = (e.jump >= 0 && insn_op(insns[pc]) != OP_GUARD_CALLEE) || e.is_call;
      reach(next, top, leader);
      if (e.is_call && s.error.empty()) s.flags[next] |= BytecodeShape::kAfterCall;
    }
  }
  return s;
}

}  // namespace ergo
