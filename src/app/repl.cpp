// repl.cpp — the read-eval-print loop: plain reading from a pipe, line editing on a terminal.
#include <editline/readline.h>
#include <unistd.h>

#include "front/eval.hpp"
#include "core/asan_stack.hpp"
#include "core/interp.hpp"
#include "ergo/engine.hpp"
#include "print/pretty.hpp"
#include "read/reader.hpp"
#include "data/port.hpp"
#include "runtime/format.hpp"
#include "runtime/print_prims.hpp"
#include "data/structs.hpp"
#include "vm/vm.hpp"

namespace ergo {

namespace {

// Racket's REPL shows errors on standard error, each line prefixed by "; ".
void report_error(Interp& I, const std::string& msg) {
  std::string out;
  size_t start = 0;
  while (start <= msg.size()) {
    size_t nl = msg.find('\n', start);
    std::string line = msg.substr(start, nl == std::string::npos ? std::string::npos : nl - start);
    out += "; " + line + "\n";
    if (nl == std::string::npos) break;
    start = nl + 1;
  }
  error_port(I).write(out);
  error_port(I).flush();
}

void fresh_line(Port& p) {
  if (p.column() != 0) p.write("\n");
}

// Racket's REPL prints each result with pretty-print in print style. Its
// output port counts columns from the end of the input just read, so a
// result printed after other output on the same line is laid out from there.
void show(Interp& I, Value v) { print_results(I, v, true); }

// Evaluate one datum, reporting an uncaught error; false only at end of input.
template <class F>
void protect(Interp& I, F&& f) {
  try {
    f();
  } catch (UncaughtException& e) {
    port_of(I.stdout_port)->flush();
    report_error(I, describe_uncaught(I, e.payload));
  } catch (SchemeError& e) {
    port_of(I.stdout_port)->flush();
    report_error(I, describe_uncaught(I, e.payload));
  } catch (ContinuationJump&) {
    report_error(I, "continuation application: attempt to jump into a finished computation");
  } catch (OutOfMemory&) {
    report_error(I, "out of memory");
  }
  forget_unwound_frames();
  vm_of(I).handlers = kNull;
  vm_of(I).winders = kNull;
}

// REPL commands, as Racket's REPL has them: a datum ,name (read as
// (unquote name)) at the prompt. `next` reads the command's argument.
// Returns true when the datum was a command; *quit is set by ,exit.
const char* kReplHelp =
    "; REPL commands:\n"
    ";   ,help          show this list\n"
    ";   ,exit [code]   leave the REPL (and ergo) with the status code, 0 by default\n"
    ";   ,enter FILE    load FILE (a string or a name) into the session\n"
    ";   ,quit          the same as ,exit\n"
    ";   ,why           why the last ergo-do or ergo-simplan found nothing: where it failed, the\n"
    ";                  fluents there, its steps and backtracks (as #:why #t prints it)\n";

template <class Next>
bool repl_command(Interp& I, Value d, Next next, bool* quit, int* status) {
  if (!is_pair(d) || car(d) != I.sym.unquote || !is_pair(cdr(d)) || !is_symbol(car(cdr(d)))) return false;
  std::string name(symbol_name(car(cdr(d))));
  Port& out = output_port(I);
  if (name == "help" || name == "h" || name == "?") {
    out.write(kReplHelp);
  } else if (name == "exit" || name == "quit" || name == "q") {
    Value code = next(false);
    *status = code.is_fixnum() ? int(code.as_fixnum()) : 0;
    *quit = true;
  } else if (name == "enter" || name == "load") {
    Value f = next(true);
    std::string path = is_string(f) ? string_utf8(f) : is_symbol(f) ? std::string(symbol_name(f)) : "";
    if (path.empty()) {
      report_error(I, "," + name + ": expected a file name");
    } else {
      protect(I, [&] { load_file(I, path); });
    }
  } else if (name == "why") {
    // The ERGO layer's explanation of its last search (ergo/search_record.cpp).
    Value why = I.global_value("%ergo-why-text");
    if (why.is_undefined()) {
      report_error(I, ",why: this program has no ERGO searches");
    } else {
      protect(I, [&] {
        Value text = I.call0(why);
        out.write(is_string(text) ? string_utf8(text) : "No search has run yet (ergo-do, ergo-simplan, ergo-gendo).\n");
      });
    }
  } else {
    report_error(I, "unknown REPL command ," + name + " (,help lists them)");
  }
  out.flush();
  return true;
}

int repl_pipe(Interp& I) {
  Port& in = *port_of(I.stdin_port);
  Port& out = output_port(I);
  Reader reader(I, in, 0);
  for (;;) {
    fresh_line(out);
    out.write("> ");
    out.flush();
    Value d = kEof;
    bool read_failed = false;
    protect(I, [&] {
      read_failed = true;
      d = reader.read();
      read_failed = false;
    });
    if (read_failed) {
      // skip the rest of the bad line
      int c;
      while ((c = in.read_byte()) >= 0 && c != '\n') {}
      if (c < 0) break;
      continue;
    }
    if (d.is_eof()) break;
    out.reset_column();
    RootedValue keep(I.heap, d);
    bool quit = false;
    int status = 0;
    auto next = [&](bool required) -> Value {
      // the argument of a command: the rest of its line
      if (!required) {
        int c;
        while ((c = in.peek_char()) == ' ' || c == '\t') in.read_char();
        if (c == '\n' || c < 0) return kFalse;
      }
      Value v = kFalse;
      protect(I, [&] { v = reader.read(); });
      return v;
    };
    if (repl_command(I, keep.get(), next, &quit, &status)) {
      if (quit) {
        out.flush();
        return status;
      }
      continue;
    }
    protect(I, [&] { show(I, eval(I, keep.get())); });
    port_of(I.stdout_port)->flush();
  }
  out.write("\n");
  out.flush();
  return 0;
}

int repl_terminal(Interp& I) {
  Port& out = output_port(I);
  std::string buffer;
  using_history();
  out.write(std::string("Welcome to ERGO ") + version() + ", an R7RS and Racket-style Scheme. ,help for commands.\n");
  for (;;) {
    fresh_line(out);
    out.flush();
    char* line = readline(buffer.empty() ? "> " : "");
    // Ctrl-C while waiting at the prompt asks for a break that has nothing
    // to break: drop it, rather than breaking the next evaluation.
    I.break_requested.store(0);
    if (!line) break;
    if (*line) add_history(line);
    buffer += line;
    buffer += '\n';
    std::free(line);
    // Evaluate every complete datum; keep an incomplete tail for more lines.
    StringInputPort port{buffer, "repl"};
    Reader reader(I, port, 0);
    RootedValues data(I.heap);
    bool incomplete = false;
    std::string error;
    try {
      for (;;) {
        Value d = reader.read();
        if (d.is_eof()) break;
        data.push_back(d);
      }
    } catch (SchemeError& e) {
      if (struct_is_a(e.payload, I.exn_type(ExnKind::ReadEof))) incomplete = true;
      else error = describe_uncaught(I, e.payload);
      forget_unwound_frames();
    }
    if (incomplete) continue;
    buffer.clear();
    out.reset_column();
    for (size_t k = 0; k < data.size(); ++k) {
      Value d = data[k];
      bool quit = false;
      int status = 0;
      auto next = [&](bool required) -> Value {
        if (k + 1 < data.size()) return data[++k];
        return kFalse;
      };
      if (repl_command(I, d, next, &quit, &status)) {
        if (quit) {
          out.flush();
          return status;
        }
        continue;
      }
      protect(I, [&] { show(I, eval(I, d)); });
      out.flush();
    }
    if (!error.empty()) report_error(I, error);
  }
  out.write("\n");
  out.flush();
  return 0;
}

}  // namespace

int Engine::repl() {
  Interp& I = *interp_;
  if (isatty(0) && isatty(1)) return repl_terminal(I);
  return repl_pipe(I);
}

}  // namespace ergo
