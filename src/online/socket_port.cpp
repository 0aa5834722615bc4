// socket_port.cpp — reading and writing a TCP connection without blocking other threads.
#include "online/socket_port.hpp"

#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/interrupts.hpp"

namespace ergo {

namespace {
[[noreturn]] void stream_error(Interp& I, const char* what, int err) {
  throw_exn(I, ExnKind::Network,
            std::string("error ") + what + " stream port\n  system error: " + std::strerror(err) +
                "; errno=" + std::to_string(err));
}
}  // namespace

SocketPort::SocketPort(Interp& interp, std::string name, int fd, unsigned direction)
    : FdPort(std::move(name), fd, direction, true), I(interp) {
  set_blocking(&interp);
  set_read_depth_limit(interp.limits.peer_read_depth);  // data from a peer is untrusted
}

void SocketPort::close() {
  if (closed_) return;
  if (is_output()) {
    try {
      flush();
    } catch (...) {
      outbuf_.clear();
    }
    if (fd_ >= 0) ::shutdown(fd_, SHUT_WR);
  }
  closed_ = true;
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

void SocketPort::flush_output() {
  size_t off = 0;
  while (off < outbuf_.size()) {
    if (fd_ < 0) break;
    ssize_t n = ::send(fd_, outbuf_.data() + off, outbuf_.size() - off, MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n < 0) {
      int err = errno;
      if (err == EINTR) continue;
      if (err == EAGAIN || err == EWOULDBLOCK) {
        if (!blocking_) {  // a finalizer: no waiting for the peer
          break;
        }
        wait_fd(*blocking_, fd_, POLLOUT);
        continue;
      }
      outbuf_.clear();
      if (!blocking_) return;
      stream_error(I, "writing to", err);
    }
    off += size_t(n);
  }
  outbuf_.clear();
}

size_t SocketPort::get(char* buf, size_t n) {
  if (fd_ < 0) return 0;
  for (;;) {
    wait_fd(I, fd_, POLLIN);
    ssize_t got = ::recv(fd_, buf, n, MSG_DONTWAIT);
    if (got >= 0) return size_t(got);
    int err = errno;
    if (err == EINTR || err == EAGAIN || err == EWOULDBLOCK) continue;
    stream_error(I, "reading from", err);
  }
}

std::pair<Value, Value> make_socket_ports(Interp& I, int fd, const std::string& name) {
  int fd2 = ::dup(fd);
  if (fd2 < 0) {
    int err = errno;
    ::close(fd);
    stream_error(I, "duplicating", err);
  }
  Value in = make_port_object(I, new SocketPort(I, name, fd, Port::kInput));
  RootedValue keep(I.heap, in);
  Value out = make_port_object(I, new SocketPort(I, name, fd2, Port::kOutput));
  return {keep.get(), out};
}

}  // namespace ergo
