// threads.cpp — Scheme threads, channels, sleep and sync/timeout on top of the GIL.
#include "online/threads.hpp"

#include <pthread.h>

#include <chrono>
#include <cmath>
#include <deque>
#include <memory>

#include "core/interrupts.hpp"
#include "print/printer.hpp"
#include "data/numbers.hpp"
#include "data/port.hpp"
#include "vm/vm.hpp"

namespace ergo {

namespace {

constexpr size_t kThreadCxxStack = size_t(64) << 20;
constexpr size_t kThreadSchemeStack = size_t(256) << 20;

// ---------------------------------------------------------------------------
// Thread records
// ---------------------------------------------------------------------------

// The C++ side of a Scheme thread. Shared by the Thread object (through its
// NativeSlot) and the running OS thread, so that it outlives both.
// Invariant: a record holds no heap link of its own (its last reference may
// be dropped without the GIL); its thunk stays reachable through the Thread
// object, which OnlineState keeps while the thread runs.
struct ThreadRecord {
  explicit ThreadRecord(Interp& I) : I(I) {}
  Interp& I;
  ThreadContext ctx;
  std::unique_ptr<Vm> vm;
  Value thunk;
  bool done = false;
  std::condition_variable done_cv;  // waits use the GIL's mutex
};

struct ThreadHandle {
  std::shared_ptr<ThreadRecord> rec;
};

void delete_thread_handle(void* p) { delete static_cast<ThreadHandle*>(p); }

ThreadRecord* record_of(Value t) {
  auto slot = reinterpret_cast<NativeSlot*>(as_generic(t)->raw());
  return static_cast<ThreadHandle*>(slot->ptr)->rec.get();
}

// Report an uncaught error of a thread as Racket does, on standard error.
void report_thread_error(Interp& I, Value payload) {
  std::string msg = I.describe_uncaught(payload);
  I.error_port().write(msg + "\n");
  I.error_port().flush();
}

void* thread_main(void* arg) {
  std::shared_ptr<ThreadRecord> rec = static_cast<ThreadHandle*>(arg)->rec;
  delete static_cast<ThreadHandle*>(arg);
  Interp& I = rec->I;
  init_thread_stack_bounds(rec->ctx.stack);
  I.gil.acquire(I, rec->ctx);
  I.heap.add_thread_stack(&rec->ctx.stack);
  rec->vm = std::make_unique<Vm>(I, kThreadSchemeStack);
  rec->vm->raise_proc = I.main_thread().vm->raise_proc;  // C++ errors raise through Scheme handlers
  rec->ctx.vm = rec->vm.get();
  try {
    I.call0(rec->thunk);
  } catch (UncaughtException& e) {
    if (!rec->ctx.kill_requested) report_thread_error(I, e.payload);
  } catch (SchemeError& e) {
    if (!rec->ctx.kill_requested) report_thread_error(I, e.payload);
  } catch (ThreadKilled&) {
  } catch (OutOfFuel&) {  // the step budget ends every thread, silently
  } catch (ContinuationJump&) {
  }
  rec->vm.reset();
  rec->ctx.vm = nullptr;
  I.heap.remove_thread_stack(&rec->ctx.stack);
  online_state(I).forget(rec.get());
  {
    std::lock_guard<std::mutex> lk(I.gil.mutex());
    if (rec->ctx.kill_requested) I.attention.fetch_sub(1);
    rec->done = true;
    rec->done_cv.notify_all();
    I.gil.release_locked(I, rec->ctx);
  }
  return nullptr;
}

// ---------------------------------------------------------------------------
// Channels: synchronous rendezvous (a put completes when a get takes it)
// ---------------------------------------------------------------------------

struct ChannelWaiter {
  Value value;           // on the waiter's own C++ stack, so scanned while parked
  bool done = false;
  std::condition_variable cv;
  ThreadContext* ctx = nullptr;  // the waiting thread
};

// Complete a waiter's rendezvous (Gil::mutex() held): it runs next.
void complete(Interp& I, ChannelWaiter* w) {
  w->done = true;
  I.gil.reserve(*w->ctx);
  w->cv.notify_one();
}

struct ChannelImpl {
  std::deque<ChannelWaiter*> putters;  // waiting to hand over a value
  std::deque<ChannelWaiter*> getters;  // waiting to receive one
};

void delete_channel(void* p) { delete static_cast<ChannelImpl*>(p); }

ChannelImpl* channel_of(Interp& I, const char* who, Value c) {
  if (!is_type(c, Type::Channel)) throw_wrong_type(I, who, "channel?", c);
  return static_cast<ChannelImpl*>(reinterpret_cast<NativeSlot*>(as_generic(c)->raw())->ptr);
}

template <class Q>
void remove_waiter(Q& q, ChannelWaiter* w) {
  for (auto it = q.begin(); it != q.end(); ++it)
    if (*it == w) {
      q.erase(it);
      return;
    }
}

// Wait on w.cv until w.done or the deadline; the GIL is released meanwhile.
// Returns false on timeout, with the waiter taken off q. An interruption
// (kill-thread, a break) takes it off q too and propagates.
template <class Q>
bool wait_parked(Interp& I, Q& q, ChannelWaiter& w, std::unique_lock<std::mutex>& lk, const double* timeout_s) {
  Clock::time_point until;
  if (timeout_s) until = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(*timeout_s));
  bool ok;
  try {
    ok = wait_interruptible(I, w.cv, lk, timeout_s ? &until : nullptr, [&] { return w.done; });
  } catch (...) {
    if (!lk.owns_lock()) lk.lock();
    if (!w.done) remove_waiter(q, &w);
    lk.unlock();
    throw;
  }
  if (!ok) remove_waiter(q, &w);
  return ok;
}

// put v; with a timeout, false if no receiver came in time
bool channel_put(Interp& I, ChannelImpl* ch, Value v, const double* timeout_s) {
  std::unique_lock<std::mutex> lk(I.gil.mutex());
  if (!ch->getters.empty()) {
    ChannelWaiter* g = ch->getters.front();
    ch->getters.pop_front();
    g->value = v;
    complete(I, g);
    return true;
  }
  if (timeout_s && *timeout_s <= 0) return false;
  ChannelWaiter w;
  w.value = v;
  w.ctx = &I.current_thread();
  ch->putters.push_back(&w);
  return wait_parked(I, ch->putters, w, lk, timeout_s);
}

// get; with a timeout, kUndefined if nothing came in time
Value channel_get(Interp& I, ChannelImpl* ch, const double* timeout_s) {
  std::unique_lock<std::mutex> lk(I.gil.mutex());
  if (!ch->putters.empty()) {
    ChannelWaiter* p = ch->putters.front();
    ch->putters.pop_front();
    Value v = p->value;
    complete(I, p);
    return v;
  }
  if (timeout_s && *timeout_s <= 0) return kUndefined;
  ChannelWaiter w;
  w.ctx = &I.current_thread();
  ch->getters.push_back(&w);
  if (!wait_parked(I, ch->getters, w, lk, timeout_s)) return kUndefined;
  return w.value;
}

double seconds_arg(Interp& I, const char* who, Value v) {
  if (!num::is_real(v) || num::sign(I, v, who) < 0) throw_wrong_type(I, who, "(>=/c 0)", v);
  return num::to_double(v);
}

// ---------------------------------------------------------------------------
// Primitives
// ---------------------------------------------------------------------------

Value p_thread(Interp& I, Value* a, int) {
  Value thunk = a[0];
  if (!(is_closure(thunk) || is_primitive(thunk) || is_type(thunk, Type::CaseLambda)))
    throw_wrong_type(I, "thread", "(-> any)", thunk);
  auto rec = std::make_shared<ThreadRecord>(I);
  rec->thunk = thunk;
  Value obj = I.make_native(new ThreadHandle{rec}, delete_thread_handle, "thread", 1, Type::Thread);
  as_generic(obj)->vals[0] = thunk;
  online_state(I).remember(rec.get(), obj);
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstacksize(&attr, kThreadCxxStack);
  pthread_attr_setdetachstate(&attr, PTHREAD_CREATE_DETACHED);
  pthread_t tid;
  auto* arg = new ThreadHandle{rec};
  {
    // threads get the lock in the order they were created
    std::lock_guard<std::mutex> lk(I.gil.mutex());
    I.gil.reserve(rec->ctx);
  }
  int rc = pthread_create(&tid, &attr, thread_main, arg);
  pthread_attr_destroy(&attr);
  if (rc != 0) {
    {
      std::lock_guard<std::mutex> lk(I.gil.mutex());
      I.gil.cancel_reservation(rec->ctx);
    }
    delete arg;
    online_state(I).forget(rec.get());
    throw_exn(I, ExnKind::Fail, "thread: cannot create a thread");
  }
  return obj;
}

Value p_thread_p(Interp&, Value* a, int) { return Value::boolean(is_type(a[0], Type::Thread)); }

Value p_thread_wait(Interp& I, Value* a, int) {
  if (!is_type(a[0], Type::Thread)) throw_wrong_type(I, "thread-wait", "thread?", a[0]);
  ThreadRecord* rec = record_of(a[0]);
  std::unique_lock<std::mutex> lk(I.gil.mutex());
  wait_interruptible(I, rec->done_cv, lk, nullptr, [&] { return rec->done; });
  return kVoid;
}

Value p_thread_running_p(Interp& I, Value* a, int) {
  if (!is_type(a[0], Type::Thread)) throw_wrong_type(I, "thread-running?", "thread?", a[0]);
  return Value::boolean(!record_of(a[0])->done);
}

Value p_thread_dead_p(Interp& I, Value* a, int) {
  if (!is_type(a[0], Type::Thread)) throw_wrong_type(I, "thread-dead?", "thread?", a[0]);
  return Value::boolean(record_of(a[0])->done);
}

// (kill-thread t): the thread stops at its next safe point or blocking wait.
Value p_kill_thread(Interp& I, Value* a, int) {
  if (!is_type(a[0], Type::Thread)) throw_wrong_type(I, "kill-thread", "thread?", a[0]);
  ThreadRecord* rec = record_of(a[0]);
  if (rec->done || rec->ctx.kill_requested) return kVoid;
  rec->ctx.kill_requested = true;
  if (&rec->ctx == &I.current_thread()) throw ThreadKilled{};
  I.attention.fetch_add(1);
  wake_thread(I, rec->ctx);
  return kVoid;
}

Value p_current_thread(Interp& I, Value*, int) { return online_state(I).current_thread_object(); }

// (sleep [secs]): give other threads the lock for at least secs seconds.
Value p_sleep(Interp& I, Value* a, int n) {
  double secs = n > 0 ? seconds_arg(I, "sleep", a[0]) : 0.0;
  if (secs <= 0) {
    I.gil.yield(I, I.current_thread());
    return kVoid;
  }
  Clock::time_point until = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(secs));
  std::condition_variable cv;  // only interruptions notify it
  std::unique_lock<std::mutex> lk(I.gil.mutex());
  wait_interruptible(I, cv, lk, &until, [&] { return Clock::now() >= until; });
  return kVoid;
}

Value p_make_channel(Interp& I, Value*, int) {
  return I.make_native(new ChannelImpl(), delete_channel, "channel", 0, Type::Channel);
}
Value p_channel_p(Interp&, Value* a, int) { return Value::boolean(is_type(a[0], Type::Channel)); }

Value p_channel_put(Interp& I, Value* a, int) {
  channel_put(I, channel_of(I, "channel-put", a[0]), a[1], nullptr);
  return kVoid;
}

Value p_channel_get(Interp& I, Value* a, int) { return channel_get(I, channel_of(I, "channel-get", a[0]), nullptr); }

Value p_channel_try_get(Interp& I, Value* a, int) {
  double zero = 0;
  Value v = channel_get(I, channel_of(I, "channel-try-get", a[0]), &zero);
  return v.is_undefined() ? kFalse : v;
}

// (channel-put-evt ch v): an event for sync/timeout (vals [channel, value]).
Value p_channel_put_evt(Interp& I, Value* a, int) {
  channel_of(I, "channel-put-evt", a[0]);
  Generic* g = I.heap.make_generic(Type::Other, 3, 0);
  g->vals[0] = I.intern("channel-put-evt");
  g->vals[1] = a[0];
  g->vals[2] = a[1];
  return Value::object(g);
}

// (sync/timeout secs evt): evt is a channel (get), a channel-put-evt, or a
// thread (its end). #f when the time runs out.
Value p_sync_timeout(Interp& I, Value* a, int) {
  double t = a[0].is_false() ? -1 : seconds_arg(I, "sync/timeout", a[0]);
  const double* tp = t < 0 ? nullptr : &t;
  Value evt = a[1];
  if (is_type(evt, Type::Channel)) {
    Value v = channel_get(I, channel_of(I, "sync/timeout", evt), tp);
    return v.is_undefined() ? kFalse : v;
  }
  if (is_type(evt, Type::Other) && as_generic(evt)->vals[0] == I.intern("channel-put-evt")) {
    bool ok = channel_put(I, channel_of(I, "sync/timeout", as_generic(evt)->vals[1]), as_generic(evt)->vals[2], tp);
    return ok ? evt : kFalse;
  }
  if (is_type(evt, Type::Thread)) {
    ThreadRecord* rec = record_of(evt);
    std::unique_lock<std::mutex> lk(I.gil.mutex());
    Clock::time_point until = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(tp ? t : 0));
    bool ok = wait_interruptible(I, rec->done_cv, lk, tp ? &until : nullptr, [&] { return rec->done; });
    return ok ? evt : kFalse;
  }
  throw_wrong_type(I, "sync/timeout", "evt?", evt);
}

const PrimDef kThreadPrims[] = {
    {"thread", p_thread, 1, 1},
    {"thread?", p_thread_p, 1, 1},
    {"thread-wait", p_thread_wait, 1, 1},
    {"thread-running?", p_thread_running_p, 1, 1},
    {"thread-dead?", p_thread_dead_p, 1, 1},
    {"kill-thread", p_kill_thread, 1, 1},
    {"current-thread", p_current_thread, 0, 0},
    {"sleep", p_sleep, 0, 1},
    {"make-channel", p_make_channel, 0, 0},
    {"channel?", p_channel_p, 1, 1},
    {"channel-put", p_channel_put, 2, 2},
    {"channel-get", p_channel_get, 1, 1},
    {"channel-try-get", p_channel_try_get, 1, 1},
    {"channel-put-evt", p_channel_put_evt, 2, 2},
    {"sync/timeout", p_sync_timeout, 2, 2},
};

}  // namespace

// ---------------------------------------------------------------------------
// OnlineState
// ---------------------------------------------------------------------------

OnlineState& online_state(Interp& I) { return *I.online; }

OnlineState::OnlineState(Interp& interp) : I(interp), threads_(interp.heap) {}

void OnlineState::remember(void* rec, Value thread_object) {
  records_.push_back(rec);
  threads_.push_back(thread_object);
}

void OnlineState::forget(void* rec) {
  for (size_t i = 0; i < records_.size(); ++i) {
    if (records_[i] == rec) {
      records_.erase(records_.begin() + long(i));
      threads_.vec().erase(threads_.vec().begin() + long(i));
      return;
    }
  }
}

Value OnlineState::current_thread_object() {
  ThreadContext* me = &I.current_thread();
  for (size_t i = 0; i < records_.size(); ++i)
    if (&static_cast<ThreadRecord*>(records_[i])->ctx == me) return threads_[i];
  if (main_thread_object_.is_empty_slot()) {
    // the main thread: an object for identity only
    auto rec = std::make_shared<ThreadRecord>(I);
    Value obj = I.make_native(new ThreadHandle{rec}, delete_thread_handle, "thread", 1, Type::Thread);
    main_thread_object_ = obj;
    I.roots.push_back(obj);
  }
  return main_thread_object_;
}

void register_thread_primitives(Interp& I) {
  auto state = std::make_unique<OnlineState>(I);
  I.online = state.get();
  I.extensions.push_back(std::move(state));
  I.define_primitives(kThreadPrims);
}

}  // namespace ergo
