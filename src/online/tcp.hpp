// tcp.hpp — Racket's TCP procedures (tcp-listen, tcp-accept, tcp-connect, tcp-close, ...) on Boost.Asio.
#pragma once

#include "core/interp.hpp"

namespace ergo {

void register_tcp_primitives(Interp& I);

}  // namespace ergo
