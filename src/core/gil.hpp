// gil.hpp — the interpreter lock: Scheme threads are OS threads, one of which runs at a time.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <vector>

#include "core/heap.hpp"

namespace ergo {

class Interp;
class Vm;

// Concurrency model. Each Scheme thread is an OS thread with its own Vm (its
// own Scheme stack). One lock per Interp, the GIL, admits one thread at a
// time to the interpreter: only the holder runs Scheme code, allocates, or
// touches any Value. A thread gives the GIL up
//   * around every blocking operation (sleep, channel and thread waits, reads
//     from terminals, pipes and sockets, accept/connect): see BlockingRegion;
//   * at a VM safe point (a procedure call) when another thread is waiting
//     for it, so that a computing thread cannot starve the others.
// A thread that is parked outside the interpreter has saved its registers
// and stack pointer in its ThreadStack, so the collector (which only runs in
// the holder) scans its C++ stack conservatively and its Vm stack precisely.
// Waiting never spins: it sleeps on condition variables.
//
// Invariant: a thread inside a BlockingRegion must not touch the heap.
//
// Wake-ups keep their order: a thread that wakes another one (a channel
// rendezvous, the end of a thread) reserves the woken thread's place in the
// lock's FIFO queue at that moment (Gil::reserve), so the woken thread runs
// before any thread that asks for the lock later, whatever the OS scheduler
// does. Blocking waits are interruptible (see online/interrupts.hpp): a
// kill-thread request, or a break for the main thread, ends them.
struct ThreadContext {
  Vm* vm = nullptr;
  ThreadStack stack;
  std::atomic<bool> kill_requested{false};  // set by kill-thread
  bool is_main = false;                     // breaks (Ctrl-C) go to the main thread
  // The condition variable the thread waits on while blocked (guarded by
  // Gil::mutex()), so that an interruption can wake it.
  std::condition_variable* blocked_on = nullptr;
  // An eventfd that wakes the thread out of poll() (created on its first wait
  // for a file descriptor; -1 before).
  std::atomic<int> wake_fd{-1};
  // A place in the lock's queue reserved by the thread that woke this one, or
  // -1 (guarded by Gil::mutex()).
  int64_t reserved_ticket = -1;
};

class Gil {
 public:
  Gil() = default;
  Gil(const Gil&) = delete;
  Gil& operator=(const Gil&) = delete;

  // Acquire for the calling thread and make it current in the Interp.
  void acquire(Interp& I, ThreadContext& t);
  // Give the lock up; the caller's registers and stack position are saved
  // first, so everything in the frames of its callers stays scanned.
  void release(Interp& I, ThreadContext& t);
  // Give the lock to a waiting thread, if any, and take it back.
  void yield(Interp& I, ThreadContext& t);
  // At a safe point with threads waiting: yield once the holder has had the
  // lock for a time slice (kSliceMs), so that computing threads share the
  // interpreter without handing it over at every call.
  void maybe_yield(Interp& I, ThreadContext& t);
  static constexpr int kSliceMs = 5;

  // Number of threads waiting to acquire (read at VM safe points).
  int waiting() const { return waiting_.load(std::memory_order_relaxed); }
  // The counter itself, which native code reads at its safe points (src/jit).
  const std::atomic<int>* waiting_counter() const { return &waiting_; }

  // The mutex protecting the lock state; condition waits of blocking
  // operations (channels, thread-wait) use it with their own condvars.
  std::mutex& mutex() { return m_; }
  // Release while holding mutex() (for a condition wait), and re-acquire.
  void release_locked(Interp& I, ThreadContext& t);
  void acquire_locked(Interp& I, ThreadContext& t, std::unique_lock<std::mutex>& lk);
  // With mutex() held: reserve t's place in the queue now (t is blocked and
  // has just been woken; its next acquire uses the place). Idempotent.
  void reserve(ThreadContext& t);
  // With mutex() held: give up t's reserved place (t will not acquire).
  void cancel_reservation(ThreadContext& t);

 private:
  void make_current(Interp& I, ThreadContext& t);
  void advance_past_skipped();
  std::mutex m_;
  std::vector<uint64_t> skipped_;  // cancelled places not yet reached
  std::condition_variable cv_;
  bool held_ = false;
  uint64_t next_ticket_ = 0;   // FIFO order of waiters
  uint64_t serving_ = 0;
  std::atomic<int> waiting_{0};
  uint32_t ticks_ = 0;                                   // safe points since the last clock check
  std::chrono::steady_clock::time_point acquired_at_;    // when the holder got the lock
};

// Releases the GIL for the duration of a blocking call of C++ code that does
// not touch the heap.
class BlockingRegion {
 public:
  explicit BlockingRegion(Interp& I);
  ~BlockingRegion();
  BlockingRegion(const BlockingRegion&) = delete;
  BlockingRegion& operator=(const BlockingRegion&) = delete;

 private:
  Interp& I;
  ThreadContext* t_;
};

}  // namespace ergo
