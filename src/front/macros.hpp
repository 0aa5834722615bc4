// macros.hpp — defining macros and expanding their uses (the Macro objects of compiler.hpp).
#pragma once

#include <utility>

#include "core/interp.hpp"

namespace ergo {

class Analyzer;
struct Scope;

// The name and Macro object of (define-syntax ...), (define-syntax-rule ...)
// or (define-macro ...). `env` is the scope where the free identifiers of a
// syntax-rules template are resolved (null or a top-level scope: the top
// level). Procedures (define-macro, a procedure transformer) are evaluated
// at top level now.
std::pair<Value, Value> macro_definition(Interp& I, Analyzer& A, Value form, Scope* env);

// The expansion of one use of a macro (the whole form; a bare identifier for
// an identifier use).
Value expand_macro_use(Interp& I, Value macro, Value form);

// Is this a define-macro macro (whose misuse Racket calls "bad form")?
bool is_define_macro(Value macro);

}  // namespace ergo
