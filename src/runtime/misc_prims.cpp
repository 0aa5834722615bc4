// misc_prims.cpp — time, sleep, the environment and command line, system-type, and the require/provide forms.
#include <sys/resource.h>
#include <sys/utsname.h>
#include <time.h>
#include <unistd.h>

#include <sched.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>

#include "compile/analyzer.hpp"
#include "compile/compiler.hpp"
#include "runtime/format.hpp"
#include "data/numbers.hpp"

namespace ergo {

namespace {

// ---------------------------------------------------------------------------
// Time
// ---------------------------------------------------------------------------

double wall_ms() {
  using namespace std::chrono;
  return duration<double, std::milli>(system_clock::now().time_since_epoch()).count();
}

double process_cpu_ms() {
  struct rusage ru;
  if (getrusage(RUSAGE_SELF, &ru) != 0) return 0;
  return double(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) * 1000.0 +
         double(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) / 1000.0;
}

Value p_current_milliseconds(Interp& I, Value*, int) { return num::make_integer(I, int64_t(std::floor(wall_ms()))); }
Value p_current_inexact_milliseconds(Interp& I, Value*, int) { return I.heap.flonum(wall_ms()); }
Value p_current_inexact_monotonic_milliseconds(Interp& I, Value*, int) {
  using namespace std::chrono;
  return I.heap.flonum(duration<double, std::milli>(steady_clock::now().time_since_epoch()).count());
}
Value p_current_seconds(Interp& I, Value*, int) { return num::make_integer(I, int64_t(std::time(nullptr))); }
Value p_current_process_milliseconds(Interp& I, Value*, int) {
  return num::make_integer(I, int64_t(process_cpu_ms()));
}
Value p_current_gc_milliseconds(Interp& I, Value*, int) {
  return num::make_integer(I, int64_t(I.heap.stats().gc_ms));
}

// (sleep [secs]): blocks the thread (no busy waiting).
Value p_sleep(Interp& I, Value* a, int n) {
  double secs = 0;
  if (n > 0) {
    if (!num::is_number(a[0]) || !num::is_real(a[0])) throw_wrong_type(I, "sleep", "(>=/c 0)", a[0]);
    secs = num::to_double(a[0]);
    if (!(secs >= 0)) throw_wrong_type(I, "sleep", "(>=/c 0)", a[0]);
  }
  if (secs > 1e9) secs = 1e9;
  struct timespec req;
  req.tv_sec = time_t(secs);
  req.tv_nsec = long((secs - double(req.tv_sec)) * 1e9);
  if (secs == 0) {
    sched_yield();
    return kVoid;
  }
  while (nanosleep(&req, &req) != 0 && errno == EINTR) {}
  return kVoid;
}

// ---------------------------------------------------------------------------
// Environment, command line, system
// ---------------------------------------------------------------------------

bool is_env_name(Value v) {
  if (!is_string(v) || string_length(v) == 0) return false;
  for (size_t i = 0; i < string_length(v); ++i) {
    char32_t c = string_data(v)[i];
    if (c == '=' || c == 0) return false;
  }
  return true;
}

Value p_getenv(Interp& I, Value* a, int) {
  if (!is_env_name(a[0])) throw_wrong_type(I, "getenv", "string-environment-variable-name?", a[0]);
  const char* v = std::getenv(string_utf8(a[0]).c_str());
  return v ? I.make_string(v) : kFalse;
}

Value p_putenv(Interp& I, Value* a, int) {
  if (!is_env_name(a[0])) throw_wrong_type(I, "putenv", "string-environment-variable-name?", a[0]);
  if (!is_string(a[1])) throw_wrong_type(I, "putenv", "string-no-nuls?", a[1]);
  return Value::boolean(::setenv(string_utf8(a[0]).c_str(), string_utf8(a[1]).c_str(), 1) == 0);
}

// (current-command-line-arguments): the arguments after -m, as a vector of
// strings; (current-command-line-arguments vec) replaces them.
Value p_current_command_line_arguments(Interp& I, Value* a, int n) {
  if (n == 1) {
    Value v = a[0];
    bool ok = is_vector(v);
    for (size_t i = 0; ok && i < vector_length(v); ++i) ok = is_string(vector_data(v)[i]);
    if (!ok) throw_wrong_type(I, "current-command-line-arguments", "(vectorof string?)", v);
    std::vector<std::string> args;
    for (size_t i = 0; i < vector_length(v); ++i) args.push_back(string_utf8(vector_data(v)[i]));
    I.command_line_args = std::move(args);
    return kVoid;
  }
  Value vec = I.make_vector(I.command_line_args.size(), kFalse);
  for (size_t i = 0; i < I.command_line_args.size(); ++i) {
    Value s = I.make_string(I.command_line_args[i]);
    I.heap.store(vec.as_object(), &vector_data(vec)[i], s);
  }
  return vec;
}

Value p_system_type(Interp& I, Value* a, int n) {
  if (n == 0 || a[0] == I.intern("os")) return I.intern("unix");
  Value what = a[0];
  if (what == I.intern("os*")) return I.intern("linux");
  if (what == I.intern("vm")) return I.intern("chez-scheme");
  if (what == I.intern("word")) return Value::fixnum(int64_t(sizeof(void*) * 8));
  if (what == I.intern("gc")) return I.intern("cs");
  if (what == I.intern("link")) return I.intern("static");
  if (what == I.intern("arch") || what == I.intern("machine")) {
    struct utsname u;
    if (uname(&u) != 0) return I.make_string("");
    if (what == I.intern("arch")) return I.intern(u.machine);
    return I.make_string(std::string(u.sysname) + " " + u.nodename + " " + u.release + " " + u.version + " " +
                         u.machine);
  }
  if (what == I.intern("so-suffix")) {
    Value b = I.make_bytes(3);
    std::memcpy(as_generic(b)->raw(), ".so", 3);
    return b;
  }
  if (what == I.intern("target-machine")) return I.intern("ta6le");
  if (what == I.intern("fs-change")) return I.make_vector(4, kFalse);
  throw_wrong_type(I, "system-type",
                   "(or/c 'os 'os* 'word 'link 'machine 'target-machine 'vm 'gc 'so-suffix 'so-mode 'fs-change "
                   "'cross 'arch)",
                   what);
}

// ---------------------------------------------------------------------------
// require and provide
// ---------------------------------------------------------------------------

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

const PrimDef kMiscPrims[] = {
    {"current-milliseconds", p_current_milliseconds, 0, 0},
    {"current-inexact-milliseconds", p_current_inexact_milliseconds, 0, 0},
    {"current-inexact-monotonic-milliseconds", p_current_inexact_monotonic_milliseconds, 0, 0},
    {"current-seconds", p_current_seconds, 0, 0},
    {"current-process-milliseconds", p_current_process_milliseconds, 0, 1},
    {"current-gc-milliseconds", p_current_gc_milliseconds, 0, 0},
    {"sleep", p_sleep, 0, 1},
    {"getenv", p_getenv, 1, 1},
    {"putenv", p_putenv, 2, 2},
    {"current-command-line-arguments", p_current_command_line_arguments, 0, 1},
    {"system-type", p_system_type, 0, 1},
};

}  // namespace

void register_misc_primitives(Interp& I) {
  I.define_primitives(kMiscPrims);
  I.compiler().define_special_form("require", f_require);
  I.compiler().define_special_form("provide", f_provide);
}

}  // namespace ergo
