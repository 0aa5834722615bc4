// interrupts_impl.hpp — the template part of interrupts.hpp (wait_interruptible).
#pragma once

#include "core/interp.hpp"

namespace ergo {

template <class Done>
bool wait_interruptible(Interp& I, std::condition_variable& cv, std::unique_lock<std::mutex>& lk,
                        const Clock::time_point* until, Done done) {
  ThreadContext& me = I.current_thread();
  if (done()) return true;
  auto stop = [&] { return done() || interruption_pending(I, me); };
  I.gil.release_locked(I, me);
  me.blocked_on = &cv;
  if (until) cv.wait_until(lk, *until, stop);
  else cv.wait(lk, stop);
  me.blocked_on = nullptr;
  I.gil.acquire_locked(I, me, lk);
  if (done()) return true;
  if (interruption_pending(I, me)) {
    lk.unlock();
    check_interruptions(I);
    lk.lock();
  }
  return done();
}

}  // namespace ergo
