// interrupts.hpp — interruptible blocking waits: kill-thread and breaks (Ctrl-C) end them.
#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>

#include "core/gil.hpp"

namespace ergo {

class Interp;

// A thread has an interruption pending when kill-thread asked it to stop,
// or, for the main thread, when a break (Ctrl-C) is pending.
bool interruption_pending(Interp& I, ThreadContext& t);

// Throw for the current thread's pending interruption: ThreadKilled for a
// killed thread, exn:break ("user break") for a break. Nothing otherwise.
void check_interruptions(Interp& I);

// Wake t out of whatever it is blocked on (a condition variable or a poll)
// so that it notices its interruption. Takes Gil::mutex().
void wake_thread(Interp& I, ThreadContext& t);

// Record a break (from a signal watcher, any thread) and wake the main thread.
void request_break(Interp& I);

// A termination signal (SIGTERM, SIGHUP) asks the main thread to stop at its
// next safe point, where exit_on_signal flushes standard output and error
// and ends the process with status 128 + signo (so what a program printed
// before it was killed is not lost). break_requested holds
// kBreakSignalBase + signo meanwhile.
constexpr int kBreakSignalBase = 1000;
void request_termination(Interp& I, int signo);
[[noreturn]] void exit_on_signal(Interp& I, int signo);

// Wait on cv (with Gil::mutex() held in lk, and the GIL held by the caller)
// until done() or the deadline (none when until is null), releasing the GIL
// meanwhile. Returns done(); on an interruption the GIL is re-acquired and
// the interruption thrown (the caller must have nothing to undo, or catch).
using Clock = std::chrono::steady_clock;
template <class Done>
bool wait_interruptible(Interp& I, std::condition_variable& cv, std::unique_lock<std::mutex>& lk,
                        const Clock::time_point* until, Done done);

// Wait until fd is ready for events (POLLIN or POLLOUT), releasing the GIL
// if it is not ready now. Interruptible: throws as check_interruptions.
void wait_fd(Interp& I, int fd, short events);

}  // namespace ergo

#include "core/interrupts_impl.hpp"
