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
#include <optional>
#include <string>

#include "action_server.hpp"
#include "datum_reader.hpp"
#include "options.hpp"
#include "server_options.hpp"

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
  return server_option_spec(
      "generic-action-server",
      "Accepts one client at a time on a TCP port and acknowledges every action\n"
      "it sends (one action per line, read as data, never evaluated).",
      [](OptionSpec& s) {
        s.value("--reply", "DATUM", "the answer to each action (default ok)")
            .flag("--no-reply", "answer nothing")
            .value("--delay", "SECONDS", "how long each action takes (default 0)")
            .flag("--print", "also print each action on standard output");
      });
}

}  // namespace

int main(int argc, char** argv) {
  OptionSpec s = spec();
  ParsedOptions o;
  if (std::optional<int> status = read_command_line(s, argc, argv, o)) return *status;
  AckHandler handler;
  Result<ServerConfig> config = server_config(o);
  if (!config) return usage_error(s, config.error());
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
  return run_action_server(*config, handler, log);
}
