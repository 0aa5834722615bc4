// threads.hpp — Scheme threads and the online state owned by the Interp.
#pragma once

#include <vector>

#include "core/interp.hpp"

namespace ergo {

// Threads that are running, kept alive (with their thunks) until they end.
class OnlineState : public Interp::Extension {
 public:
  explicit OnlineState(Interp& I);
  Interp& I;

  void remember(void* record, Value thread_object);
  void forget(void* record);
  Value current_thread_object();

 private:
  std::vector<void*> records_;  // ThreadRecord*, parallel to threads_
  RootedValues threads_;
  Value main_thread_object_;
};

OnlineState& online_state(Interp& I);

void register_thread_primitives(Interp& I);

}  // namespace ergo
