// scheme.cpp — the layers of the plain Scheme program: the Scheme system (with the native tier) without ERGO or online execution.
#include "api/boot.hpp"
#include "front/install.hpp"
#include "data/install.hpp"
#include "jit/install.hpp"
#include "print/install.hpp"
#include "runtime/install.hpp"
#include "vm/install.hpp"

namespace ergo {

namespace {
const Layer* const kLayers[] = {&kDataLayer, &kTextLayer, &kRuntimeLayer, &kFrontLayer, &kVmLayer, &kNativeLayer};
}  // namespace

std::span<const Layer* const> program_layers() { return kLayers; }

}  // namespace ergo
