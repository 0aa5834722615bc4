// asan_stack.hpp — after a C++ exception, clear the stale AddressSanitizer marks of the frames it unwound.
#pragma once

namespace ergo {

// When a C++ exception unwinds frames, AddressSanitizer clears the redzone
// marks they leave below the stack pointer (__asan_handle_no_return), but it
// skips that on a stack more than 64 MB deep, as is the interpreter's thread
// (src/app/main.cpp): a frame later pushed at those addresses is then
// reported as a stack-buffer-overflow although it is not one. Every place
// that catches an exception and goes on running Scheme code calls this
// first: it clears the marks of the whole stack below the caller's frame,
// all of which is dead then. Without AddressSanitizer it does nothing.
void forget_unwound_frames();

}  // namespace ergo
