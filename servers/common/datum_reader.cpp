// datum_reader.cpp — the incremental Scheme datum reader (a character state machine).
#include "datum_reader.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <utility>

#include <fmt/format.h>

namespace servers {

namespace {

bool is_delimiter(char c) {
  return c == '(' || c == ')' || c == '[' || c == ']' || c == '"' || c == ';' || c == '\'' ||
         c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

bool all_digits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

// [+-]? then digits with at most one '.', at least one digit, then an optional
// exponent e[+-]?digits.
bool is_decimal(std::string_view s) {
  size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  size_t digits = 0;
  bool dot = false;
  for (; i < s.size(); ++i) {
    char c = s[i];
    if (c >= '0' && c <= '9') {
      ++digits;
    } else if (c == '.' && !dot) {
      dot = true;
    } else {
      break;
    }
  }
  if (digits == 0) return false;
  if (i == s.size()) return true;
  if (s[i] != 'e' && s[i] != 'E') return false;
  ++i;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  return all_digits(s.substr(i));
}

std::string describe_char(char c) {
  unsigned char u = static_cast<unsigned char>(c);
  if (u < 0x20 || u == 0x7f) return fmt::format("control character 0x{:02x}", u);
  return fmt::format("'{}'", c);
}

// Appends the UTF-8 encoding of the code point written in hex; false for no
// digits, a surrogate or a value beyond U+10FFFF.
bool append_code_point(std::string& out, const std::string& hex) {
  if (hex.empty()) return false;
  unsigned long u = std::stoul(hex, nullptr, 16);
  if (u > 0x10FFFF || (u >= 0xD800 && u <= 0xDFFF)) return false;
  if (u < 0x80) {
    out += static_cast<char>(u);
  } else if (u < 0x800) {
    out += static_cast<char>(0xC0 | (u >> 6));
    out += static_cast<char>(0x80 | (u & 0x3F));
  } else if (u < 0x10000) {
    out += static_cast<char>(0xE0 | (u >> 12));
    out += static_cast<char>(0x80 | ((u >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (u & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (u >> 18));
    out += static_cast<char>(0x80 | ((u >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((u >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (u & 0x3F));
  }
  return true;
}

}  // namespace

Datum atom_datum(const std::string& token) {
  Datum d;
  d.kind = Datum::Kind::Number;
  d.text = token;
  if (token == "+inf.0" || token == "-inf.0" || token == "+nan.0" || token == "-nan.0") {
    d.number = token[1] == 'n' ? std::numeric_limits<double>::quiet_NaN()
                               : (token[0] == '-' ? -HUGE_VAL : HUGE_VAL);
    return d;
  }
  std::string_view s = token;
  std::string_view unsigned_part = (!s.empty() && (s[0] == '+' || s[0] == '-')) ? s.substr(1) : s;
  if (all_digits(unsigned_part)) {
    errno = 0;
    long long v = std::strtoll(token.c_str(), nullptr, 10);
    d.number = std::strtod(token.c_str(), nullptr);
    if (errno == 0) {
      d.integer = true;
      d.integer_value = v;
    }
    return d;
  }
  size_t slash = token.find('/');
  if (slash != std::string::npos) {
    std::string num = token.substr(0, slash), den = token.substr(slash + 1);
    std::string_view num_digits = num;
    if (!num_digits.empty() && (num_digits[0] == '+' || num_digits[0] == '-'))
      num_digits.remove_prefix(1);
    if (all_digits(num_digits) && all_digits(den)) {
      double n = std::strtod(num.c_str(), nullptr), q = std::strtod(den.c_str(), nullptr);
      if (q != 0) {
        d.number = n / q;
        return d;
      }
    }
  } else if (is_decimal(s)) {
    d.number = std::strtod(token.c_str(), nullptr);
    return d;
  }
  d.kind = Datum::Kind::Symbol;
  return d;
}

void DatumReader::fail(int line, int column, std::string message) {
  if (error_) return;
  error_ = std::move(message);
  error_line_ = line;
  error_column_ = column;
}

std::string DatumReader::error() const {
  return error_ ? fmt::format("{}:{}: {}", error_line_, error_column_, *error_) : std::string();
}

void DatumReader::complete(Datum d, std::vector<Datum>& out) {
  // A quote mark waiting for its datum wraps it: 'x is (quote x).
  while (!stack_.empty() && stack_.back().close == '\'') {
    Open q = std::move(stack_.back());
    stack_.pop_back();
    Datum quoted = Datum::list({Datum::symbol("quote"), std::move(d)});
    quoted.line = q.line;
    quoted.column = q.column;
    d = std::move(quoted);
  }
  if (stack_.empty()) {
    out.push_back(std::move(d));
    pending_ = 0;
  } else {
    stack_.back().items.push_back(std::move(d));
  }
}

void DatumReader::finish_atom(std::vector<Datum>& out) {
  state_ = State::Between;
  std::string token = std::move(token_);
  token_.clear();
  if (token[0] == '#') {
    Datum d;
    d.kind = Datum::Kind::Boolean;
    if (token == "#t" || token == "#true") {
      d.boolean = true;
    } else if (token == "#f" || token == "#false") {
      d.boolean = false;
    } else {
      fail(token_line_, token_column_, fmt::format("unsupported syntax {}", token));
      return;
    }
    d.text = token;
    d.line = token_line_;
    d.column = token_column_;
    complete(std::move(d), out);
    return;
  }
  for (char c : token) {
    if (c == '`' || c == ',' || c == '|' || c == '{' || c == '}') {
      fail(token_line_, token_column_,
           fmt::format("unsupported character '{}' in {} (actions are plain data)", c, token));
      return;
    }
  }
  Datum d = atom_datum(token);
  d.line = token_line_;
  d.column = token_column_;
  complete(std::move(d), out);
}

void DatumReader::finish_string(std::vector<Datum>& out) {
  state_ = State::Between;
  Datum d = Datum::string(std::move(token_));
  token_.clear();
  d.line = token_line_;
  d.column = token_column_;
  complete(std::move(d), out);
}

bool DatumReader::feed(std::string_view text, std::vector<Datum>& out) {
  for (char c : text) {
    if (error_) return false;
    const int line = line_, column = column_;
    if (c == '\n') {
      ++line_;
      column_ = 1;
    } else {
      ++column_;
    }
    const bool inside = !stack_.empty() || state_ == State::Atom || state_ == State::String ||
                        state_ == State::StringEscape || state_ == State::StringHex;
    const bool starts = state_ == State::Between && !is_space(c) && c != ';';
    if (max_pending_ && (inside || starts) && ++pending_ > max_pending_) {
      int l = stack_.empty() ? token_line_ : stack_.front().line;
      int k = stack_.empty() ? token_column_ : stack_.front().column;
      fail(l, k, fmt::format("a datum longer than {} bytes", max_pending_));
      return false;
    }
    switch (state_) {
      case State::Comment:
        if (c == '\n') state_ = State::Between;
        continue;
      case State::String:
        if (c == '"') {
          finish_string(out);
        } else if (c == '\\') {
          state_ = State::StringEscape;
        } else {
          token_ += c;
        }
        continue;
      case State::StringEscape:
        switch (c) {
          case 'n': token_ += '\n'; break;
          case 't': token_ += '\t'; break;
          case 'r': token_ += '\r'; break;
          case '"': token_ += '"'; break;
          case '\\': token_ += '\\'; break;
          case 'x':
            hex_.clear();
            state_ = State::StringHex;
            continue;
          default:
            fail(line, column, fmt::format("unknown string escape \\{}", c));
            return false;
        }
        state_ = State::String;
        continue;
      case State::StringHex:
        if (c != ';') {
          if (!std::isxdigit(static_cast<unsigned char>(c)) || hex_.size() == 6) {
            fail(line, column, fmt::format("{} in a \\x escape, which is hex digits ended by ;", describe_char(c)));
            return false;
          }
          hex_ += c;
          continue;
        }
        if (!append_code_point(token_, hex_)) {
          fail(line, column, fmt::format("\\x{}; is not a character", hex_));
          return false;
        }
        state_ = State::String;
        continue;
      case State::Atom:
        if (!is_delimiter(c)) {
          unsigned char u = static_cast<unsigned char>(c);
          if (u < 0x20 || u == 0x7f) {
            fail(line, column, fmt::format("unexpected {}", describe_char(c)));
            return false;
          }
          token_ += c;
          continue;
        }
        finish_atom(out);
        if (error_) return false;
        break;  // the delimiter is handled below
      case State::Between:
        break;
    }
    if (is_space(c)) continue;
    if (c == ';') {
      state_ = State::Comment;
      continue;
    }
    if (c == '(' || c == '[' || c == '\'') {
      if (static_cast<int>(stack_.size()) >= kMaxDepth) {
        fail(line, column, fmt::format("data nested more than {} deep", kMaxDepth));
        return false;
      }
      stack_.push_back(Open{c == '(' ? ')' : c == '[' ? ']' : '\'', line, column, {}});
      continue;
    }
    if (c == ')' || c == ']') {
      if (stack_.empty()) {
        fail(line, column, fmt::format("unexpected '{}' with no list open", c));
        return false;
      }
      if (stack_.back().close == '\'') {
        fail(line, column, fmt::format("a quote mark followed by '{}'", c));
        return false;
      }
      if (stack_.back().close != c) {
        fail(line, column,
             fmt::format("'{}' closes the list opened at {}:{}, which needs '{}'", c,
                         stack_.back().line, stack_.back().column, stack_.back().close));
        return false;
      }
      Open open = std::move(stack_.back());
      stack_.pop_back();
      Datum d = Datum::list(std::move(open.items));
      d.line = open.line;
      d.column = open.column;
      complete(std::move(d), out);
      continue;
    }
    token_line_ = line;
    token_column_ = column;
    if (c == '"') {
      state_ = State::String;
      continue;
    }
    unsigned char u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      fail(line, column, fmt::format("unexpected {}", describe_char(c)));
      return false;
    }
    state_ = State::Atom;
    token_ += c;
  }
  return !error_;
}

bool DatumReader::finish(std::vector<Datum>& out) {
  if (error_) return false;
  if (state_ == State::Atom) finish_atom(out);
  if (state_ == State::Comment) state_ = State::Between;
  if (state_ == State::String || state_ == State::StringEscape || state_ == State::StringHex) {
    fail(token_line_, token_column_, "a string that is never closed");
    return false;
  }
  if (!stack_.empty() && stack_.back().close == '\'') {
    fail(stack_.back().line, stack_.back().column, "a quote mark followed by nothing");
    return false;
  }
  if (!stack_.empty()) {
    const Open& open = stack_.front();
    fail(open.line, open.column, "unbalanced parentheses: the list opened here is never closed");
    return false;
  }
  return !error_;
}

}  // namespace servers
