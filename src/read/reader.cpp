// reader.cpp — tokens and data: lists, strings, characters, numbers, # syntax.
#include "read/reader.hpp"

#include "data/numbers.hpp"
#include "data/port.hpp"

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

char32_t closer_for(char32_t open) { return open == '(' ? ')' : open == '[' ? ']' : '}'; }

struct NamedChar {
  const char* name;
  char32_t c;
};
constexpr NamedChar kCharNames[] = {
    {"nul", 0},       {"null", 0},      {"backspace", 8}, {"tab", 9},      {"newline", 10},
    {"linefeed", 10}, {"vtab", 11},     {"page", 12},     {"return", 13},  {"space", 32},
    {"rubout", 127},  {"delete", 127},  {"alarm", 7},     {"escape", 27},
};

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

std::string Reader::read_token() {
  std::string tok;
  for (;;) {
    int32_t c = in.peek_char();
    if (is_delimiter(c)) break;
    in.read_char();
    if (c == '|') {
      // |...| quotes part of a symbol; mark with \x01 so read_atom knows
      tok += '\x01';
      for (;;) {
        int32_t d = in.read_char();
        if (d < 0) fail("end of file in `|` symbol", true);
        if (d == '|') break;
        utf8_append(tok, d);
      }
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
    utf8_append(tok, c);
  }
  return tok;
}

Value Reader::read_atom(std::string tok) {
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
      case '\n':
        while (in.peek_char() == ' ' || in.peek_char() == '\t') in.read_char();
        break;
      case 'x':
      case 'u':
      case 'U': {
        int maxd = e == 'x' ? 2 : e == 'u' ? 4 : 8;
        uint32_t v = 0;
        int n = 0;
        while (n < maxd && std::isxdigit(in.peek_char() < 128 ? in.peek_char() : 0)) {
          int32_t d = in.read_char();
          v = v * 16 + uint32_t(std::isdigit(d) ? d - '0' : std::tolower(d) - 'a' + 10);
          ++n;
        }
        if (n == 0) fail("no hex digit following `\\" + std::string(1, char(e)) + "` in string");
        if (e == 'x' && in.peek_char() == ';') in.read_char();
        s.push_back(v);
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
        fail("unknown escape sequence \\" + std::string(1, char(e)) + " in string");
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
  for (auto& nc : kCharNames)
    if (name == nc.name) return Value::character(nc.c);
  if ((c == 'x' || c == 'u' || c == 'U') && !rest.empty()) {
    bool hex = true;
    for (char d : rest) hex = hex && std::isxdigit(static_cast<unsigned char>(d));
    if (hex) return Value::character(char32_t(std::stoul(rest, nullptr, 16)));
  }
  if (c >= '0' && c <= '7' && rest.size() == 2) {
    bool oct = true;
    for (char d : rest) oct = oct && d >= '0' && d <= '7';
    if (oct) return Value::character(char32_t(std::stoul(name, nullptr, 8)));
  }
  fail("bad character constant `#\\" + name + "`");
}

Value Reader::read_list(char32_t open, uint32_t line, uint32_t col) {
  char32_t want = closer_for(open);
  Value head = kNull, tail = kNull;
  for (;;) {
    Value item;
    char32_t close = 0;
    Tok t = read_item(&item, &close);
    if (t == Tok::Eof) {
      std::string o;
      utf8_append(o, open);
      std::string w;
      utf8_append(w, want);
      fail_at(line, col, "expected a `" + w + "` to close `" + o + "`", true);
    }
    if (t == Tok::Close) {
      if (close != want) {
        std::string o, w, c;
        utf8_append(o, open);
        utf8_append(w, want);
        utf8_append(c, close);
        fail("unexpected `" + c + "` while looking for `" + w + "` to close `" + o + "`");
      }
      return head;
    }
    if (t == Tok::Dot) {
      if (head.is_null()) fail("illegal use of `.`");
      Value last = read_required("after `.`");
      I.heap.set_cdr(tail, last);
      char32_t close2 = 0;
      Value dummy;
      Tok t2 = read_item(&dummy, &close2);
      if (t2 != Tok::Close || close2 != want) fail("illegal use of `.`");
      return head;
    }
    Value cell = I.heap.cons(item, kNull);
    if (head.is_null()) {
      head = locate(cell, line, col);
    } else {
      I.heap.set_cdr(tail, cell);
    }
    tail = cell;
  }
}

Value Reader::read_required(const char* context) {
  Value v;
  char32_t close = 0;
  uint32_t line = in.line(), col = in.col();
  Tok t = read_item(&v, &close);
  if (t == Tok::Datum) return v;
  if (t == Tok::Eof) fail_at(line, col, std::string("expected a datum ") + context, true);
  fail(std::string("expected a datum ") + context);
}

Value Reader::read_hash(uint32_t line, uint32_t col) {
  int32_t c = in.peek_char();
  switch (c) {
    case '(':
    case '[':
    case '{': {
      in.read_char();
      Value lst = read_list(char32_t(c), line, col);
      size_t n = 0;
      for (Value l = lst; is_pair(l); l = cdr(l)) ++n;
      Value v = I.make_vector(n, kFalse);
      size_t i = 0;
      for (Value l = lst; is_pair(l); l = cdr(l)) vector_data(v)[i++] = car(l);
      as_generic(v)->set(kVectorImmutable);
      return v;
    }
    case '\\':
      in.read_char();
      return read_char_literal();
    case ':': {
      in.read_char();
      std::string name = read_token();
      std::string clean;
      for (char ch : name)
        if (ch != '\x01') clean += ch;
      return I.symbols.keyword(clean);
    }
    case '\'': {
      in.read_char();
      return I.list({I.intern("syntax"), read_required("after `#'`")});
    }
    case '`': {
      in.read_char();
      return I.list({I.intern("quasisyntax"), read_required("after `#``")});
    }
    case ',': {
      in.read_char();
      return I.list({I.intern("unsyntax"), read_required("after `#,`")});
    }
    case '&': {
      in.read_char();
      return I.make_box(read_required("after `#&`"));
    }
    case '|':
      in.read_char();
      skip_block_comment();
      return kUndefined;  // "nothing": the caller reads on
    case ';':
      in.read_char();
      read_required("after `#;`");
      return kUndefined;
    case '"': {
      // byte string
      in.read_char();
      Value s = read_string_body();
      std::string bytes;
      for (size_t i = 0; i < string_length(s); ++i) bytes += char(string_data(s)[i] & 0xff);
      Value b = I.make_bytes(bytes.size());
      std::memcpy(as_generic(b)->raw(), bytes.data(), bytes.size());
      return b;
    }
    default:
      break;
  }
  std::string tok = read_token();
  if (tok == "t" || tok == "true") return kTrue;
  if (tok == "f" || tok == "false") return kFalse;
  if ((tok == "rx" || tok == "px") && in.peek_char() == '"') {
    in.read_char();
    Value src = read_string_body();
    return I.make_regexp(src, tok == "px");
  }
  if (tok.rfind("rx#", 0) == 0 || tok.rfind("px#", 0) == 0) fail("byte regexps are not supported");
  if (tok == "hash" || tok == "hasheq" || tok == "hasheqv") {
    int32_t o = in.read_char();
    if (o != '(' && o != '[') fail("expected `(` after `#" + tok + "`");
    Value lst = read_list(char32_t(o), line, col);
    return I.make_hash_literal(tok, lst);
  }
  if (!tok.empty() && (tok[0] == 'x' || tok[0] == 'X' || tok[0] == 'o' || tok[0] == 'O' || tok[0] == 'b' ||
                       tok[0] == 'B' || tok[0] == 'e' || tok[0] == 'E' || tok[0] == 'i' || tok[0] == 'I' ||
                       tok[0] == 'd' || tok[0] == 'D')) {
    if (auto n = num::parse(I, "#" + tok, 10)) return *n;
    fail("bad number `#" + tok + "`");
  }
  if (!tok.empty() && tok[0] == '%') return I.intern("#" + tok);
  if (tok == "lang" || (!tok.empty() && tok[0] == '!')) {
    // #lang line or #! line: ignored
    int32_t d;
    while ((d = in.read_char()) >= 0 && d != '\n') {}
    return kUndefined;
  }
  fail("bad syntax `#" + tok + "`");
}

Reader::Tok Reader::read_item(Value* out, char32_t* close) {
  for (;;) {
    if (!skip_atmosphere()) return Tok::Eof;
    uint32_t line = in.line(), col = in.col();
    int32_t c = in.read_char();
    switch (c) {
      case '(':
      case '[':
      case '{':
        *out = read_list(char32_t(c), line, col);
        return Tok::Datum;
      case ')':
      case ']':
      case '}':
        *close = char32_t(c);
        return Tok::Close;
      case '"':
        *out = read_string_body();
        return Tok::Datum;
      case '\'':
        *out = locate(I.list({I.sym.quote, read_required("after `'`")}), line, col);
        return Tok::Datum;
      case '`':
        *out = locate(I.list({I.sym.quasiquote, read_required("after ```")}), line, col);
        return Tok::Datum;
      case ',':
        if (in.peek_char() == '@') {
          in.read_char();
          *out = locate(I.list({I.sym.unquote_splicing, read_required("after `,@`")}), line, col);
        } else {
          *out = locate(I.list({I.sym.unquote, read_required("after `,`")}), line, col);
        }
        return Tok::Datum;
      case '#': {
        Value v = read_hash(line, col);
        if (v.is_undefined()) continue;  // a comment
        *out = v;
        return Tok::Datum;
      }
      default: {
        std::string first;
        utf8_append(first, char32_t(c));
        if (c == '|' || c == '\\') {
          // put back: read_token handles quoting
          std::string tok;
          if (c == '|') {
            tok += '\x01';
            for (;;) {
              int32_t d = in.read_char();
              if (d < 0) fail("end of file in `|` symbol", true);
              if (d == '|') break;
              utf8_append(tok, d);
            }
            tok += '\x01';
          } else {
            int32_t d = in.read_char();
            tok += '\x01';
            utf8_append(tok, d);
            tok += '\x01';
          }
          tok += read_token();
          *out = read_atom(tok);
          return Tok::Datum;
        }
        std::string tok = first + read_token();
        if (tok == ".") return Tok::Dot;
        *out = read_atom(tok);
        return Tok::Datum;
      }
    }
  }
}

Value Reader::read() {
  Value v;
  char32_t close = 0;
  Tok t = read_item(&v, &close);
  switch (t) {
    case Tok::Datum: return v;
    case Tok::Eof: return kEof;
    case Tok::Close: {
      std::string c;
      utf8_append(c, close);
      fail("unexpected `" + c + "`");
    }
    case Tok::Dot: fail("illegal use of `.`");
  }
  return kEof;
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
