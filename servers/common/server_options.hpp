// server_options.hpp — the command-line options every TCP robot manager shares.
#pragma once

#include <functional>
#include <string>

#include "action_server.hpp"
#include "options.hpp"
#include "result.hpp"

namespace servers {

// The option spec of a TCP robot manager: [PORT], --port and --host, then
// the server's own options (added by `own`), then --once (unless the server
// has no use for it), --max-line, --idle-timeout and --quiet.
OptionSpec server_option_spec(std::string program, std::string summary,
                              const std::function<void(OptionSpec&)>& own, bool with_once = true);

// The ServerConfig given by the shared options (PORT or --port, --host,
// --once, --max-line, --idle-timeout); unset ones keep ServerConfig's defaults. An error
// names the offending option.
Result<ServerConfig> server_config(const ParsedOptions& o);

}  // namespace servers
