// string_prims.cpp — strings, symbols and keywords, and racket/string (string-split, string-join, string-trim...).
#include <algorithm>

#include "print/printer.hpp"
#include "runtime/format.hpp"
#include "runtime/keyword_args.hpp"
#include "data/numbers.hpp"
#include "data/port.hpp"
#include "data/regexp.hpp"
#include "data/unicode.hpp"

namespace ergo {

namespace {

using std::u32string;
using std::u32string_view;

// ---------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------

u32string_view view(Value s) { return u32string_view(string_data(s), string_length(s)); }

// Strings hold at most kMaxStringLength characters (the object's raw size
// is a 32-bit count of bytes).
constexpr size_t kMaxStringLength = size_t(1) << 28;

void check_length(Interp& I, size_t n) {
  if (n > kMaxStringLength) throw_exn(I, ExnKind::OutOfMemory, "out of memory making a string of " + std::to_string(n) + " characters");
}

Value new_string(Interp& I, u32string_view s) {
  check_length(I, s.size());
  return I.make_string(s);
}

void check_string(Interp& I, const char* who, Value v) {
  if (!is_string(v)) throw_wrong_type(I, who, "string?", v);
}

bool is_mutable_string(Value v) { return is_string(v) && !v.as_object()->has(kStringImmutable); }

// "who: contract violation / expected: exact-nonnegative-integer? / given: v /
// argument position: 2nd / first argument...: s" (string-ref, string-set!).
[[noreturn]] void bad_index_type(Interp& I, const char* who, Value index, Value first) {
  throw_exn(I, ExnKind::Contract, std::string(who) + ": contract violation\n  expected: exact-nonnegative-integer?\n  given: " +
                                      print_to_string(I, index, PrintStyle::Print) +
                                      "\n  argument position: 2nd\n  first argument...:\n   " +
                                      print_to_string(I, first, PrintStyle::Print));
}

// "who: index is out of range / index: i / valid range: [0, n-1] / string: s"
// (for an empty string: "index is out of range for empty string", and the
// string is shown too, as Racket does).
[[noreturn]] void bad_index(Interp& I, const char* who, Value index, Value str) {
  size_t len = string_length(str);
  std::string msg(who);
  msg += len == 0 ? ": index is out of range for empty string" : ": index is out of range";
  msg += "\n  index: " + print_to_string(I, index, PrintStyle::Print);
  if (len > 0) msg += "\n  valid range: [0, " + std::to_string(len - 1) + "]";
  msg += "\n  string: " + print_to_string(I, str, PrintStyle::Print);
  throw_exn(I, ExnKind::Contract, msg);
}

// An index argument: an exact non-negative integer. Bignums are valid but
// always out of range; they come back as SIZE_MAX.
bool index_value(Interp& I, Value v, size_t* out) {
  if (v.is_fixnum()) {
    if (v.as_fixnum() < 0) return false;
    *out = size_t(v.as_fixnum());
    return true;
  }
  if (num::is_exact_integer(v) && num::sign(I, v, "index") > 0) {
    *out = SIZE_MAX;
    return true;
  }
  return false;
}

// The range [start, end) of optional arguments a[at], a[at+1] of a string
// of length len, with Racket's messages ("starting index is out of range"...).
void substring_range(Interp& I, const char* who, Value* a, int n, int at, Value str, size_t* start, size_t* end) {
  size_t len = string_length(str);
  *start = 0;
  *end = len;
  auto range_text = [&]() {
    return "\n  valid range: [0, " + std::to_string(len) + "]\n  string: " + print_to_string(I, str, PrintStyle::Print);
  };
  if (n > at && !a[at].is_unsupplied()) {
    if (!index_value(I, a[at], start)) throw_wrong_type(I, who, "exact-nonnegative-integer?", a[at]);
    if (*start > len)
      throw_exn(I, ExnKind::Contract, std::string(who) + ": starting index is out of range\n  starting index: " +
                                          print_to_string(I, a[at], PrintStyle::Print) + range_text());
  }
  if (n > at + 1 && !a[at + 1].is_unsupplied()) {
    if (!index_value(I, a[at + 1], end)) throw_wrong_type(I, who, "exact-nonnegative-integer?", a[at + 1]);
    if (*end > len)
      throw_exn(I, ExnKind::Contract, std::string(who) + ": ending index is out of range\n  ending index: " +
                                          print_to_string(I, a[at + 1], PrintStyle::Print) + range_text());
    if (*end < *start)
      throw_exn(I, ExnKind::Contract, std::string(who) + ": ending index is smaller than starting index\n  ending index: " +
                                          std::to_string(*end) + "\n  starting index: " + std::to_string(*start) +
                                          range_text());
  }
}

// ---------------------------------------------------------------------------
// Basic string procedures
// ---------------------------------------------------------------------------

Value p_string_p(Interp&, Value* a, int) { return Value::boolean(is_string(a[0])); }

Value p_make_string(Interp& I, Value* a, int n) {
  int64_t k;
  if (!num::to_int64(a[0], &k) || k < 0) throw_wrong_type(I, "make-string", "valid-string-length?", a[0]);
  check_length(I, size_t(k));
  char32_t fill = 0;
  if (n > 1) {
    if (!a[1].is_char()) throw_wrong_type(I, "make-string", "char?", a[1]);
    fill = a[1].as_char();
  }
  return I.make_string_filled(size_t(k), fill);
}

Value p_string(Interp& I, Value* a, int n) {
  u32string s;
  s.reserve(size_t(n));
  for (int i = 0; i < n; ++i) {
    if (!a[i].is_char()) throw_wrong_type(I, "string", "char?", a[i]);
    s.push_back(a[i].as_char());
  }
  return new_string(I, s);
}

Value p_string_length(Interp& I, Value* a, int) {
  check_string(I, "string-length", a[0]);
  return Value::fixnum(int64_t(string_length(a[0])));
}

Value p_string_ref(Interp& I, Value* a, int) {
  check_string(I, "string-ref", a[0]);
  size_t k;
  if (!index_value(I, a[1], &k)) bad_index_type(I, "string-ref", a[1], a[0]);
  if (k >= string_length(a[0])) bad_index(I, "string-ref", a[1], a[0]);
  return Value::character(string_data(a[0])[k]);
}

Value p_string_set(Interp& I, Value* a, int) {
  if (!is_mutable_string(a[0])) throw_wrong_type(I, "string-set!", "mutable-string?", a[0]);
  size_t k;
  if (!index_value(I, a[1], &k)) bad_index_type(I, "string-set!", a[1], a[0]);
  if (k >= string_length(a[0])) bad_index(I, "string-set!", a[1], a[0]);
  if (!a[2].is_char()) throw_wrong_type(I, "string-set!", "char?", a[2]);
  string_data(a[0])[k] = a[2].as_char();
  return kVoid;
}

Value p_substring(Interp& I, Value* a, int n) {
  check_string(I, "substring", a[0]);
  size_t start, end;
  substring_range(I, "substring", a, n, 1, a[0], &start, &end);
  return new_string(I, view(a[0]).substr(start, end - start));
}

Value p_string_append(Interp& I, Value* a, int n) {
  size_t total = 0;
  for (int i = 0; i < n; ++i) {
    if (!is_string(a[i])) throw_wrong_type(I, "string-append", "string?", a[i]);
    total += string_length(a[i]);
  }
  check_length(I, total);
  Value r = I.make_string_filled(total, 0);
  char32_t* d = string_data(r);
  for (int i = 0; i < n; ++i) {
    std::copy_n(string_data(a[i]), string_length(a[i]), d);
    d += string_length(a[i]);
  }
  return r;
}

// (string-append* str ... strs)
Value p_string_append_star(Interp& I, Value* a, int n) {
  u32string s;
  for (int i = 0; i < n - 1; ++i) {
    if (!is_string(a[i])) throw_wrong_type(I, "string-append*", "string?", a[i]);
    s.append(view(a[i]));
  }
  Value l = a[n - 1];
  for (; is_pair(l); l = cdr(l)) {
    if (!is_string(car(l))) throw_wrong_type(I, "string-append*", "(listof string?)", a[n - 1]);
    s.append(view(car(l)));
  }
  if (!l.is_null()) throw_wrong_type(I, "string-append*", "(listof string?)", a[n - 1]);
  return new_string(I, s);
}

// (string-copy s [start end]): R7RS's optional range
Value p_string_copy(Interp& I, Value* a, int n) {
  check_string(I, "string-copy", a[0]);
  size_t start, end;
  substring_range(I, "string-copy", a, n, 1, a[0], &start, &end);
  return new_string(I, view(a[0]).substr(start, end - start));
}

// (string-copy! dest dest-start src [src-start src-end])
Value p_string_copy_bang(Interp& I, Value* a, int n) {
  if (!is_mutable_string(a[0])) throw_wrong_type(I, "string-copy!", "(and/c string? (not/c immutable?))", a[0]);
  size_t dstart, dend;
  substring_range(I, "string-copy!", a, 2, 1, a[0], &dstart, &dend);
  check_string(I, "string-copy!", a[2]);
  size_t start, end;
  substring_range(I, "string-copy!", a, n, 3, a[2], &start, &end);
  size_t count = end - start;
  if (dstart + count > string_length(a[0])) {
    throw_exn(I, ExnKind::Contract, "string-copy!: not enough room in target string\n  target length: " +
                                        std::to_string(string_length(a[0])) + "\n  needed length: " +
                                        std::to_string(dstart + count));
  }
  std::memmove(string_data(a[0]) + dstart, string_data(a[2]) + start, count * sizeof(char32_t));
  return kVoid;
}

// (string-fill! s c [start end]): R7RS's optional range
Value p_string_fill(Interp& I, Value* a, int n) {
  if (!is_mutable_string(a[0])) throw_wrong_type(I, "string-fill!", "mutable-string?", a[0]);
  if (!a[1].is_char()) throw_wrong_type(I, "string-fill!", "char?", a[1]);
  size_t start, end;
  substring_range(I, "string-fill!", a, n, 2, a[0], &start, &end);
  std::fill(string_data(a[0]) + start, string_data(a[0]) + end, char32_t(a[1].as_char()));
  return kVoid;
}

// (string->list s [start end]): R7RS's optional range
Value p_string_to_list(Interp& I, Value* a, int n) {
  check_string(I, "string->list", a[0]);
  size_t start, end;
  substring_range(I, "string->list", a, n, 1, a[0], &start, &end);
  Value l = kNull;
  for (size_t i = end; i-- > start;) l = I.heap.cons(Value::character(string_data(a[0])[i]), l);
  return l;
}

Value p_list_to_string(Interp& I, Value* a, int) {
  u32string s;
  Value l = a[0];
  for (; is_pair(l); l = cdr(l)) {
    if (!car(l).is_char()) {
      // a list with a non-character: is it a list at all?
      Value m = l;
      while (is_pair(m)) m = cdr(m);
      if (!m.is_null()) throw_wrong_type(I, "list->string", "list?", a[0]);
      throw_wrong_type(I, "list->string", "char?", car(l));
    }
    s.push_back(car(l).as_char());
  }
  if (!l.is_null()) throw_wrong_type(I, "list->string", "list?", a[0]);
  return new_string(I, s);
}

// (build-string n proc)
Value p_build_string(Interp& I, Value* a, int) {
  int64_t k;
  if (!num::to_int64(a[0], &k) || k < 0) throw_wrong_type(I, "build-string", "exact-nonnegative-integer?", a[0]);
  check_length(I, size_t(k));
  Value proc = a[1];
  if (!(is_closure(proc) || is_primitive(proc) || is_type(proc, Type::CaseLambda)))
    throw_wrong_type(I, "build-string", "(exact-nonnegative-integer? . -> . char?)", proc);
  Value r = I.make_string_filled(size_t(k), 0);
  for (int64_t i = 0; i < k; ++i) {
    Value c = I.call1(proc, Value::fixnum(i));
    if (!c.is_char()) throw_wrong_type(I, "build-string", "char?", c);
    string_data(r)[i] = c.as_char();
  }
  return r;
}

Value p_string_to_immutable(Interp& I, Value* a, int) {
  check_string(I, "string->immutable-string", a[0]);
  if (a[0].as_object()->has(kStringImmutable)) return a[0];
  Value r = new_string(I, view(a[0]));
  r.as_object()->set(kStringImmutable);
  return r;
}

// ---------------------------------------------------------------------------
// Comparison and case
// ---------------------------------------------------------------------------

enum class Cmp { Eq, Lt, Gt, Le, Ge };

bool holds(int c, Cmp op) {
  switch (op) {
    case Cmp::Eq: return c == 0;
    case Cmp::Lt: return c < 0;
    case Cmp::Gt: return c > 0;
    case Cmp::Le: return c <= 0;
    case Cmp::Ge: return c >= 0;
  }
  return false;
}

int compare_views(u32string_view x, u32string_view y) {
  int c = x.compare(y);
  return c < 0 ? -1 : c > 0 ? 1 : 0;
}

Value compare_strings(Interp& I, const char* who, Cmp op, bool fold, Value* a, int n) {
  for (int i = 0; i < n; ++i) check_string(I, who, a[i]);
  if (!fold) {
    for (int i = 0; i + 1 < n; ++i)
      if (!holds(compare_views(view(a[i]), view(a[i + 1])), op)) return kFalse;
    return kTrue;
  }
  u32string prev = unicode::string_foldcase(view(a[0]));
  for (int i = 1; i < n; ++i) {
    u32string cur = unicode::string_foldcase(view(a[i]));
    if (!holds(compare_views(prev, cur), op)) return kFalse;
    prev = std::move(cur);
  }
  return kTrue;
}

#define STRING_COMPARE(fname, name, op, fold) \
  Value fname(Interp& I, Value* a, int n) { return compare_strings(I, name, op, fold, a, n); }
STRING_COMPARE(p_string_eq, "string=?", Cmp::Eq, false)
STRING_COMPARE(p_string_lt, "string<?", Cmp::Lt, false)
STRING_COMPARE(p_string_gt, "string>?", Cmp::Gt, false)
STRING_COMPARE(p_string_le, "string<=?", Cmp::Le, false)
STRING_COMPARE(p_string_ge, "string>=?", Cmp::Ge, false)
STRING_COMPARE(p_string_ci_eq, "string-ci=?", Cmp::Eq, true)
STRING_COMPARE(p_string_ci_lt, "string-ci<?", Cmp::Lt, true)
STRING_COMPARE(p_string_ci_gt, "string-ci>?", Cmp::Gt, true)
STRING_COMPARE(p_string_ci_le, "string-ci<=?", Cmp::Le, true)
STRING_COMPARE(p_string_ci_ge, "string-ci>=?", Cmp::Ge, true)
#undef STRING_COMPARE

Value p_string_upcase(Interp& I, Value* a, int) {
  check_string(I, "string-upcase", a[0]);
  return new_string(I, unicode::string_upcase(view(a[0])));
}
Value p_string_downcase(Interp& I, Value* a, int) {
  check_string(I, "string-downcase", a[0]);
  return new_string(I, unicode::string_downcase(view(a[0])));
}
Value p_string_titlecase(Interp& I, Value* a, int) {
  check_string(I, "string-titlecase", a[0]);
  return new_string(I, unicode::string_titlecase(view(a[0])));
}
Value p_string_foldcase(Interp& I, Value* a, int) {
  check_string(I, "string-foldcase", a[0]);
  return new_string(I, unicode::string_foldcase(view(a[0])));
}

// ---------------------------------------------------------------------------
// Symbols and keywords
// ---------------------------------------------------------------------------

Value p_symbol_to_string(Interp& I, Value* a, int) {
  if (!is_symbol(a[0])) throw_wrong_type(I, "symbol->string", "symbol?", a[0]);
  return I.make_string(symbol_name(a[0]));
}
Value p_string_to_symbol(Interp& I, Value* a, int) {
  check_string(I, "string->symbol", a[0]);
  return I.intern(string_utf8(a[0]));
}
Value p_string_to_uninterned_symbol(Interp& I, Value* a, int) {
  check_string(I, "string->uninterned-symbol", a[0]);
  return I.symbols.uninterned(string_utf8(a[0]));
}
Value p_symbol_interned_p(Interp& I, Value* a, int) {
  if (!is_symbol(a[0])) throw_wrong_type(I, "symbol-interned?", "symbol?", a[0]);
  return Value::boolean(I.intern(symbol_name(a[0])) == a[0]);
}
Value p_symbol_lt(Interp& I, Value* a, int n) {
  for (int i = 0; i < n; ++i)
    if (!is_symbol(a[i])) throw_wrong_type(I, "symbol<?", "symbol?", a[i]);
  for (int i = 0; i + 1 < n; ++i)
    if (!(symbol_name(a[i]) < symbol_name(a[i + 1]))) return kFalse;
  return kTrue;
}
Value p_keyword_p(Interp&, Value* a, int) { return Value::boolean(is_keyword(a[0])); }
Value p_keyword_to_string(Interp& I, Value* a, int) {
  if (!is_keyword(a[0])) throw_wrong_type(I, "keyword->string", "keyword?", a[0]);
  return I.make_string(keyword_name(a[0]));
}
Value p_string_to_keyword(Interp& I, Value* a, int) {
  check_string(I, "string->keyword", a[0]);
  return I.symbols.keyword(string_utf8(a[0]));
}
Value p_keyword_lt(Interp& I, Value* a, int n) {
  for (int i = 0; i < n; ++i)
    if (!is_keyword(a[i])) throw_wrong_type(I, "keyword<?", "keyword?", a[i]);
  for (int i = 0; i + 1 < n; ++i)
    if (!(keyword_name(a[i]) < keyword_name(a[i + 1]))) return kFalse;
  return kTrue;
}

// ---------------------------------------------------------------------------
// racket/string
// ---------------------------------------------------------------------------

// Racket's default separator for string-split and string-trim: runs of
// ASCII whitespace (#px"\\s+").
bool is_ascii_space(char32_t c) { return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r'; }

// A separator: whitespace runs (the default), a literal string, or a regexp.
struct Separator {
  enum Kind { Whitespace, Literal, Regexp } kind = Whitespace;
  u32string literal;
  Value regexp;
  bool repeat = false;

  // The first match at or after `from` (not before it); false if none.
  bool find(Interp& I, u32string_view s, size_t from, size_t* mstart, size_t* mend) const {
    switch (kind) {
      case Whitespace: {
        size_t i = from;
        while (i < s.size() && !is_ascii_space(s[i])) ++i;
        if (i >= s.size()) return false;
        size_t j = i;
        while (j < s.size() && is_ascii_space(s[j])) ++j;
        *mstart = i;
        *mend = j;
        return true;
      }
      case Literal: {
        size_t i = s.find(literal, from);
        if (i == u32string_view::npos) return false;
        size_t j = i + literal.size();
        if (repeat && !literal.empty())
          while (s.substr(j, literal.size()) == literal) j += literal.size();
        *mstart = i;
        *mend = j;
        return true;
      }
      case Regexp:
        return regexp_search(I, regexp, s, from, mstart, mend);
    }
    return false;
  }
  // A match that starts exactly at `at` (for trimming the left end).
  bool match_at(Interp& I, u32string_view s, size_t at, size_t* mend) const {
    size_t ms, me;
    if (kind == Literal) {
      if (s.substr(at, literal.size()) != literal) return false;
      size_t j = at + literal.size();
      if (repeat && !literal.empty())
        while (s.substr(j, literal.size()) == literal) j += literal.size();
      *mend = j;
      return true;
    }
    if (!find(I, s, at, &ms, &me) || ms != at) return false;
    *mend = me;
    return true;
  }
  // The start of a match that ends exactly at the end of s and starts at or
  // after `from` (for trimming the right end).
  bool match_at_end(Interp& I, u32string_view s, size_t from, size_t* mstart) const {
    switch (kind) {
      case Whitespace: {
        size_t i = s.size();
        while (i > from && is_ascii_space(s[i - 1])) --i;
        if (i == s.size()) return false;
        *mstart = i;
        return true;
      }
      case Literal: {
        if (s.size() < literal.size() || s.size() - literal.size() < from) return false;
        size_t i = s.size() - literal.size();
        if (s.substr(i) != literal) return false;
        if (repeat && !literal.empty())
          while (i >= from + literal.size() && s.substr(i - literal.size(), literal.size()) == literal)
            i -= literal.size();
        *mstart = i;
        return true;
      }
      case Regexp: {
        size_t pos = from, ms, me;
        while (pos <= s.size() && regexp_search(I, regexp, s, pos, &ms, &me)) {
          if (me == s.size() && me > ms) {
            *mstart = ms;
            return true;
          }
          pos = me > ms ? me : ms + 1;
        }
        return false;
      }
    }
    return false;
  }
};

Separator separator_arg(Interp& I, const char* who, Value* a, int npos, int at, Value repeat) {
  Separator sep;
  sep.repeat = !repeat.is_unsupplied() && repeat.is_true();
  if (npos > at) {
    Value v = a[at];
    if (is_string(v)) {
      sep.kind = Separator::Literal;
      sep.literal = u32string(view(v));
    } else if (is_type(v, Type::Regexp)) {
      sep.kind = Separator::Regexp;
      sep.regexp = v;
    } else {
      throw_wrong_type(I, who, "(or/c string? regexp?)", v);
    }
  }
  return sep;
}

// [start, end) of s after trimming sep at the chosen ends.
void trim_bounds(Interp& I, u32string_view s, const Separator& sep, bool left, bool right, size_t* start,
                 size_t* end) {
  *start = 0;
  *end = s.size();
  size_t m;
  if (left && sep.match_at(I, s, 0, &m)) *start = m;
  if (right && sep.match_at_end(I, s, 0, &m)) *end = m;
  if (*end < *start) *end = *start;
}

// The pieces of s between the separators (after optional trimming).
std::vector<u32string> split_pieces(Interp& I, u32string_view s, const Separator& sep, bool trim) {
  std::vector<u32string> out;
  size_t start = 0, end = s.size();
  if (trim) trim_bounds(I, s, sep, true, true, &start, &end);
  u32string_view body = s.substr(start, end - start);
  if (body.empty()) return out;
  if (sep.kind == Separator::Literal && sep.literal.empty()) {
    out.emplace_back();
    for (char32_t c : body) out.emplace_back(1, c);
    out.emplace_back();
    return out;
  }
  size_t pos = 0, ms, me;
  size_t search = 0;
  while (search <= body.size() && sep.find(I, body, search, &ms, &me)) {
    if (me == ms) {  // an empty regexp match: split between characters
      if (ms >= body.size()) break;
      if (ms == 0) { search = 1; continue; }
    }
    out.emplace_back(body.substr(pos, ms - pos));
    pos = me;
    search = me > ms ? me : ms + 1;
  }
  out.emplace_back(body.substr(pos));
  return out;
}

Value list_of_strings(Interp& I, const std::vector<u32string>& pieces) {
  RootedValues vals(I.heap);
  for (auto& p : pieces) vals.push_back(new_string(I, p));
  return I.list_from(vals.vec().data(), vals.size());
}

// (string-split str [sep] #:trim? #t #:repeat? #f)
Value p_string_split(Interp& I, Value* a, int n) {
  KeywordArgs K(I, "string-split", a, n, {"trim?", "repeat?"});
  if (K.positional() < 1 || K.positional() > 2) throw_arity(I, a[-1], a, K.positional());
  check_string(I, "string-split", a[0]);
  Separator sep = separator_arg(I, "string-split", a, K.positional(), 1, K.get("repeat?"));
  bool trim = K.flag("trim?", true);
  return list_of_strings(I, split_pieces(I, view(a[0]), sep, trim));
}

// (string-trim str [sep] #:left? #t #:right? #t #:repeat? #f)
Value p_string_trim(Interp& I, Value* a, int n) {
  KeywordArgs K(I, "string-trim", a, n, {"left?", "right?", "repeat?"});
  if (K.positional() < 1 || K.positional() > 2) throw_arity(I, a[-1], a, K.positional());
  check_string(I, "string-trim", a[0]);
  Separator sep = separator_arg(I, "string-trim", a, K.positional(), 1, K.get("repeat?"));
  if (sep.kind == Separator::Literal && sep.literal.empty()) return a[0];
  size_t start, end;
  trim_bounds(I, view(a[0]), sep, K.flag("left?", true), K.flag("right?", true), &start, &end);
  return new_string(I, view(a[0]).substr(start, end - start));
}

// (string-normalize-spaces str [sep space] #:trim? #t #:repeat? #f)
Value p_string_normalize_spaces(Interp& I, Value* a, int n) {
  KeywordArgs K(I, "string-normalize-spaces", a, n, {"trim?", "repeat?"});
  if (K.positional() < 1 || K.positional() > 3) throw_arity(I, a[-1], a, K.positional());
  check_string(I, "string-normalize-spaces", a[0]);
  Separator sep = separator_arg(I, "string-normalize-spaces", a, K.positional(), 1, K.get("repeat?"));
  u32string space = U" ";
  if (K.positional() > 2) {
    check_string(I, "string-normalize-spaces", a[2]);
    space = u32string(view(a[2]));
  }
  auto pieces = split_pieces(I, view(a[0]), sep, K.flag("trim?", true));
  u32string out;
  for (size_t i = 0; i < pieces.size(); ++i) {
    if (i) out += space;
    out += pieces[i];
  }
  return new_string(I, out);
}

// (string-join strs [sep] #:before-first #:before-last #:after-last)
Value p_string_join(Interp& I, Value* a, int n) {
  KeywordArgs K(I, "string-join", a, n, {"before-first", "before-last", "after-last"});
  if (K.positional() < 1 || K.positional() > 2) throw_arity(I, a[-1], a, K.positional());
  std::vector<u32string_view> items;
  Value l = a[0];
  for (; is_pair(l); l = cdr(l)) {
    if (!is_string(car(l))) break;
    items.push_back(view(car(l)));
  }
  if (!l.is_null()) throw_wrong_type(I, "string-join", "(listof string?)", a[0]);
  u32string sep = U" ";
  if (K.positional() > 1) {
    check_string(I, "string-join", a[1]);
    sep = u32string(view(a[1]));
  }
  auto opt = [&](const char* key, u32string* out) {
    Value v = K.get(key);
    if (v.is_unsupplied()) return false;
    check_string(I, "string-join", v);
    *out = u32string(view(v));
    return true;
  };
  u32string before_first, before_last, after_last;
  bool has_bf = opt("before-first", &before_first);
  bool has_bl = opt("before-last", &before_last);
  bool has_al = opt("after-last", &after_last);
  u32string out;
  if (has_bf) out += before_first;
  for (size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += (has_bl && i + 1 == items.size()) ? before_last : sep;
    out += items[i];
  }
  if (has_al) out += after_last;
  return new_string(I, out);
}

// (string-replace str from to #:all? #t)
Value p_string_replace(Interp& I, Value* a, int n) {
  KeywordArgs K(I, "string-replace", a, n, {"all?"});
  if (K.positional() != 3) throw_arity(I, a[-1], a, K.positional());
  for (int i = 0; i < 3; ++i) check_string(I, "string-replace", a[i]);
  bool all = K.flag("all?", true);
  u32string_view s = view(a[0]), from = view(a[1]), to = view(a[2]);
  u32string out;
  if (from.empty()) {
    if (!all) {
      out = u32string(to);
      out += s;
      return new_string(I, out);
    }
    out += to;
    for (char32_t c : s) {
      out.push_back(c);
      out += to;
    }
    return new_string(I, out);
  }
  size_t pos = 0;
  for (;;) {
    size_t i = s.find(from, pos);
    if (i == u32string_view::npos) break;
    out += s.substr(pos, i - pos);
    out += to;
    pos = i + from.size();
    if (!all) break;
  }
  out += s.substr(pos);
  return new_string(I, out);
}

Value p_string_prefix_p(Interp& I, Value* a, int) {
  check_string(I, "string-prefix?", a[0]);
  check_string(I, "string-prefix?", a[1]);
  u32string_view s = view(a[0]), p = view(a[1]);
  return Value::boolean(s.size() >= p.size() && s.substr(0, p.size()) == p);
}
Value p_string_suffix_p(Interp& I, Value* a, int) {
  check_string(I, "string-suffix?", a[0]);
  check_string(I, "string-suffix?", a[1]);
  u32string_view s = view(a[0]), p = view(a[1]);
  return Value::boolean(s.size() >= p.size() && s.substr(s.size() - p.size()) == p);
}
Value p_string_contains_p(Interp& I, Value* a, int) {
  check_string(I, "string-contains?", a[0]);
  check_string(I, "string-contains?", a[1]);
  return Value::boolean(view(a[0]).find(view(a[1])) != u32string_view::npos);
}
Value p_non_empty_string_p(Interp&, Value* a, int) {
  return Value::boolean(is_string(a[0]) && string_length(a[0]) > 0);
}

const PrimDef kStringPrims[] = {
    {"string?", p_string_p, 1, 1},
    {"make-string", p_make_string, 1, 2},
    {"string", p_string, 0, -1},
    {"string-length", p_string_length, 1, 1},
    {"string-ref", p_string_ref, 2, 2},
    {"string-set!", p_string_set, 3, 3},
    {"substring", p_substring, 2, 3},
    {"string-append", p_string_append, 0, -1},
    {"string-append*", p_string_append_star, 1, -1},
    {"string-copy", p_string_copy, 1, 3},
    {"string-copy!", p_string_copy_bang, 3, 5},
    {"string-fill!", p_string_fill, 2, 4},
    {"string->list", p_string_to_list, 1, 3},
    {"list->string", p_list_to_string, 1, 1},
    {"build-string", p_build_string, 2, 2},
    {"string->immutable-string", p_string_to_immutable, 1, 1},
    {"string=?", p_string_eq, 1, -1},
    {"string<?", p_string_lt, 1, -1},
    {"string>?", p_string_gt, 1, -1},
    {"string<=?", p_string_le, 1, -1},
    {"string>=?", p_string_ge, 1, -1},
    {"string-ci=?", p_string_ci_eq, 1, -1},
    {"string-ci<?", p_string_ci_lt, 1, -1},
    {"string-ci>?", p_string_ci_gt, 1, -1},
    {"string-ci<=?", p_string_ci_le, 1, -1},
    {"string-ci>=?", p_string_ci_ge, 1, -1},
    {"string-upcase", p_string_upcase, 1, 1},
    {"string-downcase", p_string_downcase, 1, 1},
    {"string-titlecase", p_string_titlecase, 1, 1},
    {"string-foldcase", p_string_foldcase, 1, 1},
    {"symbol->string", p_symbol_to_string, 1, 1},
    {"string->symbol", p_string_to_symbol, 1, 1},
    {"string->uninterned-symbol", p_string_to_uninterned_symbol, 1, 1},
    {"symbol-interned?", p_symbol_interned_p, 1, 1},
    {"symbol<?", p_symbol_lt, 1, -1},
    {"keyword?", p_keyword_p, 1, 1},
    {"keyword->string", p_keyword_to_string, 1, 1},
    {"string->keyword", p_string_to_keyword, 1, 1},
    {"keyword<?", p_keyword_lt, 1, -1},
    {"string-split", p_string_split, 1, 6, kPrimKeywords},
    {"string-trim", p_string_trim, 1, 8, kPrimKeywords},
    {"string-normalize-spaces", p_string_normalize_spaces, 1, 7, kPrimKeywords},
    {"string-join", p_string_join, 1, 8, kPrimKeywords},
    {"string-replace", p_string_replace, 3, 5, kPrimKeywords},
    {"string-prefix?", p_string_prefix_p, 2, 2},
    {"string-suffix?", p_string_suffix_p, 2, 2},
    {"string-contains?", p_string_contains_p, 2, 2},
    {"non-empty-string?", p_non_empty_string_p, 1, 1},
};

}  // namespace

void register_char_primitives(Interp& I);
void register_bytes_primitives(Interp& I);

void register_regexp_primitives(Interp& I);  // regexp_prims.cpp

void register_string_primitives(Interp& I) {
  I.define_primitives(kStringPrims);
  register_char_primitives(I);
  register_bytes_primitives(I);
  register_regexp_primitives(I);
}

}  // namespace ergo
