// install.hpp — the runtime layer's families of builtins, for a program's installer table (core/install.hpp).
#pragma once

#include "core/install.hpp"

namespace ergo {

// One registration function per family (the file that defines it is named
// in runtime/install.cpp).
void register_control_primitives(Interp& I);
namespace num {
void register_primitives(Interp& I);         // number_prims.cpp
void register_random_primitives(Interp& I);  // random.cpp
}  // namespace num
void register_list_primitives(Interp& I);
void register_string_primitives(Interp& I);
void register_char_primitives(Interp& I);
void register_bytes_primitives(Interp& I);
void register_regexp_primitives(Interp& I);
void register_vector_primitives(Interp& I);
void register_hash_primitives(Interp& I);
void register_struct_primitives(Interp& I);
void register_io_primitives(Interp& I);
void register_format_primitives(Interp& I);
void register_misc_primitives(Interp& I);
void register_print_primitives(Interp& I);
void register_system_primitives(Interp& I);
void register_sequence_primitives(Interp& I);

extern const Layer kRuntimeLayer;

}  // namespace ergo
