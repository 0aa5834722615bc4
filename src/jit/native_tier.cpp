// native_tier.cpp — the native tier's policy: when to compile, and the arena and trampoline it owns.
#include "jit/native_tier.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "core/code.hpp"

namespace ergo {

namespace {

constexpr size_t kArenaBytes = size_t(1) << 30;  // reserved, committed as written
constexpr uint32_t kDefaultThreshold = 2;

}  // namespace

NativeTier::NativeTier(Interp& interp) : I(interp), arena_(kArenaBytes), pinned_(interp.heap) {
  const char* t = std::getenv("ERGO_JIT_THRESHOLD");
  threshold = t && std::atoi(t) > 0 ? uint32_t(std::atoi(t)) : kDefaultThreshold;
  if (arena_.ok()) emit_x64_trampoline(arena_, &enter_, &stubs_);
  if (const char* m = std::getenv("ERGO_JIT_MAP")) map_ = std::fopen(m, "w");
}

bool NativeTier::compile(Value code) {
  CodeInfo* ci = code_info(code);
  if (ci->native_state != kNativeNone) return ci->native_state == kNativeCompiled;
  std::string why;
  if (!enter_ || !compile_x64(I, arena_, stubs_, pinned_, code, &why)) {
    ci->native_state = kNativeRefused;
    ++refused_;
    last_refusal_ = enter_ ? why : "no executable memory";
    if (std::getenv("ERGO_JIT_DUMP")) {  // (see x64_compiler.cpp)
      Value name = code_name(code);
      std::fprintf(stderr, "; not compiled: %s: %s\n",
                   is_symbol(name) ? std::string(symbol_name(name)).c_str() : "lambda", last_refusal_.c_str());
    }
    return false;
  }
  ++compiled_;
  if (map_) {
    // start, size and name of the code, as perf's map files have them
    const uint8_t* start = static_cast<const uint8_t*>(ci->native_entry ? ci->native_entry : ci->native_body);
    const uint8_t* end = arena_.cursor();
    Value name = code_name(code);
    std::fprintf(map_, "%lx %lx %s\n", static_cast<unsigned long>(reinterpret_cast<uintptr_t>(start)),
                 static_cast<unsigned long>(end - start),
                 is_symbol(name) ? std::string(symbol_name(name)).c_str() : "lambda");
    std::fflush(map_);
  }
  return true;
}

NativeTier::~NativeTier() {
  if (map_) std::fclose(map_);
}

void register_native_tier(Interp& I) {
#if defined(__x86_64__)
  const char* e = std::getenv("ERGO_JIT");
  if (e && std::strcmp(e, "0") == 0) return;
  auto tier = std::make_unique<NativeTier>(I);
  I.native_tier = tier.get();
  I.own_extension(std::move(tier));
#else
  (void)I;
#endif
}

}  // namespace ergo
