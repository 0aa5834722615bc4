// misc_prims.cpp — time, randomness and other small procedures.
#include "core/interp.hpp"

namespace ergo {

void register_misc_primitives(Interp& I) { (void)I; }

}  // namespace ergo
