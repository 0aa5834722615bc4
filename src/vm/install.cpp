// install.cpp — the VM layer's families, and the Scheme library, in installation order.
#include "vm/install.hpp"

#include "vm/vm.hpp"

namespace ergo {

namespace {
// The core language's procedures and forms written in Scheme, loaded once
// the VM can run them; each file may use what the earlier ones define.
constexpr const char* kSchemeLibrary[] = {
    "ergo/prelude.scm",  // raise, handlers, dynamic-wind, call/cc, parameterize...
    "ergo/lists.scm",   "ergo/vectors.scm", "ergo/hashes.scm",
    "ergo/arrays.scm",  "ergo/structs.scm", "ergo/ports.scm",
    "ergo/r7rs.scm",     // R7RS names and forms
    "ergo/functions.scm", "ergo/libraries.scm", "ergo/match.scm", "ergo/sets.scm",
};

const Installer kVmFamilies[] = {
    {"machine", install_machine, {}},         // stack.cpp, exn_marks.cpp
    {"control", register_vm_primitives, {}},  // vm_prims.cpp
    {"Scheme library", nullptr, kSchemeLibrary},
};
}  // namespace

const Layer kVmLayer{"vm", kVmFamilies};

}  // namespace ergo
