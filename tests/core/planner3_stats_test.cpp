// Planner 3's stats write every counter under its name, and the smoothing's gain as a fraction.

#include "planner3_stats.h"

#include <catch2/catch.hpp>

namespace dualarm::planner3 {

TEST_CASE("the search's stats write every counter under its name", "[planner3][stats]") {
  SearchStats s;
  s.minima = 3;
  s.one_arm_blocked_by_other = 2;
  s.down_steps = 40;
  Plan plan;
  s.write(plan);
  CHECK(plan.stats.size() == 12);
  CHECK(plan.stats.at("minima") == 3.0);
  CHECK(plan.stats.at("one_arm_blocked_by_other") == 2.0);
  CHECK(plan.stats.at("down_steps") == 40.0);
  CHECK(plan.stats.at("transit_fallbacks") == 0.0);
}

TEST_CASE("the smoothing's stats give the fraction of joint travel removed", "[planner3][stats]") {
  SmoothingStats s;
  Plan plan;
  s.write(plan);
  CHECK(plan.stats.at("smoothing_gain") == 0.0);
  s.before = 4.0;
  s.after = 3.0;
  s.transits_one_arm = 1;
  s.write(plan);
  CHECK_THAT(plan.stats.at("smoothing_gain"), Catch::Matchers::WithinAbs(0.25, 1e-12));
  CHECK(plan.stats.at("transits_one_arm") == 1.0);
  CHECK(plan.stats.at("transits_two_arm") == 0.0);
}

}  // namespace dualarm::planner3
