// equal.hpp — eqv?, equal? and the hash functions that agree with them.
#pragma once

#include <cstdint>

#include "core/interp.hpp"

namespace ergo {

// eqv?: eq?, or numbers of the same exactness and value, or equal characters.
bool eqv(Value a, Value b);
// equal?: structural on pairs, vectors, strings, byte strings, boxes, hash
// tables and transparent structs (mutability is ignored for vectors,
// strings and boxes). Iterative: deep lists do not use the C++ stack.
bool equal(Interp& I, Value a, Value b);

// Hash codes, consistent with the equivalences: eq? keys have equal
// eq_hash, eqv? keys equal eqv_hash, equal? keys equal equal_hash. Every
// code fits in kHashBits bits. They are Racket CS's own codes for fixnums
// (the number, negative ones masked), characters (the code point) and
// symbols (symbol_hash, a function of the name), which is what makes the
// iteration order of immutable tables agree with Racket's for those keys.
// For other objects they are this implementation's: content-based for
// numbers, strings and structures, address-based for eq? identity.
constexpr int kHashBits = 60;
constexpr uint64_t kHashMask = (uint64_t(1) << kHashBits) - 1;

uint64_t eq_hash(Value v);
uint64_t eqv_hash(Value v);
uint64_t equal_hash(Value v);

}  // namespace ergo
