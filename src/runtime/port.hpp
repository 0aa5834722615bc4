// port.hpp — input and output ports: file descriptors, strings, (later) sockets.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "core/interp.hpp"

namespace ergo {

// A Port is a C++ object owned by a Port heap object (Type::Port, raw
// NativeSlot); the collector deletes it when the heap object dies. Ports
// hold no Values. Characters are Unicode code points; bytes are UTF-8.
class Port {
 public:
  enum Direction : unsigned { kInput = 1, kOutput = 2 };

  Port(std::string name, unsigned direction) : name_(std::move(name)), direction_(direction) {}
  virtual ~Port() = default;

  const std::string& name() const { return name_; }
  bool is_input() const { return direction_ & kInput; }
  bool is_output() const { return direction_ & kOutput; }
  bool closed() const { return closed_; }
  virtual void close() { if (!closed_) { flush(); closed_ = true; } }

  // --- output ---
  void write(std::string_view utf8);
  void write_char(char32_t c);
  virtual void flush() {}
  // Column of the next character written (for pretty-printing, fresh-line).
  size_t column() const { return column_; }
  // Forget the column (the REPL does after reading input that the terminal echoed).
  void reset_column() { column_ = 0; }

  // --- input ---
  // Next byte, or -1 at end of file. May block.
  int read_byte();
  int peek_byte();
  // Next code point (decoding UTF-8), or -1 at end of file.
  int32_t read_char();
  int32_t peek_char();
  // Is a character available without blocking?
  virtual bool char_ready();
  // Line (1-based) and column (0-based) of the next character to read.
  uint32_t line() const { return line_; }
  uint32_t col() const { return col_; }

 protected:
  // Deliver bytes to the device.
  virtual void put(std::string_view bytes) = 0;
  // Fill buf with up to n bytes; 0 at end of file. May block.
  virtual size_t get(char* buf, size_t n) { (void)buf; (void)n; return 0; }

  std::string name_;
  unsigned direction_;
  bool closed_ = false;
  size_t column_ = 0;

 private:
  bool fill();
  std::string inbuf_;
  size_t inpos_ = 0;
  bool eof_ = false;
  uint32_t line_ = 1;
  uint32_t col_ = 0;
};

// A port on a file descriptor. Output is buffered unless `unbuffered`.
class FdPort : public Port {
 public:
  FdPort(std::string name, int fd, unsigned direction, bool owns_fd, bool unbuffered = false);
  ~FdPort() override;
  void flush() override;
  void close() override;
  bool char_ready() override;
  int fd() const { return fd_; }
  void set_unbuffered(bool u) { unbuffered_ = u; }

 protected:
  void put(std::string_view bytes) override;
  size_t get(char* buf, size_t n) override;

 private:
  int fd_;
  bool owns_fd_;
  bool unbuffered_;
  std::string outbuf_;
};

// An output port collecting a string (open-output-string).
class StringOutputPort : public Port {
 public:
  StringOutputPort() : Port("string", kOutput) {}
  const std::string& contents() const { return out_; }
  void reset() { out_.clear(); column_ = 0; }

 protected:
  void put(std::string_view bytes) override { out_.append(bytes); }

 private:
  std::string out_;
};

// An input port reading a string (open-input-string).
class StringInputPort : public Port {
 public:
  explicit StringInputPort(std::string text, std::string name = "string")
      : Port(std::move(name), kInput), text_(std::move(text)) {}
  bool char_ready() override { return true; }

 protected:
  void put(std::string_view) override {}
  size_t get(char* buf, size_t n) override;

 private:
  std::string text_;
  size_t pos_ = 0;
};

// Heap object <-> Port.
Value make_port_object(Interp& I, Port* port);
inline bool is_port(Value v) { return is_type(v, Type::Port); }
Port* port_of(Value v);  // v must be a port object

void utf8_append(std::string& out, char32_t c);
std::u32string utf8_decode(std::string_view s);
std::string utf8_encode(std::u32string_view s);

void register_port_primitives(Interp& I);

}  // namespace ergo
