// install.cpp — the text layer's families, in installation order.
#include "print/install.hpp"

#include "print/printer.hpp"

namespace ergo {

namespace {
// Error messages show values in print style, through the core's hook.
void install_error_printer(Interp& I) {
  I.hooks.show_value = [](Interp& I, Value v, PrintStyle style) { return print_to_string(I, v, style); };
}

const Installer kTextFamilies[] = {
    {"error printer", install_error_printer, {}},
};
}  // namespace

const Layer kTextLayer{"text", kTextFamilies};

}  // namespace ergo
