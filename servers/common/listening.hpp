// listening.hpp — opening a TCP acceptor on an address and port, with the failure in words.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>  // before Asio, whose C++20 parts use std::exchange

#include <boost/asio/ip/tcp.hpp>

namespace servers {

// Opens, binds (reusing the address) and listens on host:port. Returns why it
// could not, in words ("not an IP address", "the port is already taken (is
// another server running?)", the system's message), or nothing on success.
std::optional<std::string> open_acceptor(boost::asio::ip::tcp::acceptor& acceptor,
                                         const std::string& host, std::uint16_t port);

}  // namespace servers
