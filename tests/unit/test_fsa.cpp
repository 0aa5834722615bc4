// test_fsa.cpp — unit tests of PlanTrail, the FSA plan under construction shared by the planners.
#include <catch2/catch.hpp>

#include "ergo/fsa.hpp"

using namespace ergo;

TEST_CASE("PlanTrail: actions and transitions of plan states", "[fsa]") {
  PlanTrail p;
  CHECK(p.act_of(1) == -1);
  CHECK(p.next_of(1, 0) == -1);
  p.add(1, 2, 7, 0);  // state 1 does action 7; on result 0 go to 2
  p.add(2, 1, 5, 3);
  p.add(1, 0, 7, 4);
  CHECK(p.size() == 3);
  CHECK(p.act_of(1) == 7);
  CHECK(p.act_of(2) == 5);
  CHECK(p.act_of(0) == -1);
  CHECK(p.next_of(1, 0) == 2);
  CHECK(p.next_of(1, 4) == 0);
  CHECK(p.next_of(1, 3) == -1);
  CHECK(p.next_of(2, 3) == 1);
}

TEST_CASE("PlanTrail: truncation takes transitions back, newest first", "[fsa]") {
  PlanTrail p(4);
  p.add(1, 2, 1, 0);
  size_t mark = p.size();
  p.add(2, 3, 2, 0);
  p.add(3, 1, 3, 1);
  p.add(1, 3, 1, 1);
  CHECK(p.next_of(1, 1) == 3);
  p.truncate(mark);
  CHECK(p.size() == 1);
  CHECK(p.act_of(2) == -1);
  CHECK(p.act_of(3) == -1);
  CHECK(p.next_of(1, 1) == -1);
  CHECK(p.next_of(1, 0) == 2);
  // a state can be given a different action once its transitions are gone
  p.add(2, 0, 9, 0);
  CHECK(p.act_of(2) == 9);
  p.truncate(0);
  CHECK(p.size() == 0);
  CHECK(p.act_of(1) == -1);
}
