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

std::u32string utf8_decode(std::string_view s) {
  std::u32string out;
  out.reserve(s.size());
  for (size_t i = 0; i < s.size();) {
    unsigned char c = static_cast<unsigned char>(s[i]);
    char32_t cp;
    size_t n;
    if (c < 0x80) { cp = c; n = 1; }
    else if ((c >> 5) == 6) { cp = c & 0x1f; n = 2; }
    else if ((c >> 4) == 14) { cp = c & 0x0f; n = 3; }
    else if ((c >> 3) == 30) { cp = c & 0x07; n = 4; }
    else { out.push_back(0xfffd); ++i; continue; }
    if (i + n > s.size()) { out.push_back(0xfffd); break; }
    bool ok = true;
    for (size_t k = 1; k < n; ++k) {
      unsigned char d = static_cast<unsigned char>(s[i + k]);
      if ((d >> 6) != 2) { ok = false; break; }
      cp = (cp << 6) | (d & 0x3f);
    }
    if (!ok) { out.push_back(0xfffd); ++i; continue; }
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
// Number of continuation bytes after a UTF-8 lead byte, or -1 if c cannot
// start a sequence.
int utf8_trailing(int c) {
  if (c < 0x80) return 0;
  if ((c >> 5) == 6) return 1;
  if ((c >> 4) == 14) return 2;
  if ((c >> 3) == 30) return 3;
  return -1;
}
}  // namespace

int32_t Port::read_char() {
  int c = read_byte();
  if (c < 0x80) return c;
  int n = utf8_trailing(c);
  if (n < 0) return 0xfffd;
  int32_t cp = c & (0x3f >> n);
  for (int k = 0; k < n; ++k) {
    int d = peek_byte();
    if (d < 0 || (d >> 6) != 2) return 0xfffd;
    read_byte();
    cp = (cp << 6) | (d & 0x3f);
  }
  return cp;
}

int32_t Port::peek_char() {
  int c = peek_byte();
  if (c < 0x80) return c;
  int n = utf8_trailing(c);
  if (n < 0) return 0xfffd;
  // The rest of a character is in the buffer or arrives with it.
  if (buffered() < size_t(n) + 1 && ensure(size_t(n) + 1) < size_t(n) + 1) return 0xfffd;
  int32_t cp = c & (0x3f >> n);
  for (int k = 1; k <= n; ++k) {
    int d = static_cast<unsigned char>(inbuf_[inpos_ + k]);
    if ((d >> 6) != 2) return 0xfffd;
    cp = (cp << 6) | (d & 0x3f);
  }
  return cp;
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
