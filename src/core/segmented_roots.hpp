// segmented_roots.hpp — a long stack of root Values in fixed chunks: it grows without copying and shrinks by freeing.
#pragma once

#include <sys/mman.h>

#include <algorithm>
#include <new>
#include <memory>
#include <vector>

#include "core/heap.hpp"

namespace ergo {

// The interface of AppendOnlyRoots (push_back, truncate, indexing) for stacks
// that grow to millions of entries, such as the trail of fluent changes and
// the history of a search: the entries live in chunks of kChunk values, so
// growing never copies nor holds an old and a new array at once (a vector's
// peak while it doubles), and truncating frees the chunks above the new size
// (one spare chunk is kept, so a search that backtracks across a chunk
// boundary does not allocate at every crossing). There is no contiguous
// data(): read entries by index.
//
// As with AppendOnlyRoots, a minor collection rescans only the entries pushed
// since the last one: an entry is never overwritten in place (truncate, then
// push, rescans from the truncation point).
class SegmentedRoots : public RootScanner {
 public:
  static constexpr size_t kChunk = size_t(1) << 13;  // values (64 KB)

  explicit SegmentedRoots(Heap& heap) : heap_(heap) { heap_.add_root_scanner(this); }
  ~SegmentedRoots() override { heap_.remove_root_scanner(this); }
  SegmentedRoots(const SegmentedRoots&) = delete;
  SegmentedRoots& operator=(const SegmentedRoots&) = delete;

  void push_back(Value v) {
    if (__builtin_expect(size_ == capacity_, 0)) grow();
    chunks_[size_ / kChunk][size_ % kChunk] = v;
    ++size_;
  }
  void truncate(size_t n) {
    if (n >= size_) return;
    size_ = n;
    if (scanned_ > n) scanned_ = n;
    size_t keep = (n + kChunk - 1) / kChunk + 1;  // the chunks in use and one spare
    if (chunks_.size() > keep) {
      chunks_.resize(keep);
      capacity_ = keep * kChunk;
    }
  }
  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  Value operator[](size_t i) const { return chunks_[i / kChunk][i % kChunk]; }
  Value back() const { return (*this)[size_ - 1]; }

  void scan_roots(Heap& heap) override {
    size_t from = heap.full_collection() ? 0 : scanned_;
    for (size_t i = from; i < size_;) {
      size_t c = i / kChunk, end = std::min(size_, (c + 1) * kChunk);
      heap.mark_range(&chunks_[c][i % kChunk], &chunks_[c][0] + (end - c * kChunk));
      i = end;
    }
    scanned_ = size_;
  }

 private:
  // A chunk's entries are not initialised: only those below size_ are read.
  // Chunks are mapped from the system, not taken from malloc, so that a
  // freed chunk goes back at once: the history of a long run, released
  // chunk by chunk while its result list grows, never stays resident
  // beside the list (malloc keeps freed memory below later allocations).
  struct FreeChunk {
    void operator()(Value* p) const { munmap(p, kChunk * sizeof(Value)); }
  };
  using Chunk = std::unique_ptr<Value[], FreeChunk>;
  static Chunk new_chunk() {
    void* p = mmap(nullptr, kChunk * sizeof(Value), PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    return Chunk(static_cast<Value*>(p));
  }

  [[gnu::noinline]] void grow() {
    chunks_.push_back(new_chunk());
    capacity_ += kChunk;
  }

  Heap& heap_;
  std::vector<Chunk> chunks_;
  size_t size_ = 0;
  size_t capacity_ = 0;  // chunks_.size() * kChunk
  size_t scanned_ = 0;  // entries below were reported to the last collection
};

}  // namespace ergo
