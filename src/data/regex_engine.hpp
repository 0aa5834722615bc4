// regex_engine.hpp — a backtracking matcher for Racket's regexp (#rx) and pregexp (#px) syntax on code points.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace ergo::rx {

// The syntax is Racket's (see the Racket reference, "Regexp Syntax"):
//
//   alternation |, grouping ( ), (?: ), modes (?i: ) (?-i: ) (?s: ) (?m: ),
//   lookahead (?= ) (?! ), lookbehind (?<= ) (?<! ) of bounded length,
//   atomic groups (?> ), conditionals (?(n)yes|no) and (?(?=...)yes|no),
//   * + ? and their lazy forms *? +? ??, . ^ $, [ranges] and [^ranges].
//   pregexp adds {n} {n,} {,m} {n,m} (and lazy forms), backreferences \N,
//   the classes \d \w \s \D \W \S (ASCII, as in Racket), \b \B,
//   \p{Ll} \P{L} (Unicode general categories) and [:alpha:]-style classes
//   inside ranges. In regexp syntax a backslash makes any character
//   literal; in pregexp only non-alphanumeric characters can be escaped.
//
// As in Racket: "." matches a newline except in multi mode (?m:), where ^
// and $ also match at line boundaries; an operand of * + or {} that could
// match the empty string is a syntax error (so loops always progress);
// case-insensitive mode compares Unicode case-folded characters.
//
// Matching is backtracking and leftmost-first (Perl semantics). It uses an
// explicit stack, not C++ recursion, except for the bodies of lookaround
// and atomic groups (recursion bounded by the nesting of the pattern).

struct CompileError {
  std::string message;  // Racket's wording, e.g. "missing closing parenthesis in pattern"
};

class Program;

struct ProgramDeleter {
  void operator()(Program* p) const;
};
using ProgramPtr = std::unique_ptr<Program, ProgramDeleter>;

// Throws CompileError.
ProgramPtr compile(std::u32string_view pattern, bool pregexp);

// Number of capturing groups (group 0, the whole match, not counted).
size_t group_count(const Program& p);

// Search subject[start, end) for the leftmost match beginning at or after
// `start`. Lookbehind, ^ and \b see the text back to `begin` (begin <=
// start) and no further; ^ matches at `begin`. On success `spans` holds
// 2 * (group_count + 1) positions (start, end per group; -1 for a group
// that did not participate).
bool search(const Program& p, const char32_t* subject, size_t begin, size_t start, size_t end,
            std::vector<ptrdiff_t>& spans);

// A match that begins exactly at `at` and is not empty (how Racket's
// iterating procedures continue after an empty match at `at`).
bool match_nonempty_at(const Program& p, const char32_t* subject, size_t begin, size_t at, size_t end,
                       std::vector<ptrdiff_t>& spans);

}  // namespace ergo::rx
