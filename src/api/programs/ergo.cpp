// ergo.cpp — the layers of the ergo program: the Scheme system with the ERGO language and online execution.
#include "api/boot.hpp"
#include "front/install.hpp"
#include "data/install.hpp"
#include "ergo/install.hpp"
#include "jit/install.hpp"
#include "online/install.hpp"
#include "print/install.hpp"
#include "runtime/install.hpp"
#include "vm/install.hpp"

namespace ergo {

namespace {
const Layer* const kLayers[] = {&kDataLayer, &kTextLayer, &kRuntimeLayer, &kFrontLayer, &kVmLayer, &kNativeLayer, &kErgoLayer, &kOnlineLayer};
}  // namespace

std::span<const Layer* const> program_layers() { return kLayers; }

}  // namespace ergo
