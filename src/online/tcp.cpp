// tcp.cpp — TCP listeners and connections on Boost.Asio; waits release the interpreter lock.
#include "online/tcp.hpp"

#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <utility>

#include <boost/asio.hpp>
#include <cerrno>
#include <cstring>

#include "core/interrupts.hpp"
#include "online/socket_port.hpp"
#include "print/printer.hpp"
#include "runtime/format.hpp"
#include "data/numbers.hpp"

namespace ergo {

namespace asio = boost::asio;
using asio::ip::tcp;

namespace {

// The Asio context of an Interp's sockets. Operations are synchronous: a
// wait for a connection or for data polls the descriptor without the lock
// (wait_fd), then the Asio call completes at once.
struct TcpState : Interp::Extension {
  asio::io_context io;
};

TcpState& tcp_state(Interp& I) {
  for (auto& e : I.extensions)
    if (auto* t = dynamic_cast<TcpState*>(e.get())) return *t;
  auto t = std::make_unique<TcpState>();
  TcpState* p = t.get();
  I.extensions.push_back(std::move(t));
  return *p;
}

// A listener object (Type::Native, kind kListenerKind) owns a Listener.
// Invariant: closed <=> the acceptor is closed.
constexpr const char* kListenerKind = "tcp-listener";
struct Listener {
  explicit Listener(asio::io_context& io) : acceptor(io) {}
  tcp::acceptor acceptor;
  bool closed = false;
};

void delete_listener(void* p) { delete static_cast<Listener*>(p); }

bool is_listener(Value v) {
  if (!is_type(v, Type::Native)) return false;
  return reinterpret_cast<NativeSlot*>(as_generic(v)->raw())->kind == kListenerKind;
}

Listener* listener_of(Interp& I, const char* who, Value v) {
  if (!is_listener(v)) throw_wrong_type(I, who, "tcp-listener?", v);
  auto* l = static_cast<Listener*>(reinterpret_cast<NativeSlot*>(as_generic(v)->raw())->ptr);
  if (l->closed)
    throw_exn(I, ExnKind::Fail, std::string(who) + ": listener is closed\n  listener: " +
                                    print_to_string(I, v, PrintStyle::Print));
  return l;
}

std::string system_error(int err) { return std::string(std::strerror(err)) + "; errno=" + std::to_string(err); }

[[noreturn]] void network_error(Interp& I, const std::string& who, const std::string& what, const std::string* host,
                                int port, const std::string& system) {
  std::string msg = who + ": " + what;
  if (host) msg += "\n  hostname: " + *host;
  msg += "\n  port number: " + std::to_string(port);
  msg += "\n  system error: " + system;
  throw_exn(I, ExnKind::Network, msg);
}

int64_t port_number_arg(Interp& I, const char* who, Value v, bool allow_zero) {
  int64_t lo = allow_zero ? 0 : 1;
  if (!v.is_fixnum() || v.as_fixnum() < lo || v.as_fixnum() > 65535)
    throw_wrong_type(I, who, allow_zero ? "listen-port-number?" : "port-number?", v);
  return v.as_fixnum();
}

std::string string_arg(Interp& I, const char* who, Value v, const char* expected) {
  if (!is_string(v)) throw_wrong_type(I, who, expected, v);
  return string_utf8(v);
}

// Resolve host (null: any address) without the lock. Returns the endpoints
// or throws Racket's "host not found".
std::vector<tcp::endpoint> resolve(Interp& I, const char* who, const std::string* host, int port, bool passive) {
  struct addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = passive ? AI_PASSIVE : 0;
  struct addrinfo* res = nullptr;
  int rc;
  {
    BlockingRegion br(I);
    rc = ::getaddrinfo(host ? host->c_str() : nullptr, std::to_string(port).c_str(), &hints, &res);
  }
  if (rc != 0)
    network_error(I, who, "host not found", host, port,
                  std::string(::gai_strerror(rc)) + "; gai_err=" + std::to_string(rc));
  std::vector<tcp::endpoint> eps;
  for (auto* ai = res; ai; ai = ai->ai_next) {
    if (ai->ai_family == AF_INET) {
      auto* sa = reinterpret_cast<sockaddr_in*>(ai->ai_addr);
      asio::ip::address_v4::bytes_type b;
      std::memcpy(b.data(), &sa->sin_addr, 4);
      eps.emplace_back(asio::ip::address_v4(b), uint16_t(port));
    } else if (ai->ai_family == AF_INET6) {
      auto* sa = reinterpret_cast<sockaddr_in6*>(ai->ai_addr);
      asio::ip::address_v6::bytes_type b;
      std::memcpy(b.data(), &sa->sin6_addr, 16);
      eps.emplace_back(asio::ip::address_v6(b, sa->sin6_scope_id), uint16_t(port));
    }
  }
  ::freeaddrinfo(res);
  // IPv4 first: "localhost" means 127.0.0.1 to the peers of the book
  std::stable_partition(eps.begin(), eps.end(), [](const tcp::endpoint& e) { return e.address().is_v4(); });
  return eps;
}

// (tcp-listen port [max-allow-wait reuse? hostname])
Value p_tcp_listen(Interp& I, Value* a, int n) {
  const char* who = "tcp-listen";
  int port = int(port_number_arg(I, who, a[0], true));
  int backlog = 4;
  if (n > 1) {
    if (!a[1].is_fixnum() || a[1].as_fixnum() < 0) throw_wrong_type(I, who, "exact-nonnegative-integer?", a[1]);
    backlog = int(std::min<int64_t>(a[1].as_fixnum(), 4096));
  }
  bool reuse = n > 2 && a[2].is_true();
  std::string host;
  bool has_host = n > 3 && !a[3].is_false();
  if (has_host) host = string_arg(I, who, a[3], "(or/c string? #f)");
  std::vector<tcp::endpoint> eps;
  if (has_host) {
    eps = resolve(I, who, &host, port, true);
  } else {
    eps.emplace_back(asio::ip::address_v6::any(), uint16_t(port));
    eps.emplace_back(asio::ip::address_v4::any(), uint16_t(port));
  }
  auto l = std::make_unique<Listener>(tcp_state(I).io);
  boost::system::error_code ec;
  for (auto& ep : eps) {
    ec.clear();
    l->acceptor.open(ep.protocol(), ec);
    if (ec) continue;
    if (ep.address().is_v6() && !has_host) l->acceptor.set_option(asio::ip::v6_only(false), ec);
    if (reuse) l->acceptor.set_option(tcp::acceptor::reuse_address(true), ec);
    ec.clear();
    l->acceptor.bind(ep, ec);
    if (!ec) l->acceptor.listen(backlog, ec);
    if (!ec) break;
    boost::system::error_code ignore;
    l->acceptor.close(ignore);
  }
  if (ec || !l->acceptor.is_open())
    network_error(I, who, "listen failed", has_host ? &host : nullptr, port, system_error(ec ? ec.value() : EADDRNOTAVAIL));
  int fd = l->acceptor.native_handle();
  ::fcntl(fd, F_SETFD, FD_CLOEXEC);
  return I.make_native(l.release(), delete_listener, kListenerKind, 0, Type::Native);
}

// (tcp-accept listener) -> (values in out)
Value p_tcp_accept(Interp& I, Value* a, int) {
  const char* who = "tcp-accept";
  for (;;) {
    Listener* l = listener_of(I, who, a[0]);
    wait_fd(I, l->acceptor.native_handle(), POLLIN);
    l = listener_of(I, who, a[0]);  // another thread may have closed it meanwhile
    int fd = ::accept4(l->acceptor.native_handle(), nullptr, nullptr, SOCK_CLOEXEC);
    if (fd < 0) {
      int err = errno;
      if (err == EINTR || err == EAGAIN || err == EWOULDBLOCK || err == ECONNABORTED) continue;
      throw_exn(I, ExnKind::Network, std::string(who) + ": accept from listener failed\n  system error: " + system_error(err));
    }
    auto ports = make_socket_ports(I, fd, "tcp-accepted");
    Value vs[2] = {ports.first, ports.second};
    return I.make_values(vs, 2);
  }
}

// (tcp-connect hostname port) -> (values in out)
Value p_tcp_connect(Interp& I, Value* a, int n) {
  const char* who = "tcp-connect";
  std::string host = string_arg(I, who, a[0], "string?");
  int port = int(port_number_arg(I, who, a[1], false));
  auto eps = resolve(I, who, &host, port, false);
  int last_err = ECONNREFUSED;
  for (auto& ep : eps) {
    tcp::socket sock(tcp_state(I).io);
    boost::system::error_code ec;
    sock.open(ep.protocol(), ec);
    if (ec) {
      last_err = ec.value();
      continue;
    }
    sock.non_blocking(true, ec);
    sock.connect(ep, ec);
    if (ec == asio::error::in_progress || ec == asio::error::would_block) {
      wait_fd(I, sock.native_handle(), POLLOUT);
      int err = 0;
      socklen_t len = sizeof err;
      ::getsockopt(sock.native_handle(), SOL_SOCKET, SO_ERROR, &err, &len);
      if (err == 0) ec.clear();
      else ec.assign(err, boost::system::system_category());
    }
    if (ec) {
      last_err = ec.value();
      continue;
    }
    sock.set_option(tcp::no_delay(true), ec);
    int fd = sock.release();
    ::fcntl(fd, F_SETFD, FD_CLOEXEC);
    auto ports = make_socket_ports(I, fd, host);
    Value vs[2] = {ports.first, ports.second};
    return I.make_values(vs, 2);
  }
  (void)n;
  network_error(I, who, "connection failed", &host, port, system_error(last_err));
}

Value p_tcp_close(Interp& I, Value* a, int) {
  Listener* l = listener_of(I, "tcp-close", a[0]);
  boost::system::error_code ec;
  l->acceptor.close(ec);
  l->closed = true;
  return kVoid;
}

Value p_tcp_listener_p(Interp&, Value* a, int) { return Value::boolean(is_listener(a[0])); }

Value p_tcp_accept_ready_p(Interp& I, Value* a, int) {
  Listener* l = listener_of(I, "tcp-accept-ready?", a[0]);
  struct pollfd p{l->acceptor.native_handle(), POLLIN, 0};
  return Value::boolean(::poll(&p, 1, 0) > 0);
}

bool is_socket_port(Value v) { return is_port(v) && dynamic_cast<SocketPort*>(port_of(v)) != nullptr; }

Value p_tcp_port_p(Interp&, Value* a, int) { return Value::boolean(is_socket_port(a[0])); }

// (tcp-addresses port-or-listener [port-numbers?])
Value p_tcp_addresses(Interp& I, Value* a, int n) {
  const char* who = "tcp-addresses";
  bool numbers = n > 1 && a[1].is_true();
  int fd;
  if (is_listener(a[0])) {
    fd = listener_of(I, who, a[0])->acceptor.native_handle();
  } else if (is_socket_port(a[0])) {
    fd = static_cast<SocketPort*>(port_of(a[0]))->fd();
    if (fd < 0) throw_exn(I, ExnKind::Fail, std::string(who) + ": port is closed");
  } else {
    throw_wrong_type(I, who, "(or/c tcp-port? tcp-listener?)", a[0]);
  }
  auto describe = [&](bool peer, std::string* addr, int* port) {
    sockaddr_storage ss{};
    socklen_t len = sizeof ss;
    int rc = peer ? ::getpeername(fd, reinterpret_cast<sockaddr*>(&ss), &len)
                  : ::getsockname(fd, reinterpret_cast<sockaddr*>(&ss), &len);
    char buf[NI_MAXHOST] = "0.0.0.0";
    char serv[NI_MAXSERV] = "0";
    if (rc == 0) ::getnameinfo(reinterpret_cast<sockaddr*>(&ss), len, buf, sizeof buf, serv, sizeof serv, NI_NUMERICHOST | NI_NUMERICSERV);
    *addr = buf;
    *port = std::atoi(serv);
  };
  std::string la, pa;
  int lp, pp;
  describe(false, &la, &lp);
  if (is_listener(a[0])) {
    pa = "0.0.0.0";
    pp = 0;
  } else {
    describe(true, &pa, &pp);
  }
  if (!numbers) {
    Value vs[2] = {I.make_string(la), I.make_string(pa)};
    return I.make_values(vs, 2);
  }
  Value vs[4] = {I.make_string(la), Value::fixnum(lp), I.make_string(pa), Value::fixnum(pp)};
  return I.make_values(vs, 4);
}

Value p_tcp_abandon_port(Interp& I, Value* a, int) {
  if (!is_socket_port(a[0])) throw_wrong_type(I, "tcp-abandon-port", "tcp-port?", a[0]);
  port_of(a[0])->close();
  return kVoid;
}

const PrimDef kTcpPrims[] = {
    {"tcp-listen", p_tcp_listen, 1, 4},
    {"tcp-accept", p_tcp_accept, 1, 1},
    {"tcp-connect", p_tcp_connect, 2, 4},
    {"tcp-close", p_tcp_close, 1, 1},
    {"tcp-listener?", p_tcp_listener_p, 1, 1},
    {"tcp-accept-ready?", p_tcp_accept_ready_p, 1, 1},
    {"tcp-port?", p_tcp_port_p, 1, 1},
    {"tcp-addresses", p_tcp_addresses, 1, 2},
    {"tcp-abandon-port", p_tcp_abandon_port, 1, 1},
};

}  // namespace

void register_tcp_primitives(Interp& I) { I.define_primitives(kTcpPrims); }

}  // namespace ergo
