// Planner 3's transit aims: the goal sector's angle test, modulo 2 pi.

#include "planner3_aims.h"

#include <catch2/catch.hpp>

namespace dualarm::planner3 {

TEST_CASE("in_sector takes angles modulo two pi, bounds included", "[planner3][aims]") {
  CHECK(in_sector(0.5, 0.0, 1.0));
  CHECK(in_sector(0.5 + kTwoPi, 0.0, 1.0));
  CHECK(in_sector(0.5 - kTwoPi, 0.0, 1.0));
  CHECK(in_sector(1.0, 0.0, 1.0));
  CHECK_FALSE(in_sector(1.5, 0.0, 1.0));
  // a sector across pi: [3, 3.5]
  CHECK(in_sector(-2.9, 3.0, 3.5));
  CHECK_FALSE(in_sector(-2.5, 3.0, 3.5));
}

}  // namespace dualarm::planner3
