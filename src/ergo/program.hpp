// program.hpp — ERGO programs as first-class values: the node kinds and their parts.
#pragma once

#include "core/interp.hpp"
#include "ergo/types.hpp"

namespace ergo {

// A program is a ProgramNode object (generic layout): its kind in the
// header's payload, and
//   vals [name (string for printing, or #f), operands...]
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
  If,         // (:if c p q): [chooser: a thunk giving p or q as c says]
  When,       // (:when c p ...): [chooser: a thunk giving the body, or #f when c is false]
  Unless,     // (:unless c p ...): [chooser: the body, or #f when c is true]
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
  ForSome,    // (:for-some v l p ...): [list-thunk, body-procedure, acts?: the body is just (:act v)]
  While,      // (:while c p ...) / (:until ...): [chooser: the next round's body or #f; until?]
  Star,       // (:star p ...): [body-thunk]
  StarDepth,  // the star at a repetition count: [body-thunk, count]
  Repeat,     // the body a fixed number of times: [body-thunk, count]
  Wait,       // (:wait [secs]): [seconds-thunk or #f]
  Search,     // (:search p ...): [body-thunk]
  kCount
};

// A node whose one operand is the procedure its form made (:act :test :>>
// :<< :if :when :unless :let :star :search) is that procedure itself: the
// closure, marked as a program of its kind (no object besides the closure;
// its name, the form's location, is the name of its code, which prints the
// same). Every other node is a ProgramNode.
constexpr uint64_t kClosureIsProgram = kFlagA;  // on a Closure: the closure is a program node

inline bool is_program(Value v) {
  if (!v.is_object()) return false;
  Object* o = v.as_object();
  return o->type() == kTypeProgramNode || (o->type() == Type::Closure && o->has(kClosureIsProgram));
}
inline ProgKind prog_kind(Value p) { return ProgKind(as_generic(p)->payload()); }
// The name a program prints with (a string or symbol), or #f.
Value prog_name(Value p);
inline Value prog_op(Value p, int i) {
  return as_generic(p)->type() == Type::Closure ? p : as_generic(p)->vals[1 + i];
}

// Build a node (operands are copied in).
Value make_program(Interp& I, ProgKind kind, Value name, std::initializer_list<Value> ops);
// A node of one of the kinds whose operand is one procedure: the closure
// itself when the form made it, else a ProgramNode.
Value make_program1(Interp& I, ProgKind kind, Value name, Value proc);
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
