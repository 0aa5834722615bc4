// online_run.hpp — %ergo-run-online: the ERGO machine with online hooks written in Scheme.
#pragma once

#include "core/interp.hpp"

namespace ergo {

// (%ergo-run-online program apply-exogenous send-endogenous wait-for-exogenous)
// runs program with DoMode::Online; the three procedures implement the
// OnlineHooks of ergo/machine.hpp (lib/ergo/online.scm provides them).
void register_online_run(Interp& I);

}  // namespace ergo
