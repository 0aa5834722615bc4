// list_copy.hpp — fresh copies of list prefixes for the list primitives, without heap vectors for short ones.
#pragma once

#include "core/interp.hpp"

namespace ergo {

// A fresh list of the first n elements of l (which has at least n pairs),
// ending in tail. l keeps the elements alive; short prefixes are gathered on
// the C++ stack (scanned conservatively), longer ones in rooted storage.
inline Value copy_prefix(Interp& I, Value l, size_t n, Value tail) {
  constexpr size_t kOnStack = 64;
  if (n <= kOnStack) {
    alignas(Value) unsigned char room[kOnStack * sizeof(Value)];  // left uninitialized
    Value* items = reinterpret_cast<Value*>(room);
    for (size_t i = 0; i < n; ++i, l = cdr(l)) items[i] = car(l);
    return I.list_from(items, n, tail);
  }
  RootedValues items(I.heap);
  for (size_t i = 0; i < n; ++i, l = cdr(l)) items.push_back(car(l));
  return I.list_from(items.vec().data(), n, tail);
}

}  // namespace ergo
