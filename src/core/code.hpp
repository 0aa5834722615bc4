// code.hpp — the Code object: one compiled lambda body (bytecode + constants).
#pragma once

#include <string>

#include "core/object.hpp"

namespace ergo {

// Raw payload of a Code object. Pointers refer into the Bytes and Vector
// objects held in the Code's vals, which the collector keeps alive and never
// moves.
struct CodeInfo {
  const uint32_t* insns;
  uint32_t ninsns;
  uint32_t nconsts;
  Value* consts;
  const uint64_t* srcmap;  // pairs of (pc, packed SrcLoc), sorted by pc
  uint32_t nsrcmap;
  uint16_t nreq;        // required positional parameters
  uint16_t nopt;        // optional positional parameters ([x default])
  uint16_t nkeys;       // keyword parameters
  bool rest;            // a rest parameter collects the other arguments
  bool simple;          // no optional, rest or keyword parameters
  uint32_t nparams;     // parameter slots after argument adaptation
  uint32_t frame_slots; // nparams + 2 (return info) + local slots
  uint32_t max_stack;   // operand stack depth needed above the frame
  uint32_t nfree;       // free variables captured by closures of this code
  SrcLoc loc;           // where the lambda is
  // The native tier (vm/native_abi.hpp, src/jit): machine code for this
  // Code, or null. native_entry takes a call from native code (see
  // jit/x64_abi.hpp) and checks the argument count, native_known follows
  // that check (for callers that know it); both only for simple procedures.
  // native_body runs from the first instruction once the frame is set up.
  const void* native_entry;
  const void* native_known;
  const void* native_body;
  // The loop heads (LOOP targets) native code can be entered at from the
  // interpreter: {n, then n pairs of (bytecode offset, address)}, or null.
  const uint64_t* native_loops;
  uint32_t hotness;     // calls and loop iterations counted by the interpreter
  uint8_t native_state; // NativeState
};

enum NativeState : uint8_t { kNativeNone = 0, kNativeCompiled, kNativeRefused };

// Code vals layout.
enum CodeVal : uint32_t {
  kCodeName = 0,     // symbol or #f
  kCodeConsts,       // Vector
  kCodeInsns,        // Bytes
  kCodeSrcmap,       // Bytes
  kCodeKeywords,     // Vector of keyword objects, in slot order after the positional slots
  kCodeKeyRequired,  // Vector of booleans, parallel to kCodeKeywords
  kCodeValCount
};

// A Code object always has kCodeValCount vals, so its CodeInfo is at a fixed
// offset (no need to read nvals).
inline CodeInfo* code_info(Value code) {
  return reinterpret_cast<CodeInfo*>(as_generic(code)->vals + kCodeValCount);
}
inline Value code_name(Value code) { return as_generic(code)->vals[kCodeName]; }

// Closure: vals[0] = code, vals[1..] = free variable values (or boxes).
inline Value closure_code(Value c) { return as_generic(c)->vals[0]; }
inline Value* closure_free(Value c) { return as_generic(c)->vals + 1; }

// A procedure's name for messages (#<procedure:name>), or empty: closures
// by their code's name, primitives and case-lambdas by vals[0].
inline std::string procedure_name(Value f) {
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

}  // namespace ergo
