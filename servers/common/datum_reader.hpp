// datum_reader.hpp — an incremental reader of Scheme data from text, without evaluation.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "datum.hpp"

namespace servers {

// Reads a stream of data fed in arbitrary chunks. Accepts symbols, numbers
// (integers, decimals, exponents, n/d, +inf.0 -inf.0 +nan.0), strings with
// escapes (\n \t \r \" \\ and \x<hex>;, as string_literal writes them), #t #f #true #false, lists in ( ) or [ ], 'x for (quote x), and
// ; comments. Anything else (` and , marks, #-syntax, |symbols|, control
// characters) is an error. The reader never recurses: open lists and quote
// marks live on an explicit stack, whose depth is limited to kMaxDepth. Invariant: after the first error, the reader
// ignores further input and error() stays set.
class DatumReader {
 public:
  static constexpr int kMaxDepth = 64;

  // max_pending: how many bytes one unfinished datum may span before the
  // reader gives up (0: no limit).
  explicit DatumReader(std::size_t max_pending = 0) : max_pending_(max_pending) {}

  // Feeds more text; every datum completed by it is appended to `out`.
  // Returns false once an error has occurred.
  bool feed(std::string_view text, std::vector<Datum>& out);

  // Declares the end of the input: finishes a trailing atom, and reports an
  // unfinished list or string as an error. Returns false on error.
  bool finish(std::vector<Datum>& out);

  bool failed() const { return error_.has_value(); }
  // "LINE:COL: message", where LINE:COL locates the problem in the input.
  std::string error() const;
  int error_line() const { return error_line_; }
  int error_column() const { return error_column_; }
  const std::string& error_message() const { return *error_; }

  // True when nothing is half read (no open list, string or atom).
  bool idle() const { return stack_.empty() && state_ == State::Between; }

 private:
  enum class State { Between, Atom, String, StringEscape, StringHex, Comment };
  struct Open {
    char close;          // ')' or ']'; '\'' for a quote mark awaiting its datum
    int line, column;    // of the opening bracket
    std::vector<Datum> items;
  };

  void fail(int line, int column, std::string message);
  void complete(Datum d, std::vector<Datum>& out);
  void finish_atom(std::vector<Datum>& out);
  void finish_string(std::vector<Datum>& out);

  std::size_t max_pending_;
  std::optional<std::string> error_;   // the message of the first error
  int error_line_ = 0, error_column_ = 0;
  State state_ = State::Between;
  std::vector<Open> stack_;
  std::string token_;
  std::string hex_;             // the digits of a \x<hex>; escape being read
  int token_line_ = 1, token_column_ = 1;
  int line_ = 1, column_ = 1;   // of the next character
  std::size_t pending_ = 0;     // bytes since the current top-level datum began
};

// Classifies an atom: a Number if it is written as one, otherwise a Symbol.
Datum atom_datum(const std::string& token);

}  // namespace servers
