// main.cpp — generic-action-server: logs the actions a client sends and acknowledges each.
//
// The simplest robot manager, and the skeleton the others share: it listens on
// a port, accepts a client, and for every action it reads (as data, one per
// line) it logs it on stderr, optionally prints it on stdout, waits the time
// the action takes, and answers with a fixed reply (ok by default), as the
// action server of Figure 6.6 of the book expects.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "action_server.hpp"
#include "datum_reader.hpp"
#include "options.hpp"

using namespace servers;

namespace {

class AckHandler : public ActionHandler {
 public:
  std::string reply = "ok";
  bool send_reply = true;
  bool print = false;
  std::chrono::milliseconds delay{0};
  int actions = 0;

  void initialize(const SessionInfo& s) override {
    actions = 0;
    log->info("client {}: session started", s.number);
  }

  Response service(const Action& a, const SessionInfo& s) override {
    ++actions;
    std::string text = abbreviate(a.text(), 200);
    if (print) {
      std::fputs((a.text() + "\n").c_str(), stdout);
      std::fflush(stdout);
    }
    Response r;
    r.delay = delay;
    if (send_reply) {
      r.replies.push_back(reply);
      log->info("client {}: {} -> {}", s.number, text, reply);
    } else {
      log->info("client {}: {}", s.number, text);
    }
    return r;
  }

  Response malformed(std::string_view why, const SessionInfo& s) override {
    log->warn("client {}: malformed line: {}", s.number, why);
    Response r;
    if (send_reply) r.replies.push_back("(error " + string_literal(why) + ")");
    return r;
  }

  void finalize(const SessionInfo& s, std::string_view) override {
    log->info("client {}: session ended after {} action{}", s.number, actions,
              actions == 1 ? "" : "s");
  }
};

OptionSpec spec() {
  OptionSpec s("generic-action-server",
               "Accepts one client at a time on a TCP port and acknowledges every action\n"
               "it sends (one action per line, read as data, never evaluated).");
  s.positional("[PORT]", 0, 1, "the TCP port to listen on (default 8123; 0: any free port)")
      .value("--host", "ADDRESS", "the address to bind (default 127.0.0.1)")
      .value("--reply", "DATUM", "the answer to each action (default ok)")
      .flag("--no-reply", "answer nothing")
      .value("--delay", "SECONDS", "how long each action takes (default 0)")
      .flag("--print", "also print each action on standard output")
      .flag("--once", "exit when the first client leaves")
      .value("--max-line", "BYTES", "the longest line accepted (default 65536)")
      .flag("--quiet", "log only warnings and errors");
  return s;
}

int usage_error(const OptionSpec& s, const std::string& message) {
  fmt::print(stderr, "{}: {}\n{} (--help lists the options)\n", s.program(), message,
             s.usage_line());
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  OptionSpec s = spec();
  Result<ParsedOptions> parsed = parse_options(s, argc, argv);
  if (!parsed) return usage_error(s, parsed.error());
  const ParsedOptions& o = *parsed;
  if (o.help) {
    fmt::print("{}", s.usage());
    return 0;
  }
  ServerConfig config;
  AckHandler handler;
  if (!o.positionals.empty()) {
    Result<std::uint16_t> port = parse_port(o.positionals[0], "PORT");
    if (!port) return usage_error(s, port.error());
    config.port = *port;
  }
  config.host = o.get("--host", config.host);
  config.once = o.has("--once");
  if (o.has("--max-line")) {
    Result<long long> n = parse_integer(o.get("--max-line", ""), "--max-line", 16, 1 << 30);
    if (!n) return usage_error(s, n.error());
    config.max_line = static_cast<std::size_t>(*n);
  }
  if (o.has("--delay")) {
    Result<double> d = parse_real(o.get("--delay", ""), "--delay", 0, 3600);
    if (!d) return usage_error(s, d.error());
    handler.delay = std::chrono::milliseconds(std::llround(*d * 1000));
  }
  if (o.has("--reply")) {
    if (o.has("--no-reply")) return usage_error(s, "--reply and --no-reply exclude each other");
    handler.reply = o.get("--reply", "");
    DatumReader reader;
    std::vector<Datum> data;
    bool one = reader.feed(handler.reply, data) && reader.finish(data) && data.size() == 1;
    if (!one)
      return usage_error(s, fmt::format("--reply must be one datum on one line, not '{}'",
                                        handler.reply));
  }
  handler.send_reply = !o.has("--no-reply");
  handler.print = o.has("--print");
  Logger log(s.program());
  log.set_quiet(o.has("--quiet"));
  return run_action_server(config, handler, log);
}
