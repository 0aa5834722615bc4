// codegen.hpp — turn an analyzed top-level lambda into a Code object.
#pragma once

#include "front/ast.hpp"
#include "core/interp.hpp"

namespace ergo {

// Decide captures and boxes, then emit bytecode for top and every lambda
// nested in it. Returns the Code object of top.
Value generate_code(Interp& I, LambdaNode* top);

}  // namespace ergo
