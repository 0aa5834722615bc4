// machine.hpp — the search machine that executes ERGO programs (ergo-do).
#pragma once

#include "core/interp.hpp"

namespace ergo {

enum class DoMode { First, Offline, Count, Online, Branching };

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

// Hooks of branching execution (ergo-gendo, gendo.cpp). At each action the
// possible states split by sensing result, and the rest of the program must
// succeed for every group, each with its own states.
class BranchHooks {
 public:
  virtual ~BranchHooks() = default;
  // Is the action known to be legal (in every possible state)?
  virtual bool legal(Value action) = 0;
  // The groups after a legal action: a vector of (result . states) pairs,
  // at least one, in the order they are to be solved.
  virtual Value split(Value action) = 0;
};

// Execute a program. The result: 'first and 'offline: the list of actions
// or #f; 'count: the number of successful executions; 'online: void when the
// program completes, #f when it fails; 'branching (with hooks): the list of
// chains (a1 r1 a2 r2 ...), one per group of states, of the first execution
// where every group succeeds, or #f. Every fluent is restored afterwards.
Value run_program(Interp& I, Value program, DoMode mode, OnlineHooks* online = nullptr,
                  BranchHooks* branch = nullptr);

void register_machine(Interp& I);

}  // namespace ergo
