// error.hpp — how C++ code raises Scheme exceptions (Racket's exn hierarchy).
#pragma once

#include <exception>
#include <string>
#include <string_view>

#include "core/value.hpp"

namespace ergo {

class Interp;

// Racket's built-in exception structure types that the runtime raises.
enum class ExnKind {
  Fail,              // exn:fail
  Contract,          // exn:fail:contract
  Arity,             // exn:fail:contract:arity
  DivideByZero,      // exn:fail:contract:divide-by-zero
  Variable,          // exn:fail:contract:variable
  Syntax,            // exn:fail:syntax
  Read,              // exn:fail:read
  ReadEof,           // exn:fail:read:eof
  Filesystem,        // exn:fail:filesystem
  Network,           // exn:fail:network
  OutOfMemory,       // exn:fail:out-of-memory
  User,              // exn:fail:user
  Break,             // exn:break
};

// The exn structure types, parents first: name, and the kind of the parent
// (kind == parent for the direct subtypes of exn itself).
struct ExnTypeDef {
  ExnKind kind;
  const char* name;
  ExnKind parent;
  bool parent_is_exn;
};
inline constexpr ExnTypeDef kExnTypes[] = {
    {ExnKind::Fail, "exn:fail", ExnKind::Fail, true},
    {ExnKind::Contract, "exn:fail:contract", ExnKind::Fail, false},
    {ExnKind::Arity, "exn:fail:contract:arity", ExnKind::Contract, false},
    {ExnKind::DivideByZero, "exn:fail:contract:divide-by-zero", ExnKind::Contract, false},
    {ExnKind::Variable, "exn:fail:contract:variable", ExnKind::Contract, false},
    {ExnKind::Syntax, "exn:fail:syntax", ExnKind::Fail, false},
    {ExnKind::Read, "exn:fail:read", ExnKind::Fail, false},
    {ExnKind::ReadEof, "exn:fail:read:eof", ExnKind::Read, false},
    {ExnKind::Filesystem, "exn:fail:filesystem", ExnKind::Fail, false},
    {ExnKind::Network, "exn:fail:network", ExnKind::Fail, false},
    {ExnKind::OutOfMemory, "exn:fail:out-of-memory", ExnKind::Fail, false},
    {ExnKind::User, "exn:fail:user", ExnKind::Fail, false},
    {ExnKind::Break, "exn:break", ExnKind::Break, true},
};

// The C++ exception that carries a raised Scheme value up to the VM, which
// turns it into a Scheme raise at the point of the failing primitive. The
// value is also held in a root of the Interp while in flight.
struct SchemeError {
  Value payload;
  bool continuable = false;
};

// Thrown by the heap when the memory limit is reached; the VM turns it into
// an exn:fail:out-of-memory.
struct OutOfMemory : std::exception {
  const char* what() const noexcept override { return "out of memory"; }
};

// Thrown at a safe point when the step budget (Interp::set_fuel) is spent.
// Not a Scheme exception: no handler sees it; VM runs unwind as for a killed
// thread, and the Engine reports it.
struct OutOfFuel {};

// Raise `payload` as a Scheme exception (raise).
[[noreturn]] void throw_raise(Interp& I, Value payload, bool continuable = false);

// Raise a new exn of `kind` with this message.
[[noreturn]] void throw_exn(Interp& I, ExnKind kind, std::string message);

// "who: contract violation\n  expected: what\n  given: v"
[[noreturn]] void throw_wrong_type(Interp& I, std::string_view who, std::string_view expected, Value given);
// Same with the argument position Racket reports when a procedure has several
// arguments: "...\n  argument position: 2nd\n  other arguments...:".
[[noreturn]] void throw_wrong_type_at(Interp& I, std::string_view who, std::string_view expected, int index,
                                      const Value* args, int argc);
// "who: index is out of range\n  index: i\n  valid range: [0, n-1]\n  <kind>: v"
[[noreturn]] void throw_index_range(Interp& I, std::string_view who, std::string_view kind, Value index,
                                    size_t length, Value object);
// "who: arity mismatch;\n the expected number of arguments does not match the given number..."
[[noreturn]] void throw_arity(Interp& I, Value procedure, const Value* args, int argc);
// A plain exn:fail:contract with "who: message".
[[noreturn]] void throw_contract(Interp& I, std::string_view who, std::string_view message);

}  // namespace ergo
