// machine.hpp — the search machine that executes ERGO programs (ergo-do).
#pragma once

#include "core/interp.hpp"

namespace ergo {

enum class DoMode { First, Offline, Count, Online };

// Hooks of online execution (src/online): exogenous actions arrive, endogenous
// ones leave. Offline runs have none.
class OnlineHooks {
 public:
  virtual ~OnlineHooks() = default;
  // Apply every exogenous action that has arrived, in arrival order.
  virtual void apply_exogenous() = 0;
  // Hand a legal endogenous action to every output interface.
  virtual void send_endogenous(Value action) = 0;
  // (:wait) and (:wait seconds): block until an exogenous action arrives or
  // the time (if any, in seconds) has passed.
  virtual void wait_for_exogenous(Value seconds) = 0;
};

// Execute a program. The result: 'first and 'offline: the list of actions
// or #f; 'count: the number of successful executions; 'online: void when the
// program completes, #f when it fails. Every fluent is restored afterwards.
Value run_program(Interp& I, Value program, DoMode mode, OnlineHooks* online = nullptr);

void register_machine(Interp& I);

}  // namespace ergo
