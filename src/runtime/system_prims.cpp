// system_prims.cpp — R7RS (scheme process-context) and (scheme eval) support: the environment, eval's environments.
#include <unistd.h>

#include "core/interp.hpp"

extern char** environ;

namespace ergo {

namespace {

// (get-environment-variables): an association list of strings, in the
// order of the process environment.
Value p_get_environment_variables(Interp& I, Value*, int) {
  RootedValues pairs(I.heap);
  for (char** e = environ; e && *e; ++e) {
    std::string_view entry(*e);
    size_t eq = entry.find('=');
    if (eq == std::string_view::npos) continue;
    Value name = I.make_string(entry.substr(0, eq));
    Value value = I.make_string(entry.substr(eq + 1));
    pairs.push_back(I.heap.cons(name, value));
  }
  return I.list_from(pairs.vec().data(), pairs.size());
}

// The one global environment, as the value of (environment ...),
// (scheme-report-environment 5) and friends: it prints as #<namespace>.
Value p_the_environment(Interp& I, Value*, int) {
  return Value::object(I.heap.make_generic(Type::Environment, 0, 0));
}

const PrimDef kSystemPrims[] = {
    {"get-environment-variables", p_get_environment_variables, 0, 0},
    {"%the-environment", p_the_environment, 0, 0},
};

}  // namespace

void register_system_primitives(Interp& I) { I.define_primitives(kSystemPrims); }

}  // namespace ergo
