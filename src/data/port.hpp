// port.hpp — input and output ports: file descriptors, strings, (later) sockets.
#pragma once

#include <cstdint>
#include <mutex>
#include <string>
#include <string_view>

#include "core/interp.hpp"

namespace ergo {

// A Port is a C++ object owned by a Port heap object (Type::Port, raw
// NativeSlot); the collector deletes it when the heap object dies. Ports
// hold no Values. Characters are Unicode code points; bytes are UTF-8.
//
// Input is buffered: bytes come from the device (get) into an internal
// buffer, and the reading calls take them from there. A read asks the device
// only when the buffer holds nothing unread (or, for peeking, too little),
// and a device returns what it has without waiting for more (a pipe that is
// held open is never read past the data a caller needs). End of file is not
// sticky: after a read returns eof, the next read asks the device again
// (terminals, sockets).
//
// Output is serialized per port (a mutex around writing and flushing), so
// several threads may write to one port; input is not synchronized: one
// thread at a time reads a given port.
//
// A port on a device that can block (a terminal, a pipe, a socket) knows its
// Interp (set_blocking): a read or write that would block releases the
// interpreter lock while it waits (online/interrupts.hpp, wait_fd), so other
// Scheme threads run, and the wait ends early on kill-thread or a break. A
// thread never waits for a port's output mutex while it holds the lock.
class Port {
 public:
  enum Direction : unsigned { kInput = 1, kOutput = 2 };

  Port(std::string name, unsigned direction) : name_(std::move(name)), direction_(direction) {}
  virtual ~Port() = default;
  Port(const Port&) = delete;
  Port& operator=(const Port&) = delete;

  const std::string& name() const { return name_; }
  bool is_input() const { return direction_ & kInput; }
  bool is_output() const { return direction_ & kOutput; }
  bool closed() const { return closed_; }
  virtual void close() { if (!closed_) { flush(); closed_ = true; } }
  // Ports on files (open-input-file, open-output-file, the standard ports).
  virtual bool is_file_stream() const { return false; }
  // Ports on strings (open-input-string, open-output-string).
  virtual bool is_string_port() const { return false; }
  virtual bool is_terminal() const { return false; }

  // --- output ---
  void write(std::string_view utf8);
  void write_char(char32_t c);
  void flush() {
    auto hold = lock_output();
    flush_output();
  }
  // Column of the next character written (for pretty-printing, fresh-line).
  size_t column() const { return column_; }
  // Bytes written to this port so far (buffered or delivered).
  uint64_t bytes_written() const { return bytes_written_; }
  // Forget the column (the REPL does after reading input that the terminal echoed).
  void reset_column() { column_ = 0; }

  // --- input ---
  // Next byte, or -1 at end of file. May block.
  int read_byte();
  int peek_byte();
  // The byte `skip` bytes after the next one, or -1 when the input ends first.
  int peek_byte_at(size_t skip);
  // Next code point (decoding UTF-8; a malformed sequence gives U+FFFD), or
  // -1 at end of file.
  int32_t read_char();
  int32_t peek_char();
  // Bytes up to and including the next `delim` (the delimiter is consumed,
  // not stored), or to the end of input; false when the input had already
  // ended. Faster than reading character by character.
  bool read_until(char delim, std::string& out);
  // Is a character available without blocking?
  virtual bool char_ready();
  // Line (1-based) and column (0-based) of the next character to read.
  uint32_t line() const { return line_; }
  uint32_t col() const { return col_; }
  // Number of characters read so far.
  uint64_t chars_read() const { return chars_read_; }

  // Before this port asks its device for input it flushes `out` (the
  // standard input flushes the standard output, so prompts appear before
  // the program waits for an answer). `out` must outlive this port.
  void set_flush_before_input(Port* out) { flush_before_input_ = out; }

  // Blocking device I/O releases I's lock (see above); null: never released.
  void set_blocking(Interp* I) { blocking_ = I; }

  // The deepest nesting `read` accepts from this port; 0 means the Interp's
  // limits.read_depth. Ports on TCP peers set Interp::limits.peer_read_depth.
  size_t read_depth_limit() const { return read_depth_limit_; }
  void set_read_depth_limit(size_t depth) { read_depth_limit_ = depth; }

 protected:
  // The output mutex, taken without holding the interpreter lock while
  // another thread has it (that thread may be waiting for the device).
  std::unique_lock<std::mutex> lock_output();
  Interp* blocking_ = nullptr;
  // Deliver bytes to the device (called with the output lock held).
  virtual void put(std::string_view bytes) = 0;
  // Push buffered output to the device (called with the output lock held).
  virtual void flush_output() {}
  // Fill buf with up to n bytes; 0 at end of file. May block.
  virtual size_t get(char* buf, size_t n) { (void)buf; (void)n; return 0; }

  std::string name_;
  unsigned direction_;
  bool closed_ = false;
  size_t column_ = 0;
  uint64_t bytes_written_ = 0;
  size_t read_depth_limit_ = 0;
  std::mutex out_mutex_;

 private:
  // Make at least n unread bytes available unless the device reaches end
  // of file first; the number of unread bytes available afterwards.
  size_t ensure(size_t n);
  size_t buffered() const { return inbuf_.size() - inpos_; }
  void count_byte(unsigned char c);

  std::string inbuf_;
  size_t inpos_ = 0;
  uint32_t line_ = 1;
  uint32_t col_ = 0;
  uint64_t chars_read_ = 0;
  Port* flush_before_input_ = nullptr;
};

// A port on a file descriptor. Output is buffered unless `unbuffered`.
// Invariant: fd_ is -1 once the port is closed (when it owns the descriptor).
class FdPort : public Port {
 public:
  FdPort(std::string name, int fd, unsigned direction, bool owns_fd, bool unbuffered = false);
  ~FdPort() override;
  void close() override;
  bool char_ready() override;
  bool is_file_stream() const override { return true; }
  bool is_terminal() const override;
  int fd() const { return fd_; }
  void set_unbuffered(bool u) { unbuffered_ = u; line_buffered_ = false; }
  bool unbuffered() const { return unbuffered_; }
  // Line buffering (Racket's 'line): output is written at each newline, as
  // Racket does for standard output on a terminal.
  void set_line_buffered(bool l) { line_buffered_ = l; unbuffered_ = unbuffered_ && !l; }
  bool line_buffered() const { return line_buffered_; }
  // Before anything is written here, flush `first` (standard error flushes
  // standard output, as in Racket, so that what both print keeps its order).
  void set_flush_first(Port* first) { flush_first_ = first; }

 protected:
  void put(std::string_view bytes) override;
  void flush_output() override;
  size_t get(char* buf, size_t n) override;

  int fd_;
  bool owns_fd_;
  bool unbuffered_;
  bool line_buffered_ = false;
  Port* flush_first_ = nullptr;  // outlives this port (the Interp's standard ports)
  std::string outbuf_;
};

// An output port collecting a string (open-output-string).
class StringOutputPort : public Port {
 public:
  explicit StringOutputPort(std::string name = "string") : Port(std::move(name), kOutput) {}
  const std::string& contents() const { return out_; }
  void reset() { out_.clear(); column_ = 0; }
  bool is_string_port() const override { return true; }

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
  bool is_string_port() const override { return true; }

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
inline bool is_input_port(Value v) { return is_port(v) && port_of(v)->is_input(); }
inline bool is_output_port(Value v) { return is_port(v) && port_of(v)->is_output(); }

void utf8_append(std::string& out, char32_t c);
// Strict UTF-8, as Racket decodes: overlong forms, encoded surrogates, code
// points over 10FFFF and stray bytes are not characters. utf8_decode_one
// reads one sequence from p[0..avail) into *cp and returns its length; at a
// byte that does not start a well-formed sequence it returns 1 with U+FFFD.
// utf8_decode turns each such byte into `replacement` and clears
// *well_formed if given.
size_t utf8_decode_one(const char* p, size_t avail, char32_t* cp);
std::u32string utf8_decode(std::string_view s, char32_t replacement = 0xfffd, bool* well_formed = nullptr);
std::string utf8_encode(std::u32string_view s);

// File output ports that are still open are flushed when the process exits,
// as Racket's plumber does: opening one adds it to a list of the Interp,
// closing it removes it.
void note_open_file_output_port(Interp& I, Value port);
void note_closed_port(Interp& I, Value port);
Value open_file_output_ports(Interp& I);  // a list of ports
// Flush the standard output and error ports, the current output port and
// every file output port still open, as the process does when it exits.
void flush_all_output_ports(Interp& I);

void register_port_primitives(Interp& I);

}  // namespace ergo
