// io_prims.cpp — display, write, print, printf and friends on the current ports.
#include "read/printer.hpp"
#include "runtime/format.hpp"
#include "runtime/port.hpp"

namespace ergo {

namespace {

Port& out_arg(Interp& I, const char* who, Value* a, int n, int at) {
  if (n > at) {
    if (!is_port(a[at]) || !port_of(a[at])->is_output()) throw_wrong_type(I, who, "output-port?", a[at]);
    return *port_of(a[at]);
  }
  return I.output_port();
}

Value p_display(Interp& I, Value* a, int n) {
  std::string s;
  print_value(I, s, a[0], PrintStyle::Display);
  out_arg(I, "display", a, n, 1).write(s);
  return kVoid;
}
Value p_write(Interp& I, Value* a, int n) {
  std::string s;
  print_value(I, s, a[0], PrintStyle::Write);
  out_arg(I, "write", a, n, 1).write(s);
  return kVoid;
}
Value p_print(Interp& I, Value* a, int n) {
  std::string s;
  print_value(I, s, a[0], PrintStyle::Print);
  out_arg(I, "print", a, n, 1).write(s);
  return kVoid;
}
Value p_newline(Interp& I, Value* a, int n) {
  out_arg(I, "newline", a, n, 0).write("\n");
  return kVoid;
}
Value p_displayln(Interp& I, Value* a, int n) {
  std::string s;
  print_value(I, s, a[0], PrintStyle::Display);
  s += '\n';
  out_arg(I, "displayln", a, n, 1).write(s);
  return kVoid;
}
Value p_printf(Interp& I, Value* a, int n) {
  I.output_port().write(format_directives(I, "printf", a[0], a + 1, n - 1));
  return kVoid;
}
Value p_eprintf(Interp& I, Value* a, int n) {
  I.error_port().write(format_directives(I, "eprintf", a[0], a + 1, n - 1));
  return kVoid;
}
Value p_format(Interp& I, Value* a, int n) {
  return I.make_string(format_directives(I, "format", a[0], a + 1, n - 1));
}

const PrimDef kIoPrims[] = {
    {"display", p_display, 1, 2}, {"write", p_write, 1, 2},     {"print", p_print, 1, 2},
    {"newline", p_newline, 0, 1}, {"displayln", p_displayln, 1, 2}, {"printf", p_printf, 1, -1},
    {"eprintf", p_eprintf, 1, -1}, {"format", p_format, 1, -1},
};

}  // namespace

void register_io_primitives(Interp& I) { I.define_primitives(kIoPrims); }

}  // namespace ergo
