// install.cpp — the ERGO layer's families, in installation order.
#include "ergo/install.hpp"

#include "ergo/bat.hpp"
#include "ergo/game.hpp"
#include "ergo/machine.hpp"
#include "ergo/planners.hpp"
#include "ergo/program.hpp"
#include "ergo/search_record.hpp"
#include "ergo/simplan.hpp"
#include "ergo/states.hpp"

namespace ergo {

namespace {
constexpr const char* kStatesScheme[] = {"ergo/states.scm"};

const Installer kErgoFamilies[] = {
    {"basic action theories", register_bat, {}},         // bat.cpp: the ErgoState, its hooks
    {"BAT forms", register_bat_forms, {}},               // bat_forms.cpp
    {"possible states", register_states, kStatesScheme},  // states_forms.cpp
    {"scans over states", register_scan_primitives, {}},  // scan.cpp
    {"programs", register_program_primitives, {}},       // program.cpp
    {"program forms", register_program_forms, {}},       // program_forms.cpp
    {"the machine", register_machine, {}},               // machine.cpp
    {"simple planner", register_simplan, {}},            // simplan.cpp
    {"generalized planners", register_planners, {}},     // planners.cpp
    {"games", register_games, {}},                       // game_play.cpp
    {"sampling", register_sampling, {}},                 // sampling.cpp
    {"search records", register_search_record, {}},     // search_record.cpp: #:why, ,why
};
}  // namespace

const Layer kErgoLayer{"ergo", kErgoFamilies};

}  // namespace ergo
