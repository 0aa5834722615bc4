// ergo.cpp — registration of every part of the ERGO engine.
#include "ergo/ergo.hpp"

#include "ergo/bat.hpp"
#include "ergo/game.hpp"
#include "ergo/machine.hpp"
#include "ergo/planners.hpp"
#include "ergo/program.hpp"
#include "ergo/simplan.hpp"

namespace ergo {

void register_sampling(Interp& I);
void register_search_record(Interp& I);

void register_ergo(Interp& I) {
  register_bat(I);
  register_program_primitives(I);
  register_program_forms(I);
  register_machine(I);
  register_simplan(I);
  register_planners(I);
  register_games(I);
  register_sampling(I);
  register_search_record(I);
}

}  // namespace ergo
