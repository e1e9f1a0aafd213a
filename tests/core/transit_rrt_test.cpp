// The sampling strategy of the transit door: RRT-Connect in the moving joints' space. Every path
// it finds is certified by the path checker; the same seed gives the same path.

#include "dualarm/transit.h"

#include "dualarm/kinematics.h"
#include "dualarm/plan_io.h"
#include "dualarm/random.h"
#include "transit_support.h"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace dualarm {

using namespace transit_test;

namespace {

TransitResult rrt(const Validity& v, const Config& from, const Config& to, std::uint64_t seed,
                  const RrtSettings& rrt_settings = {}, TransitSettings settings = {}) {
  const TransitProblem problem = transit_problem(v, from, to, settings);
  PlanContext context;
  TransitResult r;
  r.found = rrt_transit(problem, rrt_settings, seed, context, r);
  CHECK(context.stop_status() == PlanStatus::Solved);
  return r;
}

}  // namespace

TEST_CASE("RRT-Connect finds a certified transit where the straight motion is blocked",
          "[transit_rrt]") {
  const std::string text =
      GENERATE(std::string(kCrossing), std::string(kWrap), std::string(kLimited));
  const Scene scene = parse_scene(text);
  INFO(scene.name);
  const Validity v(scene);
  REQUIRE(v.is_free(scene.start));
  REQUIRE(v.is_free(scene.goal));
  const std::uint64_t seed = GENERATE(1u, 2u, 3u);
  const TransitResult r = rrt(v, scene.start, scene.goal, seed);
  require_path(scene, r, scene.start, scene.goal);
  CHECK(r.expanded >= 2);
}

TEST_CASE("RRT-Connect keeps limited joints within their stops", "[transit_rrt]") {
  // kLimited's shoulder stops at +-3 rad: the way round through pi is closed
  const Scene scene = parse_scene(kLimited);
  const Validity v(scene);
  const TransitResult r = rrt(v, scene.start, scene.goal, 7);
  require_path(scene, r, scene.start, scene.goal);
  for (const Config& c : r.waypoints) {
    CHECK(c.arms[0][0] >= -3.0);
    CHECK(c.arms[0][0] <= 3.0);
  }
}

TEST_CASE("RRT-Connect gives the same path for the same seed", "[transit_rrt]") {
  const Scene scene = parse_scene(kCrossing);
  const Validity v(scene);
  const TransitResult a = rrt(v, scene.start, scene.goal, 11);
  const TransitResult b = rrt(v, scene.start, scene.goal, 11);
  REQUIRE(a.found);
  REQUIRE(b.found);
  CHECK(a.expanded == b.expanded);
  REQUIRE(a.waypoints.size() == b.waypoints.size());
  for (std::size_t w = 0; w < a.waypoints.size(); ++w) {
    CHECK(a.waypoints[w].arms == b.waypoints[w].arms);
  }
}

TEST_CASE("RRT-Connect's partial shortcuts shorten its path and keep it certified",
          "[transit_rrt]") {
  const Scene scene = parse_scene(kCrossing);
  const Validity v(scene);
  RrtSettings greedy_only;
  greedy_only.shortcut_trials = 0;
  double longer = 0.0;
  double shorter = 0.0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const TransitResult a = rrt(v, scene.start, scene.goal, seed, greedy_only);
    const TransitResult b = rrt(v, scene.start, scene.goal, seed);
    require_path(scene, a, scene.start, scene.goal);
    require_path(scene, b, scene.start, scene.goal);
    const double ta = path_travel(a.waypoints);
    const double tb = path_travel(b.waypoints);
    CHECK(tb <= ta + 1e-12);  // the same tree: each accepted shortcut is shorter
    longer += ta;
    shorter += tb;
  }
  CHECK(shorter < longer);
}

TEST_CASE("RRT-Connect gives the same path natively and in wasm", "[transit_rrt]") {
  // Golden: a change to the draws, the trees, the shortcuts or the arithmetic shows here, in both
  // builds.
  const auto digest = [](const char* text, std::uint64_t seed) {
    const Scene scene = parse_scene(text);
    const Validity v(scene);
    const TransitResult r = rrt(v, scene.start, scene.goal, seed);
    REQUIRE(r.found);
    Plan plan;
    plan.status = PlanStatus::Solved;
    PlanSegment seg;
    seg.kind = SegmentKind::TwoArmTransit;
    seg.waypoints = r.waypoints;
    plan.segments = {seg};
    return plan_digest(plan);
  };
  CHECK(digest(kCrossing, 11) == "d24e3ee5d10465cc");
  CHECK(digest(kLimited, 7) == "d539a5c693c06b9c");
  CHECK(digest(kWrap, 3) == "dc5836b892768de0");
}

TEST_CASE("RRT-Connect moves only the arms the problem moves", "[transit_rrt]") {
  const Scene scene = parse_scene(kCrossing);
  const Validity v(scene);
  Config to = scene.start;
  to.arms[0] = scene.goal.arms[0];
  REQUIRE(v.is_free(to));
  TransitSettings one_arm;
  one_arm.moving = {true, false};
  const TransitResult r = rrt(v, scene.start, to, 3, {}, one_arm);
  require_path(scene, r, scene.start, to);
  for (const Config& c : r.waypoints) CHECK(c.arms[1] == scene.start.arms[1]);
}

TEST_CASE("RRT-Connect gives up when its samples are spent or its context stops it",
          "[transit_rrt]") {
  // kPocket's goal is reachable only if the right arm makes way: with the left arm alone, never
  const Scene scene = parse_scene(kPocket);
  const Validity v(scene);
  TransitSettings left_only;
  left_only.moving = {true, false};
  Config to = scene.start;
  to.arms[0] = scene.goal.arms[0];
  REQUIRE(v.is_free(to));
  RrtSettings few;
  few.max_samples = 300;
  const TransitResult r = rrt(v, scene.start, to, 5, few, left_only);
  CHECK_FALSE(r.found);
  CHECK(r.waypoints.empty());
  CHECK(r.expanded >= 1);

  // both arms moving it is found, unless the context stops it first
  const TransitProblem problem = transit_problem(v, scene.start, scene.goal, TransitSettings{});
  int polls = 0;
  PlanContext context;
  context.cancel = [&polls] { return ++polls > 0; };
  TransitResult stopped;
  CHECK_FALSE(rrt_transit(problem, {}, 5, context, stopped));
  CHECK(context.stop_status() == PlanStatus::Cancelled);
  CHECK(polls == 1);
  CHECK(stopped.expanded == 2);  // the two roots, nothing drawn
  const TransitResult both = rrt(v, scene.start, scene.goal, 5);
  require_path(scene, both, scene.start, scene.goal);
}

TEST_CASE("RRT-Connect behind the door: asked after the paper's strategies fail", "[transit_rrt]") {
  const Scene scene = parse_scene(kPocket);
  const Validity v(scene);
  TransitSettings settings;
  settings.max_expansions = 50;  // the grid gives up at once
  const std::array<TransitStrategy, 4> strategies{straight_transit, shortcut_transit, grid_transit,
                                                  rrt_strategy(9)};
  PlanContext context;
  const TransitResult r = plan_transit(v, scene.start, scene.goal, settings, strategies, context);
  require_path(scene, r, scene.start, scene.goal);
  PlanContext grid_context;
  const std::array<TransitStrategy, 3> paper{straight_transit, shortcut_transit, grid_transit};
  CHECK_FALSE(plan_transit(v, scene.start, scene.goal, settings, paper, grid_context).found);
}

}  // namespace dualarm
