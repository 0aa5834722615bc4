// scheme.cpp — the layers of the plain Scheme program: the Scheme system without ERGO or online execution.
#include "api/boot.hpp"
#include "compile/install.hpp"
#include "data/install.hpp"
#include "print/install.hpp"
#include "runtime/install.hpp"
#include "vm/install.hpp"

namespace ergo {

namespace {
const Layer* const kLayers[] = {&kDataLayer, &kTextLayer, &kRuntimeLayer, &kFrontLayer, &kVmLayer};
}  // namespace

std::span<const Layer* const> program_layers() { return kLayers; }

}  // namespace ergo
