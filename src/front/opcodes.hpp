// opcodes.hpp — the bytecode instruction set, in one table.
#pragma once

#include <cstdint>

namespace ergo {

// An instruction is one 32-bit word: the opcode in the low 8 bits and an
// operand A in the high 24 bits (signed for jumps and small integers), then
// `extra` further words of operands. The VM keeps a Scheme stack frame as
//
//   fp[-1]                 the procedure being run
//   fp[0 .. nparams-1]     parameters (after argument adaptation)
//   fp[nparams]            return: caller's fp, as a fixnum offset from the stack base
//   fp[nparams+1]          return: caller's pc, as a fixnum offset (-1: return to C++)
//   fp[nparams+2 ..]       local slots (let, internal define), then temporaries
//
// Slot operands index from fp. Jump offsets are relative to the word after
// the instruction and its extra words.
//
//   OP(name, extra words, description)
#define ERGO_OPCODES(OP)                                                          \
  OP(NOP, 0, "nothing")                                                           \
  OP(CONST, 0, "push consts[A]")                                                  \
  OP(FIXNUM, 0, "push the fixnum A (signed)")                                     \
  OP(TRUE, 0, "push #t")                                                          \
  OP(FALSE, 0, "push #f")                                                         \
  OP(NIL, 0, "push '()")                                                          \
  OP(VOID, 0, "push void")                                                        \
  OP(LREF, 0, "push fp[A]")                                                       \
  OP(LREF_CHECK, 1, "push fp[A]; error if undefined (name in consts[B])")         \
  OP(LREF_UNBOX, 0, "push the contents of the box fp[A]")                         \
  OP(LREF_UNBOX_CHECK, 1, "as LREF_UNBOX, error if undefined (name consts[B])")   \
  OP(LSET, 0, "fp[A] = pop")                                                      \
  OP(LSET_BOX, 0, "set the box fp[A] to pop")                                     \
  OP(LBOX, 0, "fp[A] = a new box holding fp[A]")                                  \
  OP(FREF, 0, "push free[A]")                                                     \
  OP(FREF_UNBOX, 0, "push the contents of the box free[A]")                       \
  OP(FREF_UNBOX_CHECK, 1, "as FREF_UNBOX, error if undefined (name consts[B])")   \
  OP(FSET_BOX, 0, "set the box free[A] to pop")                                   \
  OP(SELF, 0, "push the running procedure")                                       \
  OP(GREF, 0, "push the value of the global cell consts[A]")                      \
  OP(GSET, 0, "set the global cell consts[A] to pop (must be defined)")           \
  OP(GDEF, 0, "define the global cell consts[A] as pop")                          \
  OP(POP, 0, "drop the top")                                                      \
  OP(JUMP, 0, "pc += A")                                                          \
  OP(JUMPF, 0, "if pop is #f: pc += A")                                           \
  OP(JUMPF_KEEP, 0, "if top is #f: pc += A (keep it) else pop")                   \
  OP(JUMPT_KEEP, 0, "if top is true: pc += A (keep it) else pop")                 \
  OP(JUMP_IF_SUPPLIED, 1, "if fp[A] is supplied: pc += B")                        \
  OP(CLOSURE, 1, "make a closure of code consts[A] over the top B values")        \
  OP(CALL, 0, "call top-A-1 with the A values above it")                          \
  OP(TCALL, 0, "tail call: as CALL, replacing the running frame")                 \
  OP(SELF_TCALL, 0, "tail call of the running procedure with A arguments: a loop")  \
  OP(RETURN, 0, "return the top")                                                 \
  OP(JUMPT, 0, "if pop is true: pc += A")                                         \
  OP(LOOP, 0, "a loop's back edge (front/codegen.cpp): a safe point, then pc += A") \
  /* an inlined call (front/codegen.cpp): the procedure A+1 below the top is */   \
  /* the closure whose body follows, or the call is made at pc + C instead   */   \
  OP(GUARD_CALLEE, 2, "unless the value A+1 below the top is consts[B]: pc += C")  \
  /* inline primitives: A = consts index of the global cell; if the cell no */    \
  /* longer holds the builtin, the instruction becomes an ordinary call.    */    \
  OP(P_CAR, 0, "car")                                                             \
  OP(P_CDR, 0, "cdr")                                                             \
  OP(P_CONS, 0, "cons")                                                           \
  OP(P_NULLP, 0, "null?")                                                         \
  OP(P_PAIRP, 0, "pair?")                                                         \
  OP(P_NOT, 0, "not")                                                             \
  OP(P_EQ, 0, "eq?")                                                              \
  OP(P_EQV, 0, "eqv?")                                                            \
  OP(P_EQUAL, 0, "equal?")                                                        \
  OP(P_ADD, 0, "+ of two")                                                        \
  OP(P_SUB, 0, "- of two")                                                        \
  OP(P_MUL, 0, "* of two")                                                        \
  OP(P_LT, 0, "< of two")                                                         \
  OP(P_GT, 0, "> of two")                                                         \
  OP(P_LE, 0, "<= of two")                                                        \
  OP(P_GE, 0, ">= of two")                                                        \
  OP(P_NUMEQ, 0, "= of two")                                                      \
  OP(P_ZEROP, 0, "zero?")                                                         \
  OP(P_ADD1, 0, "add1")                                                           \
  OP(P_SUB1, 0, "sub1")                                                           \
  OP(P_CADR, 0, "cadr")                                                           \
  OP(P_CDDR, 0, "cddr")                                                           \
  OP(P_CAAR, 0, "caar")                                                           \
  OP(P_CDAR, 0, "cdar")                                                           \
  OP(P_VECTOR_REF, 0, "vector-ref")                                               \
  OP(P_VECTOR_SET, 0, "vector-set!")                                              \
  OP(P_SYMBOLP, 0, "symbol?")                                                     \
  OP(P_BOX_UNBOX, 0, "unbox")                                                     \
  OP(P_MIN, 0, "min of two")                                                      \
  OP(P_MAX, 0, "max of two")                                                      \
  OP(P_HALT, 0, "end of a top-level thunk (never emitted inside lambdas)")

enum Op : uint8_t {
#define ERGO_OP_ENUM(name, extra, desc) OP_##name,
  ERGO_OPCODES(ERGO_OP_ENUM)
#undef ERGO_OP_ENUM
  OP_COUNT
};

struct OpInfo {
  const char* name;
  int extra;
  const char* description;
};

inline const OpInfo& op_info(Op op) {
  static const OpInfo table[] = {
#define ERGO_OP_INFO(name, extra, desc) {#name, extra, desc},
      ERGO_OPCODES(ERGO_OP_INFO)
#undef ERGO_OP_INFO
  };
  return table[op];
}

inline uint32_t encode(Op op, int32_t a = 0) { return uint32_t(op) | (uint32_t(a) << 8); }
inline Op insn_op(uint32_t w) { return Op(w & 0xff); }
inline int32_t insn_a(uint32_t w) { return int32_t(w) >> 8; }
inline uint32_t insn_ua(uint32_t w) { return w >> 8; }

// Inline primitives: opcode, Scheme name, number of arguments.
struct InlinePrim {
  Op op;
  const char* name;
  int nargs;
};
inline constexpr InlinePrim kInlinePrims[] = {
    {OP_P_CAR, "car", 1},      {OP_P_CDR, "cdr", 1},         {OP_P_CONS, "cons", 2},
    {OP_P_NULLP, "null?", 1},  {OP_P_PAIRP, "pair?", 1},     {OP_P_NOT, "not", 1},
    {OP_P_EQ, "eq?", 2},       {OP_P_EQV, "eqv?", 2},        {OP_P_EQUAL, "equal?", 2},
    {OP_P_ADD, "+", 2},        {OP_P_SUB, "-", 2},           {OP_P_MUL, "*", 2},
    {OP_P_LT, "<", 2},         {OP_P_GT, ">", 2},            {OP_P_LE, "<=", 2},
    {OP_P_GE, ">=", 2},        {OP_P_NUMEQ, "=", 2},         {OP_P_ZEROP, "zero?", 1},
    {OP_P_ADD1, "add1", 1},    {OP_P_SUB1, "sub1", 1},       {OP_P_CADR, "cadr", 1},
    {OP_P_CDDR, "cddr", 1},    {OP_P_CAAR, "caar", 1},       {OP_P_CDAR, "cdar", 1},
    {OP_P_VECTOR_REF, "vector-ref", 2}, {OP_P_VECTOR_SET, "vector-set!", 3},
    {OP_P_SYMBOLP, "symbol?", 1}, {OP_P_BOX_UNBOX, "unbox", 1},
    {OP_P_MIN, "min", 2},      {OP_P_MAX, "max", 2},
};

}  // namespace ergo
