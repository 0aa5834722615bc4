// for_macros.hpp — registration of the `for` loop forms (native macros).
#pragma once

namespace ergo {

class Compiler;

// Defines for, for/list, for/fold, ..., their for* variants, and the book's
// for/append and for/only as native macros.
void register_for_forms(Compiler& C);

}  // namespace ergo
