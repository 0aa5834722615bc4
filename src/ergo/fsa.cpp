// fsa.cpp — FSA plans: the tmp.dot drawing for Graphviz (and its picture), and the planners' clock.
#include "ergo/fsa.hpp"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>

#include "print/printer.hpp"
#include "data/port.hpp"

namespace ergo {

int64_t plan_clock_ms() {
  using namespace std::chrono;
  return duration_cast<milliseconds>(steady_clock::now().time_since_epoch()).count();
}

namespace {

// (plan-act q plan): the action of the first transition from q, or #f
Value plan_act(Value plan, int64_t q) {
  for (Value l = plan; is_pair(l); l = cdr(l)) {
    Value tr = car(l);
    if (car(tr).as_fixnum() == q) return car(cdr(cdr(tr)));
  }
  return kFalse;
}

std::string display(Interp& I, Value v) { return print_to_string(I, v, PrintStyle::Display); }

std::string dot_path(Interp& I) {
  Value cd = I.global_value("current-directory");
  std::string dir;
  if (!cd.is_undefined()) {
    Value d = I.call0(cd);
    if (is_string(d)) dir = display(I, d);
  }
  if (!dir.empty() && dir.back() != '/') dir += '/';
  return dir + "tmp.dot";
}

}  // namespace

void draw_plan(Interp& I, Value plan, Value draw) {
  std::string out;
  out += "digraph{\n";
  out += "  node [style=filled]\n";
  out += "  edge [fontname=\"Courier-Bold\"]\n";
  out += "  0 [label=STOP,peripheries=2]\n";
  out += "  GO [label=\"\",height=0,width=0,peripheries=0]\n";
  out += plan.is_null() ? "  GO -> 0\n" : "  GO -> 1\n";
  int64_t top = 0;
  for (Value l = plan; is_pair(l); l = cdr(l)) top = std::max(top, car(car(l)).as_fixnum());
  for (int64_t q = 1; q <= top; ++q) out += "  " + std::to_string(q) + " [label=\"" + display(I, plan_act(plan, q)) + "\"]\n";
  for (Value l = plan; is_pair(l); l = cdr(l)) {
    Value tr = car(l);
    Value r = car(cdr(cdr(cdr(tr))));
    out += "  " + std::to_string(car(tr).as_fixnum()) + " -> " + std::to_string(car(cdr(tr)).as_fixnum());
    if (r == kTrue) {
      out += "\n";
    } else {
      out += " [label=\"" + display(I, r) + "    \"]\n";
    }
  }
  out += "{rank=min; GO}";
  out += "}\n";
  std::string path = dot_path(I);
  I.error_port().write("Writing plan in file tmp.dot\n");
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (f) f << out;
  if (!f) {
    int err = errno;
    throw_exn(I, ExnKind::Filesystem,
              "plan-draw: cannot write the plan\n  path: " + path + "\n  system error: " + std::strerror(err));
  }
  f.close();
  render_plan_picture(I, path, plan_picture_format(I, draw), draw != kTrue);
}

}  // namespace ergo
