// utf8.hpp — converting between UTF-8 bytes and code points (strings hold code points).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace ergo {

void utf8_append(std::string& out, char32_t c);
// Strict UTF-8, as Racket decodes: overlong forms, encoded surrogates, code
// points over 10FFFF and stray bytes are not characters. utf8_decode_one
// reads one sequence from p[0..avail) into *cp and returns its length; at a
// byte that does not start a well-formed sequence it returns 1 with U+FFFD.
// utf8_decode turns each such byte into `replacement` and clears
// *well_formed if given.
size_t utf8_decode_one(const char* p, size_t avail, char32_t* cp);
std::u32string utf8_decode(std::string_view s, char32_t replacement = 0xfffd, bool* well_formed = nullptr);
std::string utf8_encode(std::u32string_view s);

}  // namespace ergo
