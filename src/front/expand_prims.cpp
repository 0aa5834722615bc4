// expand_prims.cpp — Scheme access to macro expansion: (%expand-once form) for tests and debugging.
#include "front/expand_prims.hpp"

#include "front/compiler.hpp"

namespace ergo {

namespace {

// (%expand-once datum): the datum after one expansion of the macro use at
// its head (the datum itself when its head is not a macro), with the
// expansion's aliases shown as their symbols.
Value p_expand_once(Interp& I, Value* a, int) {
  bool expanded = false;
  Value out = I.compiler().expand_once(a[0], &expanded);
  return strip_aliases(I, out);
}

const PrimDef kExpandPrims[] = {
    {"%expand-once", p_expand_once, 1, 1},
};

}  // namespace

void register_expand_primitives(Interp& I) { I.define_primitives(kExpandPrims); }

}  // namespace ergo
