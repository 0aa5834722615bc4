// unicode.cpp — lookups in the generated Unicode tables and the full string case mappings.
#include "runtime/unicode.hpp"

#include <algorithm>

namespace ergo::unicode {

const char* const kCategoryNames[30] = {"lu", "ll", "lt", "lm", "lo", "mn", "mc", "me", "nd", "nl",
                                        "no", "ps", "pe", "pi", "pf", "pd", "pc", "po", "sc", "sm",
                                        "sk", "so", "zs", "zp", "zl", "cc", "cf", "cs", "co", "cn"};

using tables::CaseMapping;
using tables::SpecialCasing;

uint32_t properties(char32_t c) {
  if (c > 0x10ffff) return kCn;
  const uint32_t* begin = tables::kRunStart;
  const uint32_t* end = begin + tables::kRunCount;
  const uint32_t* it = std::upper_bound(begin, end, uint32_t(c));  // first run starting after c
  return tables::kRunInfo[(it - begin) - 1];
}

namespace {

char32_t map_simple(const CaseMapping* table, size_t n, char32_t c) {
  const CaseMapping* end = table + n;
  const CaseMapping* it =
      std::lower_bound(table, end, uint32_t(c), [](const CaseMapping& m, uint32_t x) { return m.from < x; });
  return it != end && it->from == c ? char32_t(it->to) : c;
}

const SpecialCasing* find_special(const SpecialCasing* table, size_t n, char32_t c) {
  const SpecialCasing* end = table + n;
  const SpecialCasing* it =
      std::lower_bound(table, end, uint32_t(c), [](const SpecialCasing& m, uint32_t x) { return m.from < x; });
  return it != end && it->from == c ? it : nullptr;
}

// Append the full mapping of c: its special casing if it has one, else its
// simple mapping.
void append_full(std::u32string& out, char32_t c, const SpecialCasing* special, size_t nspecial,
                 char32_t (*simple)(char32_t)) {
  if (const SpecialCasing* s = find_special(special, nspecial, c)) {
    for (uint32_t x : s->to)
      if (x) out.push_back(char32_t(x));
    return;
  }
  out.push_back(simple(c));
}

constexpr char32_t kCapitalSigma = 0x3a3, kSmallSigma = 0x3c3, kFinalSigma = 0x3c2;

// A capital sigma at s[i] is final when a cased letter precedes it and none
// follows it (case-ignorable characters in between are skipped).
bool is_final_sigma(std::u32string_view s, size_t i) {
  bool before = false;
  for (size_t j = i; j-- > 0;) {
    if (has(s[j], kCaseIgnorable)) continue;
    before = is_cased(s[j]);
    break;
  }
  if (!before) return false;
  for (size_t j = i + 1; j < s.size(); ++j) {
    if (has(s[j], kCaseIgnorable)) continue;
    return !is_cased(s[j]);
  }
  return true;
}

void append_downcase(std::u32string& out, std::u32string_view s, size_t i) {
  char32_t c = s[i];
  if (c < 0x80) {
    out.push_back(c >= 'A' && c <= 'Z' ? c + 32 : c);
  } else if (c == kCapitalSigma) {
    out.push_back(is_final_sigma(s, i) ? kFinalSigma : kSmallSigma);
  } else {
    append_full(out, c, tables::kSpecialDowncase, tables::kSpecialDowncaseCount, downcase);
  }
}

// Word segmentation for titlecase, a simplification of the Unicode word
// boundaries: letters, digits, marks and connectors make words; a
// "middle" character (apostrophe, period, colon...) joins two word
// characters around it.
bool is_word_char(char32_t c) {
  if (has(c, kAlphabetic | kNumeric)) return true;
  Category k = category(c);
  return k == kMn || k == kMc || k == kMe || k == kCf || k == kPc || k == kNd;
}
bool is_word_middle(char32_t c) {
  switch (c) {
    case '\'': case '.': case ':': case 0xb7: case 0x2018: case 0x2019: case 0x2024:
    case 0xfe52: case 0xfe55: case 0xff07: case 0xff0e: case 0xff1a: case 0x387: case 0x5f4:
    case 0x2027: case 0xfe13: case ',': case ';': case 0x37e: case 0x589: case 0x60c:
    case 0x60d: case 0x66c: case 0x7f8: case 0x2044: case 0xfe10: case 0xfe14: case 0xfe50:
    case 0xfe54: case 0xff0c: case 0xff1b:
      return true;
    default:
      return false;
  }
}

}  // namespace

char32_t upcase(char32_t c) {
  if (c < 0x80) return c >= 'a' && c <= 'z' ? c - 32 : c;
  return map_simple(tables::kUpcase, tables::kUpcaseCount, c);
}
char32_t downcase(char32_t c) {
  if (c < 0x80) return c >= 'A' && c <= 'Z' ? c + 32 : c;
  return map_simple(tables::kDowncase, tables::kDowncaseCount, c);
}
char32_t titlecase(char32_t c) {
  if (c < 0x80) return c >= 'a' && c <= 'z' ? c - 32 : c;
  return map_simple(tables::kTitlecase, tables::kTitlecaseCount, c);
}
char32_t foldcase(char32_t c) {
  if (c < 0x80) return c >= 'A' && c <= 'Z' ? c + 32 : c;
  return map_simple(tables::kFoldcase, tables::kFoldcaseCount, c);
}

std::u32string string_upcase(std::u32string_view s) {
  std::u32string out;
  out.reserve(s.size());
  for (char32_t c : s) {
    if (c < 0x80) out.push_back(c >= 'a' && c <= 'z' ? c - 32 : c);
    else append_full(out, c, tables::kSpecialUpcase, tables::kSpecialUpcaseCount, upcase);
  }
  return out;
}

std::u32string string_downcase(std::u32string_view s) {
  std::u32string out;
  out.reserve(s.size());
  for (size_t i = 0; i < s.size(); ++i) append_downcase(out, s, i);
  return out;
}

std::u32string string_foldcase(std::u32string_view s) {
  std::u32string out;
  out.reserve(s.size());
  for (char32_t c : s) {
    if (c < 0x80) out.push_back(c >= 'A' && c <= 'Z' ? c + 32 : c);
    else append_full(out, c, tables::kSpecialFoldcase, tables::kSpecialFoldcaseCount, foldcase);
  }
  return out;
}

std::u32string string_titlecase(std::u32string_view s) {
  std::u32string out;
  out.reserve(s.size());
  bool in_word = false;
  bool seen_cased = false;  // a cased character already started this word
  for (size_t i = 0; i < s.size(); ++i) {
    char32_t c = s[i];
    bool word = is_word_char(c) ||
                (in_word && is_word_middle(c) && i + 1 < s.size() && is_word_char(s[i + 1]) &&
                 !is_word_middle(s[i + 1]));
    if (!word) {
      in_word = false;
      seen_cased = false;
      append_downcase(out, s, i);
      continue;
    }
    if (!in_word) {
      in_word = true;
      seen_cased = false;
    }
    if (!seen_cased && is_cased(c)) {
      seen_cased = true;
      append_full(out, c, tables::kSpecialTitlecase, tables::kSpecialTitlecaseCount, titlecase);
    } else {
      append_downcase(out, s, i);
    }
  }
  return out;
}

}  // namespace ergo::unicode
