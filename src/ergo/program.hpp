// program.hpp — ERGO programs as first-class values: the node kinds and their parts.
#pragma once

#include "core/interp.hpp"
#include "ergo/types.hpp"

namespace ergo {

// A program is a ProgramNode object (generic layout):
//   vals [kind (fixnum), name (string for printing, or #f), operands...]
// Programs are immutable once built. Operands that the book evaluates at
// execution time are thunks (procedures of no arguments) or, for loops over
// elements, procedures of one argument; operands evaluated when the program
// is built are programs. Each kind lists its operands below, in order.
enum class ProgKind : int {
  Nil,        // :nil
  Fail,       // :fail
  Test,       // (:test e): [thunk] — a step that succeeds when e is true
  Act,        // (:act e): [thunk] — a step performing the action e
  Pre,        // (:>> e ...): [thunk] — evaluate for effect, then continue
  Post,       // (:<< e ...): [thunk] — evaluate if execution backtracks through here
  If,         // (:if c p q): [c-thunk, p-thunk, q-thunk]
  When,       // (:when c p ...): [c-thunk, body-thunk]
  Unless,     // (:unless c p ...): [c-thunk, body-thunk]
  Delay,      // (:let ...): [thunk returning the program to run]
  Seq,        // two programs in sequence: [p1, p2, atomic?]
  Choose,     // (:choose p ...): [vector of thunks]
  Conc,       // (:conc p ...): [vector of thunks]
  Monitor,    // (:monitor p ...): [vector of thunks]
  Conc2,      // interleaving of two running programs: [b1, b2]
  Monitor2,   // p1 before every step of p2: [p1, p2]
  AfterEach,  // p2 with p1 run after each of its steps: [p2, p1]
  ForAll,     // (:for-all v l p ...): [list-thunk, body-procedure]
  ForAllRest, // [remaining list, body-procedure]
  ForSome,    // (:for-some v l p ...): [list-thunk, body-procedure]
  While,      // (:while c p ...) / (:until ...): [c-thunk, body-thunk, until?]
  Star,       // (:star p ...): [body-thunk]
  StarDepth,  // the star at a repetition count: [body-thunk, count]
  Repeat,     // the body a fixed number of times: [body-thunk, count]
  Wait,       // (:wait [secs]): [seconds-thunk or #f]
  Search,     // (:search p ...): [body-thunk]
  kCount
};

inline bool is_program(Value v) { return is_type(v, kTypeProgramNode); }
inline ProgKind prog_kind(Value p) { return ProgKind(as_generic(p)->vals[0].as_fixnum()); }
inline Value prog_op(Value p, int i) { return as_generic(p)->vals[2 + i]; }

// Build a node (operands are copied in).
Value make_program(Interp& I, ProgKind kind, Value name, std::initializer_list<Value> ops);
// A sequence of two programs; atomic sequences are never interleaved.
Value make_seq(Interp& I, Value p1, Value p2, bool atomic);
// Raise "who: expected an ERGO program" unless v is one.
void check_program(Interp& I, const char* who, Value v);

// The constants :nil and :fail.
Value program_nil(Interp& I);
Value program_fail(Interp& I);

void register_program_primitives(Interp& I);
void register_program_forms(Interp& I);

}  // namespace ergo
