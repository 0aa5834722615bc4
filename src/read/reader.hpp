// reader.hpp — the datum reader: R7RS syntax plus Racket's extensions.
#pragma once

#include <string>

#include "core/interp.hpp"

namespace ergo {

class Port;

// Reads data from a port. Every pair that starts a list read from a file
// carries its SrcLoc (line 1-based, column 0-based, of the opening paren).
// Malformed input raises exn:fail:read with "file:line:col: read: ...";
// end of file inside a datum raises exn:fail:read:eof.
class Reader {
 public:
  Reader(Interp& I, Port& port, uint32_t file_id);
  // The next datum, or kEof when only whitespace and comments remain.
  Value read();

 private:
  enum class Tok { Datum, Close, Dot, Eof };
  Value read_required(const char* context);
  Tok read_item(Value* out, char32_t* close);
  Value read_list(char32_t open, uint32_t line, uint32_t col);
  Value read_string_body();
  Value read_hash(uint32_t line, uint32_t col);
  Value read_char_literal();
  Value read_atom(std::string first);
  std::string read_token();
  void skip_block_comment();
  bool skip_atmosphere();  // false at end of file
  [[noreturn]] void fail(const std::string& msg, bool eof = false);
  [[noreturn]] void fail_at(uint32_t line, uint32_t col, const std::string& msg, bool eof = false);
  Value locate(Value pair, uint32_t line, uint32_t col);

  Interp& I;
  Port& in;
  uint32_t file_;
};

// Read every datum of a string (for -e and tests).
Value read_all_from_string(Interp& I, std::string_view text, std::string_view name);

}  // namespace ergo
