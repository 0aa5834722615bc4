// char_prims.cpp — characters: conversion, comparison, classification and case.
#include "data/numbers.hpp"
#include "data/unicode.hpp"

namespace ergo {

namespace {

void check_char(Interp& I, const char* who, Value v) {
  if (!v.is_char()) throw_wrong_type(I, who, "char?", v);
}

Value p_char_p(Interp&, Value* a, int) { return Value::boolean(a[0].is_char()); }

Value p_char_to_integer(Interp& I, Value* a, int) {
  check_char(I, "char->integer", a[0]);
  return Value::fixnum(int64_t(a[0].as_char()));
}

Value p_integer_to_char(Interp& I, Value* a, int) {
  int64_t k;
  if (!num::to_int64(a[0], &k) || k < 0 || k > 0x10ffff || (k >= 0xd800 && k <= 0xdfff))
    throw_wrong_type(I, "integer->char", "valid-unicode-scalar-value?", a[0]);
  return Value::character(uint32_t(k));
}

enum class Cmp { Eq, Lt, Gt, Le, Ge };

Value compare_chars(Interp& I, const char* who, Cmp op, bool fold, Value* a, int n) {
  for (int i = 0; i < n; ++i) check_char(I, who, a[i]);
  for (int i = 0; i + 1 < n; ++i) {
    char32_t x = a[i].as_char(), y = a[i + 1].as_char();
    if (fold) {
      x = unicode::foldcase(x);
      y = unicode::foldcase(y);
    }
    bool ok = op == Cmp::Eq ? x == y : op == Cmp::Lt ? x < y : op == Cmp::Gt ? x > y : op == Cmp::Le ? x <= y : x >= y;
    if (!ok) return kFalse;
  }
  return kTrue;
}

#define CHAR_COMPARE(fname, name, op, fold) \
  Value fname(Interp& I, Value* a, int n) { return compare_chars(I, name, op, fold, a, n); }
CHAR_COMPARE(p_char_eq, "char=?", Cmp::Eq, false)
CHAR_COMPARE(p_char_lt, "char<?", Cmp::Lt, false)
CHAR_COMPARE(p_char_gt, "char>?", Cmp::Gt, false)
CHAR_COMPARE(p_char_le, "char<=?", Cmp::Le, false)
CHAR_COMPARE(p_char_ge, "char>=?", Cmp::Ge, false)
CHAR_COMPARE(p_char_ci_eq, "char-ci=?", Cmp::Eq, true)
CHAR_COMPARE(p_char_ci_lt, "char-ci<?", Cmp::Lt, true)
CHAR_COMPARE(p_char_ci_gt, "char-ci>?", Cmp::Gt, true)
CHAR_COMPARE(p_char_ci_le, "char-ci<=?", Cmp::Le, true)
CHAR_COMPARE(p_char_ci_ge, "char-ci>=?", Cmp::Ge, true)
#undef CHAR_COMPARE

#define CHAR_PREDICATE(fname, name, flag)        \
  Value fname(Interp& I, Value* a, int) {        \
    check_char(I, name, a[0]);                   \
    return Value::boolean(unicode::has(a[0].as_char(), flag)); \
  }
CHAR_PREDICATE(p_char_alphabetic, "char-alphabetic?", unicode::kAlphabetic)
CHAR_PREDICATE(p_char_numeric, "char-numeric?", unicode::kNumeric)
CHAR_PREDICATE(p_char_whitespace, "char-whitespace?", unicode::kWhitespace)
CHAR_PREDICATE(p_char_upper_case, "char-upper-case?", unicode::kUpperCase)
CHAR_PREDICATE(p_char_lower_case, "char-lower-case?", unicode::kLowerCase)
CHAR_PREDICATE(p_char_title_case, "char-title-case?", unicode::kTitleCase)
CHAR_PREDICATE(p_char_symbolic, "char-symbolic?", unicode::kSymbolic)
CHAR_PREDICATE(p_char_punctuation, "char-punctuation?", unicode::kPunctuation)
CHAR_PREDICATE(p_char_graphic, "char-graphic?", unicode::kGraphic)
CHAR_PREDICATE(p_char_blank, "char-blank?", unicode::kBlank)
CHAR_PREDICATE(p_char_iso_control, "char-iso-control?", unicode::kIsoControl)
#undef CHAR_PREDICATE

#define CHAR_MAPPING(fname, name, fn)                       \
  Value fname(Interp& I, Value* a, int) {                   \
    check_char(I, name, a[0]);                              \
    return Value::character(uint32_t(fn(a[0].as_char())));  \
  }
CHAR_MAPPING(p_char_upcase, "char-upcase", unicode::upcase)
CHAR_MAPPING(p_char_downcase, "char-downcase", unicode::downcase)
CHAR_MAPPING(p_char_titlecase, "char-titlecase", unicode::titlecase)
CHAR_MAPPING(p_char_foldcase, "char-foldcase", unicode::foldcase)
#undef CHAR_MAPPING

Value p_char_general_category(Interp& I, Value* a, int) {
  check_char(I, "char-general-category", a[0]);
  return I.intern(unicode::kCategoryNames[unicode::category(a[0].as_char())]);
}

Value p_char_utf8_length(Interp& I, Value* a, int) {
  check_char(I, "char-utf-8-length", a[0]);
  char32_t c = a[0].as_char();
  return Value::fixnum(c < 0x80 ? 1 : c < 0x800 ? 2 : c < 0x10000 ? 3 : 4);
}

const PrimDef kCharPrims[] = {
    {"char?", p_char_p, 1, 1},
    {"char->integer", p_char_to_integer, 1, 1},
    {"integer->char", p_integer_to_char, 1, 1},
    {"char=?", p_char_eq, 1, -1},
    {"char<?", p_char_lt, 1, -1},
    {"char>?", p_char_gt, 1, -1},
    {"char<=?", p_char_le, 1, -1},
    {"char>=?", p_char_ge, 1, -1},
    {"char-ci=?", p_char_ci_eq, 1, -1},
    {"char-ci<?", p_char_ci_lt, 1, -1},
    {"char-ci>?", p_char_ci_gt, 1, -1},
    {"char-ci<=?", p_char_ci_le, 1, -1},
    {"char-ci>=?", p_char_ci_ge, 1, -1},
    {"char-alphabetic?", p_char_alphabetic, 1, 1},
    {"char-numeric?", p_char_numeric, 1, 1},
    {"char-whitespace?", p_char_whitespace, 1, 1},
    {"char-upper-case?", p_char_upper_case, 1, 1},
    {"char-lower-case?", p_char_lower_case, 1, 1},
    {"char-title-case?", p_char_title_case, 1, 1},
    {"char-symbolic?", p_char_symbolic, 1, 1},
    {"char-punctuation?", p_char_punctuation, 1, 1},
    {"char-graphic?", p_char_graphic, 1, 1},
    {"char-blank?", p_char_blank, 1, 1},
    {"char-iso-control?", p_char_iso_control, 1, 1},
    {"char-upcase", p_char_upcase, 1, 1},
    {"char-downcase", p_char_downcase, 1, 1},
    {"char-titlecase", p_char_titlecase, 1, 1},
    {"char-foldcase", p_char_foldcase, 1, 1},
    {"char-general-category", p_char_general_category, 1, 1},
    {"char-utf-8-length", p_char_utf8_length, 1, 1},
};

}  // namespace

void register_char_primitives(Interp& I) { I.define_primitives(kCharPrims); }

}  // namespace ergo
