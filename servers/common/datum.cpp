// datum.cpp — constructors and the printer of Datum.
#include "datum.hpp"

#include <cmath>
#include <utility>

#include <fmt/format.h>

namespace servers {

Datum Datum::symbol(std::string name) {
  Datum d;
  d.kind = Kind::Symbol;
  d.text = std::move(name);
  return d;
}

Datum Datum::real(double value) {
  Datum d;
  d.kind = Kind::Number;
  d.number = value;
  d.text = format_real(value);
  return d;
}

Datum Datum::exact(long long value) {
  Datum d;
  d.kind = Kind::Number;
  d.number = static_cast<double>(value);
  d.integer = true;
  d.integer_value = value;
  d.text = std::to_string(value);
  return d;
}

Datum Datum::string(std::string contents) {
  Datum d;
  d.kind = Kind::String;
  d.text = std::move(contents);
  return d;
}

Datum Datum::list(std::vector<Datum> items) {
  Datum d;
  d.kind = Kind::List;
  d.items = std::move(items);
  return d;
}

std::string format_real(double value) {
  if (std::isnan(value)) return "+nan.0";
  if (std::isinf(value)) return value > 0 ? "+inf.0" : "-inf.0";
  std::string s = fmt::format("{}", value);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string string_literal(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
          out += fmt::format("\\x{:02x};", static_cast<unsigned char>(c));
        else
          out += c;
    }
  }
  out += '"';
  return out;
}

// Depth is bounded by the reader's kMaxDepth, so this recursion is bounded too.
static void write_datum(const Datum& d, std::string& out) {
  switch (d.kind) {
    case Datum::Kind::Symbol:
    case Datum::Kind::Number: out += d.text; break;
    case Datum::Kind::String: out += string_literal(d.text); break;
    case Datum::Kind::Boolean: out += d.boolean ? "#t" : "#f"; break;
    case Datum::Kind::List:
      out += '(';
      for (size_t i = 0; i < d.items.size(); ++i) {
        if (i) out += ' ';
        write_datum(d.items[i], out);
      }
      out += ')';
      break;
  }
}

std::string to_text(const Datum& d) {
  std::string out;
  write_datum(d, out);
  return out;
}

}  // namespace servers
