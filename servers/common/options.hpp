// options.hpp — command-line options of the servers: declared, parsed, checked.
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "result.hpp"

namespace servers {

// The options a program accepts, and its usage text. Long options only
// (--name VALUE, --name=VALUE, or --flag), plus -h/--help; positional
// arguments are named for the usage line.
class OptionSpec {
 public:
  OptionSpec(std::string program, std::string summary)
      : program_(std::move(program)), summary_(std::move(summary)) {}

  OptionSpec& flag(std::string name, std::string help);
  OptionSpec& value(std::string name, std::string metavar, std::string help);
  // min..max positional arguments, shown as `display` in the usage line.
  OptionSpec& positional(std::string display, int min, int max, std::string help);

  const std::string& program() const { return program_; }
  std::string usage() const;  // the whole help text
  std::string usage_line() const;  // its first line

  struct Option {
    std::string name, metavar, help;
    bool takes_value = false;
  };
  const Option* find(const std::string& name) const;
  int min_positional() const { return min_pos_; }
  int max_positional() const { return max_pos_; }

 private:
  std::string program_, summary_;
  std::vector<Option> options_;
  std::string pos_display_, pos_help_;
  int min_pos_ = 0, max_pos_ = 0;
};

struct ParsedOptions {
  bool help = false;
  std::map<std::string, std::string> values;   // option name (with --) -> value
  std::set<std::string> flags;
  std::vector<std::string> positionals;

  bool has(const std::string& name) const { return values.count(name) || flags.count(name); }
  std::string get(const std::string& name, const std::string& fallback) const;
};

// Parses argv[1..argc-1]. Errors name the offending argument.
Result<ParsedOptions> parse_options(const OptionSpec& spec, int argc, const char* const* argv);

// Checkers for option values; `what` names the option in the message.
Result<std::uint16_t> parse_port(const std::string& text, const std::string& what);
Result<double> parse_real(const std::string& text, const std::string& what, double min,
                          double max);
Result<long long> parse_integer(const std::string& text, const std::string& what, long long min,
                                long long max);
Result<std::uint64_t> parse_seed(const std::string& text, const std::string& what);
// "3,5" or "3 5" or "" (none); each in min..max, no repeats.
Result<std::vector<int>> parse_int_list(const std::string& text, const std::string& what, int min,
                                        int max);

}  // namespace servers
