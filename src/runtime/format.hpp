// format.hpp — Racket's format directives (~a ~s ~v ~e ~c ~b ~o ~x ~n ~% ~~) and racket/format (~a ~r ...).
#pragma once

#include <string>

#include "core/interp.hpp"

namespace ergo {

// Format like Racket's (format fmt arg ...); `who` names the caller in errors.
// The whole pattern is checked before anything is formatted: a bad tag or a
// wrong number of arguments raises exn:fail:contract with Racket's wording.
std::string format_directives(Interp& I, const char* who, Value fmt, const Value* args, int argc);

// The string contents of a Scheme string as UTF-8.
std::string string_utf8(Value s);

}  // namespace ergo
