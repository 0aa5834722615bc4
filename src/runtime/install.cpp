// install.cpp — the runtime layer's families of builtins, in installation order.
#include "runtime/install.hpp"

namespace ergo {

namespace {
const Installer kRuntimeFamilies[] = {
    {"control", register_control_primitives, {}},         // control_prims.cpp (and the exn types)
    {"numbers", num::register_primitives, {}},           // number_prims.cpp
    {"random", num::register_random_primitives, {}},          // random.cpp
    {"lists", register_list_primitives, {}},             // list_prims.cpp
    {"strings", register_string_primitives, {}},         // string_prims.cpp
    {"characters", register_char_primitives, {}},        // char_prims.cpp
    {"byte strings", register_bytes_primitives, {}},     // bytes_prims.cpp
    {"regexps", register_regexp_primitives, {}},         // regexp_prims.cpp
    {"vectors", register_vector_primitives, {}},         // vector_prims.cpp
    {"hash tables", register_hash_primitives, {}},       // hash_prims.cpp
    {"structs", register_struct_primitives, {}},         // struct_prims.cpp
    {"ports", register_io_primitives, {}},               // io_prims.cpp
    {"format", register_format_primitives, {}},          // format.cpp
    {"time and environment", register_misc_primitives, {}},  // misc_prims.cpp
    {"pretty-printing", register_print_primitives, {}},  // print_prims.cpp
    {"process context", register_system_primitives, {}},  // system_prims.cpp
    {"sequences", register_sequence_primitives, {}},     // sequences.cpp (for the `for` forms)
};
}  // namespace

const Layer kRuntimeLayer{"runtime", kRuntimeFamilies};

}  // namespace ergo
