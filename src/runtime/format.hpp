// format.hpp — Racket's format directives (~a ~s ~v ~e ~c ~b ~o ~x ~n ~% ~~).
#pragma once

#include <string>

#include "core/interp.hpp"

namespace ergo {

// Format like Racket's (format fmt arg ...); `who` names the caller in errors.
std::string format_directives(Interp& I, const char* who, Value fmt, const Value* args, int argc);

// The string contents of a Scheme string as UTF-8.
std::string string_utf8(Value s);

}  // namespace ergo
