// regexp.cpp — regexp values (#rx, #px) and the regexp procedures (seed).
#include "core/interp.hpp"
#include "runtime/format.hpp"

namespace ergo {

Value Interp::make_regexp(Value source, bool pregexp) {
  (void)pregexp;
  Generic* g = heap.make_generic(Type::Regexp, 1, sizeof(NativeSlot));
  g->vals[0] = source;
  return Value::object(g);
}

}  // namespace ergo
