// printer.cpp — display/write/print of every value, following Racket's conventions.
#include "print/printer.hpp"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "core/code.hpp"
#include "read/char_classes.hpp"
#include "print/line_printer.hpp"
#include "data/hash.hpp"
#include "data/numbers.hpp"
#include "data/port.hpp"
#include "data/structs.hpp"
#include "vm/vm.hpp"

namespace ergo {

// ---------------------------------------------------------------------------
// Atoms: characters, strings, symbols, keywords
// ---------------------------------------------------------------------------

namespace {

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

void append_hex_escape(std::string& out, char32_t c) {
  char buf[16];
  if (c < 0x10000) std::snprintf(buf, sizeof buf, "u%04X", unsigned(c));
  else std::snprintf(buf, sizeof buf, "U%08X", unsigned(c));
  out += buf;
}

// Characters that end a symbol when read (and so need quoting inside one).
bool symbol_delimiter(char32_t c) {
  switch (c) {
    case '(': case ')': case '[': case ']': case '{': case '}': case '"': case ',': case '\'': case '`':
    case ';': case '|': case '\\':
      return true;
    default:
      return c == 0xFEFF || char_is_whitespace(c);
  }
}

bool ascii_digit(char c) { return c >= '0' && c <= '9'; }
char lower(char c) { return c >= 'A' && c <= 'Z' ? char(c - 'A' + 'a') : c; }

// A recogniser for Racket's decimal number syntax (without # prefixes,
// which make a symbol need bars anyway). Each function returns the index
// after the longest match at i, or npos. Extflonums (exponent marker t,
// +inf.t) are numbers on their own but never parts of complex numbers.
class NumberSyntax {
 public:
  explicit NumberSyntax(std::string_view s) : s_(s) {}
  static constexpr size_t npos = std::string_view::npos;

  bool whole() const {
    size_t n = s_.size();
    bool ext = false;
    size_t r = real(0, &ext);
    if (r == n) return true;
    if (ext) return false;
    bool ext2 = false;
    if (r != npos && r < n && s_[r] == '@' && real(r + 1, &ext2) == n && !ext2) return true;  // polar
    if (imaginary(0) == n) return true;                                                      // +2i
    if (r != npos && imaginary(r) == n) return true;                                         // 1+2i
    return false;
  }

 private:
  bool at(size_t i, char c) const { return i < s_.size() && lower(s_[i]) == c; }
  bool digit_at(size_t i) const { return i < s_.size() && ascii_digit(s_[i]); }
  bool sign_at(size_t i) const { return i < s_.size() && (s_[i] == '+' || s_[i] == '-'); }

  size_t digits(size_t i) const {  // digit+
    size_t j = i;
    while (digit_at(j)) ++j;
    return j == i ? npos : j;
  }
  size_t hashes(size_t i) const {  // #*
    while (i < s_.size() && s_[i] == '#') ++i;
    return i;
  }
  size_t digits_hash(size_t i) const {  // digit+ #*
    size_t j = digits(i);
    return j == npos ? npos : hashes(j);
  }
  // inf.0 nan.0 inf.f nan.f inf.t nan.t
  size_t special(size_t i, bool* ext) const {
    static const char* const names[] = {"inf.0", "nan.0", "inf.f", "nan.f", "inf.t", "nan.t"};
    for (const char* name : names) {
      size_t k = 0;
      while (name[k] && at(i + k, name[k])) ++k;
      if (!name[k]) {
        if (name[4] == 't') *ext = true;
        return i + k;
      }
    }
    return npos;
  }
  size_t simple(size_t i) const {
    size_t best = npos;
    auto take = [&](size_t j) { if (j != npos && (best == npos || j > best)) best = j; };
    // digits# [.] #*
    size_t a = digits_hash(i);
    if (a != npos) {
      take(a);
      if (at(a, '.')) take(hashes(a + 1));
      // digits# / digits#
      if (at(a, '/')) take(digits_hash(a + 1));
    }
    // [digits] . digits#
    size_t b = digits(i);
    size_t dot = b == npos ? i : b;
    if (at(dot, '.')) take(digits_hash(dot + 1));
    return best;
  }
  size_t unsigned_real(size_t i, bool* ext) const {
    size_t j = simple(i);
    if (j == npos) return npos;
    // exponent: e d f s l t, optional sign, digits
    if (j < s_.size()) {
      char m = lower(s_[j]);
      if (m == 'e' || m == 'd' || m == 'f' || m == 's' || m == 'l' || m == 't') {
        size_t k = j + 1;
        if (sign_at(k)) ++k;
        size_t e = digits(k);
        if (e != npos) {
          if (m == 't') *ext = true;
          return e;
        }
      }
    }
    return j;
  }
  size_t real(size_t i, bool* ext) const {
    if (sign_at(i)) {
      size_t sp = special(i + 1, ext);
      if (sp != npos) return sp;
      return unsigned_real(i + 1, ext);
    }
    return unsigned_real(i, ext);
  }
  // sign [ureal | special] i
  size_t imaginary(size_t i) const {
    if (!sign_at(i)) return npos;
    size_t k = i + 1;
    bool ext = false;
    size_t sp = special(k, &ext);
    if (sp != npos) k = sp;
    else if (size_t u = unsigned_real(k, &ext); u != npos) k = u;
    if (ext) return npos;
    return at(k, 'i') ? k + 1 : npos;
  }

  std::string_view s_;
};

// Write a symbol-like name; `keyword` drops the rules that only matter for
// symbols (a keyword never reads as a number).
bool plain_ascii_name(std::string_view name) {
  for (unsigned char c : name) {
    if (c >= 0x80 || c <= ' ' || c == 0x7f || symbol_delimiter(c)) return false;
  }
  return true;
}

void write_name(std::string& out, std::string_view name, bool keyword) {
  // The usual case: printable ASCII, no delimiter, no leading #.
  if (!name.empty() && name[0] != '#' && name != "." && plain_ascii_name(name) &&
      (keyword || !text_reads_as_number(name))) {
    out += name;
    return;
  }
  std::u32string cps = utf8_decode(name);
  bool special = false;
  bool has_bar = false;
  for (char32_t c : cps) {
    if (c == '|') has_bar = true;
    if (symbol_delimiter(c)) special = true;
  }
  if (!cps.empty() && cps[0] == '#' && !(cps.size() >= 2 && cps[1] == '%')) special = true;
  if (name == ".") special = true;
  if (!keyword && !special && text_reads_as_number(name)) special = true;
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
  for (size_t i = 0; i < cps.size(); ++i) {
    char32_t c = cps[i];
    bool escape = symbol_delimiter(c) || (i == 0 && c == '#' && !(cps.size() >= 2 && cps[1] == '%'));
    if (escape) out += '\\';
    utf8_append(out, c);
  }
}

}  // namespace

bool text_reads_as_number(std::string_view text) { return !text.empty() && NumberSyntax(text).whole(); }

void write_string_literal(std::string& out, const char32_t* s, size_t n) {
  out += '"';
  for (size_t i = 0; i < n; ++i) {
    char32_t c = s[i];
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case 7: out += "\\a"; break;
      case 8: out += "\\b"; break;
      case 9: out += "\\t"; break;
      case 10: out += "\\n"; break;
      case 11: out += "\\v"; break;
      case 12: out += "\\f"; break;
      case 13: out += "\\r"; break;
      case 27: out += "\\e"; break;
      default:
        if (char_is_graphic(c) || char_is_blank(c)) {
          utf8_append(out, c);
        } else {
          out += '\\';
          append_hex_escape(out, c);
        }
    }
  }
  out += '"';
}

void write_char_literal(std::string& out, char32_t c) {
  out += "#\\";
  if (const char* n = char_name(c)) out += n;
  else if (char_is_graphic(c)) utf8_append(out, c);
  else append_hex_escape(out, c);
}

void write_symbol(std::string& out, std::string_view name) {
  if (name.empty()) {
    out += "||";
    return;
  }
  write_name(out, name, false);
}

void write_keyword(std::string& out, std::string_view name) {
  out += "#:";
  write_name(out, name, true);
}

// ---------------------------------------------------------------------------
// Names of procedures
// ---------------------------------------------------------------------------

std::string source_location_name(Interp& I, SrcLoc loc) {
  if (!loc.known()) return {};
  std::string path = I.file_name(loc.file);
  // The embedded libraries and strings evaluated by name are not files.
  if (path.empty() || path.rfind("ergo/", 0) == 0) return {};
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return {};
  if (path[0] != '/') {
    std::string cwd = std::filesystem::current_path(ec).string();
    if (ec) return {};
    if (cwd.empty() || cwd.back() != '/') cwd += '/';
    path = cwd + path;
  }
  std::u32string cps = utf8_decode(path);
  constexpr size_t kKeep = 19;
  std::string shown = cps.size() > kKeep ? "..." + utf8_encode(cps.substr(cps.size() - kKeep)) : path;
  return shown + ":" + std::to_string(loc.line) + ":" + std::to_string(loc.col);
}

namespace {

std::string procedure_label(Value f) {
  std::string n = Vm::procedure_name(f);
  if (n.empty() && is_type(f, Type::CaseLambda)) {
    auto g = as_generic(f);
    if (g->nvals > 1) n = Vm::procedure_name(g->vals[1]);
  }
  if (n.empty()) return "#<procedure>";
  return "#<procedure:" + n + ">";
}

// ",@x" reads as unquote-splicing, so (unquote @x) prints as ", @x".
bool needs_space_after_unquote(std::string_view prefix, Value body, bool display) {
  if ((prefix != "," && prefix != "#,") || !is_symbol(body)) return false;
  std::string s;
  if (display) s = symbol_name(body);
  else write_symbol(s, symbol_name(body));
  return !s.empty() && s[0] == '@';
}

const char* hash_constructor(Value h) {
  switch (hash_info(h)->kind) {
    case HashKind::Eq: return "hasheq";
    case HashKind::Eqv: return "hasheqv";
    default: return "hash";
  }
}

// A set's constructor (print style) or, with angle, the name after "#<".
const char* set_constructor(Value table, bool angle) {
  static const char* const names[2][2][3] = {
      {{"seteq", "seteqv", "set"}, {"mutable-seteq", "mutable-seteqv", "mutable-set"}},
      {{"seteq:", "seteqv:", "set:"}, {"mutable-seteq:", "mutable-seteqv:", "mutable-set:"}}};
  const HashInfo* info = hash_info(table);
  int kind = info->kind == HashKind::Eq ? 0 : info->kind == HashKind::Eqv ? 1 : 2;
  return names[angle][info->is_mutable][kind];
}

}  // namespace

// ---------------------------------------------------------------------------
// PrintOut
// ---------------------------------------------------------------------------

void PrintOut::put(std::string_view s) {
  text_.append(s);
  for (unsigned char c : s) advance(column_, origin_, c);
  if (limited_) {
    for (unsigned char c : s) advance(attempt_column_, attempt_origin_, c);
    if (attempt_column_ > limit_) exceeded_ = true;
  }
}

// ---------------------------------------------------------------------------
// LinePrinter
// ---------------------------------------------------------------------------

LinePrinter::LinePrinter(Interp& I, PrintGraph& graph, PrintStyle style, PrintFlavor flavor)
    : I(I), graph_(graph), style_(style), flavor_(flavor), frames_(I.heap) {}

void LinePrinter::push(const Frame& f) { frames_.push(f); }
LinePrinter::Frame LinePrinter::load_top() { return frames_.top(); }
void LinePrinter::store_top(const Frame& f) { frames_.replace_top(f); }
void LinePrinter::pop() { frames_.pop(); }

Quoting LinePrinter::to_quoted(PrintOut& out, Quoting q, Value v) {
  if (q != Quoting::Unquoted) return q;
  if (graph_.needs_constructor(v)) return Quoting::Unquoted;
  out.put('\'');
  return Quoting::Quoted;
}

bool LinePrinter::write_label(PrintOut& out, Value v) {
  if (!graph_.has_labels()) return false;
  int label = graph_.label_of(v);
  if (label < 0) return false;
  int n = graph_.label_number(label);
  if (n >= 0) {
    out.put("#" + std::to_string(n) + "#");
    return true;
  }
  n = graph_.define_label(label, flavor_ == PrintFlavor::Builtin);
  out.put("#" + std::to_string(n) + "=");
  return false;
}

const char* LinePrinter::read_macro_prefix(Value l) {
  if (!is_pair(l) || !is_symbol(car(l))) return nullptr;
  Value rest = cdr(l);
  if (!is_pair(rest) || !cdr(rest).is_null()) return nullptr;
  Value h = car(l);
  const WellKnown& s = I.sym;
  if (h == s.quote) return "'";
  if (h == s.quasiquote) return "`";
  if (h == s.unquote) return ",";
  if (h == s.unquote_splicing) return ",@";
  std::string_view n = symbol_name(h);
  if (n == "syntax") return "#'";
  if (n == "quasisyntax") return "#`";
  if (n == "unsyntax") return "#,";
  if (n == "unsyntax-splicing") return "#,@";
  return nullptr;
}

const char* LinePrinter::tail_macro_prefix(Value sym, Quoting q) {
  if (!is_symbol(sym)) return nullptr;
  if (flavor_ == PrintFlavor::Pretty) return sym == I.sym.unquote && q != Quoting::Quoted ? "," : nullptr;
  if (style_ != PrintStyle::Print) return nullptr;
  const WellKnown& s = I.sym;
  if (sym == s.quote) return "'";
  if (sym == s.quasiquote) return "`";
  if (sym == s.unquote) return ",";
  if (sym == s.unquote_splicing) return ",@";
  std::string_view n = symbol_name(sym);
  if (n == "syntax") return "#'";
  if (n == "quasisyntax") return "#`";
  if (n == "unsyntax") return "#,";
  if (n == "unsyntax-splicing") return "#,@";
  return nullptr;
}

// The entries of a table in Racket's printing order (see hash.hpp: the
// built-in printers and the pretty-printer order keys differently).
const std::vector<std::pair<Value, Value>>& LinePrinter::hash_order(Value h) {
  auto [it, fresh] = hash_orders_.try_emplace(h.as_object());
  if (fresh) hash_entries(h, it->second, flavor_ == PrintFlavor::Pretty ? HashOrder::Pretty : HashOrder::Write);
  return it->second;
}

const std::vector<std::pair<Value, Value>>& LinePrinter::set_order(Value table) {
  auto [it, fresh] = set_orders_.try_emplace(table.as_object());
  if (fresh) hash_entries(table, it->second, HashOrder::Table);
  return it->second;
}

void LinePrinter::write_marker(PrintOut& out, const PrintSeq& seq) {
  if (seq.marker) {
    out.put(seq.marker);
  } else if (!seq.marker_name.is_empty_slot()) {
    std::string s;
    std::string name(symbol_name(seq.marker_name));
    write_symbol(s, seq.marker_struct_prefix ? "struct:" + name : name);
    out.put(s);
  }
}

PrintSeq::Item LinePrinter::next_item(PrintSeq& seq) {
  using Item = PrintSeq::Item;
  switch (seq.kind) {
    case PrintSeq::List: {
      Value l = seq.src;
      if (is_pair(l)) {
        seq.src = cdr(l);
        return {PrintSeq::Element, car(l), Value()};
      }
      if (l.is_null()) return {PrintSeq::End, Value(), Value()};
      seq.src = kNull;
      return {PrintSeq::Tail, l, Value()};
    }
    case PrintSeq::Star: {
      if (seq.index) return {PrintSeq::End, Value(), Value()};
      Value l = seq.src;
      if (is_pair(l) && graph_.label_of(l) < 0) {
        seq.src = cdr(l);
        return {PrintSeq::Element, car(l), Value()};
      }
      seq.index = 1;
      return {PrintSeq::Element, l, Value()};
    }
    case PrintSeq::Vector:
      if (seq.index < vector_length(seq.src)) return {PrintSeq::Element, vector_data(seq.src)[seq.index++], Value()};
      return {PrintSeq::End, Value(), Value()};
    case PrintSeq::Fields:
      if (seq.index < struct_nfields(seq.src)) return {PrintSeq::Element, struct_fields(seq.src)[seq.index++], Value()};
      return {PrintSeq::End, Value(), Value()};
    case PrintSeq::BoxContent:
      if (seq.index == 0) {
        seq.index = 1;
        return {PrintSeq::Element, box_value(seq.src), Value()};
      }
      return {PrintSeq::End, Value(), Value()};
    case PrintSeq::HashFlat: {
      const auto& order = *seq.order;
      if (seq.index / 2 >= order.size()) return {PrintSeq::End, Value(), Value()};
      const auto& e = order[seq.index / 2];
      Value v = seq.index % 2 == 0 ? e.first : e.second;
      ++seq.index;
      return {PrintSeq::Element, v, Value()};
    }
    case PrintSeq::HashEntries: {
      const auto& order = *seq.order;
      if (seq.index >= order.size()) return {PrintSeq::End, Value(), Value()};
      const auto& e = order[seq.index++];
      return {PrintSeq::EntryItem, e.first, e.second};
    }
    case PrintSeq::SetElements: {
      const auto& order = *seq.order;
      if (seq.index >= order.size()) return {PrintSeq::End, Value(), Value()};
      return {PrintSeq::Element, order[seq.index++].first, Value()};
    }
    case PrintSeq::Entry:
      if (seq.index == 0) {
        seq.index = 1;
        return {PrintSeq::Element, seq.src, Value()};
      }
      if (seq.index == 1) {
        seq.index = 2;
        return {PrintSeq::Tail, seq.aux, Value()};
      }
      return {PrintSeq::End, Value(), Value()};
  }
  return Item{PrintSeq::End, Value(), Value()};
}

bool LinePrinter::seq_at_end(const PrintSeq& seq) {
  PrintSeq copy = seq;
  return next_item(copy).kind == PrintSeq::End;
}

bool LinePrinter::seq_has_element(const PrintSeq& seq) {
  PrintSeq copy = seq;
  auto k = next_item(copy).kind;
  return k == PrintSeq::Element || k == PrintSeq::EntryItem;
}

LinePrinter::Opened LinePrinter::open_compound(PrintOut& out, Value v, Quoting q, bool convert_pairs) {
  Opened o{PrintSeq{}, q, false};
  PrintSeq& seq = o.seq;
  switch (v.as_object()->type()) {
    case Type::Pair: {
      // q is the quoting after to_quoted (the caller handles read macros).
      seq.src = v;
      if (q != Quoting::Unquoted || !convert_pairs) {
        seq.kind = PrintSeq::List;
        return o;
      }
      Value l = v;
      while (is_pair(l)) l = cdr(l);
      if (l.is_null()) {
        seq.kind = PrintSeq::List;
        seq.marker = "list";
      } else {
        seq.kind = PrintSeq::Star;
        seq.marker = is_pair(cdr(v)) && graph_.label_of(cdr(v)) < 0 ? "list*" : "cons";
      }
      return o;
    }
    case Type::Vector:
      o.quoting = to_quoted(out, q, v);
      seq.kind = PrintSeq::Vector;
      seq.src = v;
      if (o.quoting == Quoting::Unquoted) seq.marker = "vector";
      else out.put('#');
      return o;
    case Type::Box:
      o.quoting = to_quoted(out, q, v);
      seq.kind = PrintSeq::BoxContent;
      seq.src = v;
      if (o.quoting == Quoting::Unquoted) {
        seq.marker = "box";
      } else {
        out.put("#&");
        o.is_box_prefix = true;
      }
      return o;
    case Type::Struct: {
      if (is_racket_set(v)) {
        // (set 1 2) where constructor notation applies, else #<set: 1 2>
        seq.kind = PrintSeq::SetElements;
        seq.src = racket_set_table(v);
        seq.order = &set_order(seq.src);
        seq.angle = q != Quoting::Unquoted;
        seq.marker = set_constructor(seq.src, seq.angle);
        return o;
      }
      Value st = struct_type_of(v);
      bool prefab = struct_type_info(st)->prefab;
      if (prefab) o.quoting = to_quoted(out, q, v);
      seq.kind = PrintSeq::Fields;
      seq.src = v;
      seq.marker_name = struct_type_name(st);
      if (o.quoting != Quoting::Unquoted) {
        out.put(prefab ? "#s" : "#");
        seq.marker_struct_prefix = !prefab;
      }
      return o;
    }
    case Type::HashTable:
      o.quoting = to_quoted(out, q, v);
      seq.src = v;
      seq.order = &hash_order(v);
      if (o.quoting == Quoting::Unquoted) {
        seq.kind = PrintSeq::HashFlat;
        seq.marker = hash_constructor(v);
      } else {
        seq.kind = PrintSeq::HashEntries;
        out.put('#');
        out.put(hash_constructor(v));
      }
      return o;
    default:
      return o;
  }
}

void LinePrinter::write_atom(PrintOut& out, Value v, Quoting q) {
  std::string s;
  bool display = style_ == PrintStyle::Display;
  if (v.is_fixnum()) {
    out.put(std::to_string(v.as_fixnum()));
    return;
  }
  if (v.is_imm()) {
    switch (v.imm_kind()) {
      case Value::Imm::False: out.put("#f"); return;
      case Value::Imm::True: out.put("#t"); return;
      case Value::Imm::Null:
        to_quoted(out, q, v);
        out.put("()");
        return;
      case Value::Imm::Void: out.put("#<void>"); return;
      case Value::Imm::Eof: out.put("#<eof>"); return;
      case Value::Imm::Undefined: out.put("#<undefined>"); return;
      case Value::Imm::Unsupplied: out.put("#<unsupplied>"); return;
      case Value::Imm::Char:
        if (display) utf8_append(s, v.as_char());
        else write_char_literal(s, v.as_char());
        out.put(s);
        return;
    }
  }
  if (!v.is_object()) {
    out.put("#<empty>");
    return;
  }
  switch (v.as_object()->type()) {
    case Type::Flonum:
    case Type::Bignum:
    case Type::Ratnum:
    case Type::Complex:
      out.put(num::to_string(I, v));
      return;
    case Type::Symbol:
      to_quoted(out, q, v);
      if (display) out.put(symbol_name(v));
      else write_symbol(s, symbol_name(v)), out.put(s);
      return;
    case Type::Keyword:
      to_quoted(out, q, v);
      if (display) {
        out.put("#:");
        out.put(keyword_name(v));
      } else {
        write_keyword(s, keyword_name(v));
        out.put(s);
      }
      return;
    case Type::String:
      if (display) s = utf8_encode(std::u32string_view(string_data(v), string_length(v)));
      else write_string_literal(s, string_data(v), string_length(v));
      out.put(s);
      return;
    case Type::Bytes: {
      auto g = as_generic(v);
      if (display) {
        out.put(std::string_view(reinterpret_cast<const char*>(g->raw()), g->nraw));
        return;
      }
      s += "#\"";
      for (uint32_t i = 0; i < g->nraw; ++i) {
        unsigned char c = g->raw()[i];
        switch (c) {
          case '"': s += "\\\""; break;
          case '\\': s += "\\\\"; break;
          case 7: s += "\\a"; break;
          case 8: s += "\\b"; break;
          case 9: s += "\\t"; break;
          case 10: s += "\\n"; break;
          case 11: s += "\\v"; break;
          case 12: s += "\\f"; break;
          case 13: s += "\\r"; break;
          case 27: s += "\\e"; break;
          default:
            if (c >= 32 && c < 127) {
              s += char(c);
            } else {
              // octal, padded to three digits when a digit follows
              bool digit_next = i + 1 < g->nraw && g->raw()[i + 1] >= '0' && g->raw()[i + 1] <= '7';
              char buf[8];
              std::snprintf(buf, sizeof buf, digit_next ? "\\%03o" : "\\%o", unsigned(c));
              s += buf;
            }
        }
      }
      s += '"';
      out.put(s);
      return;
    }
    case Type::Struct: {  // opaque
      out.put("#<");
      out.put(symbol_name(struct_type_name(struct_type_of(v))));
      out.put(">");
      return;
    }
    case Type::StructType:
      out.put("#<struct-type:");
      out.put(symbol_name(struct_type_name(v)));
      out.put(">");
      return;
    case Type::Closure:
    case Type::Primitive:
    case Type::CaseLambda:
      out.put(procedure_label(v));
      return;
    case Type::Parameter: {
      auto g = as_generic(v);
      if (g->nvals > 2 && is_symbol(g->vals[2])) {
        out.put("#<procedure:");
        out.put(symbol_name(g->vals[2]));
        out.put(">");
      } else {
        out.put("#<procedure:parameter-procedure>");
      }
      return;
    }
    case Type::Continuation:
    case Type::EscapeCont:
      out.put("#<procedure>");
      return;
    case Type::Promise: {
      auto g = as_generic(v);
      if (g->vals[0].is_true()) {
        // forced: the value, written
        PrintGraph inner_graph(I, g->vals[1], false, false);
        LinePrinter inner(I, inner_graph, PrintStyle::Write, flavor_);
        out.put("#<promise!");
        std::string t;
        PrintOut inner_out(t, out.column());
        inner.write(inner_out, g->vals[1], Quoting::Off);
        out.put(t);
        out.put(">");
      } else {
        std::string n = Vm::procedure_name(g->vals[1]);
        out.put(n.empty() ? "#<promise>" : "#<promise:" + n + ">");
      }
      return;
    }
    case Type::Values: {
      auto g = as_generic(v);
      for (uint32_t i = 0; i < g->nvals; ++i) {
        if (i) out.put(" ");
        PrintGraph inner_graph(I, g->vals[i], q != Quoting::Off, false);
        LinePrinter inner(I, inner_graph, style_, flavor_);
        inner.write(out, g->vals[i], q);
      }
      return;
    }
    case Type::Port: {
      Port* p = port_of(v);
      out.put(p->is_input() ? "#<input-port:" : "#<output-port:");
      out.put(p->name());
      out.put(">");
      return;
    }
    case Type::Regexp: {
      out.put("#rx");
      Value src = as_generic(v)->vals[0];
      if (is_string(src)) write_string_literal(s, string_data(src), string_length(src));
      out.put(s);
      return;
    }
    case Type::Alias: {
      Value base = v;
      while (is_type(base, Type::Alias)) base = as_generic(base)->vals[0];
      write_atom(out, base, q);
      return;
    }
    case Type::Cell: out.put("#<global>"); return;
    case Type::Code: out.put("#<code>"); return;
    case Type::Macro: out.put("#<macro>"); return;
    case Type::Environment: out.put("#<namespace>"); return;
    default: break;
  }
  if (auto& hook = I.print_hook(v.as_object()->type())) {
    hook(I, s, v, style_);
    out.put(s);
    return;
  }
  if (v.as_object()->type() == Type::Native) {
    auto slot = reinterpret_cast<NativeSlot*>(as_generic(v)->raw());
    out.put("#<");
    out.put(slot->kind ? slot->kind : "native");
    out.put(">");
    return;
  }
  out.put("#<object>");
}

void LinePrinter::start(PrintOut& out, Value v, Quoting q) {
  for (;;) {
    if (out.exceeded()) return;
    if (!print_is_compound(v)) {
      write_atom(out, v, q);
      return;
    }
    if (write_label(out, v)) return;
    if (is_pair(v)) {
      q = to_quoted(out, q, v);
      bool abbreviate = flavor_ == PrintFlavor::Builtin ? style_ == PrintStyle::Print : q != Quoting::Unquoted;
      if (const char* prefix = abbreviate ? read_macro_prefix(v) : nullptr) {
        out.put(prefix);
        Value body = car(cdr(v));
        if (needs_space_after_unquote(prefix, body, style_ == PrintStyle::Display)) out.put(" ");
        v = body;
        continue;
      }
      Opened o = open_compound(out, v, q, true);
      out.put("(");
      write_marker(out, o.seq);
      push(Frame{o.seq, q, !o.seq.has_marker(), true, o.seq.has_marker()});
      return;
    }
    Opened o = open_compound(out, v, q, true);
    if (o.is_box_prefix) {
      v = box_value(v);
      q = o.quoting;
      continue;
    }
    out.put(o.seq.angle ? "#<" : "(");
    write_marker(out, o.seq);
    push(Frame{o.seq, o.quoting, !o.seq.has_marker(), false, false});
    return;
  }
}

void LinePrinter::step(PrintOut& out) {
  Frame f = load_top();
  PrintSeq& seq = f.seq;
  const char* space = f.first ? "" : " ";
  if (seq.kind == PrintSeq::List && !f.first) {
    Value l = seq.src;
    if (f.check_tail && is_pair(l) && !f.skip_label && graph_.has_labels()) {
      int label = graph_.label_of(l);
      if (label >= 0) {
        out.put(" . ");
        if (write_label(out, l)) {
          out.put(")");
          pop();
          return;
        }
        // the labelled tail prints as a list of its own: " . #0=(...))"
        seq.src = kNull;
        store_top(f);
        out.put("(");
        PrintSeq inner;
        inner.kind = PrintSeq::List;
        inner.src = l;
        push(Frame{inner, f.quoting, true, true, false});
        return;
      }
    }
    f.skip_label = false;
    if (f.check_tail && is_pair(l)) {
      Value rest = cdr(l);
      if (const char* prefix = tail_macro_prefix(car(l), f.quoting);
          prefix && is_pair(rest) && cdr(rest).is_null()) {
        out.put(" . ");
        out.put(prefix);
        Value body = car(rest);
        if (flavor_ == PrintFlavor::Builtin && needs_space_after_unquote(prefix, body, false)) out.put(" ");
        seq.src = kNull;
        store_top(f);
        start(out, body, f.quoting);
        return;
      }
    }
  }
  if (seq.kind == PrintSeq::Star && flavor_ == PrintFlavor::Pretty) {
    // pretty-print: (list* a b . ,c) when the element before the last is
    // `unquote` (the built-in print leaves constructor lists alone)
    Value l = seq.src;
    if (!seq.index && is_pair(l) && graph_.label_of(l) < 0) {
      Value rest = cdr(l);
      bool last_follows = !is_pair(rest) || graph_.label_of(rest) >= 0;
      if (const char* prefix = tail_macro_prefix(car(l), f.quoting); prefix && last_follows) {
        out.put(" . ");
        out.put(prefix);
        seq.index = 1;
        store_top(f);
        start(out, rest, f.quoting);
        return;
      }
    }
  }
  PrintSeq::Item item = next_item(seq);
  switch (item.kind) {
    case PrintSeq::End:
      out.put(seq.angle ? ">" : ")");
      pop();
      return;
    case PrintSeq::Element:
      f.first = false;
      store_top(f);
      out.put(space);
      start(out, item.value, f.quoting);
      return;
    case PrintSeq::Tail:
      f.first = false;
      store_top(f);
      out.put(" . ");
      start(out, item.value, f.quoting);
      return;
    case PrintSeq::EntryItem: {
      f.first = false;
      store_top(f);
      out.put(space);
      out.put("(");
      PrintSeq entry;
      entry.kind = PrintSeq::Entry;
      entry.src = item.value;
      entry.aux = item.aux;
      push(Frame{entry, f.quoting, true, false, false});
      return;
    }
  }
}

bool LinePrinter::write(PrintOut& out, Value v, Quoting q) {
  size_t base = frames_.size();
  start(out, v, q);
  return run(out, base);
}

bool LinePrinter::write_entry(PrintOut& out, Value key, Value value, Quoting q) {
  size_t base = frames_.size();
  out.put("(");
  PrintSeq entry;
  entry.kind = PrintSeq::Entry;
  entry.src = key;
  entry.aux = value;
  push(Frame{entry, q, true, false, false});
  return run(out, base);
}

bool LinePrinter::run(PrintOut& out, size_t base) {
  while (frames_.size() > base) {
    if (out.exceeded()) {
      while (frames_.size() > base) pop();
      return false;
    }
    step(out);
  }
  return !out.exceeded();
}

// ---------------------------------------------------------------------------
// The built-in printer
// ---------------------------------------------------------------------------

void print_value(Interp& I, std::string& out, Value v, PrintStyle style, bool show_sharing) {
  PrintOut o(out, 0);
  bool quoting = style == PrintStyle::Print;
  PrintGraph graph(I, v, quoting, show_sharing);
  LinePrinter p(I, graph, style, PrintFlavor::Builtin);
  p.write(o, v, quoting ? Quoting::Unquoted : Quoting::Off);
}

std::string print_to_string(Interp& I, Value v, PrintStyle style) {
  std::string s;
  print_value(I, s, v, style);
  return s;
}

}  // namespace ergo
