// install.cpp — the data layer's families, in installation order.
#include "data/install.hpp"

#include "data/port.hpp"

namespace ergo {

namespace {
const Installer kDataFamilies[] = {
    {"standard ports", install_standard_ports, {}},
};
}  // namespace

const Layer kDataLayer{"data", kDataFamilies};

}  // namespace ergo
