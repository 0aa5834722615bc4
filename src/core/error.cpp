// error.cpp — building Racket-worded error messages and raising them.
#include "core/error.hpp"

#include "core/interp.hpp"
#include "print/printer.hpp"
#include "vm/vm.hpp"

namespace ergo {

namespace {
std::string ordinal(int n) {
  std::string s = std::to_string(n);
  int m100 = n % 100, m10 = n % 10;
  if (m100 >= 11 && m100 <= 13) return s + "th";
  if (m10 == 1) return s + "st";
  if (m10 == 2) return s + "nd";
  if (m10 == 3) return s + "rd";
  return s + "th";
}
}  // namespace

void throw_raise(Interp& I, Value payload, bool continuable) {
  I.inflight.set(payload);
  throw SchemeError{payload, continuable};
}

void throw_exn(Interp& I, ExnKind kind, std::string message) {
  throw_raise(I, I.make_exn(kind, message));
}

void throw_wrong_type(Interp& I, std::string_view who, std::string_view expected, Value given) {
  std::string msg(who);
  msg += ": contract violation\n  expected: ";
  msg += expected;
  msg += "\n  given: ";
  msg += print_to_string(I, given, PrintStyle::Print);
  throw_exn(I, ExnKind::Contract, msg);
}

void throw_wrong_type_at(Interp& I, std::string_view who, std::string_view expected, int index, const Value* args,
                         int argc) {
  if (argc <= 1) throw_wrong_type(I, who, expected, args[index]);
  std::string msg(who);
  msg += ": contract violation\n  expected: ";
  msg += expected;
  msg += "\n  given: ";
  msg += print_to_string(I, args[index], PrintStyle::Print);
  msg += "\n  argument position: " + ordinal(index + 1);
  msg += "\n  other arguments...:";
  for (int i = 0; i < argc; ++i) {
    if (i == index) continue;
    msg += "\n   ";
    msg += print_to_string(I, args[i], PrintStyle::Print);
  }
  throw_exn(I, ExnKind::Contract, msg);
}

void throw_index_range(Interp& I, std::string_view who, std::string_view kind, Value index, size_t length,
                       Value object) {
  std::string msg(who);
  if (length == 0) {
    msg += ": index is out of range for empty ";
    msg += kind;
    msg += "\n  index: " + print_to_string(I, index, PrintStyle::Print);
    msg += "\n  ";
    msg += kind;
    msg += ": " + print_to_string(I, object, PrintStyle::Print);
  } else {
    msg += ": index is out of range\n  index: " + print_to_string(I, index, PrintStyle::Print);
    msg += "\n  valid range: [0, " + std::to_string(length - 1) + "]";
    msg += "\n  ";
    msg += kind;
    msg += ": " + print_to_string(I, object, PrintStyle::Print);
  }
  throw_exn(I, ExnKind::Contract, msg);
}

void throw_arity(Interp& I, Value procedure, const Value* args, int argc) {
  (void)args;
  std::string name = Vm::procedure_name(procedure);
  std::string msg = name.empty() ? "arity mismatch;" : name + ": arity mismatch;";
  msg += "\n the expected number of arguments does not match the given number";
  std::string expected = I.arity_description(procedure);
  if (!expected.empty()) msg += "\n  expected: " + expected;
  msg += "\n  given: " + std::to_string(argc);
  throw_exn(I, ExnKind::Arity, msg);
}

void throw_contract(Interp& I, std::string_view who, std::string_view message) {
  std::string msg(who);
  msg += ": ";
  msg += message;
  throw_exn(I, ExnKind::Contract, msg);
}

}  // namespace ergo
