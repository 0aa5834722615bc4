// print_prims.cpp — pretty-print, pretty-write, pretty-display, pretty-format and pretty-print-columns.
#include "runtime/print_prims.hpp"

#include <string>

#include "print/pretty.hpp"
#include "data/numbers.hpp"
#include "data/port.hpp"

namespace ergo {

namespace {

constexpr int64_t kDefaultColumns = 79;

bool is_infinity(Interp& I, Value v) { return is_symbol(v) && v == I.intern("infinity"); }

size_t width_of(Interp& I, Value v) {
  if (is_infinity(I, v)) return kPrettyUnlimited;
  if (v.is_fixnum()) return v.as_fixnum() < 0 ? 0 : size_t(v.as_fixnum());
  if (num::is_exact_integer(v)) return num::sign(I, v, "pretty-print-columns") < 0 ? 0 : kPrettyUnlimited;
  return size_t(kDefaultColumns);
}

// The guard of pretty-print-columns.
Value p_columns_guard(Interp& I, Value* a, int) {
  Value v = a[0];
  bool ok = is_infinity(I, v) || (num::is_number(v) && num::is_integer(v));
  if (!ok) throw_wrong_type(I, "pretty-print-columns", "(or/c integer? 'infinity)", v);
  return v;
}

// (pretty-print v [port [quote-depth]] #:newline? [newline? #t]) and friends.
// Keywords arrive as ordinary arguments (kPrimKeywords), indistinguishable
// from keyword values: only #:newline? followed by an argument is taken as
// the keyword.
Value pretty_common(Interp& I, const char* who, Value* a, int n, PrintStyle style, bool allow_depth) {
  Value positional[3];
  int npos = 0;
  bool newline = true;
  for (int i = 0; i < n; ++i) {
    if (is_keyword(a[i]) && keyword_name(a[i]) == "newline?" && i + 1 < n) {
      Value flag = a[++i];
      if (!flag.is_bool()) throw_wrong_type(I, who, "boolean?", flag);
      newline = flag.is_true();
      continue;
    }
    if (npos == (allow_depth ? 3 : 2)) throw_arity(I, a[-1], a, n);
    positional[npos++] = a[i];
  }
  if (npos == 0) throw_arity(I, a[-1], a, n);
  Value port = npos > 1 ? positional[1] : I.current_output();
  if (!is_port(port) || !port_of(port)->is_output()) throw_wrong_type(I, who, "output-port?", port);
  bool quoted = false;
  if (npos > 2) {
    Value d = positional[2];
    if (!(d.is_fixnum() && (d.as_fixnum() == 0 || d.as_fixnum() == 1))) throw_wrong_type(I, who, "(or/c 0 1)", d);
    quoted = d.as_fixnum() == 1;
  }
  // Racket counts columns only on ports that count lines; ours never do
  // outside the REPL, so every layout starts at column 0.
  size_t width = pretty_print_width(I);
  std::string s;
  PrintStyle effective = style == PrintStyle::Print && quoted ? PrintStyle::Write : style;
  pretty_print(I, s, positional[0], effective, width, 0);
  // An unlimited width writes no final newline (Racket's print-line hook).
  if (newline && width != kPrettyUnlimited) s += '\n';
  port_of(port)->write(s);
  return kVoid;
}

Value p_pretty_print(Interp& I, Value* a, int n) { return pretty_common(I, "pretty-print", a, n, PrintStyle::Print, true); }
Value p_pretty_write(Interp& I, Value* a, int n) { return pretty_common(I, "pretty-write", a, n, PrintStyle::Write, false); }
Value p_pretty_display(Interp& I, Value* a, int n) {
  return pretty_common(I, "pretty-display", a, n, PrintStyle::Display, false);
}

// (pretty-format v [width] #:mode ['print | 'write | 'display])
Value p_pretty_format(Interp& I, Value* a, int n) {
  Value positional[2];
  int npos = 0;
  PrintStyle style = PrintStyle::Print;
  for (int i = 0; i < n; ++i) {
    if (is_keyword(a[i]) && keyword_name(a[i]) == "mode" && i + 1 < n) {
      Value m = a[++i];
      std::string_view name = is_symbol(m) ? symbol_name(m) : "";
      if (name == "print") style = PrintStyle::Print;
      else if (name == "write") style = PrintStyle::Write;
      else if (name == "display") style = PrintStyle::Display;
      else throw_wrong_type(I, "pretty-format", "(or/c 'print 'write 'display)", m);
      continue;
    }
    if (npos == 2) throw_arity(I, a[-1], a, n);
    positional[npos++] = a[i];
  }
  if (npos == 0) throw_arity(I, a[-1], a, n);
  size_t width = pretty_print_width(I);
  if (npos > 1) width = width_of(I, p_columns_guard(I, &positional[1], 1));
  std::string s;
  pretty_print(I, s, positional[0], style, width, 0);
  return I.make_string(s);
}

const PrimDef kPrintPrims[] = {
    {"pretty-print", p_pretty_print, 1, -1, kPrimKeywords},
    {"pretty-write", p_pretty_write, 1, -1, kPrimKeywords},
    {"pretty-display", p_pretty_display, 1, -1, kPrimKeywords},
    {"pretty-format", p_pretty_format, 1, -1, kPrimKeywords},
};

}  // namespace

size_t pretty_print_width(Interp& I) {
  Value param = I.global_value("pretty-print-columns");
  if (!is_type(param, Type::Parameter)) return size_t(kDefaultColumns);
  return width_of(I, as_generic(param)->vals[0]);
}

void register_print_primitives(Interp& I) {
  I.define_primitives(kPrintPrims);
  Generic* param = I.heap.make_generic(Type::Parameter, 2, 0);
  param->vals[0] = Value::fixnum(kDefaultColumns);
  param->vals[1] = I.make_primitive_object("pretty-print-columns", p_columns_guard, 1, 1, 0, 0);
  I.define_global("pretty-print-columns", Value::object(param));
}

}  // namespace ergo
