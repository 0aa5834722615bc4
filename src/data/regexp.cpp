// regexp.cpp — regexp values (#rx, #px): compiling a pattern and searching with it.
#include "data/regexp.hpp"

#include <cstring>

#include "print/printer.hpp"
#include "data/regex_engine.hpp"

namespace ergo {

namespace {

void delete_program(void* p) { rx::ProgramDeleter()(static_cast<rx::Program*>(p)); }

std::u32string_view view(Value s) { return std::u32string_view(string_data(s), string_length(s)); }

}  // namespace

const rx::Program& regexp_program(Value rx) {
  auto slot = reinterpret_cast<NativeSlot*>(as_generic(rx)->raw());
  return *static_cast<const rx::Program*>(slot->ptr);
}

Value compile_regexp(Interp& I, Value source, bool pregexp, const char* who) {
  rx::ProgramPtr prog;
  try {
    prog = rx::compile(view(source), pregexp);
  } catch (rx::CompileError& e) {
    std::string msg = std::string(who) + ": " + e.message + "\n  pattern: " + print_to_string(I, source, PrintStyle::Write);
    throw_exn(I, std::string_view(who) == "read" ? ExnKind::Read : ExnKind::Contract, msg);
  }
  Value src = I.make_string(view(source));
  src.as_object()->set(kStringImmutable);
  Value rx = I.make_native(prog.release(), delete_program, "regexp", 1, Type::Regexp);
  I.heap.store(rx.as_object(), &as_generic(rx)->vals[0], src);
  if (pregexp) rx.as_object()->set(kRegexpPregexp);
  return rx;
}

Value Interp::make_regexp(Value source, bool pregexp) { return compile_regexp(*this, source, pregexp, "read"); }

bool regexp_search(Interp&, Value rx, std::u32string_view s, size_t from, size_t* mstart, size_t* mend) {
  std::vector<ptrdiff_t> spans;
  if (!rx::search(regexp_program(rx), s.data(), 0, from, s.size(), spans)) return false;
  *mstart = size_t(spans[0]);
  *mend = size_t(spans[1]);
  return true;
}

}  // namespace ergo
