// install.cpp — the online layer's families, in installation order.
#include "online/install.hpp"

#include "online/online_run.hpp"
#include "online/tcp.hpp"
#include "online/threads.hpp"

namespace ergo {

namespace {
constexpr const char* kOnlineScheme[] = {"ergo/online.scm"};

const Installer kOnlineFamilies[] = {
    {"threads and channels", register_thread_primitives, {}},  // threads.cpp
    {"TCP", register_tcp_primitives, {}},                      // tcp.cpp
    {"online execution", register_online_run, kOnlineScheme},  // online_run.cpp
};
}  // namespace

const Layer kOnlineLayer{"online", kOnlineFamilies};

}  // namespace ergo
