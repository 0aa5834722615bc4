// engine.cpp — the public Engine API on top of Interp.
#include "ergo/engine.hpp"
#include "core/asan_stack.hpp"

#include "api/boot.hpp"
#include "front/eval.hpp"
#include "core/interp.hpp"
#include "core/interrupts.hpp"
#include "data/port.hpp"
#include "print/printer.hpp"
#include "read/reader.hpp"
#include "runtime/print_prims.hpp"
#include "vm/vm.hpp"

namespace ergo {

const char* version() { return "1.0.0"; }

Engine::Engine() : interp_(std::make_unique<Interp>()) { boot(*interp_); }

Engine::~Engine() { flush(); }

void Engine::flush() { flush_all_output_ports(*interp_); }

void Engine::request_break() { ergo::request_break(*interp_); }
void Engine::request_termination(int signo) { ergo::request_termination(*interp_, signo); }

bool Engine::guarded(const std::function<void()>& f) {
  Interp& I = *interp_;
  try {
    f();
    return true;
  } catch (UncaughtException& e) {
    last_error_ = describe_uncaught(I, e.payload);
  } catch (SchemeError& e) {
    last_error_ = describe_uncaught(I, e.payload);
  } catch (ContinuationJump&) {
    last_error_ = "continuation application: attempt to jump into a finished computation";
  } catch (OutOfMemory&) {
    last_error_ = "out of memory";
  } catch (ThreadKilled&) {
    last_error_ = "the main thread was killed";
  } catch (OutOfFuel&) {
    last_error_ = "out of fuel: the evaluation used up its budget of steps";
  }
  forget_unwound_frames();
  // The dynamic state of the failed evaluation is gone.
  vm_of(I).handlers = kNull;
  vm_of(I).winders = kNull;
  I.inflight.set(kFalse);
  return false;
}

// A result of -e or -m, as Racket's REPL printer shows it: pretty-print in
// print style at pretty-print-columns (79), each value of (values ...) on its own line.
// Racket's standard output does not count columns outside the REPL, so the
// layout starts at column 0 even after other output on the line.
static void print_result(Interp& I, Value v) { print_results(I, v, false); }

bool Engine::load_file(const std::string& path) {
  return guarded([&] { ergo::load_file(*interp_, path); });
}

bool Engine::eval(std::string_view text, bool print) {
  Interp& I = *interp_;
  return guarded([&] {
    StringInputPort port{std::string(text), "eval"};
    Reader r(I, port, 0);
    for (;;) {
      Value d = r.read();
      if (d.is_eof()) break;
      Value v = ergo::eval(I, d);
      if (print) print_result(I, v);
    }
  });
}

bool Engine::eval_to_string(std::string_view text, std::string* result) {
  Interp& I = *interp_;
  return guarded([&] {
    StringInputPort port{std::string(text), "eval"};
    Reader r(I, port, 0);
    Value v = kVoid;
    for (;;) {
      Value d = r.read();
      if (d.is_eof()) break;
      v = ergo::eval(I, d);
    }
    *result = print_to_string(I, v, PrintStyle::Write);
  });
}

bool Engine::call_main(const std::vector<std::string>& args) {
  Interp& I = *interp_;
  return guarded([&] {
    Value main = I.global_value("main");
    if (main.is_undefined()) I.throw_undefined_global(I.intern("main"));
    RootedValues argv(I.heap);
    for (auto& a : args) argv.push_back(I.make_string(a));
    Value v = I.apply(main, argv.vec().data(), int(argv.size()));
    print_result(I, v);
  });
}

void Engine::set_fuel(uint64_t steps) { interp_->set_fuel(steps); }

void Engine::clear_fuel() { interp_->clear_fuel(); }

uint64_t Engine::fuel_left() const { return interp_->fuel_limited() ? interp_->fuel_left() : UINT64_MAX; }

void Engine::set_read_depth_limit(size_t depth) { interp_->limits.read_depth = depth; }

void Engine::set_macro_expansion_limit(size_t depth) { interp_->limits.macro_expansion_depth = depth; }

void Engine::set_command_line_arguments(const std::vector<std::string>& args) { interp_->command_line_args = args; }

}  // namespace ergo
