// equal.hpp — eqv?, equal? and the hash functions that agree with them.
#pragma once

#include <cstdint>

#include "core/interp.hpp"

namespace ergo {

// eqv?: eq?, or numbers of the same exactness and value, or equal characters.
bool eqv(Value a, Value b);
// equal?: structural on pairs, vectors, strings, boxes, bytes, hash tables
// and transparent structs. Iterative: deep lists do not use the C++ stack.
bool equal(Interp& I, Value a, Value b);

uint64_t eq_hash(Value v);
uint64_t eqv_hash(Value v);
uint64_t equal_hash(Value v);

}  // namespace ergo
