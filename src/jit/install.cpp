// install.cpp — the native tier's families, in installation order.
#include "jit/install.hpp"

#include "jit/native_tier.hpp"

namespace ergo {

namespace {
const Installer kNativeFamilies[] = {
    {"native tier", register_native_tier, {}},  // native_tier.cpp (unless ERGO_JIT=0)
};
}  // namespace

const Layer kNativeLayer{"native", kNativeFamilies};

}  // namespace ergo
