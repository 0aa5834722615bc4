// code_arena.hpp — one reserved range of executable memory that holds all native code.
#pragma once

#include <cstddef>
#include <cstdint>

namespace ergo {

// Native code is placed by bumping a cursor through one reserved range, so
// that any code address is a 32-bit offset from the base (how frames name a
// native landing, see vm/native_abi.hpp). Pages are committed by the kernel
// as they are written. Code is never freed or moved: a frame may return into
// it as long as the stack holds that frame.
class CodeArena {
 public:
  explicit CodeArena(size_t reserve_bytes);
  ~CodeArena();
  CodeArena(const CodeArena&) = delete;
  CodeArena& operator=(const CodeArena&) = delete;

  bool ok() const { return base_ != nullptr; }
  uint8_t* base() const { return base_; }
  // Where the next code will go (16-byte aligned).
  uint8_t* cursor() const { return base_ + used_; }
  size_t remaining() const { return reserve_ - used_; }
  size_t size_used() const { return used_; }
  // Take n bytes at the cursor (the caller has written them there).
  void commit(size_t n);
  uint64_t offset_of(const void* p) const { return uint64_t(static_cast<const uint8_t*>(p) - base_); }

 private:
  uint8_t* base_ = nullptr;
  size_t reserve_ = 0;
  size_t used_ = 0;
};

}  // namespace ergo
