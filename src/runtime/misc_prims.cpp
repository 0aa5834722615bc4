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

#include "core/interrupts.hpp"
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

// (sleep [secs]): give other threads the lock for at least secs seconds
// (interruptible: a break or kill-thread ends the wait).
Value p_sleep(Interp& I, Value* a, int n) {
  double secs = 0.0;
  if (n > 0) {
    if (!num::is_real(a[0]) || num::sign(I, a[0], "sleep") < 0) throw_wrong_type(I, "sleep", "(>=/c 0)", a[0]);
    secs = num::to_double(a[0]);
  }
  if (secs <= 0) {
    I.gil.yield(I, I.current_thread());
    return kVoid;
  }
  Clock::time_point until = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(secs));
  std::condition_variable cv;  // only interruptions notify it
  std::unique_lock<std::mutex> lk(I.gil.mutex());
  wait_interruptible(I, cv, lk, &until, [&] { return Clock::now() >= until; });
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
}

}  // namespace ergo
