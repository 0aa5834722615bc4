// install.cpp — the front end's families (compiler, special forms, native macros), in installation order.
#include "front/install.hpp"

#include "front/compiler.hpp"
#include "front/eval.hpp"
#include "front/expand_prims.hpp"
#include "front/for_macros.hpp"

namespace ergo {

namespace {
const Installer kFrontFamilies[] = {
    {"compiler and core forms", install_compiler, {}},  // compiler.cpp, forms.cpp
    {"for forms", [](Interp& I) { register_for_forms(I.compiler()); }, {}},  // front/for_macros.cpp
    {"expansion procedures", register_expand_primitives, {}},                // front/expand_prims.cpp
    {"struct forms", register_struct_forms, {}},                             // front/struct_forms.cpp
    {"require and provide", [](Interp& I) { register_require_forms(I.compiler()); }, {}},  // require_forms.cpp
    {"eval and load", register_eval_primitives, {}},  // eval.cpp
    // Last: the builtins that the inline instructions stand for must exist.
    {"inline primitives", [](Interp& I) { I.compiler().bind_inline_primitives(); }, {}},
};
}  // namespace

const Layer kFrontLayer{"front", kFrontFamilies};

}  // namespace ergo
