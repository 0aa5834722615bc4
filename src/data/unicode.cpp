// unicode.cpp — lookups in the generated Unicode tables and the full string case mappings.
#include "data/unicode.hpp"

#include <algorithm>
#include <vector>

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

// For the context of a final sigma, Racket counts a character as cased
// when it has a simple case mapping (so ß and ŉ, whose mappings are only
// special, are not).
bool has_simple_mapping(char32_t c);

// A capital sigma at s[i] is final when a cased character precedes it in
// the text converted so far (`done`) and none follows it in the input
// (case-ignorable characters in between are skipped either way).
bool is_final_sigma(std::u32string_view done, std::u32string_view s, size_t i) {
  bool before = false;
  for (size_t j = done.size(); j-- > 0;) {
    if (has(done[j], kCaseIgnorable)) continue;
    before = has_simple_mapping(done[j]);
    break;
  }
  if (!before) return false;
  for (size_t j = i + 1; j < s.size(); ++j) {
    if (has(s[j], kCaseIgnorable)) continue;
    return !has_simple_mapping(s[j]);
  }
  return true;
}

void append_downcase(std::u32string& out, std::u32string_view s, size_t i) {
  char32_t c = s[i];
  if (c < 0x80) {
    out.push_back(c >= 'A' && c <= 'Z' ? c + 32 : c);
  } else if (c == kCapitalSigma) {
    out.push_back(is_final_sigma(out, s, i) ? kFinalSigma : kSmallSigma);
  } else {
    append_full(out, c, tables::kSpecialDowncase, tables::kSpecialDowncaseCount, downcase);
  }
}

// Word segmentation for titlecase: the rules of Unicode word boundaries
// (UAX #29) that matter for case, as Racket applies them, with word-break
// classes derived from the general category, the kWordLetter flag and a few
// explicit character sets.
enum class WordClass { Other, Letter, Numeric, Katakana, Extend, ExtendNumLet, MidLetter, MidNumLet, MidNum, SingleQuote };

bool is_katakana(char32_t c) {
  return (c >= 0x30a0 && c <= 0x30ff) || (c >= 0x31f0 && c <= 0x31ff) || (c >= 0xff66 && c <= 0xff9d) ||
         (c >= 0x32d0 && c <= 0x32fe) || (c >= 0x3300 && c <= 0x3357);
}

WordClass word_class(char32_t c) {
  switch (c) {
    case '\'': return WordClass::SingleQuote;
    case ':': case 0xb7: case 0x387: case 0x55f: case 0x5f4: case 0x2027: case 0xfe13: case 0xfe55: case 0xff1a:
      return WordClass::MidLetter;
    case '.': case 0x2018: case 0x2019: case 0x2024: case 0xfe52: case 0xff07: case 0xff0e:
      return WordClass::MidNumLet;
    case ',': case ';': case 0x37e: case 0x589: case 0x60c: case 0x60d: case 0x66c: case 0x7f8: case 0x2044:
    case 0xfe10: case 0xfe14: case 0xfe50: case 0xfe54: case 0xff0c: case 0xff1b:
      return WordClass::MidNum;
    case 0x202f: return WordClass::ExtendNumLet;
    case 0x200d: return WordClass::Extend;
    default: break;
  }
  Category k = category(c);
  if (k == kMn || k == kMc || k == kMe || k == kCf) return WordClass::Extend;
  if (k == kPc) return WordClass::ExtendNumLet;
  if (k == kNd) return WordClass::Numeric;
  if (is_katakana(c)) return WordClass::Katakana;
  if (has(c, kWordLetter)) return WordClass::Letter;
  return WordClass::Other;
}

// Do two adjacent characters (by class, Extend and Format already
// attached to the one before) belong to the same word? prev2 is the class
// before prev, for the rules about middle characters.
bool same_word(WordClass prev2, WordClass prev, WordClass next) {
  using W = WordClass;
  auto letter = [](W w) { return w == W::Letter; };
  auto mid_letter = [](W w) { return w == W::MidLetter || w == W::MidNumLet || w == W::SingleQuote; };
  auto mid_num = [](W w) { return w == W::MidNum || w == W::MidNumLet || w == W::SingleQuote; };
  if (letter(prev) && letter(next)) return true;
  // Racket keeps a middle character after a letter or digit in the word
  // whatever follows it
  if (letter(prev) && mid_letter(next)) return true;
  if (letter(prev2) && mid_letter(prev) && letter(next)) return true;
  if ((prev == W::Numeric || letter(prev)) && (next == W::Numeric || letter(next))) return true;
  if (prev == W::Numeric && mid_num(next)) return true;
  if (prev2 == W::Numeric && mid_num(prev) && next == W::Numeric) return true;
  if (prev == W::Katakana && next == W::Katakana) return true;
  bool joins = letter(prev) || prev == W::Numeric || prev == W::Katakana || prev == W::ExtendNumLet;
  if (joins && next == W::ExtendNumLet) return true;
  if (prev == W::ExtendNumLet && (letter(next) || next == W::Numeric || next == W::Katakana)) return true;
  return false;
}

// The character of a word that is titlecased: the first one with a case
// mapping (so ª or ʰ, which have none, are passed over).
bool starts_titlecase(char32_t c) {
  return has_simple_mapping(c) || find_special(tables::kSpecialTitlecase, tables::kSpecialTitlecaseCount, c) != nullptr;
}

// Words (whose first cased character is titlecased) are segments that begin
// with a letter, digit, katakana or connector; other segments (spaces,
// punctuation, and marks at the very start) are only downcased.
bool is_word_base(WordClass w) {
  return w == WordClass::Letter || w == WordClass::Numeric || w == WordClass::Katakana || w == WordClass::ExtendNumLet;
}

bool has_simple_mapping(char32_t c) { return upcase(c) != c || downcase(c) != c || titlecase(c) != c; }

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
  // Word-break classes, with Extend/Format characters taking the class of
  // the character they follow (except at the start and after a newline).
  std::vector<WordClass> cls(s.size());
  for (size_t i = 0; i < s.size(); ++i) {
    WordClass w = word_class(s[i]);
    if (w == WordClass::Extend && i > 0 && s[i - 1] != '\n' && s[i - 1] != '\r') w = cls[i - 1];
    cls[i] = w;
  }
  // The index of the next character that is not an attached Extend/Format.
  auto is_attached = [&](size_t i) { return i > 0 && word_class(s[i]) == WordClass::Extend && s[i - 1] != '\n' && s[i - 1] != '\r'; };
  std::vector<size_t> bases;  // positions of the characters that are not attached
  for (size_t i = 0; i < s.size(); ++i)
    if (!is_attached(i)) bases.push_back(i);
  std::vector<bool> word_start(s.size(), false);
  for (size_t b = 0; b < bases.size(); ++b) {
    if (b == 0) {
      word_start[bases[b]] = true;
      continue;
    }
    auto at = [&](ptrdiff_t k) { return k >= 0 && size_t(k) < bases.size() ? cls[bases[size_t(k)]] : WordClass::Other; };
    ptrdiff_t k = ptrdiff_t(b);
    word_start[bases[b]] = !same_word(at(k - 2), at(k - 1), at(k));
  }
  std::u32string out;
  out.reserve(s.size());
  bool titled = true;  // this segment has had its titlecase character (or is not a word)
  for (size_t i = 0; i < s.size(); ++i) {
    if (word_start[i]) titled = !is_word_base(cls[i]);
    char32_t c = s[i];
    if (!titled && starts_titlecase(c)) {
      titled = true;
      append_full(out, c, tables::kSpecialTitlecase, tables::kSpecialTitlecaseCount, titlecase);
    } else {
      append_downcase(out, s, i);
    }
  }
  return out;
}

}  // namespace ergo::unicode
