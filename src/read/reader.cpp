// reader.cpp — tokens and data: lists, strings, characters, numbers, # syntax, datum labels.
#include "read/reader.hpp"

#include <cstdlib>
#include <new>
#include <unordered_map>
#include <unordered_set>

#include "data/hash.hpp"
#include "data/numbers.hpp"
#include "data/port.hpp"
#include "data/regexp.hpp"
#include "data/unicode.hpp"

namespace ergo {

namespace {

bool is_delimiter(int32_t c) {
  if (c < 0) return true;
  switch (c) {
    case '(': case ')': case '[': case ']': case '{': case '}': case '"': case ';': case '\'': case '`':
    case ',':
      return true;
    default:
      return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
  }
}

bool is_space(int32_t c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
bool is_intraline_space(int32_t c) { return c == ' ' || c == '\t'; }
bool is_hex(int32_t c) { return c >= 0 && c < 128 && std::isxdigit(c); }
uint32_t hex_value(int32_t d) { return uint32_t(std::isdigit(d) ? d - '0' : std::tolower(d) - 'a' + 10); }
// A character is a Unicode scalar value: up to U+10FFFF, not a surrogate
// (as Racket's reader and integer->char require).
bool is_scalar_value(uint32_t v) { return v <= 0x10FFFF && (v < 0xD800 || v > 0xDFFF); }

char32_t closer_for(char32_t open) { return open == '(' ? ')' : open == '[' ? ']' : '}'; }

std::string utf8_of(char32_t c) {
  std::string s;
  utf8_append(s, c);
  return s;
}

struct NamedChar {
  const char* name;
  char32_t c;
};
constexpr NamedChar kCharNames[] = {
    {"nul", 0},       {"null", 0},      {"backspace", 8}, {"tab", 9},      {"newline", 10},
    {"linefeed", 10}, {"vtab", 11},     {"page", 12},     {"return", 13},  {"space", 32},
    {"rubout", 127},  {"delete", 127},  {"alarm", 7},     {"escape", 27},
};

std::string fold_utf8(std::string_view s) {
  std::string out;
  for (char32_t c : utf8_decode(s)) utf8_append(out, unicode::foldcase(c));
  return out;
}

}  // namespace

Reader::Reader(Interp& interp, Port& port, uint32_t file_id) : I(interp), in(port), file_(file_id) {}

void Reader::fail_at(uint32_t line, uint32_t col, const std::string& msg, bool eof) {
  std::string where = I.format_srcloc(SrcLoc{file_, line, col});
  throw_exn(I, eof ? ExnKind::ReadEof : ExnKind::Read, (where.empty() ? "" : where + ": ") + "read: " + msg);
}

void Reader::fail(const std::string& msg, bool eof) { fail_at(in.line(), in.col(), msg, eof); }

Value Reader::locate(Value pair, uint32_t line, uint32_t col) {
  if (file_ && is_pair(pair)) {
    Object* o = pair.as_object();
    o->set_payload(SrcLoc{file_, line, col}.pack());
    o->set(kPairHasLoc);
  }
  return pair;
}

// ---------------------------------------------------------------------------
// Atmosphere: whitespace and comments
// ---------------------------------------------------------------------------

void Reader::skip_block_comment() {
  int depth = 1;
  uint32_t line = in.line(), col = in.col();
  while (depth > 0) {
    int32_t c = in.read_char();
    if (c < 0) fail_at(line, col, "end of file in `#|` comment", true);
    if (c == '|' && in.peek_char() == '#') {
      in.read_char();
      --depth;
    } else if (c == '#' && in.peek_char() == '|') {
      in.read_char();
      ++depth;
    }
  }
}

bool Reader::skip_atmosphere() {
  for (;;) {
    int32_t c = in.peek_char();
    if (c < 0) return false;
    if (is_space(c)) {
      in.read_char();
      continue;
    }
    if (c == ';') {
      while ((c = in.read_char()) >= 0 && c != '\n') {}
      continue;
    }
    return true;
  }
}

// ---------------------------------------------------------------------------
// Atoms: symbols, numbers, strings, characters
// ---------------------------------------------------------------------------

// The text of a symbol or number up to a delimiter. Parts quoted with |...|
// or a backslash are marked with \x01 so that read_atom reads them as a
// symbol, verbatim.
std::string Reader::read_token() {
  std::string tok;
  for (;;) {
    int32_t c = in.peek_char();
    if (is_delimiter(c)) break;
    in.read_char();
    if (c == '|') {
      tok += '\x01';
      read_bar_symbol_part(tok);
      tok += '\x01';
      continue;
    }
    if (c == '\\') {
      int32_t d = in.read_char();
      if (d < 0) fail("end of file after `\\`", true);
      tok += '\x01';
      utf8_append(tok, d);
      tok += '\x01';
      continue;
    }
    utf8_append(tok, fold_case_ ? unicode::foldcase(char32_t(c)) : char32_t(c));
  }
  return tok;
}

// The inside of |...| (the opening bar already read), taken verbatim up to
// the closing bar: as in Racket, a backslash there is an ordinary character
// (|a\b| is the three characters a, \, b), so every symbol that write puts
// in bars reads back as itself. R7RS's escapes inside bars (|H\x65;llo|)
// are not read: Racket's meaning wins where both accept a text.
void Reader::read_bar_symbol_part(std::string& tok) {
  for (;;) {
    int32_t d = in.read_char();
    if (d < 0) fail("end of file in `|` symbol", true);
    if (d == '|') return;
    utf8_append(tok, char32_t(d));
  }
}

Value Reader::read_atom(const std::string& tok) {
  bool quoted = tok.find('\x01') != std::string::npos;
  if (!quoted) {
    if (auto n = num::parse(I, tok, 10)) return *n;
    if (tok == ".") fail("illegal use of `.`");
    return I.intern(tok);
  }
  std::string name;
  for (char c : tok)
    if (c != '\x01') name += c;
  return I.intern(name);
}

Value Reader::read_string_body() {
  std::u32string s;
  uint32_t line = in.line(), col = in.col();
  for (;;) {
    int32_t c = in.read_char();
    if (c < 0) fail_at(line, col, "expected a closing `\"`", true);
    if (c == '"') break;
    if (c != '\\') {
      s.push_back(char32_t(c));
      continue;
    }
    int32_t e = in.read_char();
    switch (e) {
      case 'n': s.push_back('\n'); break;
      case 't': s.push_back('\t'); break;
      case 'r': s.push_back('\r'); break;
      case 'a': s.push_back(7); break;
      case 'b': s.push_back(8); break;
      case 'v': s.push_back(11); break;
      case 'f': s.push_back(12); break;
      case 'e': s.push_back(27); break;
      case '"': s.push_back('"'); break;
      case '\\': s.push_back('\\'); break;
      case '\'': s.push_back('\''); break;
      case '|': s.push_back('|'); break;
      case ' ':
      case '\t':
      case '\n': {
        // a line continuation: \ <intraline space>* newline <intraline space>*
        int32_t d = e;
        while (is_intraline_space(d)) d = in.read_char();
        if (d != '\n') fail("unknown escape sequence \\" + std::string(1, char(e)) + " in string");
        while (is_intraline_space(in.peek_char())) in.read_char();
        break;
      }
      case 'x':
      case 'u':
      case 'U': {
        // R7RS \x<hex>; (any number of digits, then `;`), else Racket's
        // \x with up to 2 digits, \u up to 4, \U up to 8.
        int maxd = e == 'x' ? 2 : e == 'u' ? 4 : 8;
        std::string digits;
        while (digits.size() < 8 && is_hex(in.peek_char())) digits += char(in.read_char());
        if (digits.empty()) fail("no hex digit following `\\" + std::string(1, char(e)) + "` in string");
        if (e == 'x' && in.peek_char() == ';') {
          in.read_char();
          uint32_t v = 0;
          for (char d : digits) v = v * 16 + hex_value(d);
          if (!is_scalar_value(v)) fail("escape sequence \\x" + digits + "; in string is not a character");
          s.push_back(v);
          break;
        }
        uint32_t v = 0;
        size_t used = std::min(digits.size(), size_t(maxd));
        for (size_t k = 0; k < used; ++k) v = v * 16 + hex_value(digits[k]);
        if (!is_scalar_value(v))
          fail("escape sequence \\" + std::string(1, char(e)) + digits.substr(0, used) + " in string is not a character");
        s.push_back(v);
        for (size_t k = used; k < digits.size(); ++k) s.push_back(char32_t(digits[k]));
        break;
      }
      default:
        if (e >= '0' && e <= '7') {
          uint32_t v = uint32_t(e - '0');
          for (int k = 0; k < 2 && in.peek_char() >= '0' && in.peek_char() <= '7'; ++k)
            v = v * 8 + uint32_t(in.read_char() - '0');
          s.push_back(v);
          break;
        }
        if (e < 0) fail_at(line, col, "expected a closing `\"`", true);
        fail("unknown escape sequence \\" + utf8_of(char32_t(e)) + " in string");
    }
  }
  Value str = I.make_string(std::u32string_view(s));
  as_generic(str)->set(kStringImmutable);
  return str;
}

Value Reader::read_char_literal() {
  int32_t c = in.read_char();
  if (c < 0) fail("end of file after `#\\`", true);
  // A single character unless letters follow.
  std::string rest;
  while (!is_delimiter(in.peek_char())) utf8_append(rest, in.read_char());
  if (rest.empty()) return Value::character(char32_t(c));
  std::string name;
  utf8_append(name, c);
  name += rest;
  std::string lookup = fold_case_ ? fold_utf8(name) : name;
  for (auto& nc : kCharNames)
    if (lookup == nc.name) return Value::character(nc.c);
  if ((c == 'x' || c == 'u' || c == 'U') && !rest.empty() && rest.size() <= 8) {
    bool hex = true;
    for (char d : rest) hex = hex && std::isxdigit(static_cast<unsigned char>(d));
    if (hex) {
      auto v = uint32_t(std::stoul(rest, nullptr, 16));
      if (is_scalar_value(v)) return Value::character(char32_t(v));
    }
  }
  if (c >= '0' && c <= '7' && rest.size() == 2) {
    bool oct = true;
    for (char d : rest) oct = oct && d >= '0' && d <= '7';
    if (oct) return Value::character(char32_t(std::stoul(name, nullptr, 8)));
  }
  fail("bad character constant `#\\" + name + "`");
}

// ---------------------------------------------------------------------------
// Tokens
// ---------------------------------------------------------------------------

// The next token. Compound data are not read here: an opening parenthesis
// is a token, and read() assembles data on an explicit stack, so deeply
// nested input needs no C++ recursion.
Reader::Token Reader::next_token() {
  for (;;) {
    Token t;
    if (!skip_atmosphere()) {
      t.kind = TokKind::Eof;
      return t;
    }
    t.line = in.line();
    t.col = in.col();
    int32_t c = in.read_char();
    switch (c) {
      case '(':
      case '[':
      case '{':
        t.kind = TokKind::Open;
        t.open = char32_t(c);
        return t;
      case ')':
      case ']':
      case '}':
        t.kind = TokKind::Close;
        t.open = char32_t(c);
        return t;
      case '"':
        t.kind = TokKind::Atom;
        t.value = read_string_body();
        return t;
      case '\'':
        return prefix(t, I.sym.quote, "'");
      case '`':
        return prefix(t, I.sym.quasiquote, "`");
      case ',':
        if (in.peek_char() == '@') {
          in.read_char();
          return prefix(t, I.sym.unquote_splicing, ",@");
        }
        return prefix(t, I.sym.unquote, ",");
      case '#':
        if (read_hash(t)) return t;
        continue;  // a comment or a directive
      default: {
        std::string tok;
        if (c == '|') {
          tok += '\x01';
          read_bar_symbol_part(tok);
          tok += '\x01';
        } else if (c == '\\') {
          int32_t d = in.read_char();
          if (d < 0) fail("end of file after `\\`", true);
          tok += '\x01';
          utf8_append(tok, d);
          tok += '\x01';
        } else {
          utf8_append(tok, fold_case_ ? unicode::foldcase(char32_t(c)) : char32_t(c));
        }
        tok += read_token();
        if (tok == ".") {
          t.kind = TokKind::Dot;
          return t;
        }
        t.kind = TokKind::Atom;
        t.value = read_atom(tok);
        return t;
      }
    }
  }
}

Reader::Token& Reader::prefix(Token& t, Value symbol, const char* text) {
  t.kind = TokKind::Prefix;
  t.value = symbol;
  t.text = text;
  return t;
}

// After `#`: fills t and returns true, or returns false for a comment or a
// reader directive (#|...|#, #!fold-case, #lang ...), after which the caller
// reads on. `#;` is the token DatumComment: read() drops the next datum.
bool Reader::read_hash(Token& t) {
  int32_t c = in.peek_char();
  switch (c) {
    case '(':
    case '[':
    case '{':
      in.read_char();
      t.kind = TokKind::Open;
      t.open = char32_t(c);
      t.compound = Compound::Vector;
      return true;
    case '\\':
      in.read_char();
      t.kind = TokKind::Atom;
      t.value = read_char_literal();
      return true;
    case ':': {
      in.read_char();
      std::string name = read_token();
      std::string clean;
      for (char ch : name)
        if (ch != '\x01') clean += ch;
      t.kind = TokKind::Atom;
      t.value = I.symbols.keyword(clean);
      return true;
    }
    case '\'':
      in.read_char();
      prefix(t, I.intern("syntax"), "#'");
      return true;
    case '`':
      in.read_char();
      prefix(t, I.intern("quasisyntax"), "#`");
      return true;
    case ',':
      in.read_char();
      prefix(t, I.intern("unsyntax"), "#,");
      return true;
    case '&':
      in.read_char();
      t.kind = TokKind::Box;
      return true;
    case '|':
      in.read_char();
      skip_block_comment();
      return false;
    case ';':
      in.read_char();
      t.kind = TokKind::DatumComment;
      return true;
    case '"': {
      // byte string
      in.read_char();
      Value s = read_string_body();
      std::string bytes;
      for (size_t i = 0; i < string_length(s); ++i) bytes += char(string_data(s)[i] & 0xff);
      Value b = I.make_bytes(bytes.size());
      std::memcpy(as_generic(b)->raw(), bytes.data(), bytes.size());
      t.kind = TokKind::Atom;
      t.value = b;
      return true;
    }
    default:
      break;
  }
  if (c >= '0' && c <= '9') {
    // #n= and #n#: datum labels
    uint64_t n = 0;
    std::string digits;
    while (in.peek_char() >= '0' && in.peek_char() <= '9') {
      digits += char(in.read_char());
      if (digits.size() > 18) fail("datum label `#" + digits + "` is too large");
      n = n * 10 + uint64_t(digits.back() - '0');
    }
    int32_t m = in.peek_char();
    if (m == '=' || m == '#') {
      in.read_char();
      t.kind = m == '=' ? TokKind::LabelDef : TokKind::LabelRef;
      t.label = n;
      return true;
    }
    // not a label: a number with a radix or exactness prefix cannot start
    // with a digit either
    std::string tok = digits + read_token();
    fail("bad syntax `#" + tok + "`");
  }
  std::string tok = read_token();
  if (tok == "t" || tok == "true") return atom(t, kTrue);
  if (tok == "f" || tok == "false") return atom(t, kFalse);
  if ((tok == "u8" || tok == "U8") && in.peek_char() == '(') {
    in.read_char();
    t.kind = TokKind::Open;
    t.open = '(';
    t.compound = Compound::Bytevector;
    return true;
  }
  if ((tok == "rx" || tok == "px") && in.peek_char() == '"') {
    in.read_char();
    Value src = read_string_body();
    return atom(t, compile_regexp(I, src, tok == "px", "read"));
  }
  if (tok.rfind("rx#", 0) == 0 || tok.rfind("px#", 0) == 0) fail("byte regexps are not supported");
  if (tok == "hash" || tok == "hasheq" || tok == "hasheqv") {
    int32_t o = in.read_char();
    if (o != '(' && o != '[') fail("expected `(` after `#" + tok + "`");
    t.kind = TokKind::Open;
    t.open = char32_t(o);
    t.compound = Compound::Hash;
    t.text = tok == "hash" ? "hash" : tok == "hasheq" ? "hasheq" : "hasheqv";
    return true;
  }
  if (!tok.empty() && (tok[0] == 'x' || tok[0] == 'X' || tok[0] == 'o' || tok[0] == 'O' || tok[0] == 'b' ||
                       tok[0] == 'B' || tok[0] == 'e' || tok[0] == 'E' || tok[0] == 'i' || tok[0] == 'I' ||
                       tok[0] == 'd' || tok[0] == 'D')) {
    if (auto n = num::parse(I, "#" + tok, 10)) return atom(t, *n);
    fail("bad number `#" + tok + "`");
  }
  if (!tok.empty() && tok[0] == '%') return atom(t, I.intern("#" + tok));
  if (tok == "!fold-case" || tok == "!no-fold-case") {
    fold_case_ = tok == "!fold-case";
    return false;
  }
  if (tok == "lang" || (!tok.empty() && tok[0] == '!')) {
    // #lang line or #! line: ignored
    int32_t d;
    while ((d = in.read_char()) >= 0 && d != '\n') {}
    return false;
  }
  fail("bad syntax `#" + tok + "`");
}

bool Reader::atom(Token& t, Value v) {
  t.kind = TokKind::Atom;
  t.value = v;
  return true;
}

// ---------------------------------------------------------------------------
// Data, assembled on an explicit stack
// ---------------------------------------------------------------------------

namespace {

// One datum being assembled. A List frame collects items (for lists,
// vectors, bytevectors and hash literals); the others wait for the one
// datum they apply to.
enum class FrameKind { List, Prefix, Box, DatumComment, Label };

// Frames are kept small (32 bytes) and a List frame allocates nothing until
// its first item arrives, so that 10^7 open parentheses cost one frame each
// and no heap data.
struct Frame {
  Value record = kNull;              // (head . last pair) of a List once it has an item,
                                     // (symbol . ()) of a Prefix; () otherwise
  union {
    const char* text = "";           // Hash: which kind; Prefix: the prefix as written
    uint64_t label;                  // Label
  };
  uint32_t line = 0, col = 0;
  char32_t open = 0;
  FrameKind kind = FrameKind::List;
  Reader::Compound compound = Reader::Compound::List;
  bool dotted = false;               // List: the datum after `.` was read
  bool want_tail = false;            // List: `.` was read, the tail comes next
};

// A stack of frames in chunks of doubling size (64, 128, 256, ... frames):
// growing it never copies frames, a shallow stack (the first chunk, inside
// the object) costs no allocation, and the untouched part of the last chunk
// is never written.
class FrameStack {
 public:
  FrameStack() { chunks_[0] = reinterpret_cast<Frame*>(first_); }
  FrameStack(const FrameStack&) = delete;
  FrameStack& operator=(const FrameStack&) = delete;
  ~FrameStack() {
    for (size_t c = 1; c < nchunks_; ++c) std::free(chunks_[c]);
  }
  bool empty() const { return size_ == 0; }
  size_t size() const { return size_; }
  Frame& back() { return at(size_ - 1); }
  Frame& at(size_t i) {
    // chunk c holds the frames from kFirst * (2^c - 1) on
    size_t j = i / kFirst + 1;
    int c = 63 - __builtin_clzll(j);
    return chunks_[size_t(c)][i - kFirst * ((size_t(1) << c) - 1)];
  }
  void push_back(const Frame& f) {
    size_t j = size_ / kFirst + 1;
    size_t c = size_t(63 - __builtin_clzll(j));
    if (c == nchunks_) {
      void* mem = std::malloc((kFirst << c) * sizeof(Frame));
      if (!mem) throw std::bad_alloc();
      chunks_[nchunks_++] = static_cast<Frame*>(mem);
    }
    new (&chunks_[c][size_ - kFirst * ((size_t(1) << c) - 1)]) Frame(f);
    ++size_;
  }
  void pop_back() { --size_; }

 private:
  static constexpr size_t kFirst = 64;
  // The first chunk is part of the stack object, so that the usual datum (a
  // top-level form less than 64 levels deep) costs no allocation; chunk c
  // holds kFirst * 2^c frames, so 58 chunks cover any size_t.
  alignas(Frame) unsigned char first_[kFirst * sizeof(Frame)];
  Frame* chunks_[58];
  size_t nchunks_ = 1;
  size_t size_ = 0;
};

}  // namespace

Value Reader::read() {
  last_had_label_ref_ = false;
  FrameStack stack;
  // Each frame's Values (a List's head and last pair, a Prefix's symbol)
  // are the car and cdr of its record, a pair on the heap list `records`
  // (innermost first), so that a deep stack is traced by the collector like
  // any old data, not rescanned as roots at every collection. Only frames
  // that have a record are on that list; a List frame gets its record when
  // its first item arrives, while it is the innermost frame, so the list
  // stays in stack order.
  RootedValue records(I.heap, kNull);
  RootedValues keep(I.heap);  // the label placeholders and data
  // The nesting bound: the port's own (a TCP peer's), or the Interp's.
  const size_t max_depth = in.read_depth_limit() ? in.read_depth_limit() : I.limits.read_depth;
  auto give_record = [&](Frame& f, Value a, Value b) {
    f.record = I.heap.cons(a, b);
    records.set(I.heap.cons(f.record, records.get()));
  };
  auto push_frame = [&](const Frame& f) {
    if (stack.size() >= max_depth)
      fail_at(f.line, f.col, "nesting too deep: more than " + std::to_string(max_depth) +
                                 " levels of lists, vectors, quotes and boxes");
    stack.push_back(f);
  };
  auto pop_frame = [&]() {
    if (is_pair(stack.back().record)) records.set(cdr(records.get()));
    stack.pop_back();
  };
  std::unordered_map<uint64_t, Value> labels;        // label -> datum (or its placeholder)
  std::unordered_set<uint64_t> placeholder_bits;     // placeholders still to be replaced
  std::vector<std::pair<Value, Value>> patches;      // placeholder -> datum, for the final walk
  auto finish_list = [&](Frame& f) -> Value {
    Value head = is_pair(f.record) ? car(f.record) : kNull;
    switch (f.compound) {
      case Compound::List: return head;
      case Compound::Vector: {
        size_t n = 0;
        for (Value l = head; is_pair(l); l = cdr(l)) ++n;
        Value v = I.make_vector(n, kFalse);
        size_t i = 0;
        for (Value l = head; is_pair(l); l = cdr(l)) vector_data(v)[i++] = car(l);
        as_generic(v)->set(kVectorImmutable);
        return v;
      }
      case Compound::Bytevector: {
        size_t n = 0;
        for (Value l = head; is_pair(l); l = cdr(l)) {
          Value b = car(l);
          if (!b.is_fixnum() || b.as_fixnum() < 0 || b.as_fixnum() > 255)
            fail_at(f.line, f.col, "expected a byte (an exact integer from 0 to 255) in `#u8(`");
          ++n;
        }
        Value v = I.make_bytes(n);
        size_t i = 0;
        for (Value l = head; is_pair(l); l = cdr(l)) as_generic(v)->raw()[i++] = uint8_t(car(l).as_fixnum());
        return v;
      }
      case Compound::Hash: return make_hash_literal(I, f.text, head);
    }
    return head;
  };
  for (;;) {
    Token t = next_token();
    Value datum;
    bool have = false;
    switch (t.kind) {
      case TokKind::Eof:
        if (stack.empty()) return kEof;
        for (size_t k = stack.size(); k-- > 0;) {
          Frame* it = &stack.at(k);
          if (it->kind != FrameKind::List) continue;
          std::string o = utf8_of(it->open), w = utf8_of(closer_for(it->open));
          if (it->compound == Compound::Vector) o = "#" + o;
          if (it->compound == Compound::Bytevector) o = "#u8" + o;
          fail_at(it->line, it->col, "expected a `" + w + "` to close `" + o + "`", true);
        }
        switch (stack.back().kind) {
          case FrameKind::Prefix:
            fail_at(stack.back().line, stack.back().col, std::string("expected a datum after `") + stack.back().text + "`", true);
          case FrameKind::Box: fail_at(stack.back().line, stack.back().col, "expected a datum after `#&`", true);
          case FrameKind::DatumComment:
            fail_at(stack.back().line, stack.back().col, "expected a datum after `#;`", true);
          default:
            fail_at(stack.back().line, stack.back().col, "expected a datum after a datum label", true);
        }
        break;
      case TokKind::Atom:
        datum = t.value;
        have = true;
        break;
      case TokKind::Open: {
        Frame f;
        f.kind = FrameKind::List;
        f.compound = t.compound;
        f.open = t.open;
        f.line = t.line;
        f.col = t.col;
        f.text = t.text;
        push_frame(f);
        break;
      }
      case TokKind::Close: {
        if (stack.empty() || stack.back().kind != FrameKind::List) fail("unexpected `" + utf8_of(t.open) + "`");
        Frame& f = stack.back();
        if (t.open != closer_for(f.open)) {
          fail("unexpected `" + utf8_of(t.open) + "` while looking for `" + utf8_of(closer_for(f.open)) +
               "` to close `" + utf8_of(f.open) + "`");
        }
        if (f.want_tail && !f.dotted) fail("illegal use of `.`");
        datum = finish_list(f);
        pop_frame();
        have = true;
        break;
      }
      case TokKind::Dot: {
        if (stack.empty() || stack.back().kind != FrameKind::List) fail("illegal use of `.`");
        Frame& f = stack.back();
        if (!is_pair(f.record) || f.want_tail || f.compound != Compound::List) fail("illegal use of `.`");
        f.want_tail = true;
        break;
      }
      case TokKind::Prefix: {
        Frame f;
        f.kind = FrameKind::Prefix;
        f.text = t.text;
        f.line = t.line;
        f.col = t.col;
        push_frame(f);
        give_record(stack.back(), t.value, kNull);
        break;
      }
      case TokKind::Box:
      case TokKind::DatumComment: {
        Frame f;
        f.kind = t.kind == TokKind::Box ? FrameKind::Box : FrameKind::DatumComment;
        f.line = t.line;
        f.col = t.col;
        push_frame(f);
        break;
      }
      case TokKind::LabelDef: {
        if (labels.count(t.label)) fail("multiple `#" + std::to_string(t.label) + "=` definitions");
        // Until its datum is complete, the label stands for a placeholder
        // (an uninterned symbol), replaced once the whole datum is read.
        Value ph = I.symbols.uninterned("datum-label");
        keep.push_back(ph);
        labels[t.label] = ph;
        placeholder_bits.insert(ph.bits());
        Frame f;
        f.kind = FrameKind::Label;
        f.label = t.label;
        f.line = t.line;
        f.col = t.col;
        push_frame(f);
        break;
      }
      case TokKind::LabelRef: {
        last_had_label_ref_ = true;
        auto it = labels.find(t.label);
        if (it == labels.end()) fail("no datum labelled `#" + std::to_string(t.label) + "=`");
        datum = it->second;
        have = true;
        break;
      }
    }
    // Deliver a complete datum to the frames waiting for it.
    while (have) {
      if (stack.empty()) {
        if (!patches.empty()) replace_placeholders(datum, patches, placeholder_bits);
        return datum;
      }
      Frame& f = stack.back();
      switch (f.kind) {
        case FrameKind::List:
          if (f.dotted) fail("illegal use of `.`");
          if (f.want_tail) {
            I.heap.set_cdr(cdr(f.record), datum);
            f.dotted = true;
          } else {
            Value cell = I.heap.cons(datum, kNull);
            if (!is_pair(f.record)) {
              give_record(f, f.compound == Compound::List ? locate(cell, f.line, f.col) : cell, cell);
            } else {
              I.heap.set_cdr(cdr(f.record), cell);
              I.heap.set_cdr(f.record, cell);
            }
          }
          have = false;
          break;
        case FrameKind::Prefix: {
          Value form = locate(I.list({car(f.record), datum}), f.line, f.col);
          pop_frame();
          datum = form;
          break;
        }
        case FrameKind::Box:
          datum = I.make_box(datum);
          pop_frame();
          break;
        case FrameKind::DatumComment:
          pop_frame();
          have = false;
          break;
        case FrameKind::Label: {
          Value ph = labels[f.label];
          if (datum == ph) fail("datum label `#" + std::to_string(f.label) + "#` refers to itself");
          labels[f.label] = datum;
          keep.push_back(datum);
          patches.emplace_back(ph, datum);
          pop_frame();
          break;
        }
      }
    }
  }
}

// Replace every placeholder of a datum label inside v by its datum. The walk
// uses its own stack and visits each pair and vector once (the datum may be
// circular now).
void Reader::replace_placeholders(Value v, const std::vector<std::pair<Value, Value>>& patches,
                                  const std::unordered_set<uint64_t>& placeholders) {
  std::unordered_map<uint64_t, Value> target;
  for (auto& [ph, d] : patches) target[ph.bits()] = d;
  // a label's datum may itself be another label's placeholder: resolve chains
  auto resolve = [&](Value x) {
    for (int guard = 0; guard < 1000 && placeholders.count(x.bits()); ++guard) {
      auto it = target.find(x.bits());
      if (it == target.end()) break;
      x = it->second;
    }
    return x;
  };
  std::unordered_set<uint64_t> seen;
  std::vector<Value> todo{v};
  while (!todo.empty()) {
    Value x = todo.back();
    todo.pop_back();
    if (!x.is_object() || !seen.insert(x.bits()).second) continue;
    if (is_pair(x)) {
      Value a = car(x), d = cdr(x);
      if (placeholders.count(a.bits())) I.heap.set_car(x, a = resolve(a));
      if (placeholders.count(d.bits())) I.heap.set_cdr(x, d = resolve(d));
      todo.push_back(d);
      todo.push_back(a);
    } else if (is_vector(x)) {
      for (size_t i = 0; i < vector_length(x); ++i) {
        Value e = vector_data(x)[i];
        if (placeholders.count(e.bits())) {
          vector_data(x)[i] = e = resolve(e);
          I.heap.write_barrier(x.as_object());
        }
        todo.push_back(e);
      }
    } else if (is_type(x, Type::Box)) {
      Value e = box_value(x);
      if (placeholders.count(e.bits())) I.heap.store(x.as_object(), &box_value(x), e = resolve(e));
      todo.push_back(e);
    }
  }
}

Value read_all_from_string(Interp& I, std::string_view text, std::string_view name) {
  StringInputPort port{std::string(text), std::string(name)};
  Reader r(I, port, 0);
  RootedValues items(I.heap);
  for (;;) {
    Value v = r.read();
    if (v.is_eof()) break;
    items.push_back(v);
  }
  return I.list_from(items.vec().data(), items.size());
}

}  // namespace ergo
