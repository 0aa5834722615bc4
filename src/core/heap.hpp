// heap.hpp — the garbage-collected heap: allocation, write barrier, roots.
#pragma once

#include <csetjmp>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <vector>

#include "core/object.hpp"

namespace ergo {

class Heap;

// Conservative scanning reads every word of a stack range, including the
// redzones AddressSanitizer puts between locals: the one function that does it
// is built without address checks (its reads are checked by find_object).
#define ERGO_NO_SANITIZE_ADDRESS __attribute__((no_sanitize_address))
#if defined(__SANITIZE_ADDRESS__)
#define ERGO_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ERGO_ASAN 1
#endif
#endif
#ifndef ERGO_ASAN
#define ERGO_ASAN 0
#endif

// The collector (heap.cpp) is a non-moving, mark-region collector in the
// style of Immix with "sticky" mark bits for generations:
//
// * Memory is one reserved address range cut into 32 KB blocks of 256-byte
//   lines. Small objects are bump-allocated into holes (runs of free lines);
//   objects over kLargeObjectBytes get their own allocation.
// * Each block keeps a start bitmap (one bit per 8-byte granule: an object
//   begins here) and a mark bitmap. An object is old exactly when its mark
//   bit is set. A minor collection marks only unmarked (young) objects
//   reachable from the roots and from the remembered set; a full collection
//   clears every mark first.
// * Objects never move, so addresses are stable: eq-hashing by address is
//   sound, and C++ code may keep raw pointers to live objects.
// * Roots: the C++ stacks of interpreter threads are scanned conservatively
//   (any word that points into a live object keeps it), so C++ locals need no
//   registration. Everything else is precise: RootScanner implementations
//   (VM stacks, symbol table) and RootedValues vectors.
//
// Invariants every user of the heap must keep:
//  1. A Value stored in C++ heap memory (std::vector, a map, a member of a
//     C++ object) is invisible to the collector unless it is in a
//     RootedValues, or reported by a RootScanner. Raw Values on the C++
//     stack are fine.
//  2. After storing a Value into a field of an existing heap object, call
//     write_barrier(holder) (the store helpers below do). Storing into an
//     object allocated since the last allocation needs no barrier, but the
//     barrier is always safe.
//  3. Allocation returns zeroed memory; an object is traceable at once.
class RootScanner {
 public:
  virtual ~RootScanner() = default;
  // Call heap.mark_value(v) for every root Value, or mark_range for spans.
  virtual void scan_roots(Heap& heap) = 0;
};

// The C++ stack of one interpreter thread, scanned conservatively.
struct ThreadStack {
  void* base = nullptr;       // highest address of the stack (stacks grow down)
  // The lowest address C++ code that recurses over nested input may reach:
  // the end of the stack plus kNativeStackReserve (null when unknown). See
  // Interp::native_stack_low.
  void* recursion_limit = nullptr;
  void* saved_sp = nullptr;   // set while the thread is parked outside the interpreter
  std::jmp_buf saved_regs{};  // callee-saved registers at park time
  bool parked = false;
};

// What stays free below ThreadStack::recursion_limit: room for the frames
// that report the error (formatting a message, unwinding), and for the larger
// frames of sanitizer builds.
constexpr size_t kNativeStackReserve = size_t(1) << 20;

// Sets base and recursion_limit from the calling thread's own stack.
void init_thread_stack_bounds(ThreadStack& s);

struct HeapStats {
  size_t minor_collections = 0;
  size_t full_collections = 0;
  size_t bytes_allocated_total = 0;
  size_t live_bytes_after_gc = 0;
  size_t heap_bytes = 0;       // blocks in use plus large objects
  double gc_ms = 0;
};

class RootedValues;

class Heap {
 public:
  static constexpr size_t kBlockBytes = 32 * 1024;
  static constexpr size_t kLineBytes = 256;
  static constexpr size_t kLinesPerBlock = kBlockBytes / kLineBytes;
  static constexpr size_t kGranules = kBlockBytes / 8;
  static constexpr size_t kLargeObjectBytes = 8 * 1024;

  Heap();
  ~Heap();
  Heap(const Heap&) = delete;
  Heap& operator=(const Heap&) = delete;

  // --- allocation (all memory is zeroed) ---
  Object* allocate(size_t bytes, Type type) {
    bytes = (bytes + 7) & ~size_t(7);
    char* p = bump_;
    if (bytes <= kLargeObjectBytes && static_cast<size_t>(limit_ - p) >= bytes && !stress_) {
      bump_ = p + bytes;
      note_start(p);
      auto o = reinterpret_cast<Object*>(p);
      o->header = uint64_t(type);
      return o;
    }
    return allocate_slow(bytes, type);
  }
  Pair* make_pair(Value a, Value d) {
    auto p = static_cast<Pair*>(allocate(sizeof(Pair), Type::Pair));
    p->car = a;
    p->cdr = d;
    return p;
  }
  Value cons(Value a, Value d) { return Value::object(make_pair(a, d)); }
  Value flonum(double x) {
    auto f = static_cast<Flonum*>(allocate(sizeof(Flonum), Type::Flonum));
    f->value = x;
    return Value::object(f);
  }
  Generic* make_generic(Type type, uint32_t nvals, uint32_t nraw) {
    auto g = static_cast<Generic*>(allocate(sizeof(Generic) + size_t(nvals) * 8 + nraw, type));
    g->nvals = nvals;
    g->nraw = nraw;
    return g;
  }

  // The allocation cursor, for native code that inlines allocate's fast path
  // (src/jit): the same rules, including no inline allocation under stress.
  char** bump_slot() { return &bump_; }
  char** limit_slot() { return &limit_; }
  bool stress() const { return stress_ != 0; }

  // --- write barrier: see invariant 2 ---
  void write_barrier(Object* holder) {
    if (!(holder->header & kLogged)) log_object(holder);
  }
  void store(Object* holder, Value* slot, Value v) {
    *slot = v;
    write_barrier(holder);
  }
  void set_car(Value pair, Value v) { store(pair.as_object(), &as_pair(pair)->car, v); }
  void set_cdr(Value pair, Value v) { store(pair.as_object(), &as_pair(pair)->cdr, v); }

  // --- collection ---
  void collect(bool full);
  // While inhibited (a count), allocation never collects.
  void inhibit() { ++inhibit_; }
  void uninhibit() { --inhibit_; }
  // Collect at every n-th slow-path allocation and never bump-allocate
  // inline (0 turns stress mode off); every full_every-th of those
  // collections is a full one (0: all minor). ERGO_GC_STRESS=N and
  // ERGO_GC_STRESS_FULL=M set them for the GC-stress tests.
  void set_stress(unsigned every_n, unsigned full_every = 0);
  void set_memory_limit(size_t bytes) { memory_limit_ = bytes; }
  size_t memory_limit() const { return memory_limit_; }
  const HeapStats& stats() const { return stats_; }
  void set_gc_listener(std::function<void(bool full, double ms)> f) { gc_listener_ = std::move(f); }

  // --- roots ---
  void add_root_scanner(RootScanner* s) { scanners_.push_back(s); }
  void remove_root_scanner(RootScanner* s);
  void add_thread_stack(ThreadStack* t) { threads_.push_back(t); }
  void remove_thread_stack(ThreadStack* t);
  // The stack of the thread that allocates: GC scans it from the current
  // stack pointer up to this base.
  void set_current_thread(ThreadStack* t) { current_thread_ = t; }
  ThreadStack* current_thread() const { return current_thread_; }

  // During scan_roots: is this a full collection? In a minor collection a
  // scanner may skip roots it already reported to an earlier collection and
  // that have not changed since: those objects are old (see AppendOnlyRoots).
  bool full_collection() const { return full_marking_; }

  // Marking entry points for RootScanner implementations.
  void mark_value(Value v) {
    if (v.is_object()) mark_object(v.as_object());
  }
  void mark_range(const Value* begin, const Value* end) {
    for (auto p = begin; p < end; ++p) mark_value(*p);
  }
  ERGO_NO_SANITIZE_ADDRESS void mark_range_conservative(const void* begin, const void* end);

  // Register an object whose finalizer (raw NativeSlot) must run when it dies.
  void register_finalizer(Object* o);

  // Is this an address inside a live heap object? Returns the object or null.
  Object* find_object(uintptr_t addr) const;

 // Block metadata (defined in heap.cpp).
  struct BlockHeader;

 private:
  friend class RootedValues;
  struct LargeObject { size_t bytes; };

  Object* allocate_slow(size_t bytes, Type type);
  Object* allocate_large(size_t bytes, Type type);
  bool next_hole(size_t bytes);
  BlockHeader* acquire_block();
  void note_start(char* p) {
    uintptr_t a = reinterpret_cast<uintptr_t>(p);
    uint64_t* bits = reinterpret_cast<uint64_t*>(a & ~(kBlockBytes - 1));  // BlockHeader::start_bits is first
    size_t g = (a & (kBlockBytes - 1)) >> 3;
    bits[g >> 6] |= uint64_t(1) << (g & 63);
  }
  void log_object(Object* o);
  void mark_object(Object* o);
  void drain_mark_stack();
  void trace_children(Object* o);
  void scan_all_roots();
  void sweep(bool full);
  void maybe_collect_before_alloc(size_t bytes);
  BlockHeader* block_of(uintptr_t addr) const;

  // reservation
  char* reserve_base_ = nullptr;
  size_t reserve_bytes_ = 0;
  size_t blocks_used_ = 0;  // high-water mark of blocks carved from the reservation

  // allocation cursor
  char* bump_ = nullptr;
  char* limit_ = nullptr;
  BlockHeader* cur_block_ = nullptr;
  size_t cur_line_ = 0;

  std::vector<BlockHeader*> all_blocks_;
  std::vector<BlockHeader*> free_blocks_;        // no live line
  std::vector<BlockHeader*> recyclable_blocks_;  // some free lines, not yet visited since the last GC
  std::map<uintptr_t, size_t> large_;            // address -> bytes

  std::vector<Object*> mark_stack_;
  std::vector<Object*> remembered_;
  std::vector<Object*> finalizable_;
  std::vector<RootScanner*> scanners_;
  std::vector<ThreadStack*> threads_;
  ThreadStack* current_thread_ = nullptr;
  RootedValues* rooted_head_ = nullptr;

  size_t bytes_since_gc_ = 0;
  size_t minor_budget_ = 2u << 20;
  size_t old_bytes_ = 0;        // bytes marked (old) after the last collection
  size_t full_threshold_ = 64u << 20;
  size_t memory_limit_ = size_t(16) << 30;
  int inhibit_ = 0;
  unsigned stress_ = 0;
  unsigned stress_count_ = 0;
  unsigned stress_full_every_ = 0;    // every so many stress collections is full (0: never)
  unsigned stress_collections_ = 0;   // stress collections since the last full one
  bool trace_ = false;  // ERGO_GC_TRACE: report every collection on stderr
  bool collecting_ = false;
  bool full_marking_ = false;
  HeapStats stats_;
  std::function<void(bool, double)> gc_listener_;
};

// A std::vector of Values that the collector scans (invariant 1). Use it for
// Values held in C++ heap memory: compiler tables, temporary collections in
// builtins.
class RootedValues {
 public:
  explicit RootedValues(Heap& heap) : heap_(&heap) { link(); }
  RootedValues(const RootedValues& o) : heap_(o.heap_), v_(o.v_) { link(); }
  ~RootedValues() { unlink(); }
  RootedValues& operator=(const RootedValues& o) { v_ = o.v_; return *this; }

  std::vector<Value>& vec() { return v_; }
  const std::vector<Value>& vec() const { return v_; }
  void push_back(Value v) { v_.push_back(v); }
  Value& operator[](size_t i) { return v_[i]; }
  Value operator[](size_t i) const { return v_[i]; }
  size_t size() const { return v_.size(); }
  bool empty() const { return v_.empty(); }
  void clear() { v_.clear(); }
  Value back() const { return v_.back(); }
  void pop_back() { v_.pop_back(); }
  auto begin() { return v_.begin(); }
  auto end() { return v_.end(); }

 private:
  friend class Heap;
  void link() {
    next_ = heap_->rooted_head_;
    prev_ = nullptr;
    if (next_) next_->prev_ = this;
    heap_->rooted_head_ = this;
  }
  void unlink() {
    if (prev_) prev_->next_ = next_; else heap_->rooted_head_ = next_;
    if (next_) next_->prev_ = prev_;
  }
  Heap* heap_;
  std::vector<Value> v_;
  RootedValues* prev_ = nullptr;
  RootedValues* next_ = nullptr;
};

// A growable array of Values used as a stack (appended to and truncated,
// never changed in place below its top), scanned as a root. A minor
// collection scans only the entries added since the previous collection:
// older entries were marked then and are old now, and old objects are not
// traced again by a minor collection. So a long history or trail costs the
// collector nothing per collection.
class AppendOnlyRoots : public RootScanner {
 public:
  explicit AppendOnlyRoots(Heap& heap) : heap_(heap) { heap_.add_root_scanner(this); }
  ~AppendOnlyRoots() override { heap_.remove_root_scanner(this); }
  AppendOnlyRoots(const AppendOnlyRoots&) = delete;
  AppendOnlyRoots& operator=(const AppendOnlyRoots&) = delete;

  void push_back(Value v) { v_.push_back(v); }
  void reserve(size_t n) { v_.reserve(n); }
  void truncate(size_t n) {
    if (n < v_.size()) v_.resize(n);
    if (scanned_ > n) scanned_ = n;
  }
  size_t size() const { return v_.size(); }
  bool empty() const { return v_.empty(); }
  Value operator[](size_t i) const { return v_[i]; }
  Value back() const { return v_.back(); }
  const Value* data() const { return v_.data(); }

  void scan_roots(Heap& heap) override {
    size_t from = heap.full_collection() ? 0 : scanned_;
    for (size_t i = from; i < v_.size(); ++i) heap.mark_value(v_[i]);
    scanned_ = v_.size();
  }

 private:
  Heap& heap_;
  std::vector<Value> v_;
  size_t scanned_ = 0;  // entries below were reported to the last collection
};

// Keeps one Value alive while it is held only in C++ heap memory.
class RootedValue {
 public:
  RootedValue(Heap& heap, Value v) : r_(heap) { r_.push_back(v); }
  Value get() const { return r_[0]; }
  void set(Value v) { r_[0] = v; }
 private:
  RootedValues r_;
};

// Finalizable C++ payload of a Native object (stored in its raw bytes).
struct NativeSlot {
  void* ptr;
  void (*finalize)(void*);
  const char* kind;  // for printing: #<kind>
};

}  // namespace ergo
