// printer.cpp — display/write/print of every value, following Racket's conventions.
#include "read/printer.hpp"

#include <vector>

#include "compile/code.hpp"
#include "runtime/hash.hpp"
#include "runtime/numbers.hpp"
#include "runtime/port.hpp"
#include "runtime/structs.hpp"
#include "vm/vm.hpp"

namespace ergo {

namespace {

constexpr int kMaxDepth = 1000000;

bool is_delimiter_char(char32_t c) {
  switch (c) {
    case '(': case ')': case '[': case ']': case '{': case '}': case '"': case ',': case '\'': case '`':
    case ';': case '|': case '\\':
      return true;
    default:
      return c <= ' ' || c == 0x7f;
  }
}

bool looks_like_number(std::string_view name) {
  if (name.empty()) return false;
  char c = name[0];
  if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '+' || c == '-' || c == '.' || c == '#')) return false;
  // A cheap syntactic check: digits, signs, dots, exponents, slashes.
  bool digit = false;
  for (char ch : name) {
    if (std::isdigit(static_cast<unsigned char>(ch))) digit = true;
    else if (!(ch == '+' || ch == '-' || ch == '.' || ch == 'e' || ch == 'E' || ch == '/' || ch == '#' ||
               ch == 'i' || ch == 'n' || ch == 'f' || ch == 'a'))
      return false;
  }
  if (name == "+inf.0" || name == "-inf.0" || name == "+nan.0" || name == "-nan.0" || name == "+inf.f" ||
      name == "-inf.f")
    return true;
  if (!digit) return false;
  // e.g. "1+" and "-a" are symbols: only names made of digits with at most a
  // leading sign, one dot or slash, and an exponent read as numbers.
  size_t i = 0;
  if (name[i] == '+' || name[i] == '-') ++i;
  bool seen_digit = false, seen_dot = false, seen_exp = false, seen_slash = false;
  for (; i < name.size(); ++i) {
    char ch = name[i];
    if (std::isdigit(static_cast<unsigned char>(ch))) seen_digit = true;
    else if (ch == '.' && !seen_dot && !seen_exp && !seen_slash) seen_dot = true;
    else if ((ch == 'e' || ch == 'E') && seen_digit && !seen_exp) {
      seen_exp = true;
      if (i + 1 < name.size() && (name[i + 1] == '+' || name[i + 1] == '-')) ++i;
      if (i + 1 >= name.size()) return false;
    } else if (ch == '/' && seen_digit && !seen_slash && !seen_dot) {
      seen_slash = true;
      seen_digit = false;
    } else {
      return false;
    }
  }
  return seen_digit;
}

const char* char_name(char32_t c) {
  switch (c) {
    case 0: return "nul";
    case 8: return "backspace";
    case 9: return "tab";
    case 10: return "newline";
    case 11: return "vtab";
    case 12: return "page";
    case 13: return "return";
    case 32: return "space";
    case 127: return "rubout";
    default: return nullptr;
  }
}

std::string procedure_label(Value f) {
  std::string n = Vm::procedure_name(f);
  if (n.empty()) return "#<procedure>";
  return "#<procedure:" + n + ">";
}

class Printer {
 public:
  Printer(Interp& I, std::string& out, PrintStyle style) : I(I), out(out), style(style) {}

  void top(Value v) {
    if (style == PrintStyle::Print) print_mode(v, 0);
    else datum(v, 0);
  }

 private:
  // Print style outside any quote: quote what needs it, or use constructor
  // notation when the value cannot be written as a quoted datum.
  void print_mode(Value v, int depth) {
    if (depth > kMaxDepth) { out += "..."; return; }
    if (!print_needs_quote(v)) {
      if (is_type(v, Type::Struct) && struct_type_info(struct_type_of(v))->transparent) {
        out += '(';
        write_symbol(out, symbol_name(struct_type_name(struct_type_of(v))));
        size_t n = struct_nfields(v);
        for (size_t i = 0; i < n; ++i) {
          out += ' ';
          print_mode(struct_fields(v)[i], depth + 1);
        }
        out += ')';
        return;
      }
      datum(v, depth);
      return;
    }
    if (print_quotable(v)) {
      out += '\'';
      datum(v, depth);
      return;
    }
    // constructor notation
    if (is_pair(v)) {
      // a proper list prints as (list ...), otherwise nested cons
      Value l = v;
      size_t n = 0;
      while (is_pair(l)) { l = cdr(l); ++n; }
      if (l.is_null()) {
        out += "(list";
        for (Value x = v; is_pair(x); x = cdr(x)) {
          out += ' ';
          print_mode(car(x), depth + 1);
        }
        out += ')';
      } else {
        out += "(cons ";
        print_mode(car(v), depth + 1);
        out += ' ';
        print_mode(cdr(v), depth + 1);
        out += ')';
      }
      return;
    }
    if (is_vector(v)) {
      out += "(vector";
      for (size_t i = 0; i < vector_length(v); ++i) {
        out += ' ';
        print_mode(vector_data(v)[i], depth + 1);
      }
      out += ')';
      return;
    }
    if (is_type(v, Type::Box)) {
      out += "(box ";
      print_mode(box_value(v), depth + 1);
      out += ')';
      return;
    }
    if (is_hash(v)) {
      HashInfo* h = hash_info(v);
      out += h->kind == HashKind::Eq ? "(hasheq" : h->kind == HashKind::Eqv ? "(hasheqv" : "(hash";
      hash_each(v, [&](Value k, Value x) {
        out += ' ';
        print_mode(k, depth + 1);
        out += ' ';
        print_mode(x, depth + 1);
        return true;
      });
      out += ')';
      return;
    }
    datum(v, depth);
  }

  // write/display of a datum (also the inside of a quoted print).
  void datum(Value v, int depth) {
    if (depth > kMaxDepth) { out += "..."; return; }
    if (v.is_fixnum()) { out += std::to_string(v.as_fixnum()); return; }
    if (v.is_imm()) { immediate(v); return; }
    if (!v.is_object()) { out += "#<empty>"; return; }
    switch (v.as_object()->type()) {
      case Type::Pair: list(v, depth); return;
      case Type::Flonum:
      case Type::Bignum:
      case Type::Ratnum: out += num::to_string(I, v); return;
      case Type::Symbol:
        if (style == PrintStyle::Display) out += symbol_name(v);
        else write_symbol(out, symbol_name(v));
        return;
      case Type::Keyword: out += "#:"; out += keyword_name(v); return;
      case Type::String:
        if (style == PrintStyle::Display) {
          const char32_t* d = string_data(v);
          for (size_t i = 0, n = string_length(v); i < n; ++i) utf8_append(out, d[i]);
        } else {
          write_string_literal(out, string_data(v), string_length(v));
        }
        return;
      case Type::Vector: {
        out += "#(";
        for (size_t i = 0; i < vector_length(v); ++i) {
          if (i) out += ' ';
          datum(vector_data(v)[i], depth + 1);
        }
        out += ')';
        return;
      }
      case Type::Bytes: {
        auto g = as_generic(v);
        out += "#\"";
        for (uint32_t i = 0; i < g->nraw; ++i) {
          unsigned char c = g->raw()[i];
          if (c == '"' || c == '\\') { out += '\\'; out += char(c); }
          else if (c >= 32 && c < 127) out += char(c);
          else { out += '\\'; out += std::to_string(int(c)); }
        }
        out += '"';
        return;
      }
      case Type::Box: out += "#&"; datum(box_value(v), depth + 1); return;
      case Type::HashTable: {
        HashInfo* h = hash_info(v);
        out += h->kind == HashKind::Eq ? "#hasheq(" : h->kind == HashKind::Eqv ? "#hasheqv(" : "#hash(";
        bool first = true;
        hash_each(v, [&](Value k, Value x) {
          if (!first) out += ' ';
          first = false;
          out += '(';
          datum(k, depth + 1);
          out += " . ";
          datum(x, depth + 1);
          out += ')';
          return true;
        });
        out += ')';
        return;
      }
      case Type::Struct: {
        Value st = struct_type_of(v);
        if (struct_type_info(st)->transparent) {
          out += "#(struct:";
          out += symbol_name(struct_type_name(st));
          for (size_t i = 0; i < struct_nfields(v); ++i) {
            out += ' ';
            datum(struct_fields(v)[i], depth + 1);
          }
          out += ')';
        } else {
          out += "#<";
          out += symbol_name(struct_type_name(st));
          out += '>';
        }
        return;
      }
      case Type::StructType:
        out += "#<struct-type:";
        out += symbol_name(struct_type_name(v));
        out += '>';
        return;
      case Type::Closure:
      case Type::Primitive:
      case Type::CaseLambda: out += procedure_label(v); return;
      case Type::Parameter: out += "#<procedure:parameter-procedure>"; return;
      case Type::Continuation: out += "#<continuation>"; return;
      case Type::Promise: out += "#<promise>"; return;
      case Type::Values: {
        auto g = as_generic(v);
        for (uint32_t i = 0; i < g->nvals; ++i) {
          if (i) out += ' ';
          datum(g->vals[i], depth + 1);
        }
        return;
      }
      case Type::Port: {
        Port* p = port_of(v);
        out += p->is_input() ? "#<input-port:" : "#<output-port:";
        out += p->name();
        out += '>';
        return;
      }
      case Type::Regexp: {
        out += "#rx";
        Value src = as_generic(v)->vals[0];
        if (is_string(src)) write_string_literal(out, string_data(src), string_length(src));
        return;
      }
      case Type::Alias: datum(as_generic(v)->vals[0], depth); return;
      case Type::Cell: out += "#<global>"; return;
      case Type::Code: out += "#<code>"; return;
      default: break;
    }
    if (auto& hook = I.print_hook(v.as_object()->type())) {
      hook(I, out, v, style);
      return;
    }
    if (v.as_object()->type() == Type::Native) {
      auto slot = reinterpret_cast<NativeSlot*>(as_generic(v)->raw());
      out += "#<";
      out += slot->kind ? slot->kind : "native";
      out += '>';
      return;
    }
    out += "#<object>";
  }

  void immediate(Value v) {
    switch (v.imm_kind()) {
      case Value::Imm::False: out += "#f"; return;
      case Value::Imm::True: out += "#t"; return;
      case Value::Imm::Null: out += "()"; return;
      case Value::Imm::Void: out += "#<void>"; return;
      case Value::Imm::Eof: out += "#<eof>"; return;
      case Value::Imm::Undefined: out += "#<undefined>"; return;
      case Value::Imm::Unsupplied: out += "#<unsupplied>"; return;
      case Value::Imm::Char:
        if (style == PrintStyle::Display) utf8_append(out, v.as_char());
        else write_char_literal(out, v.as_char());
        return;
    }
  }

  void list(Value v, int depth) {
    // quote abbreviations, (quote x) => 'x, in print style only (Racket's
    // write and display spell the forms out)
    Value head = car(v);
    if (style == PrintStyle::Print && is_symbol(head) && is_pair(cdr(v)) && cdr(cdr(v)).is_null()) {
      const char* prefix = nullptr;
      if (head == I.sym.quote) prefix = "'";
      else if (head == I.sym.quasiquote) prefix = "`";
      else if (head == I.sym.unquote) prefix = ",";
      else if (head == I.sym.unquote_splicing) prefix = ",@";
      if (prefix) {
        out += prefix;
        datum(car(cdr(v)), depth + 1);
        return;
      }
    }
    out += '(';
    datum(head, depth + 1);
    Value l = cdr(v);
    while (is_pair(l)) {
      out += ' ';
      datum(car(l), depth + 1);
      l = cdr(l);
    }
    if (!l.is_null()) {
      out += " . ";
      datum(l, depth + 1);
    }
    out += ')';
  }

  Interp& I;
  std::string& out;
  PrintStyle style;
};

}  // namespace

void write_string_literal(std::string& out, const char32_t* s, size_t n) {
  out += '"';
  for (size_t i = 0; i < n; ++i) {
    char32_t c = s[i];
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      case 7: out += "\\a"; break;
      case 8: out += "\\b"; break;
      case 11: out += "\\v"; break;
      case 12: out += "\\f"; break;
      case 27: out += "\\e"; break;
      default:
        if (c < 32 || c == 127) {
          char buf[16];
          std::snprintf(buf, sizeof buf, "\\u%04X", unsigned(c));
          out += buf;
        } else {
          utf8_append(out, c);
        }
    }
  }
  out += '"';
}

void write_char_literal(std::string& out, char32_t c) {
  out += "#\\";
  if (const char* n = char_name(c)) {
    out += n;
  } else if (c < 32) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "u%04X", unsigned(c));
    out += buf;
  } else {
    utf8_append(out, c);
  }
}

void write_symbol(std::string& out, std::string_view name) {
  if (name.empty()) {
    out += "||";
    return;
  }
  bool special = looks_like_number(name) || name == "." ||
                 (name[0] == '#' && !(name.size() >= 2 && name[1] == '%'));
  bool has_bar = false;
  for (unsigned char c : name) {
    if (c == '|') has_bar = true;
    if (c < 0x80 && is_delimiter_char(c)) special = true;
  }
  if (!special) {
    out += name;
    return;
  }
  if (!has_bar) {
    out += '|';
    out += name;
    out += '|';
    return;
  }
  for (size_t i = 0; i < name.size(); ++i) {
    unsigned char c = static_cast<unsigned char>(name[i]);
    if ((c < 0x80 && is_delimiter_char(c)) || (i == 0 && c == '#')) out += '\\';
    out += char(c);
  }
}

bool print_needs_quote(Value v) {
  if (v.is_null()) return true;
  if (!v.is_object()) return false;
  switch (v.as_object()->type()) {
    case Type::Pair:
    case Type::Symbol:
    case Type::Keyword:
    case Type::Vector:
    case Type::Box:
    case Type::HashTable:
      return true;
    default:
      return false;
  }
}

bool print_quotable(Value v) {
  std::vector<Value> todo{v};
  size_t budget = 0;
  while (!todo.empty()) {
    Value x = todo.back();
    todo.pop_back();
    if (++budget > 50000000) return true;
    if (!x.is_object()) continue;
    switch (x.as_object()->type()) {
      case Type::Pair:
        todo.push_back(car(x));
        todo.push_back(cdr(x));
        break;
      case Type::Vector:
      case Type::Box:
        for (uint32_t i = 0; i < as_generic(x)->nvals; ++i) todo.push_back(as_generic(x)->vals[i]);
        break;
      case Type::HashTable:
        hash_each(x, [&](Value k, Value y) {
          todo.push_back(k);
          todo.push_back(y);
          return true;
        });
        break;
      case Type::Struct:
        if (struct_type_info(struct_type_of(x))->transparent) return false;
        break;
      default:
        break;
    }
  }
  return true;
}

void print_value(Interp& I, std::string& out, Value v, PrintStyle style) {
  Printer p(I, out, style);
  p.top(v);
}

std::string print_to_string(Interp& I, Value v, PrintStyle style) {
  std::string s;
  print_value(I, s, v, style);
  return s;
}

}  // namespace ergo
