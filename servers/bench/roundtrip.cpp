// roundtrip.cpp — servers-roundtrip: times action/answer round trips to a server on loopback.
//
//   servers-roundtrip [--clients K] [--greeting] PORT [N [ACTION]]
//
// Connects K clients (default 1) to 127.0.0.1:PORT, each on its own thread;
// with --greeting, each first reads the line the server sends on connection
// (the Squirrel World's squirrel name). Then every client, N times (default
// 1000), sends ACTION (default sonar-request!) as one line and waits for one
// line of answer. Prints the median, 99th percentile and maximum round trip
// in microseconds, over all clients, and the actions per second they made
// together. A measurement tool, not a test.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>
#include <string>
#include <thread>
#include <utility>  // before Asio, whose C++20 parts use std::exchange
#include <vector>

#include <boost/asio.hpp>
#include <fmt/format.h>

#include "options.hpp"

namespace {

namespace asio = boost::asio;
using asio::ip::tcp;

struct ClientRun {
  std::vector<double> micros;
  std::string error;
};

void run_client(std::uint16_t port, long long n, const std::string& line, bool greeting, ClientRun& out) {
  try {
    asio::io_context io;
    tcp::socket socket(io);
    socket.connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), port));
    socket.set_option(tcp::no_delay(true));
    asio::streambuf answers;
    if (greeting) answers.consume(asio::read_until(socket, answers, '\n'));
    out.micros.reserve(static_cast<size_t>(n));
    for (long long i = 0; i < n; ++i) {
      auto t0 = std::chrono::steady_clock::now();
      asio::write(socket, asio::buffer(line));
      std::size_t got = asio::read_until(socket, answers, '\n');
      auto t1 = std::chrono::steady_clock::now();
      answers.consume(got);
      out.micros.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
  } catch (const boost::system::system_error& e) {
    out.error = e.code().message();
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace servers;
  OptionSpec spec("servers-roundtrip",
                  "Times round trips of one action and its answer to a server on 127.0.0.1.");
  spec.positional("PORT [N [ACTION]]", 1, 3, "the port, the round trips per client, the action")
      .value("--clients", "K", "how many clients at once (default 1)")
      .flag("--greeting", "read the line each client is sent on connection first");
  ParsedOptions o;
  if (std::optional<int> status = read_command_line(spec, argc, argv, o)) return *status;
  Result<std::uint16_t> port = parse_port(o.positionals[0], "PORT");
  Result<long long> n = parse_integer(o.positionals.size() > 1 ? o.positionals[1] : "1000", "N", 1, 100000000);
  Result<long long> clients = parse_integer(o.get("--clients", "1"), "--clients", 1, 64);
  if (!port) return usage_error(spec, port.error());
  if (!n) return usage_error(spec, n.error());
  if (!clients) return usage_error(spec, clients.error());
  const std::string action = o.positionals.size() > 2 ? o.positionals[2] : "sonar-request!";
  const std::string line = action + "\n";

  std::vector<ClientRun> runs(static_cast<size_t>(*clients));
  std::vector<std::thread> threads;
  auto t0 = std::chrono::steady_clock::now();
  for (ClientRun& run : runs)
    threads.emplace_back(run_client, *port, *n, std::cref(line), o.has("--greeting"), std::ref(run));
  for (std::thread& t : threads) t.join();
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::vector<double> micros;
  for (const ClientRun& run : runs) {
    if (!run.error.empty()) {
      fmt::print(stderr, "servers-roundtrip: {}\n", run.error);
      return 1;
    }
    micros.insert(micros.end(), run.micros.begin(), run.micros.end());
  }
  std::sort(micros.begin(), micros.end());
  fmt::print("{} round trips of {} by {} client{}: median {:.0f} us, 99th percentile {:.0f} us, "
             "max {:.0f} us; {:.0f} actions/s\n",
             micros.size(), action, *clients, *clients == 1 ? "" : "s", micros[(micros.size() - 1) / 2],
             micros[micros.size() * 99 / 100 - (micros.size() >= 100 ? 1 : 0)], micros.back(),
             static_cast<double>(micros.size()) / seconds);
  return 0;
}
