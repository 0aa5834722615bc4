// require_forms.cpp — require and provide: accepted for the libraries that are built in.
#include "front/analyzer.hpp"
#include "front/compiler.hpp"
#include "runtime/format.hpp"

namespace ergo {

namespace {

// Every procedure of these libraries is built in, so requiring them does
// nothing.
constexpr const char* kBuiltinLibraries[] = {
    "racket",          "racket/base",     "racket/list",          "racket/string",   "racket/math",
    "racket/format",   "racket/port",     "racket/file",          "racket/vector",   "racket/function",
    "racket/bool",     "racket/set",      "racket/hash",          "racket/match",    "racket/pretty",
    "racket/include",  "racket/local",    "racket/stream",        "racket/sequence", "racket/promise",
    "racket/tcp",      "racket/system",   "racket/async-channel", "racket/date",     "racket/control",
    "racket/private/misc", "racket/unsafe/ops", "racket/flonum",  "racket/fixnum",   "racket/contract",
    "racket/trace",    "racket/exn",      "racket/symbol",        "racket/keyword",  "racket/dict",
    "racket/class",    "racket/path",     "racket/runtime-path",  "racket/random",   "racket/block",
    "racket/generator", "racket/splicing", "racket/syntax",       "racket/undefined", "racket/struct",
    "racket/mpair",    "racket/shared",   "racket/place",         "racket/future",   "racket/os",
    "r5rs",            "scheme",          "scheme/base",          "math/array",      "math/base",
    "math/distributions", "math/statistics", "math/number-theory", "srfi/1",         "srfi/13",
    "ergo",
};

bool builtin_library(std::string_view name) {
  for (const char* lib : kBuiltinLibraries)
    if (name == lib) return true;
  return false;
}

// Check one require spec: a library name, a string, or a wrapper such as
// (only-in lib id ...), (prefix-in p lib), (rename-in lib ...),
// (except-in lib ...), (for-syntax spec ...), (lib "name").
void check_require_spec(Analyzer& A, Value form, Value spec) {
  Interp& I = A.I;
  if (is_identifier(spec)) {
    std::string name(symbol_name(identifier_symbol(spec)));
    if (builtin_library(name)) return;
    std::string collection = name.substr(0, name.find('/'));
    throw_exn(I, ExnKind::Filesystem, "standard-module-name-resolver: collection not found\n  for module path: " +
                                          name + "\n  collection: \"" + collection +
                                          "\"\n  (the libraries ERGO provides are built in; this one is not)");
  }
  if (is_string(spec)) {
    throw_exn(I, ExnKind::Filesystem, "require: module files are not supported\n  module path: \"" +
                                          string_utf8(spec) + "\"\n  (use include or load for Scheme files)");
  }
  if (is_pair(spec) && is_identifier(car(spec))) {
    std::string head(symbol_name(identifier_symbol(car(spec))));
    if (head == "only-in" || head == "except-in" || head == "rename-in" || head == "combine-in") {
      if (!is_pair(cdr(spec))) A.bad_syntax(form);
      if (head == "combine-in") {
        for (Value l = cdr(spec); is_pair(l); l = cdr(l)) check_require_spec(A, form, car(l));
      } else {
        check_require_spec(A, form, car(cdr(spec)));
      }
      return;
    }
    if (head == "prefix-in") {
      if (!is_pair(cdr(spec)) || !is_pair(cdr(cdr(spec)))) A.bad_syntax(form);
      check_require_spec(A, form, car(cdr(cdr(spec))));
      return;
    }
    if (head == "for-syntax" || head == "for-label" || head == "for-template" || head == "for-meta") {
      Value l = cdr(spec);
      if (head == "for-meta" && is_pair(l)) l = cdr(l);
      for (; is_pair(l); l = cdr(l)) check_require_spec(A, form, car(l));
      return;
    }
    if (head == "lib" && is_pair(cdr(spec)) && is_string(car(cdr(spec)))) {
      std::string name = string_utf8(car(cdr(spec)));
      if (name.size() > 4 && name.substr(name.size() - 4) == ".rkt") name = name.substr(0, name.size() - 4);
      if (name.size() > 5 && name.substr(name.size() - 5) == "/main") name = name.substr(0, name.size() - 5);
      if (builtin_library(name)) return;
      throw_exn(I, ExnKind::Filesystem, "require: unknown library\n  module path: (lib \"" + name + "\")");
    }
  }
  A.bad_syntax(form);
}

Node* f_require(Analyzer& A, Value form, Scope*) {
  for (Value l = cdr(form); is_pair(l); l = cdr(l)) check_require_spec(A, form, car(l));
  return A.void_node();
}

Node* f_provide(Analyzer& A, Value, Scope*) { return A.void_node(); }

}  // namespace

void register_require_forms(Compiler& C) {
  C.define_special_form("require", f_require);
  C.define_special_form("provide", f_provide);
}

}  // namespace ergo
