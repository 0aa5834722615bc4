// code_arena.cpp — reserving and filling the executable range of native code.
#include "jit/code_arena.hpp"

#include <sys/mman.h>

namespace ergo {

CodeArena::CodeArena(size_t reserve_bytes) {
  void* p = mmap(nullptr, reserve_bytes, PROT_READ | PROT_WRITE | PROT_EXEC,
                 MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (p == MAP_FAILED) return;
  base_ = static_cast<uint8_t*>(p);
  reserve_ = reserve_bytes;
}

CodeArena::~CodeArena() {
  if (base_) munmap(base_, reserve_);
}

void CodeArena::commit(size_t n) { used_ = (used_ + n + 15) & ~size_t(15); }

}  // namespace ergo
