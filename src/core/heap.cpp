// heap.cpp — the mark-region collector with sticky mark bits (see heap.hpp).
#include "core/heap.hpp"

#include <pthread.h>
#include <sys/mman.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <new>

#include "core/error.hpp"

namespace ergo {

// Block metadata lives in the first lines of its own block. start_bits must
// stay the first member: Heap::note_start relies on it.
struct Heap::BlockHeader {
  uint64_t start_bits[kGranules / 64];
  uint64_t mark_bits[kGranules / 64];
  uint8_t line_live[kLinesPerBlock];
  // The number of live lines as of the last sweep. Only a block allocated
  // into since then can gain live lines in a minor collection (young objects
  // are nowhere else), so the sweep recounts only those, and every block at a
  // full collection.
  uint16_t live_lines;
  bool allocated_since_gc;
  bool in_use;
  bool never_used;  // fresh from the reserve: its lines are still the kernel's zero pages
};

namespace {

constexpr size_t kHeaderLines = 5;  // lines taken by the BlockHeader

inline bool test_bit(const uint64_t* bits, size_t i) { return (bits[i >> 6] >> (i & 63)) & 1; }
inline void set_bit(uint64_t* bits, size_t i) { bits[i >> 6] |= uint64_t(1) << (i & 63); }

double now_ms() {
  using namespace std::chrono;
  return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

}  // namespace

static_assert(sizeof(Heap::BlockHeader) <= kHeaderLines * Heap::kLineBytes, "block header must fit its lines");

Heap::Heap() {
  // Reserve address space once; the kernel commits pages on first touch.
  size_t want = size_t(64) << 30;
  void* p = MAP_FAILED;
  while (want >= (size_t(256) << 20)) {
    p = mmap(nullptr, want + kBlockBytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    if (p != MAP_FAILED) break;
    want /= 2;
  }
  if (p == MAP_FAILED) {
    std::fprintf(stderr, "ergo: cannot reserve memory for the heap\n");
    std::abort();
  }
  // Huge pages make first touches of new heap memory far cheaper.
  madvise(p, want + kBlockBytes, MADV_HUGEPAGE);
  uintptr_t a = (reinterpret_cast<uintptr_t>(p) + kBlockBytes - 1) & ~(kBlockBytes - 1);
  reserve_base_ = reinterpret_cast<char*>(a);
  reserve_bytes_ = want;
  if (memory_limit_ > want) memory_limit_ = want;
  if (const char* s = std::getenv("ERGO_GC_STRESS")) {
    const char* full = std::getenv("ERGO_GC_STRESS_FULL");
    set_stress(unsigned(std::atoi(s)), full ? unsigned(std::atoi(full)) : 0);
  }
  trace_ = std::getenv("ERGO_GC_TRACE") != nullptr;  // one line per collection on stderr
  if (const char* s = std::getenv("ERGO_NURSERY_KB")) minor_budget_ = size_t(std::atol(s)) << 10;
}

Heap::~Heap() {
  for (auto* o : finalizable_) {
    auto g = static_cast<Generic*>(o);
    auto slot = reinterpret_cast<NativeSlot*>(g->raw());
    if (slot->finalize && slot->ptr) slot->finalize(slot->ptr);
  }
  for (auto& [addr, bytes] : large_) std::free(reinterpret_cast<void*>(addr));
  munmap(reserve_base_, reserve_bytes_);
}

void Heap::set_stress(unsigned every_n, unsigned full_every) {
  stress_ = every_n;
  stress_count_ = 0;
  stress_full_every_ = full_every;
  stress_collections_ = 0;
  if (stress_) { bump_ = limit_ = nullptr; }
}

void Heap::remove_root_scanner(RootScanner* s) {
  scanners_.erase(std::remove(scanners_.begin(), scanners_.end(), s), scanners_.end());
}

void init_thread_stack_bounds(ThreadStack& s) {
  pthread_attr_t attr;
  if (pthread_getattr_np(pthread_self(), &attr) != 0) return;
  void* addr;
  size_t size;
  if (pthread_attr_getstack(&attr, &addr, &size) == 0) {
    s.base = static_cast<char*>(addr) + size;
    // A stack smaller than twice the reserve keeps half of itself free.
    size_t reserve = size > 2 * kNativeStackReserve ? kNativeStackReserve : size / 2;
    s.recursion_limit = static_cast<char*>(addr) + reserve;
  }
  pthread_attr_destroy(&attr);
}

void Heap::remove_thread_stack(ThreadStack* t) {
  threads_.erase(std::remove(threads_.begin(), threads_.end(), t), threads_.end());
  if (current_thread_ == t) current_thread_ = nullptr;
}

void Heap::register_finalizer(Object* o) {
  o->set(kFinalize);
  finalizable_.push_back(o);
}

Heap::BlockHeader* Heap::block_of(uintptr_t addr) const {
  uintptr_t base = reinterpret_cast<uintptr_t>(reserve_base_);
  if (addr < base || addr >= base + blocks_used_ * kBlockBytes) return nullptr;
  auto b = reinterpret_cast<BlockHeader*>(addr & ~(kBlockBytes - 1));
  return b->in_use ? b : nullptr;
}

// ---------------------------------------------------------------------------
// Allocation
// ---------------------------------------------------------------------------

Heap::BlockHeader* Heap::acquire_block() {
  if (!free_blocks_.empty()) {
    auto b = free_blocks_.back();
    free_blocks_.pop_back();
    return b;
  }
  if ((blocks_used_ + 1) * kBlockBytes > reserve_bytes_) return nullptr;
  auto b = reinterpret_cast<BlockHeader*>(reserve_base_ + blocks_used_ * kBlockBytes);
  ++blocks_used_;
  b->in_use = true;  // fresh pages are zero: bitmaps and line marks are clear
  b->never_used = true;
  all_blocks_.push_back(b);
  stats_.heap_bytes += kBlockBytes;
  return b;
}

// Find the next hole of at least `bytes` in the current block, or in the next
// recyclable or free block. Returns false when no block is left.
bool Heap::next_hole(size_t bytes) {
  for (;;) {
    if (cur_block_) {
      auto* b = cur_block_;
      size_t line = cur_line_;
      while (line < kLinesPerBlock) {
        while (line < kLinesPerBlock && b->line_live[line]) ++line;
        size_t start = line;
        while (line < kLinesPerBlock && !b->line_live[line]) ++line;
        if (line > start) {
          char* lo = reinterpret_cast<char*>(b) + start * kLineBytes;
          char* hi = reinterpret_cast<char*>(b) + line * kLineBytes;
          // Dead objects were removed from the start bitmap by the sweep;
          // their bytes are still there, so zero the hole before reuse. A
          // block never used is one hole of zero pages: writing zeros would
          // only make the kernel supply the pages early.
          if (!b->never_used) std::memset(lo, 0, size_t(hi - lo));
          b->never_used = false;
          // No start bit can be set here: every object that began in a free
          // line was dead and the sweep removed its bit.
          bytes_since_gc_ += size_t(hi - lo);
          b->allocated_since_gc = true;
          if (size_t(hi - lo) >= bytes) {
            bump_ = lo;
            limit_ = hi;
            cur_line_ = line;
            return true;
          }
        }
      }
      cur_block_ = nullptr;
    }
    BlockHeader* nb = nullptr;
    if (!recyclable_blocks_.empty()) {
      nb = recyclable_blocks_.back();
      recyclable_blocks_.pop_back();
    } else {
      nb = acquire_block();
      if (!nb) return false;
    }
    cur_block_ = nb;
    cur_line_ = kHeaderLines;
  }
}

void Heap::maybe_collect_before_alloc(size_t bytes) {
  if (inhibit_ || collecting_) return;
  if (stress_) {
    if (++stress_count_ >= stress_) {
      stress_count_ = 0;
      bool full = stress_full_every_ && ++stress_collections_ >= stress_full_every_;
      if (full) stress_collections_ = 0;
      collect(full);
    }
    return;
  }
  if (bytes_since_gc_ + bytes >= minor_budget_) collect(old_bytes_ > full_threshold_);
}

Object* Heap::allocate_slow(size_t bytes, Type type) {
  maybe_collect_before_alloc(bytes);
  if (stats_.heap_bytes + bytes > memory_limit_) {
    collect(true);
    if (stats_.heap_bytes + bytes > memory_limit_) throw OutOfMemory();
  }
  stats_.bytes_allocated_total += bytes;
  if (bytes > kLargeObjectBytes) return allocate_large(bytes, type);
  if (static_cast<size_t>(limit_ - bump_) < bytes) {
    if (!next_hole(bytes)) {
      collect(true);
      if (!next_hole(bytes)) throw OutOfMemory();
    }
  }
  char* p = bump_;
  bump_ = p + bytes;
  note_start(p);
  auto o = reinterpret_cast<Object*>(p);
  o->header = uint64_t(type);
  if (stress_) {  // keep every allocation on the slow path
    limit_ = bump_;
  }
  return o;
}

Object* Heap::allocate_large(size_t bytes, Type type) {
  void* p = std::calloc(1, bytes);
  if (!p) {
    collect(true);
    p = std::calloc(1, bytes);
    if (!p) throw OutOfMemory();
  }
  large_.emplace(reinterpret_cast<uintptr_t>(p), bytes);
  stats_.heap_bytes += bytes;
  bytes_since_gc_ += bytes;
  auto o = static_cast<Object*>(p);
  o->header = uint64_t(type);
  return o;
}

void Heap::log_object(Object* o) {
  o->header |= kLogged;
  remembered_.push_back(o);
}

// ---------------------------------------------------------------------------
// Marking
// ---------------------------------------------------------------------------

void Heap::mark_object(Object* o) {
  uintptr_t a = reinterpret_cast<uintptr_t>(o);
  if (auto* b = block_of(a)) {
    size_t g = (a & (kBlockBytes - 1)) >> 3;
    if (test_bit(b->mark_bits, g)) return;
    set_bit(b->mark_bits, g);
    size_t off = a & (kBlockBytes - 1);
    size_t size = object_size(o);
    size_t l0 = off / kLineBytes, l1 = (off + size - 1) / kLineBytes;
    for (size_t l = l0; l <= l1; ++l) b->line_live[l] = 1;
    old_bytes_ += size;
  } else {
    if (o->header & kLargeMark) return;
    o->header |= kLargeMark;
    old_bytes_ += object_size(o);
  }
  if (o->type() != Type::Flonum) mark_stack_.push_back(o);
}

// Children are pushed last field first, so the first fields are traced
// first and the last one (a list's cdr, the next frame of a chain of
// continuation frames) waits on the mark stack alone: a long chain keeps the
// stack short instead of leaving one entry per link behind.
void Heap::trace_children(Object* o) {
  if (o->type() == Type::Pair) {
    auto p = static_cast<Pair*>(o);
    mark_value(p->cdr);
    mark_value(p->car);
  } else if (o->type() != Type::Flonum) {
    auto g = static_cast<Generic*>(o);
    for (uint32_t i = g->nvals; i-- > 0;) mark_value(g->vals[i]);
  }
}

void Heap::drain_mark_stack() {
  while (!mark_stack_.empty()) {
    Object* o = mark_stack_.back();
    mark_stack_.pop_back();
    trace_children(o);
  }
}

Object* Heap::find_object(uintptr_t addr) const {
  if (auto* b = block_of(addr)) {
    size_t g = (addr & (kBlockBytes - 1)) >> 3;
    if (g < kHeaderLines * kLineBytes / 8) return nullptr;
    // nearest start bit at or below g
    size_t w = g >> 6;
    uint64_t bits = b->start_bits[w] & (~uint64_t(0) >> (63 - (g & 63)));
    while (!bits) {
      if (w == 0) return nullptr;
      bits = b->start_bits[--w];
    }
    size_t s = (w << 6) + (63 - size_t(__builtin_clzll(bits)));
    auto o = reinterpret_cast<Object*>(reinterpret_cast<char*>(b) + s * 8);
    if (s * 8 < kHeaderLines * kLineBytes) return nullptr;
    if (addr < reinterpret_cast<uintptr_t>(o) + object_size(o)) return o;
    return nullptr;
  }
  if (large_.empty()) return nullptr;
  auto it = large_.upper_bound(addr);
  if (it == large_.begin()) return nullptr;
  --it;
  if (addr < it->first + it->second) return reinterpret_cast<Object*>(it->first);
  return nullptr;
}

// Under AddressSanitizer, "fake stacks" (detect_stack_use_after_return) would
// move C++ locals off the thread's stack, out of reach of the conservative
// scan, and the collector would free objects still in use. They stay off;
// leak detection is off too, since the command line ends with _Exit and
// leaves its Engine to the operating system by design. ASAN_OPTIONS in the
// environment still override these defaults.
#if ERGO_ASAN
extern "C" const char* __asan_default_options() { return "detect_stack_use_after_return=0:detect_leaks=0"; }
#endif

ERGO_NO_SANITIZE_ADDRESS void Heap::mark_range_conservative(const void* begin, const void* end) {
  auto p = reinterpret_cast<const uintptr_t*>(reinterpret_cast<uintptr_t>(begin) & ~uintptr_t(7));
  auto e = reinterpret_cast<const uintptr_t*>(end);
  for (; p < e; ++p) {
    uintptr_t w = *p;
    if (w & 7) {
      if (w & 1) continue;     // a fixnum
      w &= ~uintptr_t(7);      // a possibly tagged pointer
    }
    if (Object* o = find_object(w)) mark_object(o);
  }
}

__attribute__((noinline)) static void* current_stack_pointer() { return __builtin_frame_address(0); }

void Heap::scan_all_roots() {
  // The running thread: spill callee-saved registers onto the stack first.
  std::jmp_buf regs;
  setjmp(regs);
  mark_range_conservative(&regs, reinterpret_cast<char*>(&regs) + sizeof(regs));
  if (current_thread_ && current_thread_->base) {
    void* sp = current_stack_pointer();
    mark_range_conservative(sp, current_thread_->base);
  }
  for (auto* t : threads_) {
    if (t == current_thread_ || !t->parked || !t->base) continue;
    mark_range_conservative(&t->saved_regs, reinterpret_cast<char*>(&t->saved_regs) + sizeof(t->saved_regs));
    mark_range_conservative(t->saved_sp, t->base);
  }
  for (auto* s : scanners_) s->scan_roots(*this);
  for (auto* r = rooted_head_; r; r = r->next_) {
    for (Value v : r->v_) mark_value(v);
  }
  drain_mark_stack();
}

// ---------------------------------------------------------------------------
// Collection
// ---------------------------------------------------------------------------

void Heap::collect(bool full) {
  if (collecting_) return;
  collecting_ = true;
  double t0 = now_ms();
  full_marking_ = full;

  if (full) {
    for (auto* b : all_blocks_) {
      std::memset(b->mark_bits, 0, sizeof(b->mark_bits));
      std::memset(b->line_live, 0, sizeof(b->line_live));
    }
    for (auto& [addr, bytes] : large_) reinterpret_cast<Object*>(addr)->header &= ~kLargeMark;
    for (auto* o : remembered_) o->header &= ~kLogged;
    remembered_.clear();
    old_bytes_ = 0;
  } else {
    // Old objects written since the last collection may point to young ones.
    for (auto* o : remembered_) {
      o->header &= ~kLogged;
      uintptr_t a = reinterpret_cast<uintptr_t>(o);
      bool old;
      if (auto* b = block_of(a)) old = test_bit(b->mark_bits, (a & (kBlockBytes - 1)) >> 3);
      else old = (o->header & kLargeMark) != 0;
      if (old) trace_children(o);
    }
    remembered_.clear();
  }
  scan_all_roots();
  sweep(full);

  bump_ = limit_ = nullptr;
  cur_block_ = nullptr;
  bytes_since_gc_ = 0;
  if (full) {
    ++stats_.full_collections;
    full_threshold_ = std::max<size_t>(size_t(64) << 20, old_bytes_ * 2);
  } else {
    ++stats_.minor_collections;
  }
  stats_.live_bytes_after_gc = old_bytes_;
  double ms = now_ms() - t0;
  stats_.gc_ms += ms;
  collecting_ = false;
  full_marking_ = false;
  if (gc_listener_) gc_listener_(full, ms);
  if (trace_) std::fprintf(stderr, "gc %s live %zu KB heap %zu KB %.1f ms\n", full ? "full" : "minor", old_bytes_ >> 10, stats_.heap_bytes >> 10, ms);
}

void Heap::sweep(bool full) {
  free_blocks_.clear();
  recyclable_blocks_.clear();
  for (auto* b : all_blocks_) {
    if (full || b->allocated_since_gc) {
      for (size_t w = 0; w < kGranules / 64; ++w) b->start_bits[w] &= b->mark_bits[w];
      b->allocated_since_gc = false;
      size_t n = 0;
      for (size_t l = kHeaderLines; l < kLinesPerBlock; ++l) n += b->line_live[l];
      b->live_lines = uint16_t(n);
    }
    size_t live = b->live_lines;
    if (live == 0) free_blocks_.push_back(b);
    else if (live < kLinesPerBlock - kHeaderLines) recyclable_blocks_.push_back(b);
  }
  for (auto it = large_.begin(); it != large_.end();) {
    auto o = reinterpret_cast<Object*>(it->first);
    if (!(o->header & kLargeMark)) {
      if (o->header & kFinalize) {
        auto slot = reinterpret_cast<NativeSlot*>(static_cast<Generic*>(o)->raw());
        if (slot->finalize && slot->ptr) slot->finalize(slot->ptr);
        finalizable_.erase(std::remove(finalizable_.begin(), finalizable_.end(), o), finalizable_.end());
      }
      stats_.heap_bytes -= it->second;
      std::free(o);
      it = large_.erase(it);
    } else {
      ++it;
    }
  }
  // Finalizers of small objects that died.
  size_t keep = 0;
  for (size_t i = 0; i < finalizable_.size(); ++i) {
    Object* o = finalizable_[i];
    uintptr_t a = reinterpret_cast<uintptr_t>(o);
    bool alive;
    if (auto* b = block_of(a)) alive = test_bit(b->mark_bits, (a & (kBlockBytes - 1)) >> 3);
    else alive = large_.count(a) != 0;
    if (alive) {
      finalizable_[keep++] = o;
    } else if (block_of(a)) {
      auto slot = reinterpret_cast<NativeSlot*>(static_cast<Generic*>(o)->raw());
      if (slot->finalize && slot->ptr) slot->finalize(slot->ptr);
    }
  }
  finalizable_.resize(keep);
}

}  // namespace ergo
