// main.cpp — the ergo command line: -f, -e, -m, -i, -l, processed left to right.
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "ergo/engine.hpp"

namespace {

const char* kUsage =
    "usage: ergo [-l ergo] [-f FILE | -e EXPRS]... [-m [ARG ...]] [-i] [ARG ...]\n"
    "       ergo FILE [ARG ...]\n"
    "\n"
    "  -f FILE, --load FILE   load FILE without printing the values of its forms\n"
    "  -e EXPRS, --eval EXPRS evaluate EXPRS, printing each result that is not void\n"
    "  -m, --main [ARG ...]   call (main ARG ...) with the remaining arguments as\n"
    "                         strings and print its result unless it is void\n"
    "  -i, --repl             run the read-eval-print loop after the other options\n"
    "  -l LIB, --lib LIB      accepted for compatibility (ERGO is always loaded)\n"
    "  -h, --help             show this help\n"
    "  --version              show the version\n"
    "\n"
    "With no arguments, ergo runs the read-eval-print loop. Options are\n"
    "processed from left to right; an uncaught error stops the rest and exits\n"
    "with status 1. The arguments after -m, or after the options, are\n"
    "(current-command-line-arguments) from the start.\n";

// Signals: the handler only writes the signal's number to a pipe; a watcher
// thread reads it. Ctrl-C (SIGINT) asks the engine for a break, which wakes
// the main thread out of any blocking wait. SIGTERM and SIGHUP ask it to
// flush its output and exit; if it reaches no safe point within a few
// seconds (a long C++ computation), the watcher exits the process itself.
// A write to a peer that has gone is an error of the write, not SIGPIPE.
int g_break_pipe[2] = {-1, -1};
ergo::Engine* g_break_engine = nullptr;  // set once, before the watcher reads it

void on_signal(int sig) {
  char c = char(sig);
  ssize_t r = ::write(g_break_pipe[1], &c, 1);
  (void)r;
}

void* termination_deadline(void* sig) {
  ::sleep(3);
  std::_Exit(128 + int(reinterpret_cast<intptr_t>(sig)));
  return nullptr;
}

void* break_watcher(void*) {
  for (;;) {
    char c;
    ssize_t r = ::read(g_break_pipe[0], &c, 1);
    if (r <= 0 || !g_break_engine) continue;
    if (c == SIGINT) {
      g_break_engine->request_break();
      continue;
    }
    g_break_engine->request_termination(c);
    pthread_t t;
    if (pthread_create(&t, nullptr, termination_deadline, reinterpret_cast<void*>(intptr_t(c))) == 0)
      pthread_detach(t);
  }
  return nullptr;
}

void install_signal_handlers(ergo::Engine& engine) {
  g_break_engine = &engine;
  if (::pipe(g_break_pipe) != 0) return;
  pthread_t t;
  pthread_create(&t, nullptr, break_watcher, nullptr);
  pthread_detach(t);
  struct sigaction sa{};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGHUP, &sa, nullptr);
}

struct Job {
  int argc;
  char** argv;
  int status = 0;
};

void report(ergo::Engine& engine) {
  engine.flush();
  // Written by length: a message may hold NUL characters (a symbol read from a NUL byte).
  const std::string& msg = engine.last_error();
  std::fwrite(msg.data(), 1, msg.size(), stderr);
  std::fputc('\n', stderr);
  std::fflush(stderr);
}

void run(Job* job) {
  // Every early return below must flush: see the end of main.
  std::vector<std::string> args(job->argv + 1, job->argv + job->argc);
  if (!args.empty() && (args[0] == "-h" || args[0] == "--help")) {
    std::fputs(kUsage, stdout);
    return;
  }
  if (!args.empty() && args[0] == "--version") {
    std::printf("ERGO %s\n", ergo::version());
    return;
  }
  // The engine is never destroyed: the process ends with _Exit once its
  // output is flushed, so threads still blocked (online interfaces) cannot
  // outlive the interpreter they belong to.
  ergo::Engine& engine = *new ergo::Engine;
  engine.set_read_depth_limit(10000000);  // files and -e text are the user's own: a generous bound
  install_signal_handlers(engine);
  bool want_repl = args.empty();
  // As in Racket, the arguments after -m, or from the first argument that is
  // not an option, are (current-command-line-arguments) from the start, so
  // a file can read them while it loads. A first argument that is a file
  // name is loaded, as with -f.
  size_t trailing = args.size();
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-m" || a == "--main") {
      engine.set_command_line_arguments(std::vector<std::string>(args.begin() + long(i) + 1, args.end()));
      break;
    }
    if (a == "-f" || a == "--load" || a == "-e" || a == "--eval" || a == "-l" || a == "--lib") {
      ++i;
      continue;
    }
    if (!a.empty() && a[0] != '-') {
      trailing = i == 0 ? 1 : i;
      engine.set_command_line_arguments(std::vector<std::string>(args.begin() + long(trailing), args.end()));
      break;
    }
  }
  if (trailing == 1 && !args[0].empty() && args[0][0] != '-') {
    if (!engine.load_file(args[0])) {
      report(engine);
      job->status = 1;
      return;
    }
  }
  for (size_t i = 0; i < trailing; ++i) {
    const std::string& a = args[i];
    if (i == 0 && trailing == 1 && !a.empty() && a[0] != '-') break;  // loaded above
    auto need = [&](const char* what) -> const std::string& {
      if (i + 1 >= args.size()) {
        std::fprintf(stderr, "ergo: %s expects %s\n%s", a.c_str(), what, kUsage);
        std::exit(2);
      }
      return args[++i];
    };
    if (a == "-f" || a == "--load") {
      if (!engine.load_file(need("a file name"))) {
        report(engine);
        job->status = 1;
        return;
      }
    } else if (a == "-e" || a == "--eval") {
      if (!engine.eval(need("expressions"), true)) {
        report(engine);
        job->status = 1;
        return;
      }
    } else if (a == "-l" || a == "--lib") {
      need("a library name");
    } else if (a == "-i" || a == "--repl") {
      want_repl = true;
    } else if (a == "-m" || a == "--main") {
      std::vector<std::string> rest(args.begin() + long(i) + 1, args.end());
      if (!engine.call_main(rest)) {
        report(engine);
        job->status = 1;
        return;
      }
      break;
    } else if (a == "-h" || a == "--help") {
      std::fputs(kUsage, stdout);
    } else if (a == "--version") {
      std::printf("ERGO %s\n", ergo::version());
    } else {
      std::fprintf(stderr, "ergo: unknown option %s\n%s", a.c_str(), kUsage);
      job->status = 2;
      return;
    }
  }
  if (want_repl) job->status = engine.repl();
  engine.flush();
}

void* thread_main(void* p) {
  run(static_cast<Job*>(p));
  return nullptr;
}

}  // namespace

int main(int argc, char** argv) {
  // The interpreter runs on a thread with a large stack, so that recursion in
  // C++ over deeply nested data (printing, equal?, the reader) has room.
  ::signal(SIGPIPE, SIG_IGN);
  Job job{argc, argv};
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstacksize(&attr, size_t(1) << 30);
  pthread_t t;
  if (pthread_create(&t, &attr, thread_main, &job) != 0) {
    run(&job);
  } else {
    pthread_join(t, nullptr);
  }
  pthread_attr_destroy(&attr);
  ergo::exit_process(job.status);
}
