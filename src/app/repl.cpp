// repl.cpp — the read-eval-print loop: plain reading from a pipe, line editing on a terminal.
#include <editline/readline.h>
#include <unistd.h>

#include "core/interp.hpp"
#include "ergo/engine.hpp"
#include "print/pretty.hpp"
#include "read/reader.hpp"
#include "data/port.hpp"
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
  I.error_port().write(out);
  I.error_port().flush();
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
    report_error(I, I.describe_uncaught(e.payload));
  } catch (SchemeError& e) {
    port_of(I.stdout_port)->flush();
    report_error(I, I.describe_uncaught(e.payload));
  } catch (ContinuationJump&) {
    report_error(I, "continuation application: attempt to jump into a finished computation");
  } catch (OutOfMemory&) {
    report_error(I, "out of memory");
  }
  I.vm().handlers = kNull;
  I.vm().winders = kNull;
}

int repl_pipe(Interp& I) {
  Port& in = *port_of(I.stdin_port);
  Port& out = I.output_port();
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
    protect(I, [&] { show(I, I.eval(keep.get())); });
    port_of(I.stdout_port)->flush();
  }
  out.write("\n");
  out.flush();
  return 0;
}

int repl_terminal(Interp& I) {
  Port& out = I.output_port();
  std::string buffer;
  using_history();
  for (;;) {
    fresh_line(out);
    out.flush();
    char* line = readline(buffer.empty() ? "> " : "");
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
      else error = I.describe_uncaught(e.payload);
    }
    if (incomplete) continue;
    buffer.clear();
    out.reset_column();
    for (Value d : data.vec()) {
      protect(I, [&] { show(I, I.eval(d)); });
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
