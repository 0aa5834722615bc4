// string_prims.cpp — strings, characters and symbols.
#include "runtime/format.hpp"
#include "runtime/port.hpp"

namespace ergo {

namespace {

Value p_string_p(Interp&, Value* a, int) { return Value::boolean(is_string(a[0])); }
Value p_string_length(Interp& I, Value* a, int) {
  if (!is_string(a[0])) throw_wrong_type(I, "string-length", "string?", a[0]);
  return Value::fixnum(int64_t(string_length(a[0])));
}
Value p_string_append(Interp& I, Value* a, int n) {
  std::u32string s;
  for (int i = 0; i < n; ++i) {
    if (!is_string(a[i])) throw_wrong_type_at(I, "string-append", "string?", i, a, n);
    s.append(string_data(a[i]), string_length(a[i]));
  }
  return I.make_string(std::u32string_view(s));
}
Value p_symbol_to_string(Interp& I, Value* a, int) {
  if (!is_symbol(a[0])) throw_wrong_type(I, "symbol->string", "symbol?", a[0]);
  return I.make_string(symbol_name(a[0]));
}
Value p_string_to_symbol(Interp& I, Value* a, int) {
  if (!is_string(a[0])) throw_wrong_type(I, "string->symbol", "string?", a[0]);
  return I.intern(string_utf8(a[0]));
}

const PrimDef kStringPrims[] = {
    {"string?", p_string_p, 1, 1},
    {"string-length", p_string_length, 1, 1},
    {"string-append", p_string_append, 0, -1},
    {"symbol->string", p_symbol_to_string, 1, 1},
    {"string->symbol", p_string_to_symbol, 1, 1},
};

}  // namespace

void register_string_primitives(Interp& I) { I.define_primitives(kStringPrims); }

}  // namespace ergo
