// syntax_rules.hpp — syntax-rules transformers with renaming hygiene.
#pragma once

#include "core/interp.hpp"

namespace ergo {

// Build the transformer spec of (syntax-rules (literal ...) [pattern template] ...)
// or (syntax-rules ellipsis (literal ...) ...), checking the rules as Racket
// does (misplaced ellipses, variables used twice, missing or extra ellipses
// in templates). `env` says where the free identifiers of the templates are
// resolved: #t for a macro defined at top level (they mean top-level
// bindings), else the definition's Scope (see Analyzer::resolve).
Value make_syntax_rules(Interp& I, Value spec_form, Value env);

// Expand a use of a syntax-rules macro. Template identifiers that are not
// pattern variables are inserted as fresh Alias objects (one per identifier
// per expansion) carrying `env`, so bindings they introduce cannot capture
// user variables and user bindings cannot change what they refer to.
Value expand_syntax_rules(Interp& I, Value spec, Value form);

}  // namespace ergo
