// types.hpp — the object kinds and Interp extension slots of the ERGO layer, numbered after the core's.
#pragma once

#include "core/interp.hpp"

namespace ergo {

inline constexpr Type kTypeProgramNode = Type(uint8_t(Type::kFirstExtension) + 0);  // a program: ergo/program.hpp
inline constexpr Type kTypeAction = Type(uint8_t(Type::kFirstExtension) + 1);       // an action definition: ergo/bat.hpp
// A success or failure continuation of the ERGO machine: ergo/machine.cpp.
inline constexpr Type kTypeErgoFrame = Type(uint8_t(Type::kFirstExtension) + 2);
// An immutable set of possible states, and the values of one fluent in each: ergo/states.hpp.
inline constexpr Type kTypeStateSet = Type(uint8_t(Type::kFirstExtension) + 3);
inline constexpr Type kTypeStateColumn = Type(uint8_t(Type::kFirstExtension) + 4);
// Scratch object of a loop over states (accumulator, effects builder): ergo/states_forms.cpp.
inline constexpr Type kTypeStateScan = Type(uint8_t(Type::kFirstExtension) + 5);
// The first kind free for the layers above.
inline constexpr uint8_t kErgoTypesEnd = uint8_t(Type::kFirstExtension) + 6;

// The ErgoState's slot (bat.hpp), and the first slot free for the layers above.
inline constexpr int kErgoStateSlot = Interp::kFirstExtensionSlot;
inline constexpr int kErgoSlotsEnd = kErgoStateSlot + 1;

// A set! of a fluent's cell goes through the store hook (see bat.cpp).
constexpr uint64_t kCellFluent = kCellStoreHook;

}  // namespace ergo
