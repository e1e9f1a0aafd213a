#include "support.h"

#include "dualarm/internal_error.h"
#include "planner_run.h"

#include <catch2/catch.hpp>

#include <string>

using namespace dualarm;
using namespace dualarm::test;

TEST_CASE("a plan its own checker rejects is an internal error, never a failed plan",
          "[planner_run]") {
  const Scene scene = load_scene("tests/data/scenes/p1-free.json");
  PlanContext context(1, 10.0, {});
  detail::PlanRun run(scene, "planner1", context);
  PlanSegment stay;
  stay.kind = SegmentKind::TwoArmTransit;
  stay.waypoints = {scene.start, scene.start};  // ends at the start, not at the goal
  run.plan().segments.push_back(stay);
  CHECK_THROWS_AS(run.certify(), InternalError);
  try {
    run.certify();
  } catch (const InternalError& error) {
    CHECK_THAT(error.what(), Catch::Matchers::StartsWith(
                                 "internal error: planner1 built a plan that the path checker "
                                 "rejects: "));
  }
}
