// unicode.hpp — character properties, general categories and case mappings, as Racket defines them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace ergo::unicode {

// The properties of a code point are one 32-bit word: the general category
// (an index into kCategoryNames) in bits 0..4 and the flags below from bit 5.
// The tables (unicode_tables.cpp) are generated from Racket's own character
// procedures by tools/gen-unicode-tables.rkt, so char-alphabetic?,
// char-general-category, string-upcase... answer exactly as Racket's do.
enum Flag : uint32_t {
  kAlphabetic = 1u << 0,
  kLowerCase = 1u << 1,
  kUpperCase = 1u << 2,
  kTitleCase = 1u << 3,
  kNumeric = 1u << 4,
  kSymbolic = 1u << 5,
  kPunctuation = 1u << 6,
  kGraphic = 1u << 7,
  kWhitespace = 1u << 8,
  kBlank = 1u << 9,
  kIsoControl = 1u << 10,
  kCaseIgnorable = 1u << 11,  // skipped when deciding a final sigma
  kWordLetter = 1u << 12,     // joins the letters around it into one word (titlecase)
};

// Category indices, in the order of kCategoryNames.
enum Category : uint8_t {
  kLu, kLl, kLt, kLm, kLo, kMn, kMc, kMe, kNd, kNl, kNo, kPs, kPe, kPi, kPf,
  kPd, kPc, kPo, kSc, kSm, kSk, kSo, kZs, kZp, kZl, kCc, kCf, kCs, kCo, kCn,
};

// Racket's names: "lu", "ll", ... "cn".
extern const char* const kCategoryNames[30];

uint32_t properties(char32_t c);  // category | flags << 5
inline Category category(char32_t c) { return Category(properties(c) & 31); }
inline bool has(char32_t c, uint32_t flag) { return ((properties(c) >> 5) & flag) != 0; }
inline bool is_cased(char32_t c) { return has(c, kLowerCase | kUpperCase | kTitleCase); }

// Simple (one character to one character) mappings: char-upcase and friends.
char32_t upcase(char32_t c);
char32_t downcase(char32_t c);
char32_t titlecase(char32_t c);
char32_t foldcase(char32_t c);

// Full string mappings: string-upcase and friends (ß upcases to SS, a final
// sigma downcases to ς, titlecase starts each word with a titlecase letter).
std::u32string string_upcase(std::u32string_view s);
std::u32string string_downcase(std::u32string_view s);
std::u32string string_titlecase(std::u32string_view s);
std::u32string string_foldcase(std::u32string_view s);

namespace tables {
struct CaseMapping {
  uint32_t from, to;
};
struct SpecialCasing {
  uint32_t from;
  uint32_t to[3];  // unused entries are 0
};
extern const uint32_t kRunStart[];
extern const uint32_t kRunInfo[];
extern const size_t kRunCount;
extern const CaseMapping kUpcase[], kDowncase[], kTitlecase[], kFoldcase[];
extern const size_t kUpcaseCount, kDowncaseCount, kTitlecaseCount, kFoldcaseCount;
extern const SpecialCasing kSpecialUpcase[], kSpecialDowncase[], kSpecialTitlecase[], kSpecialFoldcase[];
extern const size_t kSpecialUpcaseCount, kSpecialDowncaseCount, kSpecialTitlecaseCount, kSpecialFoldcaseCount;
}  // namespace tables

}  // namespace ergo::unicode
