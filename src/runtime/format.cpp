// format.cpp — the format/printf directive interpreter.
#include "runtime/format.hpp"

#include "read/printer.hpp"
#include "runtime/numbers.hpp"
#include "runtime/port.hpp"

namespace ergo {

std::string string_utf8(Value s) { return utf8_encode(std::u32string_view(string_data(s), string_length(s))); }

std::string format_directives(Interp& I, const char* who, Value fmt, const Value* args, int argc) {
  if (!is_string(fmt)) throw_wrong_type(I, who, "string?", fmt);
  const char32_t* f = string_data(fmt);
  size_t n = string_length(fmt);
  std::string out;
  int next = 0;
  auto take = [&](char32_t d) -> Value {
    if (next >= argc) {
      std::string msg = std::string(who) + ": ill-formed pattern string\n  explanation: format string requires " +
                        "more arguments than are given\n  pattern string: " +
                        print_to_string(I, fmt, PrintStyle::Write);
      (void)d;
      throw_exn(I, ExnKind::Contract, msg);
    }
    return args[next++];
  };
  for (size_t i = 0; i < n; ++i) {
    char32_t c = f[i];
    if (c != '~') {
      utf8_append(out, c);
      continue;
    }
    if (i + 1 >= n) throw_contract(I, who, "ill-formed pattern string\n  explanation: tag `~` not followed by a character");
    char32_t d = f[++i];
    switch (d) {
      case 'a': case 'A': print_value(I, out, take(d), PrintStyle::Display); break;
      case 's': case 'S': print_value(I, out, take(d), PrintStyle::Write); break;
      case 'v': case 'V': case 'e': case 'E': print_value(I, out, take(d), PrintStyle::Print); break;
      case 'c': case 'C': {
        Value ch = take(d);
        if (!ch.is_char()) throw_wrong_type(I, who, "char?", ch);
        utf8_append(out, ch.as_char());
        break;
      }
      case 'b': case 'B': case 'o': case 'O': case 'x': case 'X': {
        Value x = take(d);
        int radix = (d == 'b' || d == 'B') ? 2 : (d == 'o' || d == 'O') ? 8 : 16;
        if (!num::is_exact_integer(x)) throw_wrong_type(I, who, "exact-integer?", x);
        out += num::to_string(I, x, radix);
        break;
      }
      case 'n': case '%': out += '\n'; break;
      case '~': out += '~'; break;
      default:
        if (d == ' ' || d == '\t' || d == '\n') {
          // ~ followed by whitespace: skip the whitespace (and one newline)
          size_t j = i;
          bool nl = false;
          while (j < n && (f[j] == ' ' || f[j] == '\t' || (f[j] == '\n' && !nl))) {
            if (f[j] == '\n') nl = true;
            ++j;
          }
          i = j - 1;
          break;
        }
        {
          std::string msg = std::string(who) + ": ill-formed pattern string\n  explanation: tag `~";
          utf8_append(msg, d);
          msg += "` not allowed\n  pattern string: " + print_to_string(I, fmt, PrintStyle::Write);
          throw_exn(I, ExnKind::Contract, msg);
        }
    }
  }
  if (next < argc) {
    std::string msg = std::string(who) + ": format string requires " + std::to_string(next) +
                      " arguments, given " + std::to_string(argc) + "; arguments were:";
    for (int k = 0; k < argc; ++k) msg += " " + print_to_string(I, args[k], PrintStyle::Print);
    throw_exn(I, ExnKind::Contract, msg);
  }
  return out;
}

}  // namespace ergo
