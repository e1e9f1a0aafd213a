// Planner 3's potentials: the joint-range comfort, and NF1 over the bar's own configurations
// (steps from the goal, theta wrapping, blocked points unreached).

#include "planner3_potential.h"

#include <catch2/catch.hpp>

#include <cstdint>

namespace dualarm::planner3 {
namespace {

Scene arms_with_limits() {
  Scene scene;
  for (Arm& arm : scene.arms) {
    arm.links = {1.0, 1.0, 0.5};
    arm.limits = {{false, 0.0, 0.0}, {true, -1.0, 1.0}, {true, 0.0, 2.0}};
  }
  return scene;
}

// A bar grid of nx x 1 x ntheta points, all free but those listed.
BarGrid bar_grid(int nx, int ntheta, std::initializer_list<std::array<int, 2>> blocked) {
  BarGrid bars;
  bars.spec.nx = nx;
  bars.spec.ny = 1;
  bars.spec.ntheta = ntheta;
  bars.free.assign(static_cast<std::size_t>(nx * ntheta), 1);
  for (const auto& [i, k] : blocked) bars.free[static_cast<std::size_t>(bars.index(i, 0, k))] = 0;
  return bars;
}

}  // namespace

TEST_CASE("comfort is zero at the middle of the limited joints and one at a stop",
          "[planner3][potential]") {
  const Scene scene = arms_with_limits();
  Config q;
  q.arms = {std::vector<double>{3.0, 0.0, 1.0}, std::vector<double>{-2.0, 0.0, 1.0}};
  // the first joint has no stop: its value does not count
  CHECK_THAT(comfort_of(scene, q), Catch::Matchers::WithinAbs(0.0, 1e-12));
  q.arms[1][2] = 2.0;
  CHECK_THAT(comfort_of(scene, q), Catch::Matchers::WithinAbs(1.0, 1e-12));
  q.arms[0][1] = -0.5;
  CHECK_THAT(comfort_of(scene, q), Catch::Matchers::WithinAbs(1.25, 1e-12));
}

TEST_CASE(
    "cobj_nf1 counts steps from the goal, theta wrapping, and leaves blocked points "
    "unreached",
    "[planner3][potential]") {
  PlanContext context(1, 10.0);
  bool stopped = false;
  // x in [0, 4), theta in [0, 6); the point (2, theta 3) is blocked
  const BarGrid bars = bar_grid(4, 6, {{2, 3}});
  const CobjField f = cobj_nf1(bars, {0, 0, 0}, context, stopped);
  REQUIRE_FALSE(stopped);
  CHECK(f.steps(0, 0, 0) == 0);
  CHECK(f.steps(3, 0, 0) == 3);
  // theta 5 is one step from theta 0 the other way round
  CHECK(f.steps(0, 0, 5) == 1);
  CHECK(f.steps(0, 0, 3) == 3);
  CHECK(f.steps(2, 0, 3) == kUnreachedSteps);
  CHECK(f.steps(3, 0, 3) == 6);
}

TEST_CASE("cobj_nf1 leaves points cut off from the goal unreached", "[planner3][potential]") {
  PlanContext context(1, 10.0);
  bool stopped = false;
  // x = 1 blocked at every theta: x = 2 and 3 are cut off from the goal at x = 0
  const BarGrid bars = bar_grid(4, 3, {{1, 0}, {1, 1}, {1, 2}});
  const CobjField f = cobj_nf1(bars, {0, 0, 1}, context, stopped);
  REQUIRE_FALSE(stopped);
  CHECK(f.steps(0, 0, 2) == 1);
  for (int k = 0; k < 3; ++k) {
    CHECK(f.steps(2, 0, k) == kUnreachedSteps);
    CHECK(f.steps(3, 0, k) == kUnreachedSteps);
  }
}

}  // namespace dualarm::planner3
