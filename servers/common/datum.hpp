// datum.hpp — the data a server reads: symbols, numbers, strings, booleans, lists.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace servers {

// One Scheme datum as read from a peer. It is only data: nothing read is ever
// evaluated. Invariants: `text` is the symbol's name, the number as written, or
// the string's contents (escapes decoded); `number` is meaningful only for
// Number (as a double; `integer` tells whether it was written as an integer
// that fits in a long long, then held exactly in `integer_value`); `items`
// only for List. Nesting depth is bounded by the reader (DatumReader::kMaxDepth).
struct Datum {
  enum class Kind { Symbol, Number, String, Boolean, List };

  Kind kind = Kind::List;
  std::string text;
  double number = 0;
  bool integer = false;
  long long integer_value = 0;
  bool boolean = false;
  std::vector<Datum> items;
  int line = 1;    // where the datum starts in its input (1-based)
  int column = 1;

  bool is_symbol() const { return kind == Kind::Symbol; }
  bool is_number() const { return kind == Kind::Number; }
  bool is_list() const { return kind == Kind::List; }
  bool is_symbol(std::string_view name) const { return kind == Kind::Symbol && text == name; }

  static Datum symbol(std::string name);
  static Datum real(double value);
  static Datum exact(long long value);
  static Datum string(std::string contents);
  static Datum list(std::vector<Datum> items);
};

// The datum written as Scheme's `write` would: (move! 2.5), "a \"b\"", #t.
std::string to_text(const Datum& d);

// A double in the shortest form that reads back exactly, always with a
// decimal point or an exponent so Scheme reads it as inexact: 7.0, 0.1, 1e-05.
std::string format_real(double value);

// A Scheme string literal for s: quotes, \" \\ \n \t \r escapes, and \xHH; for
// other control characters (so a log line never carries terminal controls).
std::string string_literal(std::string_view s);

}  // namespace servers
