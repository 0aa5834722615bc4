// port.cpp — buffered byte and character I/O for file descriptors and strings.
#include "data/port.hpp"

#include "core/interrupts.hpp"

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace ergo {

void utf8_append(std::string& out, char32_t c) {
  if (c < 0x80) {
    out.push_back(char(c));
  } else if (c < 0x800) {
    out.push_back(char(0xc0 | (c >> 6)));
    out.push_back(char(0x80 | (c & 0x3f)));
  } else if (c < 0x10000) {
    out.push_back(char(0xe0 | (c >> 12)));
    out.push_back(char(0x80 | ((c >> 6) & 0x3f)));
    out.push_back(char(0x80 | (c & 0x3f)));
  } else {
    out.push_back(char(0xf0 | (c >> 18)));
    out.push_back(char(0x80 | ((c >> 12) & 0x3f)));
    out.push_back(char(0x80 | ((c >> 6) & 0x3f)));
    out.push_back(char(0x80 | (c & 0x3f)));
  }
}

size_t utf8_decode_one(const char* p, size_t avail, char32_t* cp) {
  auto b = [&](size_t k) { return static_cast<unsigned char>(p[k]); };
  unsigned char c = b(0);
  *cp = 0xfffd;
  if (c < 0x80) {
    *cp = c;
    return 1;
  }
  size_t n;
  char32_t v, min;
  if (c >= 0xc2 && c <= 0xdf) { n = 2; v = c & 0x1f; min = 0x80; }
  else if (c >= 0xe0 && c <= 0xef) { n = 3; v = c & 0x0f; min = 0x800; }
  else if (c >= 0xf0 && c <= 0xf4) { n = 4; v = c & 0x07; min = 0x10000; }
  else return 1;  // a continuation byte, C0, C1 or F5..FF
  if (avail < n) return 1;
  for (size_t k = 1; k < n; ++k) {
    if ((b(k) >> 6) != 2) return 1;
    v = (v << 6) | (b(k) & 0x3f);
  }
  if (v < min || v > 0x10ffff || (v >= 0xd800 && v <= 0xdfff)) return 1;  // overlong, too big, a surrogate
  *cp = v;
  return n;
}

std::u32string utf8_decode(std::string_view s, char32_t replacement, bool* well_formed) {
  std::u32string out;
  out.reserve(s.size());
  if (well_formed) *well_formed = true;
  for (size_t i = 0; i < s.size();) {
    char32_t cp;
    size_t n = utf8_decode_one(s.data() + i, s.size() - i, &cp);
    if (n == 1 && cp == 0xfffd) {
      cp = replacement;
      if (well_formed) *well_formed = false;
    }
    out.push_back(cp);
    i += n;
  }
  return out;
}

std::string utf8_encode(std::u32string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char32_t c : s) utf8_append(out, c);
  return out;
}

// ---------------------------------------------------------------------------
// Port
// ---------------------------------------------------------------------------

std::unique_lock<std::mutex> Port::lock_output() {
  std::unique_lock<std::mutex> lk(out_mutex_, std::try_to_lock);
  if (!lk.owns_lock()) {
    if (blocking_) {
      BlockingRegion br(*blocking_);
      lk.lock();
    } else {
      lk.lock();
    }
  }
  return lk;
}

void Port::write(std::string_view utf8) {
  if (utf8.empty()) return;
  auto hold = lock_output();
  put(utf8);
  bytes_written_ += utf8.size();
  size_t nl = utf8.rfind('\n');
  if (nl == std::string_view::npos) {
    for (unsigned char c : utf8) if ((c & 0xc0) != 0x80) ++column_;
  } else {
    column_ = 0;
    for (unsigned char c : utf8.substr(nl + 1)) if ((c & 0xc0) != 0x80) ++column_;
  }
}

void Port::write_char(char32_t c) {
  std::string s;
  utf8_append(s, c);
  write(s);
}

size_t Port::ensure(size_t n) {
  while (buffered() < n) {
    if (inpos_ > 0) {
      inbuf_.erase(0, inpos_);
      inpos_ = 0;
    }
    if (flush_before_input_) flush_before_input_->flush();
    size_t have = inbuf_.size();
    size_t want = std::max<size_t>(4096, n - have);
    inbuf_.resize(have + want);
    size_t got = get(inbuf_.data() + have, want);
    inbuf_.resize(have + got);
    if (got == 0) break;  // end of file (for now)
  }
  return buffered();
}

void Port::count_byte(unsigned char c) {
  if (c == '\n') {
    ++line_;
    col_ = 0;
  } else if ((c & 0xc0) != 0x80) {
    ++col_;
  }
  if ((c & 0xc0) != 0x80) ++chars_read_;
}

int Port::read_byte() {
  if (buffered() == 0 && ensure(1) == 0) return -1;
  unsigned char c = static_cast<unsigned char>(inbuf_[inpos_++]);
  count_byte(c);
  return c;
}

int Port::peek_byte() {
  if (buffered() == 0 && ensure(1) == 0) return -1;
  return static_cast<unsigned char>(inbuf_[inpos_]);
}

int Port::peek_byte_at(size_t skip) {
  if (buffered() <= skip && ensure(skip + 1) <= skip) return -1;
  return static_cast<unsigned char>(inbuf_[inpos_ + skip]);
}

namespace {
// The length of the UTF-8 sequence a lead byte announces (1 for bytes that
// cannot start one: utf8_decode_one then rejects them).
size_t utf8_announced_length(int c) {
  if (c >= 0xc2 && c <= 0xdf) return 2;
  if (c >= 0xe0 && c <= 0xef) return 3;
  if (c >= 0xf0 && c <= 0xf4) return 4;
  return 1;
}
}  // namespace

// Both decode with utf8_decode_one: a byte that does not start a
// well-formed sequence is one U+FFFD, and decoding resumes at the next byte.
int32_t Port::read_char() {
  int c = peek_byte();
  if (c < 0x80) {
    if (c >= 0) read_byte();
    return c;
  }
  size_t want = utf8_announced_length(c);
  size_t avail = buffered() >= want ? want : ensure(want);
  char32_t cp;
  size_t n = utf8_decode_one(inbuf_.data() + inpos_, std::min(avail, want), &cp);
  for (size_t k = 0; k < n; ++k) read_byte();
  return int32_t(cp);
}

int32_t Port::peek_char() {
  int c = peek_byte();
  if (c < 0x80) return c;
  size_t want = utf8_announced_length(c);
  // The rest of a character is in the buffer or arrives with it.
  size_t avail = buffered() >= want ? want : ensure(want);
  char32_t cp;
  utf8_decode_one(inbuf_.data() + inpos_, std::min(avail, want), &cp);
  return int32_t(cp);
}

bool Port::read_until(char delim, std::string& out) {
  bool any = false;
  for (;;) {
    if (buffered() == 0 && ensure(1) == 0) return any;
    any = true;
    const char* start = inbuf_.data() + inpos_;
    size_t n = buffered();
    const void* hit = std::memchr(start, delim, n);
    size_t take = hit ? size_t(static_cast<const char*>(hit) - start) : n;
    for (size_t k = 0; k < take; ++k) count_byte(static_cast<unsigned char>(start[k]));
    out.append(start, take);
    inpos_ += take;
    if (hit) {
      count_byte(static_cast<unsigned char>(inbuf_[inpos_++]));
      return true;
    }
  }
}

bool Port::char_ready() { return buffered() > 0; }

// ---------------------------------------------------------------------------
// FdPort
// ---------------------------------------------------------------------------

FdPort::FdPort(std::string name, int fd, unsigned direction, bool owns_fd, bool unbuffered)
    : Port(std::move(name), direction), fd_(fd), owns_fd_(owns_fd), unbuffered_(unbuffered) {}

FdPort::~FdPort() {
  blocking_ = nullptr;  // the collector may run this: never release the lock here
  if (!closed_) flush_output();
  if (owns_fd_ && fd_ >= 0) ::close(fd_);
}

void FdPort::put(std::string_view bytes) {
  if (flush_first_) flush_first_->flush();
  outbuf_.append(bytes);
  if (unbuffered_ || outbuf_.size() >= 8192 ||
      (line_buffered_ && std::memchr(bytes.data(), '\n', bytes.size()) != nullptr))
    flush_output();
}

void FdPort::flush_output() {
  size_t off = 0;
  while (off < outbuf_.size()) {
    if (blocking_ && fd_ >= 0) wait_fd(*blocking_, fd_, POLLOUT);
    ssize_t n = ::write(fd_, outbuf_.data() + off, outbuf_.size() - off);
    if (n < 0) {
      if (errno == EINTR) continue;
      break;  // the peer is gone: drop the output
    }
    off += size_t(n);
  }
  outbuf_.clear();
}

void FdPort::close() {
  if (closed_) return;
  flush();
  closed_ = true;
  if (owns_fd_ && fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

size_t FdPort::get(char* buf, size_t n) {
  if (fd_ < 0) return 0;
  for (;;) {
    if (blocking_) wait_fd(*blocking_, fd_, POLLIN);
    ssize_t got = ::read(fd_, buf, n);
    if (got < 0) {
      if (errno == EINTR) continue;
      return 0;
    }
    return size_t(got);
  }
}

bool FdPort::is_terminal() const { return fd_ >= 0 && ::isatty(fd_) == 1; }

bool FdPort::char_ready() {
  if (Port::char_ready()) return true;
  if (fd_ < 0) return true;
  struct pollfd p{fd_, POLLIN, 0};
  return ::poll(&p, 1, 0) > 0;
}

size_t StringInputPort::get(char* buf, size_t n) {
  size_t k = std::min(n, text_.size() - pos_);
  std::memcpy(buf, text_.data() + pos_, k);
  pos_ += k;
  return k;
}

// ---------------------------------------------------------------------------
// Heap objects
// ---------------------------------------------------------------------------

namespace {
void delete_port(void* p) { delete static_cast<Port*>(p); }
}  // namespace

Value make_port_object(Interp& I, Port* port) {
  return I.make_native(port, delete_port, "port", 0, Type::Port);
}

// The file output ports that are open, as a list kept in a hidden global:
// they are flushed when the process exits (see flush_all_output_ports).
// Closing a port takes it off the list.
namespace {
constexpr std::string_view kOpenFilePortsName = "%open-file-output-ports";
}  // namespace

Value open_file_output_ports(Interp& I) {
  Value v = cell_value(I.global_cell(kOpenFilePortsName));
  return is_pair(v) ? v : kNull;
}

void note_open_file_output_port(Interp& I, Value port) {
  Value cell = I.global_cell(kOpenFilePortsName);
  I.set_global(cell, I.heap.cons(port, open_file_output_ports(I)));
}

void note_closed_port(Interp& I, Value port) {
  Value kept = kNull;
  bool found = false;
  RootedValues rest(I.heap);
  for (Value l = open_file_output_ports(I); is_pair(l); l = cdr(l)) {
    if (car(l) == port) found = true;
    else rest.push_back(car(l));
  }
  if (!found) return;
  kept = I.list_from(rest.vec().data(), rest.size());
  I.set_global(I.global_cell(kOpenFilePortsName), kept);
}

Port* port_of(Value v) {
  auto slot = reinterpret_cast<NativeSlot*>(as_generic(v)->raw());
  return static_cast<Port*>(slot->ptr);
}

void flush_all_output_ports(Interp& I) {
  for (Value l = open_file_output_ports(I); is_pair(l); l = cdr(l)) port_of(car(l))->flush();
  if (is_port(I.current_output())) port_of(I.current_output())->flush();
  port_of(I.stdout_port)->flush();
  port_of(I.stderr_port)->flush();
}

}  // namespace ergo
