// sequences.hpp — Racket sequences for the `for` forms: sequence objects and their runtime support.
#pragma once

#include "core/interp.hpp"

namespace ergo {

// What a `for` clause may iterate over when its kind is known only at run
// time: a proper list, an exact nonnegative integer n (0..n-1), a vector, a
// string, a hash table (two values: key and value), a racket/set set (its
// elements, see StructTypeInfo::racket_set), or a sequence object made
// by in-range, in-list, in-naturals, in-vector, in-string, in-hash,
// in-hash-keys, in-hash-values, in-hash-pairs, in-indexed or in-value.
//
// A sequence object is a Native whose NativeSlot::ptr is the address of a
// private tag (so no other Native is mistaken for one) and whose vals are
// [kind (fixnum SeqKind), a, b, c]; it prints as #<stream> or #<sequence>
// like Racket's.
//
// The runtime protocol used by the generic clause expansion (for_macros.cpp):
//   s    = (%for-seq e 'id)      a normal form of e: a proper list, or an
//                                "indexed" value (fixnum count, vector,
//                                string or sequence object)
//   lim  = (%for-limit s)        #f for a list, else the element count (a
//                                number, +inf.0 for unbounded sequences)
//   position: the rest of the list for a list, else an index from 0;
//   (%for-step s pos lim)        for an index (or the empty list): the pair
//                                (element . next position), or #f at the end.
//                                Element i of an indexed s is i itself when s
//                                is the count (eq? s lim), else (%for-ref s i).
// and for clauses binding several identifiers, (%for-seq-rows e n 'ids) is
// the list of elements: (key . value) pairs for two, lists for more.
bool is_sequence_object(Value v);

// The elements of a single-valued sequence, in order (hash tables and the
// two-valued sequences raise Racket's result arity error). `who` names the
// identifier for the "expected a sequence" error.
void sequence_elements(Interp& I, Value seq, RootedValues& out, const std::string& who);

void register_sequence_primitives(Interp& I);

}  // namespace ergo
