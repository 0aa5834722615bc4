// engine.cpp — the public Engine API on top of Interp.
#include "ergo/engine.hpp"

#include "core/interp.hpp"
#include "read/pretty.hpp"
#include "read/reader.hpp"
#include "runtime/port.hpp"
#include "runtime/structs.hpp"
#include "vm/vm.hpp"

namespace ergo {

const char* version() { return "1.0.0"; }

Engine::Engine() : interp_(std::make_unique<Interp>()) {}

Engine::~Engine() { flush(); }

void Engine::flush() { flush_all_output_ports(*interp_); }

bool Engine::guarded(const std::function<void()>& f) {
  Interp& I = *interp_;
  try {
    f();
    return true;
  } catch (UncaughtException& e) {
    last_error_ = I.describe_uncaught(e.payload);
  } catch (SchemeError& e) {
    last_error_ = I.describe_uncaught(e.payload);
  } catch (ContinuationJump&) {
    last_error_ = "continuation application: attempt to jump into a finished computation";
  } catch (OutOfMemory&) {
    last_error_ = "out of memory";
  }
  // The dynamic state of the failed evaluation is gone.
  I.vm().handlers = kNull;
  I.vm().winders = kNull;
  I.inflight.set(kFalse);
  return false;
}

static void print_result(Interp& I, Value v) {
  if (v.is_void()) return;
  Port& out = I.output_port();
  if (is_type(v, Type::Values)) {
    auto g = as_generic(v);
    for (uint32_t i = 0; i < g->nvals; ++i) {
      Value x = g->vals[i];
      std::string s;
      pretty_print(I, s, x, PrintStyle::Print, 79, 0);
      s += '\n';
      out.write(s);
    }
    return;
  }
  std::string s;
  pretty_print(I, s, v, PrintStyle::Print, 79, out.column());
  s += '\n';
  out.write(s);
}

bool Engine::load_file(const std::string& path) {
  return guarded([&] { interp_->load_file(path); });
}

bool Engine::eval(std::string_view text, bool print) {
  Interp& I = *interp_;
  return guarded([&] {
    StringInputPort port{std::string(text), "eval"};
    Reader r(I, port, 0);
    for (;;) {
      Value d = r.read();
      if (d.is_eof()) break;
      Value v = I.eval(d);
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
      v = I.eval(d);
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

void Engine::set_command_line_arguments(const std::vector<std::string>& args) { interp_->command_line_args = args; }

}  // namespace ergo
