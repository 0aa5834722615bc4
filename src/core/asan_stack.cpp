// asan_stack.cpp — after a C++ exception, clear the stale AddressSanitizer marks of the frames it unwound.
#include "core/asan_stack.hpp"

#include "core/heap.hpp"  // ERGO_ASAN, ERGO_NO_SANITIZE_ADDRESS

#if ERGO_ASAN
#include <pthread.h>
#include <sanitizer/asan_interface.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#endif

namespace ergo {

#if ERGO_ASAN
namespace {

// The lowest address of the calling thread's stack.
char* stack_low_end() {
  static thread_local char* low = nullptr;
  if (!low) {
    pthread_attr_t attr;
    void* addr = nullptr;
    size_t size = 0;
    if (pthread_getattr_np(pthread_self(), &attr) == 0) {
      pthread_attr_getstack(&attr, &addr, &size);
      pthread_attr_destroy(&attr);
    }
    low = static_cast<char*>(addr);
  }
  return low;
}

}  // namespace

// The shadow of [low, here) is cleared: its whole pages are given back to
// the system (they read as zeros, "addressable", from then on, and cost
// nothing where the stack was never that deep), the pieces at either end
// are unpoisoned through the sanitizer's interface.
ERGO_NO_SANITIZE_ADDRESS __attribute__((noinline)) void forget_unwound_frames() {
  char* low = stack_low_end();
  char* here = static_cast<char*>(__builtin_frame_address(0));
  if (!low || here <= low) return;
  size_t scale = 0, offset = 0;
  __asan_get_shadow_mapping(&scale, &offset);
  const uintptr_t page = uintptr_t(sysconf(_SC_PAGESIZE));
  const uintptr_t shadow_begin = (uintptr_t(low) >> scale) + offset;
  const uintptr_t shadow_end = (uintptr_t(here) >> scale) + offset;
  const uintptr_t pages_begin = (shadow_begin + page - 1) & ~(page - 1);
  const uintptr_t pages_end = shadow_end & ~(page - 1);
  if (pages_begin >= pages_end) {
    __asan_unpoison_memory_region(low, size_t(here - low));
    return;
  }
  auto app = [&](uintptr_t shadow) { return reinterpret_cast<char*>((shadow - offset) << scale); };
  __asan_unpoison_memory_region(low, size_t(app(pages_begin) - low));
  madvise(reinterpret_cast<void*>(pages_begin), pages_end - pages_begin, MADV_DONTNEED);
  __asan_unpoison_memory_region(app(pages_end), size_t(here - app(pages_end)));
}
#else
void forget_unwound_frames() {}
#endif

}  // namespace ergo
