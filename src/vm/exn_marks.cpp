// exn_marks.cpp — where an exn was raised (its continuation marks), and the message of an uncaught one.
#include <cstdlib>
#include <cstring>

#include "core/utf8.hpp"
#include "data/structs.hpp"
#include "print/printer.hpp"
#include "vm/vm.hpp"

namespace ergo {

namespace {

// An exn's continuation-marks field holds an opaque object that prints as
// #<continuation-mark-set>, like Racket's; its one Value is the list of the
// source locations (strings, innermost first) where the exn was raised.
constexpr const char* kMarkSetKind = "continuation-mark-set";

Value make_mark_set(Interp& I, Value locations) {
  Value m = I.make_native(nullptr, nullptr, kMarkSetKind, 1);
  I.heap.store(m.as_object(), &as_generic(m)->vals[0], locations);
  return m;
}

bool is_mark_set(Value v) {
  if (!is_type(v, Type::Native) || as_generic(v)->nvals != 1) return false;
  const char* kind = reinterpret_cast<const NativeSlot*>(as_generic(v)->raw())->kind;
  return kind && std::strcmp(kind, kMarkSetKind) == 0;
}

// The annotator: record where an exn was raised, if its field is unset.
void record_raise_location(Interp& I, Value exn) {
  if (!is_type(exn, Type::Struct) || !struct_is_a(exn, I.exn_type(ExnKind::Fail))) {
    if (!is_type(exn, Type::Struct) || struct_nfields(exn) < 2) return;
  }
  if (struct_nfields(exn) < 2 || !struct_fields(exn)[1].is_false()) return;
  // Innermost first; frames in the embedded libraries (lib/ergo) are left
  // out so that the location names the user's code.
  auto frames = vm_of(I).backtrace(16);
  SrcLoc here = vm_of(I).current_location();
  frames.insert(frames.begin(), here);
  RootedValues locs(I.heap);
  for (auto& f : frames) {
    std::string s = I.format_srcloc(f);
    if (s.empty() || s.rfind("ergo/", 0) == 0) continue;
    locs.push_back(I.make_string(s));
  }
  Value marks = make_mark_set(I, I.list_from(locs.vec().data(), locs.size()));
  I.heap.store(exn.as_object(), &struct_fields(exn)[1], marks);
}

size_t default_stack_bytes() {
  // 512 MB of address space (committed only as it is used): room for some
  // ten million nested non-tail calls, while a runaway recursion stops with
  // an error in seconds rather than exhausting the machine. ERGO_STACK_MB
  // overrides it.
  size_t mb = 512;
  if (const char* env = std::getenv("ERGO_STACK_MB")) {
    long v = std::strtol(env, nullptr, 10);
    if (v >= 16) mb = size_t(v);
  }
  return mb << 20;
}

// Owns the main thread's Vm (the other threads own theirs).
struct MainVm : Interp::Extension {
  std::unique_ptr<Vm> vm;
};

}  // namespace

void install_machine(Interp& I) {
  auto main = std::make_unique<MainVm>();
  main->vm = std::make_unique<Vm>(I, default_stack_bytes());
  I.main_thread().evaluator = main->vm.get();
  I.own_extension(std::move(main));
  I.hooks.exn_annotators.push_back(record_raise_location);
}

std::string describe_uncaught(Interp& I, Value payload) {
  std::string msg;
  std::string where;
  if (is_type(payload, Type::Struct) && struct_nfields(payload) >= 2 && is_string(struct_fields(payload)[0]) &&
      struct_is_a(payload, I.exn_type(ExnKind::Fail))) {
    Value m = struct_fields(payload)[0];
    msg = utf8_encode(std::u32string_view(string_data(m), string_length(m)));
    Value marks = struct_fields(payload)[1];
    if (is_mark_set(marks)) marks = as_generic(marks)->vals[0];
    if (is_pair(marks) && is_string(car(marks))) {
      Value w = car(marks);
      where = utf8_encode(std::u32string_view(string_data(w), string_length(w)));
    }
  } else if (is_type(payload, Type::Struct) && struct_nfields(payload) >= 1 && is_string(struct_fields(payload)[0])) {
    Value m = struct_fields(payload)[0];
    msg = utf8_encode(std::u32string_view(string_data(m), string_length(m)));
  } else {
    msg = "uncaught exception: " + print_to_string(I, payload, PrintStyle::Print);
  }
  // Syntax and read errors carry their location in the message already.
  bool located = is_type(payload, Type::Struct) && (struct_is_a(payload, I.exn_type(ExnKind::Syntax)) ||
                                                    struct_is_a(payload, I.exn_type(ExnKind::Read)));
  if (!where.empty() && !located) return where + ": " + msg;
  return msg;
}

}  // namespace ergo
