// graphviz.cpp — a plan's tmp.dot rendered to a picture (tmp.svg, tmp.png, ...) by Graphviz's dot, when installed.
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "ergo/fsa.hpp"
#include "data/port.hpp"
#include "print/printer.hpp"

extern char** environ;

namespace ergo {

namespace {

// The full path of an executable named `name` on PATH, or "".
std::string find_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (!path) return "";
  std::string dirs = path;
  size_t start = 0;
  while (start <= dirs.size()) {
    size_t colon = dirs.find(':', start);
    std::string dir = dirs.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
    if (dir.empty()) dir = ".";
    std::string candidate = dir + "/" + name;
    struct stat st;
    if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(candidate.c_str(), X_OK) == 0)
      return candidate;
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  return "";
}

// A format name dot knows is letters and digits (svg, png, pdf, ...).
bool plausible_format(const std::string& f) {
  if (f.empty() || f.size() > 16) return false;
  for (char c : f)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9'))) return false;
  return true;
}

}  // namespace

std::string plan_picture_format(Interp& I, Value draw) {
  if (draw.is_false()) return "";
  if (is_symbol(draw) || is_string(draw)) {
    std::string f = print_to_string(I, draw, PrintStyle::Display);
    if (plausible_format(f)) return f;
  }
  return "svg";
}

void render_plan_picture(Interp& I, const std::string& dot_file, const std::string& format, bool asked) {
  Port& err = I.error_port();
  std::string dot = find_on_path("dot");
  if (dot.empty()) {
    if (asked) err.write("Graphviz is not installed (no dot program on PATH): only tmp.dot was written\n");
    return;
  }
  std::string picture = dot_file.substr(0, dot_file.size() - 4) + "." + format;  // tmp.dot -> tmp.svg
  size_t slash = picture.rfind('/');
  std::string name = slash == std::string::npos ? picture : picture.substr(slash + 1);
  err.write("Writing plan in file " + name + "\n");
  err.flush();
  std::string type = "-T" + format;
  std::vector<char*> argv = {const_cast<char*>("dot"), type.data(), const_cast<char*>(dot_file.c_str()),
                             const_cast<char*>("-o"), picture.data(), nullptr};
  pid_t pid;
  int rc = ::posix_spawn(&pid, dot.c_str(), nullptr, nullptr, argv.data(), environ);
  if (rc != 0) {
    err.write("dot could not be started: " + std::string(std::strerror(rc)) + "\n");
    return;
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    err.write("dot " + type + " failed: " + name + " was not written\n");
}

}  // namespace ergo
