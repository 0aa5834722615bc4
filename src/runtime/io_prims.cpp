// io_prims.cpp — output (display, write, printf...), input (read, read-line, read-char...) and port procedures.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "print/printer.hpp"
#include "read/reader.hpp"
#include "runtime/format.hpp"
#include "runtime/keyword_args.hpp"
#include "data/numbers.hpp"
#include "data/port.hpp"

namespace ergo {

namespace {

// ---------------------------------------------------------------------------
// Argument helpers
// ---------------------------------------------------------------------------

bool supplied(Value* a, int n, int at) { return n > at && !a[at].is_unsupplied(); }

[[noreturn]] void port_closed(Interp& I, const char* who, Value port, bool input) {
  throw_exn(I, ExnKind::Fail, std::string(who) + (input ? ": input port is closed\n  input port: "
                                                         : ": output port is closed\n  output port: ") +
                                  print_to_string(I, port, PrintStyle::Print));
}

// The output port argument at a[at], or the current output port. `closed_who`
// names the procedure Racket blames when the port is closed (display and
// write report write-string, the procedure they are built on).
Port& out_arg(Interp& I, const char* who, Value* a, int n, int at, const char* closed_who = nullptr) {
  Value p;
  if (supplied(a, n, at)) {
    p = a[at];
    if (!is_output_port(p)) throw_wrong_type(I, who, "output-port?", p);
  } else {
    p = I.current_output();
    if (!is_output_port(p)) throw_wrong_type(I, "current-output-port", "output-port?", p);
  }
  Port* port = port_of(p);
  if (port->closed()) port_closed(I, closed_who ? closed_who : who, p, false);
  return *port;
}

Port& in_arg(Interp& I, const char* who, Value* a, int n, int at, const char* closed_who = nullptr) {
  Value p;
  if (supplied(a, n, at)) {
    p = a[at];
    if (!is_input_port(p)) throw_wrong_type(I, who, "input-port?", p);
  } else {
    p = I.current_input();
    if (!is_input_port(p)) throw_wrong_type(I, "current-input-port", "input-port?", p);
  }
  Port* port = port_of(p);
  if (port->closed()) port_closed(I, closed_who ? closed_who : who, p, true);
  return *port;
}

Value string_arg(Interp& I, const char* who, Value v) {
  if (!is_string(v)) throw_wrong_type(I, who, "string?", v);
  return v;
}

size_t natural_arg(Interp& I, const char* who, Value v) {
  int64_t k;
  if (!num::to_int64(v, &k) || k < 0) throw_wrong_type(I, who, "exact-nonnegative-integer?", v);
  return size_t(k);
}

// ---------------------------------------------------------------------------
// Output
// ---------------------------------------------------------------------------

void print_to(Interp& I, Port& port, Value v, PrintStyle style, const char* tail = nullptr) {
  std::string s;
  print_value(I, s, v, style);
  if (tail) s += tail;
  port.write(s);
}

Value p_display(Interp& I, Value* a, int n) {
  print_to(I, out_arg(I, "display", a, n, 1, "write-string"), a[0], PrintStyle::Display);
  return kVoid;
}
Value p_write(Interp& I, Value* a, int n) {
  print_to(I, out_arg(I, "write", a, n, 1, "write-string"), a[0], PrintStyle::Write);
  return kVoid;
}
// R7RS write-shared: labels for all shared structure, not only cycles.
Value p_write_shared(Interp& I, Value* a, int n) {
  std::string s;
  print_value(I, s, a[0], PrintStyle::Write, true);
  out_arg(I, "write-shared", a, n, 1, "write-string").write(s);
  return kVoid;
}
Value p_print(Interp& I, Value* a, int n) {
  Port& out = out_arg(I, "print", a, n, 1, "write-string");
  if (supplied(a, n, 2)) {
    int64_t depth;
    if (!num::to_int64(a[2], &depth) || depth < 0 || depth > 1)
      throw_wrong_type(I, "print", "(or/c 0 1)", a[2]);
    // quote depth 1: the value is already inside a quote
    if (depth == 1) {
      print_to(I, out, a[0], PrintStyle::Write);
      return kVoid;
    }
  }
  print_to(I, out, a[0], PrintStyle::Print);
  return kVoid;
}
Value p_displayln(Interp& I, Value* a, int n) {
  print_to(I, out_arg(I, "displayln", a, n, 1, "write-string"), a[0], PrintStyle::Display, "\n");
  return kVoid;
}
Value p_writeln(Interp& I, Value* a, int n) {
  print_to(I, out_arg(I, "writeln", a, n, 1, "write-string"), a[0], PrintStyle::Write, "\n");
  return kVoid;
}
Value p_println(Interp& I, Value* a, int n) {
  print_to(I, out_arg(I, "println", a, n, 1, "write-string"), a[0], PrintStyle::Print, "\n");
  return kVoid;
}
Value p_newline(Interp& I, Value* a, int n) {
  out_arg(I, "newline", a, n, 0).write("\n");
  return kVoid;
}

// The [start, end) range of optional arguments a[at], a[at+1] over a
// sequence of length len, checked as Racket does.
void index_range(Interp& I, const char* who, Value* a, int n, int at, size_t len, Value seq, size_t* start,
                 size_t* end) {
  *start = 0;
  *end = len;
  auto tail = [&]() {
    return "\n  valid range: [0, " + std::to_string(len) + "]\n  byte string: " + print_to_string(I, seq, PrintStyle::Print);
  };
  if (supplied(a, n, at)) {
    int64_t s;
    if (!num::to_int64(a[at], &s) || s < 0) throw_wrong_type(I, who, "exact-nonnegative-integer?", a[at]);
    if (size_t(s) > len)
      throw_exn(I, ExnKind::Contract, std::string(who) + ": starting index is out of range\n  starting index: " +
                                          std::to_string(s) + tail());
    *start = size_t(s);
  }
  if (supplied(a, n, at + 1)) {
    int64_t e;
    if (!num::to_int64(a[at + 1], &e) || e < 0) throw_wrong_type(I, who, "exact-nonnegative-integer?", a[at + 1]);
    if (size_t(e) > len)
      throw_exn(I, ExnKind::Contract, std::string(who) + ": ending index is out of range\n  ending index: " +
                                          std::to_string(e) + tail());
    if (size_t(e) < *start)
      throw_exn(I, ExnKind::Contract, std::string(who) + ": ending index is smaller than starting index\n  ending index: " +
                                          std::to_string(e) + "\n  starting index: " + std::to_string(*start) + tail());
    *end = size_t(e);
  }
}

// (write-string str [out start end]) -> number of characters written
Value p_write_string(Interp& I, Value* a, int n) {
  string_arg(I, "write-string", a[0]);
  Port& out = out_arg(I, "write-string", a, n, 1);
  size_t start, end;
  index_range(I, "write-string", a, n, 2, string_length(a[0]), a[0], &start, &end);
  out.write(utf8_encode(std::u32string_view(string_data(a[0]) + start, end - start)));
  return Value::fixnum(int64_t(end - start));
}

Value p_write_char(Interp& I, Value* a, int n) {
  if (!a[0].is_char()) throw_wrong_type(I, "write-char", "char?", a[0]);
  out_arg(I, "write-char", a, n, 1, "write-byte").write_char(a[0].as_char());
  return kVoid;
}

Value p_write_byte(Interp& I, Value* a, int n) {
  int64_t b;
  if (!num::to_int64(a[0], &b) || b < 0 || b > 255) throw_wrong_type(I, "write-byte", "byte?", a[0]);
  char c = char(b);
  out_arg(I, "write-byte", a, n, 1).write(std::string_view(&c, 1));
  return kVoid;
}

Value p_write_bytes(Interp& I, Value* a, int n) {
  if (!is_type(a[0], Type::Bytes)) throw_wrong_type(I, "write-bytes", "bytes?", a[0]);
  Port& out = out_arg(I, "write-bytes", a, n, 1);
  size_t start, end;
  index_range(I, "write-bytes", a, n, 2, as_generic(a[0])->nraw, a[0], &start, &end);
  out.write(std::string_view(reinterpret_cast<const char*>(as_generic(a[0])->raw()) + start, end - start));
  return Value::fixnum(int64_t(end - start));
}

Value p_printf(Interp& I, Value* a, int n) {
  std::string s = format_directives(I, "printf", a[0], a + 1, n - 1);
  out_arg(I, "printf", a, 0, 0, "write-string").write(s);
  return kVoid;
}
Value p_fprintf(Interp& I, Value* a, int n) {
  if (!is_output_port(a[0])) throw_wrong_type(I, "fprintf", "output-port?", a[0]);
  std::string s = format_directives(I, "fprintf", a[1], a + 2, n - 2);
  out_arg(I, "fprintf", a, n, 0, "write-string").write(s);
  return kVoid;
}
Value p_eprintf(Interp& I, Value* a, int n) {
  std::string s = format_directives(I, "eprintf", a[0], a + 1, n - 1);
  Value p = I.current_error();
  if (!is_output_port(p)) throw_wrong_type(I, "current-error-port", "output-port?", p);
  if (port_of(p)->closed()) port_closed(I, "write-string", p, false);
  port_of(p)->write(s);
  return kVoid;
}
Value p_format(Interp& I, Value* a, int n) { return I.make_string(format_directives(I, "format", a[0], a + 1, n - 1)); }

Value p_flush_output(Interp& I, Value* a, int n) {
  out_arg(I, "flush-output", a, n, 0).flush();
  return kVoid;
}

// (%console-output-count): the bytes written so far to the process's
// standard output (whatever current-output-port is), for the online run's
// rest (lib/ergo/online.scm).
Value p_console_output_count(Interp& I, Value*, int) {
  return Value::fixnum(int64_t(port_of(I.stdout_port)->bytes_written()));
}

// ---------------------------------------------------------------------------
// Input
// ---------------------------------------------------------------------------

Value p_read(Interp& I, Value* a, int n) {
  Port& in = in_arg(I, "read", a, n, 0, "read-char-or-special");
  Reader r(I, in, 0);
  return r.read();
}

Value p_read_char(Interp& I, Value* a, int n) {
  int32_t c = in_arg(I, "read-char", a, n, 0).read_char();
  return c < 0 ? kEof : Value::character(uint32_t(c));
}

Value p_peek_char(Interp& I, Value* a, int n) {
  Port& in = in_arg(I, "peek-char", a, n, 0);
  if (!supplied(a, n, 1)) {
    int32_t c = in.peek_char();
    return c < 0 ? kEof : Value::character(uint32_t(c));
  }
  // skip counts bytes; decode the character that starts there
  size_t skip = natural_arg(I, "peek-char", a[1]);
  int b = in.peek_byte_at(skip);
  if (b < 0) return kEof;
  std::string bytes(1, char(b));
  int extra = b < 0x80 ? 0 : (b >> 5) == 6 ? 1 : (b >> 4) == 14 ? 2 : (b >> 3) == 30 ? 3 : 0;
  for (int k = 1; k <= extra; ++k) {
    int d = in.peek_byte_at(skip + size_t(k));
    if (d < 0) break;
    bytes.push_back(char(d));
  }
  std::u32string cs = utf8_decode(bytes);
  return Value::character(cs.empty() ? 0xfffd : uint32_t(cs[0]));
}

Value p_read_byte(Interp& I, Value* a, int n) {
  int b = in_arg(I, "read-byte", a, n, 0).read_byte();
  return b < 0 ? kEof : Value::fixnum(b);
}

Value p_peek_byte(Interp& I, Value* a, int n) {
  Port& in = in_arg(I, "peek-byte", a, n, 0);
  size_t skip = supplied(a, n, 1) ? natural_arg(I, "peek-byte", a[1]) : 0;
  int b = in.peek_byte_at(skip);
  return b < 0 ? kEof : Value::fixnum(b);
}

Value p_char_ready(Interp& I, Value* a, int n) {
  return Value::boolean(in_arg(I, "char-ready?", a, n, 0, "byte-ready?").char_ready());
}
Value p_byte_ready(Interp& I, Value* a, int n) {
  return Value::boolean(in_arg(I, "byte-ready?", a, n, 0).char_ready());
}

enum class LineMode { Linefeed, Return, ReturnLinefeed, Any, AnyOne };

LineMode line_mode_arg(Interp& I, const char* who, Value* a, int n, int at) {
  if (!supplied(a, n, at)) return LineMode::Linefeed;
  Value m = a[at];
  if (m == I.intern("linefeed")) return LineMode::Linefeed;
  if (m == I.intern("return")) return LineMode::Return;
  if (m == I.intern("return-linefeed")) return LineMode::ReturnLinefeed;
  if (m == I.intern("any")) return LineMode::Any;
  if (m == I.intern("any-one")) return LineMode::AnyOne;
  throw_wrong_type(I, who, "(or/c 'linefeed 'return 'return-linefeed 'any 'any-one)", m);
}

// One line without its terminator; false at end of file before any character.
bool read_line(Port& in, LineMode mode, std::u32string& line) {
  if (mode == LineMode::Linefeed) {
    std::string bytes;
    if (!in.read_until('\n', bytes)) return false;
    line = utf8_decode(bytes);
    return true;
  }
  bool any = false;
  for (;;) {
    int32_t c = in.read_char();
    if (c < 0) return any;
    any = true;
    switch (mode) {
      case LineMode::Linefeed:
        if (c == '\n') return true;
        break;
      case LineMode::Return:
        if (c == '\r') return true;
        break;
      case LineMode::ReturnLinefeed:
        if (c == '\r' && in.peek_char() == '\n') {
          in.read_char();
          return true;
        }
        break;
      case LineMode::Any:
        if (c == '\n') return true;
        if (c == '\r') {
          if (in.peek_char() == '\n') in.read_char();
          return true;
        }
        break;
      case LineMode::AnyOne:
        if (c == '\n' || c == '\r') return true;
        break;
    }
    line.push_back(char32_t(c));
  }
}

Value p_read_line(Interp& I, Value* a, int n) {
  Port& in = in_arg(I, "read-line", a, n, 0);
  LineMode mode = line_mode_arg(I, "read-line", a, n, 1);
  std::u32string line;
  if (!read_line(in, mode, line)) return kEof;
  return I.make_string(std::u32string_view(line));
}

Value p_read_bytes_line(Interp& I, Value* a, int n) {
  Port& in = in_arg(I, "read-bytes-line", a, n, 0);
  LineMode mode = line_mode_arg(I, "read-bytes-line", a, n, 1);
  std::u32string line;
  if (!read_line(in, mode, line)) return kEof;
  std::string bytes = utf8_encode(line);
  Value b = I.make_bytes(bytes.size());
  std::memcpy(as_generic(b)->raw(), bytes.data(), bytes.size());
  return b;
}

Value p_read_string(Interp& I, Value* a, int n) {
  size_t amt = natural_arg(I, "read-string", a[0]);
  Port& in = in_arg(I, "read-string", a, n, 1);
  if (amt == 0) return I.make_string(std::u32string_view());
  std::u32string s;
  while (s.size() < amt) {
    int32_t c = in.read_char();
    if (c < 0) break;
    s.push_back(char32_t(c));
  }
  if (s.empty()) return kEof;
  return I.make_string(std::u32string_view(s));
}

Value p_peek_string(Interp& I, Value* a, int n) {
  size_t amt = natural_arg(I, "peek-string", a[0]);
  size_t skip = natural_arg(I, "peek-string", a[1]);
  Port& in = in_arg(I, "peek-string", a, n, 2);
  if (amt == 0) return I.make_string(std::u32string_view());
  // Collect enough bytes for amt characters after skipping skip bytes.
  std::string bytes;
  size_t chars = 0;
  for (size_t k = skip;; ++k) {
    int b = in.peek_byte_at(k);
    if (b < 0) break;
    if ((b & 0xc0) != 0x80) {
      if (chars == amt) break;
      ++chars;
    }
    bytes.push_back(char(b));
  }
  if (bytes.empty()) return kEof;
  return I.make_string(std::u32string_view(utf8_decode(bytes)));
}

Value p_read_bytes(Interp& I, Value* a, int n) {
  size_t amt = natural_arg(I, "read-bytes", a[0]);
  Port& in = in_arg(I, "read-bytes", a, n, 1);
  std::string s;
  while (s.size() < amt) {
    int b = in.read_byte();
    if (b < 0) break;
    s.push_back(char(b));
  }
  if (s.empty() && amt > 0) return kEof;
  Value v = I.make_bytes(s.size());
  std::memcpy(as_generic(v)->raw(), s.data(), s.size());
  return v;
}

Value p_eof_object_p(Interp&, Value* a, int) { return Value::boolean(a[0].is_eof()); }

// (port->string [in] #:close? b) and (port->lines [in] #:line-mode m #:close? b)
Value p_port_to_string(Interp& I, Value* a, int n) {
  KeywordArgs K(I, "port->string", a, n, {"close?"});
  Port& in = in_arg(I, "port->string", a, K.positional(), 0);
  std::u32string s;
  for (int32_t c; (c = in.read_char()) >= 0;) s.push_back(char32_t(c));
  if (K.flag("close?", false)) in.close();
  return I.make_string(std::u32string_view(s));
}

Value p_port_to_lines(Interp& I, Value* a, int n) {
  KeywordArgs K(I, "port->lines", a, n, {"line-mode", "close?"});
  Port& in = in_arg(I, "port->lines", a, K.positional(), 0);
  Value mode_arg = K.get("line-mode");
  LineMode mode = mode_arg.is_unsupplied() ? LineMode::Any : line_mode_arg(I, "port->lines", &mode_arg, 1, 0);
  RootedValues lines(I.heap);
  for (;;) {
    std::u32string line;
    if (!read_line(in, mode, line)) break;
    lines.push_back(I.make_string(std::u32string_view(line)));
  }
  if (K.flag("close?", false)) in.close();
  return I.list_from(lines.vec().data(), lines.size());
}

// ---------------------------------------------------------------------------
// Ports: predicates, string ports, closing
// ---------------------------------------------------------------------------

Value p_port_p(Interp&, Value* a, int) { return Value::boolean(is_port(a[0])); }
Value p_input_port_p(Interp&, Value* a, int) { return Value::boolean(is_input_port(a[0])); }
Value p_output_port_p(Interp&, Value* a, int) { return Value::boolean(is_output_port(a[0])); }
Value p_port_closed_p(Interp& I, Value* a, int) {
  if (!is_port(a[0])) throw_wrong_type(I, "port-closed?", "port?", a[0]);
  return Value::boolean(port_of(a[0])->closed());
}
Value p_string_port_p(Interp& I, Value* a, int) {
  if (!is_port(a[0])) throw_wrong_type(I, "string-port?", "port?", a[0]);
  return Value::boolean(port_of(a[0])->is_string_port());
}
Value p_file_stream_port_p(Interp& I, Value* a, int) {
  if (!is_port(a[0])) throw_wrong_type(I, "file-stream-port?", "port?", a[0]);
  return Value::boolean(port_of(a[0])->is_file_stream());
}
Value p_terminal_port_p(Interp& I, Value* a, int) {
  if (!is_port(a[0])) throw_wrong_type(I, "terminal-port?", "port?", a[0]);
  return Value::boolean(port_of(a[0])->is_terminal());
}

std::string port_name_arg(Interp& I, Value* a, int n, int at) {
  if (!supplied(a, n, at)) return "string";
  Value v = a[at];
  if (is_symbol(v)) return std::string(symbol_name(v));
  if (is_string(v)) return string_utf8(v);
  return print_to_string(I, v, PrintStyle::Display);
}

Value p_open_input_string(Interp& I, Value* a, int n) {
  string_arg(I, "open-input-string", a[0]);
  return make_port_object(I, new StringInputPort(string_utf8(a[0]), port_name_arg(I, a, n, 1)));
}
Value p_open_output_string(Interp& I, Value* a, int n) {
  return make_port_object(I, new StringOutputPort(port_name_arg(I, a, n, 0)));
}

StringOutputPort* string_output_port(Value v) {
  if (!is_output_port(v) || !port_of(v)->is_string_port()) return nullptr;
  return static_cast<StringOutputPort*>(port_of(v));
}

Value p_get_output_string(Interp& I, Value* a, int) {
  StringOutputPort* p = string_output_port(a[0]);
  if (!p) throw_wrong_type(I, "get-output-string", "(and/c output-port? string-port?)", a[0]);
  return I.make_string(p->contents());
}

Value p_open_input_bytes(Interp& I, Value* a, int n) {
  if (!is_type(a[0], Type::Bytes)) throw_wrong_type(I, "open-input-bytes", "bytes?", a[0]);
  std::string text(reinterpret_cast<const char*>(as_generic(a[0])->raw()), as_generic(a[0])->nraw);
  return make_port_object(I, new StringInputPort(std::move(text), port_name_arg(I, a, n, 1)));
}

// (get-output-bytes out [reset?])
Value p_get_output_bytes(Interp& I, Value* a, int n) {
  StringOutputPort* p = string_output_port(a[0]);
  if (!p) throw_wrong_type(I, "get-output-bytes", "(and/c output-port? string-port?)", a[0]);
  const std::string& text = p->contents();
  Value b = I.make_bytes(text.size());
  if (!text.empty()) std::memcpy(as_generic(b)->raw(), text.data(), text.size());
  if (n > 1 && a[1].is_true()) p->reset();
  return b;
}

// Every port counts lines and columns (the reader needs them), so these
// only check their argument.
Value p_port_count_lines(Interp& I, Value* a, int) {
  if (!is_port(a[0])) throw_wrong_type(I, "port-count-lines!", "port?", a[0]);
  return kVoid;
}
Value p_port_counts_lines_p(Interp& I, Value* a, int) {
  if (!is_port(a[0])) throw_wrong_type(I, "port-counts-lines?", "port?", a[0]);
  return kTrue;
}

// (file-stream-buffer-mode port [mode]): 'block, 'line or 'none for output
// file streams (standard output on a terminal starts as 'line); #f for other ports.
Value p_file_stream_buffer_mode(Interp& I, Value* a, int n) {
  if (!is_port(a[0])) throw_wrong_type(I, "file-stream-buffer-mode", "port?", a[0]);
  Port* p = port_of(a[0]);
  if (!p->is_file_stream()) {
    if (n > 1) throw_contract(I, "file-stream-buffer-mode", "cannot set buffer mode on port\n  port: " + print_to_string(I, a[0], PrintStyle::Print));
    return kFalse;
  }
  auto* fd = static_cast<FdPort*>(p);
  if (n == 1) return I.intern(fd->unbuffered() ? "none" : fd->line_buffered() ? "line" : "block");
  Value m = a[1];
  if (m != I.intern("none") && m != I.intern("line") && m != I.intern("block"))
    throw_wrong_type(I, "file-stream-buffer-mode", "(or/c 'none 'line 'block)", m);
  fd->flush();
  fd->set_unbuffered(m == I.intern("none"));
  fd->set_line_buffered(m == I.intern("line"));
  return kVoid;
}

Value p_close_input_port(Interp& I, Value* a, int) {
  if (!is_input_port(a[0])) throw_wrong_type(I, "close-input-port", "input-port?", a[0]);
  port_of(a[0])->close();
  return kVoid;
}
Value p_close_output_port(Interp& I, Value* a, int) {
  if (!is_output_port(a[0])) throw_wrong_type(I, "close-output-port", "output-port?", a[0]);
  port_of(a[0])->close();
  note_closed_port(I, a[0]);
  return kVoid;
}

// ---------------------------------------------------------------------------
// Files
// ---------------------------------------------------------------------------

constexpr std::string_view kCurrentDirectoryName = "%current-directory";

// The directory relative paths are resolved against, with a trailing slash.
std::string current_directory(Interp& I) {
  Value d = cell_value(I.global_cell(kCurrentDirectoryName));
  if (is_string(d)) return string_utf8(d);
  char buf[4096];
  std::string cwd = ::getcwd(buf, sizeof buf) ? buf : "/";
  if (cwd.empty() || cwd.back() != '/') cwd += '/';
  return cwd;
}

std::string path_arg(Interp& I, const char* who, Value v) {
  if (!is_string(v) || string_length(v) == 0) throw_wrong_type(I, who, "path-string?", v);
  std::string p = string_utf8(v);
  if (p.find('\0') != std::string::npos) throw_wrong_type(I, who, "path-string?", v);
  return p;
}

std::string complete_path(Interp& I, const std::string& p) {
  if (!p.empty() && p[0] == '/') return p;
  return current_directory(I) + p;
}

[[noreturn]] void filesystem_error(Interp& I, const std::string& who_and_what, const std::string& path, int err) {
  throw_exn(I, ExnKind::Filesystem, who_and_what + "\n  path: " + path + "\n  system error: " + std::strerror(err) +
                                        "; errno=" + std::to_string(err));
}

void check_mode(Interp& I, const char* who, Value mode) {
  if (mode.is_unsupplied()) return;
  if (mode != I.intern("binary") && mode != I.intern("text")) throw_wrong_type(I, who, "(or/c 'binary 'text)", mode);
}

Value open_input_file(Interp& I, const char* who, Value path_value, Value mode) {
  std::string path = complete_path(I, path_arg(I, who, path_value));
  check_mode(I, who, mode);
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) filesystem_error(I, std::string(who) + ": cannot open input file", path, errno);
  struct stat st;
  if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
    ::close(fd);
    filesystem_error(I, std::string(who) + ": cannot open input file", path, EISDIR);
  }
  auto* port = new FdPort(path, fd, Port::kInput, true);
  port->set_blocking(&I);  // a named pipe may block
  return make_port_object(I, port);
}

Value open_output_file(Interp& I, const char* who, Value path_value, Value exists, Value mode) {
  std::string path = complete_path(I, path_arg(I, who, path_value));
  check_mode(I, who, mode);
  std::string how = exists.is_unsupplied() ? "error" : is_symbol(exists) ? std::string(symbol_name(exists)) : "";
  int flags = O_WRONLY | O_CLOEXEC;
  bool replace = false;
  if (how == "error") flags |= O_CREAT | O_EXCL;
  else if (how == "append") flags |= O_CREAT | O_APPEND;
  else if (how == "update") {}
  else if (how == "can-update") flags |= O_CREAT;
  else if (how == "replace") { flags |= O_CREAT | O_TRUNC; replace = true; }
  else if (how == "truncate") flags |= O_CREAT | O_TRUNC;
  else if (how == "must-truncate") flags |= O_TRUNC;
  else if (how == "truncate/replace") flags |= O_CREAT | O_TRUNC;
  else
    throw_wrong_type(I, who,
                     "(or/c 'error 'append 'update 'can-update 'replace 'truncate 'must-truncate 'truncate/replace)",
                     exists);
  if (replace) ::unlink(path.c_str());
  int fd = ::open(path.c_str(), flags, 0666);
  if (fd < 0) {
    int err = errno;
    if (err == EEXIST && how == "error") throw_exn(I, ExnKind::Filesystem, std::string(who) + ": file exists\n  path: " + path);
    filesystem_error(I, std::string(who) + ": error opening file", path, err);
  }
  Value port = make_port_object(I, new FdPort(path, fd, Port::kOutput, true));
  note_open_file_output_port(I, port);
  return port;
}

Value p_open_input_file(Interp& I, Value* a, int n) {
  KeywordArgs K(I, "open-input-file", a, n, {"mode", "for-module?"});
  if (K.positional() != 1) throw_arity(I, a[-1], a, K.positional());
  return open_input_file(I, "open-input-file", a[0], K.get("mode"));
}

Value p_open_output_file(Interp& I, Value* a, int n) {
  KeywordArgs K(I, "open-output-file", a, n, {"exists", "mode", "permissions", "replace-permissions?"});
  if (K.positional() != 1) throw_arity(I, a[-1], a, K.positional());
  return open_output_file(I, "open-output-file", a[0], K.get("exists"), K.get("mode"));
}

Value p_file_exists_p(Interp& I, Value* a, int) {
  std::string path = complete_path(I, path_arg(I, "file-exists?", a[0]));
  struct stat st;
  return Value::boolean(::stat(path.c_str(), &st) == 0 && !S_ISDIR(st.st_mode));
}

Value p_directory_exists_p(Interp& I, Value* a, int) {
  std::string path = complete_path(I, path_arg(I, "directory-exists?", a[0]));
  struct stat st;
  return Value::boolean(::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode));
}

Value p_delete_file(Interp& I, Value* a, int) {
  std::string path = complete_path(I, path_arg(I, "delete-file", a[0]));
  if (::unlink(path.c_str()) != 0) filesystem_error(I, "delete-file: cannot delete file", path, errno);
  return kVoid;
}

Value p_make_directory(Interp& I, Value* a, int) {
  std::string path = complete_path(I, path_arg(I, "make-directory", a[0]));
  if (::mkdir(path.c_str(), 0777) != 0) {
    int err = errno;
    if (err == EEXIST)
      throw_exn(I, ExnKind::Filesystem, "make-directory: cannot make directory;\n the path already exists\n  path: " + path);
    filesystem_error(I, "make-directory: cannot make directory", path, err);
  }
  return kVoid;
}

Value p_delete_directory(Interp& I, Value* a, int) {
  std::string path = complete_path(I, path_arg(I, "delete-directory", a[0]));
  if (::rmdir(path.c_str()) != 0) filesystem_error(I, "delete-directory: cannot delete directory", path, errno);
  return kVoid;
}

Value p_rename_file(Interp& I, Value* a, int n) {
  std::string from = complete_path(I, path_arg(I, "rename-file-or-directory", a[0]));
  std::string to = complete_path(I, path_arg(I, "rename-file-or-directory", a[1]));
  bool exists_ok = n > 2 && a[2].is_true();
  struct stat st;
  if (!exists_ok && ::stat(to.c_str(), &st) == 0) {
    throw_exn(I, ExnKind::Filesystem, "rename-file-or-directory: cannot rename file or directory\n  source path: " +
                                          from + "\n  dest path: " + to + "\n  system error: File exists; errno=17");
  }
  if (::rename(from.c_str(), to.c_str()) != 0) {
    int err = errno;
    throw_exn(I, ExnKind::Filesystem, "rename-file-or-directory: cannot rename file or directory\n  source path: " +
                                          from + "\n  dest path: " + to + "\n  system error: " + std::strerror(err) +
                                          "; errno=" + std::to_string(err));
  }
  return kVoid;
}

Value p_file_size(Interp& I, Value* a, int) {
  std::string path = complete_path(I, path_arg(I, "file-size", a[0]));
  struct stat st;
  if (::stat(path.c_str(), &st) != 0 || S_ISDIR(st.st_mode))
    filesystem_error(I, "file-size: cannot get size", path, errno ? errno : EISDIR);
  return num::make_integer(I, int64_t(st.st_size));
}

// (current-directory) / (current-directory path): paths are strings here.
Value p_current_directory(Interp& I, Value* a, int n) {
  if (n == 0) return I.make_string(current_directory(I));
  std::string p = complete_path(I, path_arg(I, "current-directory", a[0]));
  if (p.back() != '/') p += '/';
  I.set_global(I.global_cell(kCurrentDirectoryName), I.make_string(p));
  return kVoid;
}

// Paths are represented by strings: these conversions check and pass through.
Value p_path_to_string(Interp& I, Value* a, int) {
  if (!is_string(a[0])) throw_wrong_type(I, "path->string", "path?", a[0]);
  return a[0];
}
Value p_string_to_path(Interp& I, Value* a, int) {
  path_arg(I, "string->path", a[0]);
  return a[0];
}
Value p_path_string_p(Interp&, Value* a, int) {
  if (!is_string(a[0]) || string_length(a[0]) == 0) return kFalse;
  for (size_t i = 0; i < string_length(a[0]); ++i)
    if (string_data(a[0])[i] == 0) return kFalse;
  return kTrue;
}

// (%open-input-file path mode) and (%open-output-file path exists mode):
// the plain versions the Scheme library's call-with-*/with-* procedures use.
Value p_open_input_file_plain(Interp& I, Value* a, int) { return open_input_file(I, "open-input-file", a[0], a[1]); }
Value p_open_output_file_plain(Interp& I, Value* a, int) {
  return open_output_file(I, "open-output-file", a[0], a[1], a[2]);
}

// The guards of current-output-port, current-error-port and
// current-input-port (the Interp's Parameter objects): a new value must be a
// port of the right direction.
Value p_output_port_guard(Interp& I, Value* a, int) {
  if (!is_output_port(a[0])) throw_wrong_type(I, std::string(symbol_name(primitive_data(a, 0))), "output-port?", a[0]);
  return a[0];
}
Value p_input_port_guard(Interp& I, Value* a, int) {
  if (!is_input_port(a[0])) throw_wrong_type(I, "current-input-port", "input-port?", a[0]);
  return a[0];
}

const PrimDef kIoPrims[] = {
    // output
    {"display", p_display, 1, 2},
    {"write", p_write, 1, 2},
    {"write-shared", p_write_shared, 1, 2},
    {"print", p_print, 1, 3},
    {"displayln", p_displayln, 1, 2},
    {"writeln", p_writeln, 1, 2},
    {"println", p_println, 1, 2},
    {"newline", p_newline, 0, 1},
    {"write-string", p_write_string, 1, 4},
    {"write-char", p_write_char, 1, 2},
    {"write-byte", p_write_byte, 1, 2},
    {"write-bytes", p_write_bytes, 1, 4},
    {"printf", p_printf, 1, -1},
    {"fprintf", p_fprintf, 2, -1},
    {"eprintf", p_eprintf, 1, -1},
    {"format", p_format, 1, -1},
    {"flush-output", p_flush_output, 0, 1},
    {"%console-output-count", p_console_output_count, 0, 0},
    // input
    {"read", p_read, 0, 1},
    {"read-char", p_read_char, 0, 1},
    {"peek-char", p_peek_char, 0, 2},
    {"read-byte", p_read_byte, 0, 1},
    {"peek-byte", p_peek_byte, 0, 2},
    {"char-ready?", p_char_ready, 0, 1},
    {"byte-ready?", p_byte_ready, 0, 1},
    {"read-line", p_read_line, 0, 2},
    {"read-bytes-line", p_read_bytes_line, 0, 2},
    {"read-string", p_read_string, 1, 2},
    {"peek-string", p_peek_string, 2, 3},
    {"read-bytes", p_read_bytes, 1, 2},
    {"eof-object?", p_eof_object_p, 1, 1},

    {"port->string", p_port_to_string, 0, 3, kPrimKeywords},
    {"port->lines", p_port_to_lines, 0, 5, kPrimKeywords},
    // ports
    {"port?", p_port_p, 1, 1},
    {"input-port?", p_input_port_p, 1, 1},
    {"output-port?", p_output_port_p, 1, 1},
    {"port-closed?", p_port_closed_p, 1, 1},
    {"string-port?", p_string_port_p, 1, 1},
    {"file-stream-port?", p_file_stream_port_p, 1, 1},
    {"terminal-port?", p_terminal_port_p, 1, 1},
    {"open-input-string", p_open_input_string, 1, 2},
    {"open-output-string", p_open_output_string, 0, 1},
    {"get-output-string", p_get_output_string, 1, 1},
    {"open-input-bytes", p_open_input_bytes, 1, 2},
    {"open-output-bytes", p_open_output_string, 0, 1},
    {"get-output-bytes", p_get_output_bytes, 1, 2},
    {"port-count-lines!", p_port_count_lines, 1, 1},
    {"port-counts-lines?", p_port_counts_lines_p, 1, 1},
    {"file-stream-buffer-mode", p_file_stream_buffer_mode, 1, 2},
    {"close-input-port", p_close_input_port, 1, 1},
    {"close-output-port", p_close_output_port, 1, 1},
    // files
    {"open-input-file", p_open_input_file, 1, 5, kPrimKeywords},
    {"open-output-file", p_open_output_file, 1, 9, kPrimKeywords},
    {"%open-input-file", p_open_input_file_plain, 2, 2},
    {"%open-output-file", p_open_output_file_plain, 3, 3},
    {"file-exists?", p_file_exists_p, 1, 1},
    {"directory-exists?", p_directory_exists_p, 1, 1},
    {"delete-file", p_delete_file, 1, 1},
    {"make-directory", p_make_directory, 1, 2},
    {"delete-directory", p_delete_directory, 1, 1},
    {"rename-file-or-directory", p_rename_file, 2, 3},
    {"file-size", p_file_size, 1, 1},
    {"current-directory", p_current_directory, 0, 1},
    {"path->string", p_path_to_string, 1, 1},
    {"string->path", p_string_to_path, 1, 1},
    {"path-string?", p_path_string_p, 1, 1},
};

}  // namespace

void register_io_primitives(Interp& I) {
  I.define_primitives(kIoPrims);
  // The current ports are parameters with guards.
  struct PortParam {
    const char* name;
    Value param;
    bool input;
  } params[] = {{"current-output-port", I.param_current_output, false},
                {"current-error-port", I.param_current_error, false},
                {"current-input-port", I.param_current_input, true}};
  for (auto& p : params) {
    Value guard = p.input ? I.make_primitive_with_data(p.name, p_input_port_guard, 1, 1, {I.intern(p.name)})
                          : I.make_primitive_with_data(p.name, p_output_port_guard, 1, 1, {I.intern(p.name)});
    I.heap.store(p.param.as_object(), &as_generic(p.param)->vals[1], guard);
    I.define_global(p.name, p.param);
  }
  register_format_primitives(I);
  I.define_global("eof", kEof);
  // Reading the standard input first shows what was written to the standard output.
  port_of(I.stdin_port)->set_flush_before_input(port_of(I.stdout_port));
}

}  // namespace ergo
