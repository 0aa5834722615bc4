// roundtrip.cpp — servers-roundtrip: times action/answer round trips to a server on loopback.
//
//   servers-roundtrip PORT [N [ACTION]]
//
// Connects to 127.0.0.1:PORT, then N times (default 1000) sends ACTION (default
// sonar-request!) as one line and waits for one line of answer; prints the
// median, 99th percentile and maximum of the round trips in microseconds.
// A measurement tool, not a test.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <utility>  // before Asio, whose C++20 parts use std::exchange
#include <vector>

#include <boost/asio.hpp>
#include <fmt/format.h>

#include "options.hpp"

int main(int argc, char** argv) {
  using namespace servers;
  namespace asio = boost::asio;
  using asio::ip::tcp;
  if (argc < 2 || argc > 4) {
    fmt::print(stderr, "usage: servers-roundtrip PORT [N [ACTION]]\n");
    return 2;
  }
  Result<std::uint16_t> port = parse_port(argv[1], "PORT");
  Result<long long> n = parse_integer(argc > 2 ? argv[2] : "1000", "N", 1, 100000000);
  if (!port || !n) {
    fmt::print(stderr, "servers-roundtrip: {}\n", !port ? port.error() : n.error());
    return 2;
  }
  const std::string line = std::string(argc > 3 ? argv[3] : "sonar-request!") + "\n";
  try {
    asio::io_context io;
    tcp::socket socket(io);
    socket.connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), *port));
    socket.set_option(tcp::no_delay(true));
    asio::streambuf answers;
    std::vector<double> micros;
    micros.reserve(static_cast<size_t>(*n));
    for (long long i = 0; i < *n; ++i) {
      auto t0 = std::chrono::steady_clock::now();
      asio::write(socket, asio::buffer(line));
      std::size_t got = asio::read_until(socket, answers, '\n');
      auto t1 = std::chrono::steady_clock::now();
      answers.consume(got);
      micros.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
    std::sort(micros.begin(), micros.end());
    fmt::print("{} round trips of {}: median {:.0f} us, 99th percentile {:.0f} us, max {:.0f} us\n",
               micros.size(), line.substr(0, line.size() - 1), micros[(micros.size() - 1) / 2],
               micros[micros.size() * 99 / 100 - (micros.size() >= 100 ? 1 : 0)], micros.back());
  } catch (const boost::system::system_error& e) {
    fmt::print(stderr, "servers-roundtrip: {}\n", e.code().message());
    return 1;
  }
  return 0;
}
