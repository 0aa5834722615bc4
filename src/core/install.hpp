// install.hpp — the installer table: what a program installs into an Interp at start, layer by layer.
#pragma once

#include <span>

#include "core/interp.hpp"

namespace ergo {

// As Lua's linit.c, one table says what is installed at start, so that
// nothing is wired by a chain of calls across files and the core knows
// nothing of the layers above it. Each layer lists its own families in its
// install.cpp (data/install.cpp, runtime/install.cpp, front/install.cpp,
// vm/install.cpp, ergo/install.cpp, online/install.cpp); a program lists its
// layers, lowest first (api/programs/*.cpp, one per executable).
//
// Start-up (api/boot.cpp) runs the natives of every family of every layer
// in table order, then loads the Scheme files of every family in table
// order: a Scheme file may use the natives of every layer of the program
// and what the files before it define.
//
// One family of a layer: its natives (primitives, special forms, native
// macros, state and hooks) and its Scheme files (paths under lib/, compiled
// into the binary by cmake/embed.cmake).
struct Installer {
  const char* family;
  void (*install)(Interp& I);                 // null: Scheme files only
  std::span<const char* const> scheme_files;  // loaded in this order
};

// A layer: its name (as in ERGO_LAYERS of CMakeLists.txt) and its families
// in installation order.
struct Layer {
  const char* name;
  std::span<const Installer> families;
};

}  // namespace ergo
