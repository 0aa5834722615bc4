// regexp.hpp — regexp values (#rx, #px) and searching them from C++.
#pragma once

#include <string_view>

#include "core/interp.hpp"

namespace ergo {

namespace rx {
class Program;
}

// A regexp is a Type::Regexp object: vals[0] is the source string, the raw
// bytes a NativeSlot whose ptr is the compiled rx::Program (deleted by the
// finalizer). The header flag kRegexpPregexp marks a pregexp (#px).
//
// The procedures follow Racket's (see regex_engine.hpp for the syntax),
// with these limits: there are no byte regexps (#rx#"...", byte-regexp); a
// byte string input is matched as UTF-8 text and its results are byte
// strings with byte positions; an input port is read to its end before
// matching (Racket consumes only through the match); the input-prefix and
// output-port arguments are accepted and ignored. Patterns that combine
// conditionals or backreferences with groups that can match the empty
// string may be accepted where Racket rejects them, or the reverse.
constexpr uint64_t kRegexpPregexp = kFlagA;

inline bool is_regexp(Value v) { return is_type(v, Type::Regexp); }
inline bool is_pregexp(Value v) { return is_regexp(v) && v.as_object()->has(kRegexpPregexp); }

// Compile a pattern; on a syntax error raise exn:fail:contract "who: message"
// (who "read" raises exn:fail:read, for literals).
Value compile_regexp(Interp& I, Value source, bool pregexp, const char* who);

// The compiled program of a regexp value.
const rx::Program& regexp_program(Value rx);

// Search s[from..] for the leftmost match of rx (^ matches at 0); the match
// is [*mstart, *mend).
bool regexp_search(Interp& I, Value rx, std::u32string_view s, size_t from, size_t* mstart, size_t* mend);

}  // namespace ergo
