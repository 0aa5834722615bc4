// types.hpp — the object kinds and Interp extension slots of the online layer, numbered after the ERGO layer's.
#pragma once

#include "ergo/types.hpp"

namespace ergo {

inline constexpr Type kTypeChannel = Type(kErgoTypesEnd + 0);
inline constexpr Type kTypeThread = Type(kErgoTypesEnd + 1);
inline constexpr Type kTypeSemaphore = Type(kErgoTypesEnd + 2);
inline constexpr uint8_t kOnlineTypesEnd = kErgoTypesEnd + 3;
inline constexpr int kOnlineStateSlot = kErgoSlotsEnd;  // OnlineState (threads.hpp)
inline constexpr int kTcpStateSlot = kErgoSlotsEnd + 1;     // the Asio context of the sockets (tcp.cpp)
static_assert(kOnlineTypesEnd <= uint8_t(Type::kCount), "too many object kinds for the print hooks");

}  // namespace ergo
