// x64_compiler.hpp — compiling one Code's bytecode to x86-64 machine code in the code arena.
#pragma once

#include <string>

#include "core/interp.hpp"
#include "jit/code_arena.hpp"
#include "vm/native_abi.hpp"

namespace ergo {

// What the compiled code refers to besides the Code itself: objects whose
// addresses the machine code compares against (a global procedure it calls
// directly). They must stay alive as long as the code may run.
class AppendOnlyRoots;

struct X64Stubs {
  const void* exit = nullptr;  // restores the trampoline's registers and returns eax (a NativeExit)
};

// Compile `code` (a Code object) into the arena and fill in its CodeInfo's
// native entries. Returns false, with the reason in *why, when the code is
// not compiled (it then stays interpreted).
bool compile_x64(Interp& I, CodeArena& arena, const X64Stubs& stubs, AppendOnlyRoots& pinned, Value code,
                 std::string* why);

// The trampoline: enter(ctx, fp, target, value) runs native code; the exit
// stub returns from it. Written once at the start of the arena.
using NativeEnterFn = uint32_t (*)(NativeContext* ctx, Value* fp, const void* target, uint64_t value);
bool emit_x64_trampoline(CodeArena& arena, NativeEnterFn* enter, X64Stubs* stubs);

}  // namespace ergo
