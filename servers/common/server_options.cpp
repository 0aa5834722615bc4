// server_options.cpp — the shared options of the TCP robot managers, declared and read.
#include "server_options.hpp"

#include <cstddef>
#include <cstdint>
#include <utility>

namespace servers {

OptionSpec server_option_spec(std::string program, std::string summary,
                              const std::function<void(OptionSpec&)>& own, bool with_once) {
  OptionSpec s(std::move(program), std::move(summary));
  s.positional("[PORT]", 0, 1, "the TCP port to listen on (default 8123; 0: any free port)")
      .value("--port", "PORT", "the same as PORT")
      .value("--host", "ADDRESS", "the address to bind (default 127.0.0.1)");
  own(s);
  if (with_once) s.flag("--once", "exit when the first client leaves");
  s.value("--max-line", "BYTES", "the longest line accepted (default 65536)")
      .value("--idle-timeout", "SECONDS", "close a client silent for that long (default: never)")
      .flag("--quiet", "log only warnings and errors");
  return s;
}

Result<ServerConfig> server_config(const ParsedOptions& o) {
  using R = Result<ServerConfig>;
  ServerConfig config;
  if (!o.positionals.empty() && o.has("--port"))
    return R::failure("give the port once: as PORT or with --port, not both");
  if (!o.positionals.empty() || o.has("--port")) {
    const bool positional = !o.positionals.empty();
    Result<std::uint16_t> port =
        parse_port(positional ? o.positionals[0] : o.get("--port", ""), positional ? "PORT" : "--port");
    if (!port) return R::failure(port.error());
    config.port = *port;
  }
  config.host = o.get("--host", config.host);
  config.once = o.has("--once");
  if (o.has("--max-line")) {
    Result<long long> n = parse_integer(o.get("--max-line", ""), "--max-line", 16, 1 << 30);
    if (!n) return R::failure(n.error());
    config.max_line = static_cast<std::size_t>(*n);
  }
  if (o.has("--idle-timeout")) {
    Result<double> t = parse_real(o.get("--idle-timeout", ""), "--idle-timeout", 0.001, 1e6);
    if (!t) return R::failure(t.error());
    config.idle_timeout = std::chrono::milliseconds(static_cast<long long>(*t * 1000 + 0.5));
  }
  return config;
}

}  // namespace servers
