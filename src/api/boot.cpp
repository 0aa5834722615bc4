// boot.cpp — starting an Interp: the natives of every family of the program's layers, then their Scheme files.
#include "api/boot.hpp"

#include <cstdio>
#include <cstdlib>

#include "front/eval.hpp"
#include "core/embedded.hpp"

namespace ergo {

void boot(Interp& I) {
  auto layers = program_layers();
  for (const Layer* layer : layers)
    for (const Installer& family : layer->families)
      if (family.install) family.install(I);
  for (const Layer* layer : layers) {
    for (const Installer& family : layer->families) {
      for (const char* file : family.scheme_files) {
        const char* text = embedded_file(file);
        if (!text) {
          std::fprintf(stderr, "ergo: %s (layer %s, %s) is not embedded in the program\n", file, layer->name,
                       family.family);
          std::abort();
        }
        eval_string(I, text, file);
      }
    }
  }
}

}  // namespace ergo
