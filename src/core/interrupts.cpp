// interrupts.cpp — interruption flags, waking blocked threads, and polling a descriptor without the GIL.
#include "core/interrupts.hpp"

#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <cerrno>

#include "core/interp.hpp"
#include "online/threads.hpp"

namespace ergo {

bool interruption_pending(Interp& I, ThreadContext& t) {
  if (t.kill_requested.load()) return true;
  return t.is_main && I.break_requested.load() != 0;
}

void check_interruptions(Interp& I) {
  ThreadContext& me = I.current_thread();
  if (me.kill_requested.load()) throw ThreadKilled{};
  if (!me.is_main) return;
  int b = I.break_requested.exchange(0);
  if (b >= kBreakSignalBase) exit_on_signal(I, b - kBreakSignalBase);
  if (b) throw_exn(I, ExnKind::Break, "user break");
}

void wake_thread(Interp& I, ThreadContext& t) {
  std::lock_guard<std::mutex> lk(I.gil.mutex());
  if (t.blocked_on) t.blocked_on->notify_all();
  int fd = t.wake_fd.load();
  if (fd >= 0) {
    uint64_t one = 1;
    ssize_t r = ::write(fd, &one, sizeof one);
    (void)r;
  }
}

void request_break(Interp& I) {
  I.break_requested.store(1);
  wake_thread(I, I.main_thread());
}

void request_termination(Interp& I, int signo) {
  I.break_requested.store(kBreakSignalBase + signo);
  wake_thread(I, I.main_thread());
}

namespace {
int wake_fd_of(ThreadContext& t) {
  int fd = t.wake_fd.load();
  if (fd < 0) {
    fd = ::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
    t.wake_fd.store(fd);
  }
  return fd;
}
}  // namespace

void wait_fd(Interp& I, int fd, short events) {
  struct pollfd now{fd, events, 0};
  if (::poll(&now, 1, 0) > 0) return;
  ThreadContext& me = I.current_thread();
  int wfd = wake_fd_of(me);
  for (;;) {
    check_interruptions(I);
    bool ready = false;
    {
      BlockingRegion br(I);
      struct pollfd ps[2] = {{fd, events, 0}, {wfd, POLLIN, 0}};
      int n = ::poll(ps, wfd >= 0 ? 2 : 1, -1);
      if (n > 0 && wfd >= 0 && (ps[1].revents & POLLIN)) {
        uint64_t v;
        ssize_t r = ::read(wfd, &v, sizeof v);
        (void)r;
      }
      if (n > 0 && ps[0].revents) ready = true;
      if (n < 0 && errno != EINTR) ready = true;  // let the caller's I/O report the error
    }
    if (ready) return;
  }
}

}  // namespace ergo
