// engine.hpp — the public embedding API: one Engine owns an ERGO interpreter.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace ergo {

class Interp;

// An ERGO interpreter: a Scheme system with the ERGO language loaded. All of
// its state lives in this object; several Engines may exist in one process
// (each used from one thread at a time).
//
// Every evaluating call reports failure by returning false; the message of
// the uncaught exception (as the command line prints it) is then available
// from last_error(). Output goes to the process's standard output and error.
class Engine {
 public:
  Engine();
  ~Engine();
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  // Load a file: evaluate its forms in order without printing their values.
  bool load_file(const std::string& path);

  // Evaluate every expression in text; when print is true each result that
  // is not void is printed on standard output with the REPL printer.
  bool eval(std::string_view text, bool print = true);

  // Call (main arg ...) with the arguments as strings and print the result
  // unless it is void (the command line's -m).
  bool call_main(const std::vector<std::string>& args);

  // Evaluate text and return the printed (write style) form of its last value.
  bool eval_to_string(std::string_view text, std::string* result);

  // The value of (current-command-line-arguments).
  void set_command_line_arguments(const std::vector<std::string>& args);

  // Run the read-eval-print loop on standard input until end of file. With a
  // terminal it offers line editing and history. Returns the exit status.
  int repl();

  // The message of the last failure.
  const std::string& last_error() const { return last_error_; }

  // Flush the standard output and error ports.
  void flush();

  // Ask the main thread to stop with exn:break ("user break") at its next
  // safe point or blocking wait (Ctrl-C). Callable from any thread, but not
  // from a signal handler.
  void request_break();

  // A budget of evaluation steps for the calls that follow: each procedure
  // call, loop iteration and macro expansion spends one. An evaluation that
  // finds the budget spent stops (Scheme handlers cannot catch it) and fails
  // with last_error() starting "out of fuel"; later ones fail the same way
  // until set_fuel or clear_fuel. Without a budget evaluation costs nothing extra;
  // with one, calls take the VM's slower path.
  void set_fuel(uint64_t steps);
  void clear_fuel();
  // The steps left, or UINT64_MAX without a budget.
  uint64_t fuel_left() const;

  // The deepest nesting of data accepted in text given to eval, eval_to_string
  // and load_file, and by Scheme's `read` on file and string ports (10000
  // unless set; the command line sets 10^7). Deeper input fails with a read
  // error naming the place. TCP peers have their own, lower bound.
  void set_read_depth_limit(size_t depth);

  // How deeply macro uses may expand one inside another (100000 unless set):
  // a macro that expands into a use of itself for ever stops with a syntax
  // error naming it, rather than running until memory is exhausted.
  void set_macro_expansion_limit(size_t depth);

  // Ask the interpreter to flush its output and exit with status 128 + signo
  // at its next safe point (SIGTERM, SIGHUP). Safe from any thread.
  void request_termination(int signo);

  // The implementation (for the project's own tools and tests).
  Interp& interp() { return *interp_; }

 private:
  bool guarded(const std::function<void()>& f);
  std::unique_ptr<Interp> interp_;
  std::string last_error_;
};

// End the process with status at once, as the command line does: no
// destructors run, so threads blocked in an interpreter cannot outlive it.
// Flush first (Engine::flush). A coverage build writes its counters here.
[[noreturn]] void exit_process(int status);

// The version string printed by `ergo --version`.
const char* version();

}  // namespace ergo
