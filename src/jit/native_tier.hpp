// native_tier.hpp — the native tier: which procedures are compiled to machine code, and running them.
#pragma once

#include <cstdio>
#include <string>

#include "core/interp.hpp"
#include "jit/code_arena.hpp"
#include "jit/x64_compiler.hpp"
#include "vm/native_abi.hpp"

namespace ergo {

// One per Interp (its threads share the compiled code). The interpreter
// counts calls and loop iterations of every Code (CodeInfo::hotness) and
// asks for a compilation at the threshold; the code is compiled once, and
// what cannot be compiled stays interpreted. ERGO_JIT=0 turns the tier off
// (every procedure is interpreted); ERGO_JIT_THRESHOLD=N sets the threshold
// (1 compiles every procedure at its first call, which the tests use);
// ERGO_JIT_MAP=file writes where each compiled procedure's code is, one
// "start size name" line each (hexadecimal, as perf's map files), for
// profilers (tools/native-profile.py reads it with callgrind's output).
class NativeTier : public NativeTierApi, public Interp::Extension {
 public:
  explicit NativeTier(Interp& I);
  ~NativeTier() override;

  bool compile(Value code) override;
  NativeExit enter(NativeContext& ctx, const void* target, Value* fp, Value value) override {
    ctx.arena_base = arena_.base();
    return NativeExit(enter_(&ctx, fp, target, value.bits()));
  }
  const void* arena_base() const { return arena_.base(); }

  // Counts, for tests and diagnostics.
  size_t compiled() const { return compiled_; }
  size_t refused() const { return refused_; }
  size_t code_bytes() const { return arena_.size_used(); }
  // Why the last refused compilation was refused.
  const std::string& last_refusal() const { return last_refusal_; }

 private:
  Interp& I;
  CodeArena arena_;
  NativeEnterFn enter_ = nullptr;
  X64Stubs stubs_;
  AppendOnlyRoots pinned_;
  size_t compiled_ = 0;
  size_t refused_ = 0;
  std::string last_refusal_;
  std::FILE* map_ = nullptr;
};

// Install the native tier in I unless ERGO_JIT=0 (or the machine is not
// x86-64, or executable memory is refused).
void register_native_tier(Interp& I);

}  // namespace ergo
