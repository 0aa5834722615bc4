// options.cpp — OptionSpec, parse_options, and the value checkers.
#include "options.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cctype>
#include <cstdlib>
#include <optional>

#include <fmt/format.h>

namespace servers {

OptionSpec& OptionSpec::flag(std::string name, std::string help) {
  options_.push_back(Option{std::move(name), "", std::move(help), false});
  return *this;
}

OptionSpec& OptionSpec::value(std::string name, std::string metavar, std::string help) {
  options_.push_back(Option{std::move(name), std::move(metavar), std::move(help), true});
  return *this;
}

OptionSpec& OptionSpec::positional(std::string display, int min, int max, std::string help) {
  pos_display_ = std::move(display);
  pos_help_ = std::move(help);
  min_pos_ = min;
  max_pos_ = max;
  return *this;
}

const OptionSpec::Option* OptionSpec::find(const std::string& name) const {
  for (const Option& o : options_)
    if (o.name == name) return &o;
  return nullptr;
}

std::string OptionSpec::usage_line() const {
  return fmt::format("usage: {} [options]{}{}", program_, pos_display_.empty() ? "" : " ",
                     pos_display_);
}

std::string OptionSpec::usage() const {
  std::string s = fmt::format("{}\n{}\n", usage_line(), summary_);
  if (!pos_help_.empty()) s += fmt::format("\n  {:<22} {}\n", pos_display_, pos_help_);
  s += "\noptions:\n";
  for (const Option& o : options_) {
    std::string left = o.takes_value ? o.name + " " + o.metavar : o.name;
    s += fmt::format("  {:<22} {}\n", left, o.help);
  }
  s += fmt::format("  {:<22} {}\n", "-h, --help", "print this help and exit");
  return s;
}

std::string ParsedOptions::get(const std::string& name, const std::string& fallback) const {
  auto it = values.find(name);
  return it == values.end() ? fallback : it->second;
}

Result<ParsedOptions> parse_options(const OptionSpec& spec, int argc, const char* const* argv) {
  using R = Result<ParsedOptions>;
  ParsedOptions p;
  bool only_positional = false;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (only_positional || arg.size() < 2 || arg[0] != '-' ||
        (arg[1] != '-' && arg != "-h" && !std::isalpha(static_cast<unsigned char>(arg[1])))) {
      p.positionals.push_back(arg);
      continue;
    }
    if (arg == "--") {
      only_positional = true;
      continue;
    }
    if (arg == "-h" || arg == "--help") {
      p.help = true;
      continue;
    }
    if (arg[1] != '-') return R::failure(fmt::format("unknown option {}", arg));
    std::string name = arg, value;
    bool has_value = false;
    if (size_t eq = arg.find('='); eq != std::string::npos) {
      name = arg.substr(0, eq);
      value = arg.substr(eq + 1);
      has_value = true;
    }
    const OptionSpec::Option* o = spec.find(name);
    if (!o) return R::failure(fmt::format("unknown option {}", name));
    if (!o->takes_value) {
      if (has_value) return R::failure(fmt::format("{} takes no value", name));
      p.flags.insert(name);
      continue;
    }
    if (!has_value) {
      if (i + 1 >= argc) return R::failure(fmt::format("{} needs a value ({})", name, o->metavar));
      value = argv[++i];
    }
    p.values[name] = value;
  }
  if (p.help) return p;
  int n = static_cast<int>(p.positionals.size());
  if (n < spec.min_positional())
    return R::failure(spec.max_positional() == 1 ? "missing argument"
                                                 : fmt::format("missing arguments"));
  if (n > spec.max_positional())
    return R::failure(fmt::format("unexpected argument '{}'", p.positionals[spec.max_positional()]));
  return p;
}

Result<long long> parse_integer(const std::string& text, const std::string& what, long long min,
                                long long max) {
  using R = Result<long long>;
  errno = 0;
  char* end = nullptr;
  long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno != 0 || std::isspace(static_cast<unsigned char>(text[0])))
    return R::failure(fmt::format("{} must be an integer, not '{}'", what, text));
  if (v < min || v > max)
    return R::failure(fmt::format("{} must be between {} and {}, not {}", what, min, max, v));
  return v;
}

Result<std::uint16_t> parse_port(const std::string& text, const std::string& what) {
  Result<long long> v = parse_integer(text, what, 0, 65535);
  if (!v) return Result<std::uint16_t>::failure(v.error() + " (a TCP port; 0 picks a free one)");
  return static_cast<std::uint16_t>(*v);
}

Result<double> parse_real(const std::string& text, const std::string& what, double min,
                          double max) {
  using R = Result<double>;
  errno = 0;
  char* end = nullptr;
  double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno != 0 || !std::isfinite(v) ||
      std::isspace(static_cast<unsigned char>(text[0])))
    return R::failure(fmt::format("{} must be a number, not '{}'", what, text));
  if (v < min || v > max)
    return R::failure(fmt::format("{} must be between {} and {}, not {}", what, min, max, text));
  return v;
}

Result<std::uint64_t> parse_seed(const std::string& text, const std::string& what) {
  using R = Result<std::uint64_t>;
  errno = 0;
  char* end = nullptr;
  if (text.empty() || text[0] == '-' || std::isspace(static_cast<unsigned char>(text[0])))
    return R::failure(fmt::format("{} must be a non-negative integer, not '{}'", what, text));
  unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (*end != '\0' || errno != 0)
    return R::failure(fmt::format("{} must be a non-negative integer, not '{}'", what, text));
  return static_cast<std::uint64_t>(v);
}

Result<std::vector<int>> parse_int_list(const std::string& text, const std::string& what, int min,
                                        int max) {
  using R = Result<std::vector<int>>;
  std::vector<int> out;
  std::string item;
  auto flush = [&]() -> std::optional<std::string> {
    if (item.empty()) return std::nullopt;
    Result<long long> v = parse_integer(item, what, min, max);
    item.clear();
    if (!v) return v.error();
    if (std::find(out.begin(), out.end(), static_cast<int>(*v)) != out.end())
      return fmt::format("{} lists {} twice", what, *v);
    out.push_back(static_cast<int>(*v));
    return std::nullopt;
  };
  for (char c : text) {
    if (c == ',' || c == ' ') {
      if (auto e = flush()) return R::failure(*e);
    } else {
      item += c;
    }
  }
  if (auto e = flush()) return R::failure(*e);
  return out;
}

}  // namespace servers
