// reader.hpp — the datum reader: R7RS syntax plus Racket's extensions.
#pragma once

#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

#include "core/interp.hpp"

namespace ergo {

class Port;

// Reads data from a port. Every pair that starts a list read from a file
// carries its SrcLoc (line 1-based, column 0-based, of the opening paren).
// Malformed input raises exn:fail:read with "file:line:col: read: ...";
// end of file inside a datum raises exn:fail:read:eof.
//
// Compound data are assembled on an explicit stack (read()), so nesting
// depth costs heap memory, never C++ stack. The depth is bounded by the
// port's read_depth_limit, or else the Interp's limits.read_depth: deeper
// input is a read error at the opening that goes too deep. Beyond Racket's syntax it reads
// R7RS's: #u8(...) bytevectors, datum labels #n= and #n#, \x<hex>; escapes
// in strings and |symbols|, line continuations, #!fold-case and
// #!no-fold-case (which last until the Reader is gone).
class Reader {
 public:
  Reader(Interp& I, Port& port, uint32_t file_id);
  // The next datum, or kEof when only whitespace and comments remain.
  Value read();
  // Whether the last datum read() returned may contain itself: only a datum
  // label referred to (#n#) can make a datum cyclic, so without one it is a
  // tree (or a DAG) and the compiler need not look for cycles.
  bool last_may_be_cyclic() const { return last_had_label_ref_; }

  // What an opening parenthesis starts.
  enum class Compound { List, Vector, Bytevector, Hash };

 private:
  enum class TokKind { Eof, Atom, Open, Close, Dot, Prefix, Box, DatumComment, LabelDef, LabelRef };
  struct Token {
    TokKind kind = TokKind::Eof;
    Value value;                        // Atom: the datum; Prefix: the symbol
    char32_t open = 0;                  // Open, Close: the parenthesis
    Compound compound = Compound::List; // Open
    const char* text = "";              // Prefix: as written; Open of a hash: its kind
    uint64_t label = 0;                 // LabelDef, LabelRef
    uint32_t line = 0, col = 0;
  };
  Token next_token();
  Token& prefix(Token& t, Value symbol, const char* text);
  bool read_hash(Token& t);
  bool atom(Token& t, Value v);
  Value read_string_body();
  Value read_char_literal();
  Value read_atom(const std::string& tok);
  std::string read_token();
  void read_bar_symbol_part(std::string& tok);
  void skip_block_comment();
  bool skip_atmosphere();  // false at end of file
  void replace_placeholders(Value v, const std::vector<std::pair<Value, Value>>& patches,
                            const std::unordered_set<uint64_t>& placeholders);
  [[noreturn]] void fail(const std::string& msg, bool eof = false);
  [[noreturn]] void fail_at(uint32_t line, uint32_t col, const std::string& msg, bool eof = false);
  Value locate(Value pair, uint32_t line, uint32_t col);

  Interp& I;
  Port& in;
  uint32_t file_;
  bool fold_case_ = false;  // after #!fold-case: symbols and character names are case-folded
  bool last_had_label_ref_ = false;  // the datum being read, or the last one, holds a #n#
};

// Read every datum of a string (for -e and tests).
Value read_all_from_string(Interp& I, std::string_view text, std::string_view name);

}  // namespace ergo
