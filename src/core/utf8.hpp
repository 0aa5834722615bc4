// utf8.hpp — converting between UTF-8 bytes and code points (strings hold code points).
#pragma once

#include <string>
#include <string_view>

namespace ergo {

void utf8_append(std::string& out, char32_t c);
// Invalid or truncated sequences become U+FFFD.
std::u32string utf8_decode(std::string_view s);
std::string utf8_encode(std::u32string_view s);

}  // namespace ergo
