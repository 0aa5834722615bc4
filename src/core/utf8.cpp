// utf8.cpp — converting between UTF-8 bytes and code points.
#include "core/utf8.hpp"

namespace ergo {

void utf8_append(std::string& out, char32_t c) {
  if (c < 0x80) {
    out.push_back(char(c));
  } else if (c < 0x800) {
    out.push_back(char(0xc0 | (c >> 6)));
    out.push_back(char(0x80 | (c & 0x3f)));
  } else if (c < 0x10000) {
    out.push_back(char(0xe0 | (c >> 12)));
    out.push_back(char(0x80 | ((c >> 6) & 0x3f)));
    out.push_back(char(0x80 | (c & 0x3f)));
  } else {
    out.push_back(char(0xf0 | (c >> 18)));
    out.push_back(char(0x80 | ((c >> 12) & 0x3f)));
    out.push_back(char(0x80 | ((c >> 6) & 0x3f)));
    out.push_back(char(0x80 | (c & 0x3f)));
  }
}

size_t utf8_decode_one(const char* p, size_t avail, char32_t* cp) {
  auto b = [&](size_t k) { return static_cast<unsigned char>(p[k]); };
  unsigned char c = b(0);
  *cp = 0xfffd;
  if (c < 0x80) {
    *cp = c;
    return 1;
  }
  size_t n;
  char32_t v, min;
  if (c >= 0xc2 && c <= 0xdf) { n = 2; v = c & 0x1f; min = 0x80; }
  else if (c >= 0xe0 && c <= 0xef) { n = 3; v = c & 0x0f; min = 0x800; }
  else if (c >= 0xf0 && c <= 0xf4) { n = 4; v = c & 0x07; min = 0x10000; }
  else return 1;  // a continuation byte, C0, C1 or F5..FF
  if (avail < n) return 1;
  for (size_t k = 1; k < n; ++k) {
    if ((b(k) >> 6) != 2) return 1;
    v = (v << 6) | (b(k) & 0x3f);
  }
  if (v < min || v > 0x10ffff || (v >= 0xd800 && v <= 0xdfff)) return 1;  // overlong, too big, a surrogate
  *cp = v;
  return n;
}

std::u32string utf8_decode(std::string_view s, char32_t replacement, bool* well_formed) {
  std::u32string out;
  out.reserve(s.size());
  if (well_formed) *well_formed = true;
  for (size_t i = 0; i < s.size();) {
    char32_t cp;
    size_t n = utf8_decode_one(s.data() + i, s.size() - i, &cp);
    if (n == 1 && cp == 0xfffd) {
      cp = replacement;
      if (well_formed) *well_formed = false;
    }
    out.push_back(cp);
    i += n;
  }
  return out;
}

std::string utf8_encode(std::u32string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char32_t c : s) utf8_append(out, c);
  return out;
}

}  // namespace ergo
