// gil.cpp — acquiring, releasing and handing over the interpreter lock in FIFO order.
#include "core/gil.hpp"

#include "core/interp.hpp"

namespace ergo {

void Gil::make_current(Interp& I, ThreadContext& t) {
  t.stack.parked = false;
  I.set_current_thread(&t);
  I.heap.set_current_thread(&t.stack);
}

void Gil::reserve(ThreadContext& t) {
  if (t.reserved_ticket >= 0) return;
  t.reserved_ticket = int64_t(next_ticket_++);
  waiting_.fetch_add(1, std::memory_order_relaxed);
}

void Gil::cancel_reservation(ThreadContext& t) {
  if (t.reserved_ticket < 0) return;
  // the place is skipped: a holder that releases serves the next one
  skipped_.push_back(uint64_t(t.reserved_ticket));
  t.reserved_ticket = -1;
  waiting_.fetch_sub(1, std::memory_order_relaxed);
  advance_past_skipped();
}

void Gil::advance_past_skipped() {
  for (bool moved = true; moved;) {
    moved = false;
    for (auto it = skipped_.begin(); it != skipped_.end(); ++it)
      if (*it == serving_) {
        skipped_.erase(it);
        ++serving_;
        moved = true;
        break;
      }
  }
  cv_.notify_all();
}

void Gil::acquire_locked(Interp& I, ThreadContext& t, std::unique_lock<std::mutex>& lk) {
  uint64_t ticket;
  if (t.reserved_ticket >= 0) {
    ticket = uint64_t(t.reserved_ticket);
    t.reserved_ticket = -1;
  } else {
    ticket = next_ticket_++;
    waiting_.fetch_add(1, std::memory_order_relaxed);
  }
  cv_.wait(lk, [&] { return !held_ && serving_ == ticket; });
  waiting_.fetch_sub(1, std::memory_order_relaxed);
  held_ = true;
  ++serving_;
  advance_past_skipped();
  acquired_at_ = std::chrono::steady_clock::now();
  make_current(I, t);
}

void Gil::acquire(Interp& I, ThreadContext& t) {
  std::unique_lock<std::mutex> lk(m_);
  acquire_locked(I, t, lk);
}

// Not inlined: its own frame lies below every frame of its callers, so the
// conservative scan from here covers all their locals.
__attribute__((noinline)) void Gil::release_locked(Interp& I, ThreadContext& t) {
  (void)I;
  setjmp(t.stack.saved_regs);
  t.stack.saved_sp = __builtin_frame_address(0);
  t.stack.parked = true;
  held_ = false;
  cv_.notify_all();
}

void Gil::release(Interp& I, ThreadContext& t) {
  std::lock_guard<std::mutex> lk(m_);
  release_locked(I, t);
}

void Gil::yield(Interp& I, ThreadContext& t) {
  std::unique_lock<std::mutex> lk(m_);
  if (waiting_.load(std::memory_order_relaxed) == 0) return;
  release_locked(I, t);
  acquire_locked(I, t, lk);
}

void Gil::maybe_yield(Interp& I, ThreadContext& t) {
  if ((++ticks_ & 1023) != 0) return;
  if (std::chrono::steady_clock::now() - acquired_at_ < std::chrono::milliseconds(kSliceMs)) return;
  yield(I, t);
}

BlockingRegion::BlockingRegion(Interp& interp) : I(interp), t_(&interp.current_thread()) { I.gil.release(I, *t_); }

BlockingRegion::~BlockingRegion() { I.gil.acquire(I, *t_); }

}  // namespace ergo
