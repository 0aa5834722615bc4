// syntax_rules.hpp — syntax-rules transformers with renaming hygiene.
#pragma once

#include "core/interp.hpp"

namespace ergo {

// Build the transformer spec of (syntax-rules (literal ...) [pattern template] ...)
// or (syntax-rules ellipsis (literal ...) ...). `global` says whether the
// macro is defined at top level (its free template identifiers then refer to
// top-level bindings).
Value make_syntax_rules(Interp& I, Value spec_form, bool global);

// Expand a use of a syntax-rules macro. Template identifiers that are not
// pattern variables are inserted as fresh Alias objects (one per identifier
// per expansion), so bindings they introduce cannot capture user variables.
Value expand_syntax_rules(Interp& I, Value spec, Value form);

}  // namespace ergo
