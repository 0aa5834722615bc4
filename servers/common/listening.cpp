// listening.cpp — open_acceptor.
#include "listening.hpp"

#include <boost/asio.hpp>

namespace servers {

namespace asio = boost::asio;
using asio::ip::tcp;

std::optional<std::string> open_acceptor(tcp::acceptor& acceptor, const std::string& host,
                                         std::uint16_t port) {
  boost::system::error_code ec;
  asio::ip::address address = asio::ip::make_address(host, ec);
  if (ec) return std::string("not an IP address");
  tcp::endpoint where(address, port);
  acceptor.open(where.protocol(), ec);
  if (!ec) acceptor.set_option(tcp::acceptor::reuse_address(true), ec);
  if (!ec) acceptor.bind(where, ec);
  if (!ec) acceptor.listen(asio::socket_base::max_listen_connections, ec);
  if (!ec) return std::nullopt;
  if (ec == asio::error::address_in_use) return std::string("the port is already taken (is another server running?)");
  return ec.message();
}

}  // namespace servers
