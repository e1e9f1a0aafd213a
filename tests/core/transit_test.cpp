// Transit paths: the arms move with the bar fixed, by best-first search on a joint grid. Every path
// found is certified by the path checker as a two-arm transit of a scene whose start and goal are
// its ends.

#include "dualarm/transit.h"

#include "transit_support.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

namespace dualarm {

using namespace transit_test;

TEST_CASE("a transit with a free straight motion is that motion, without search", "[transit]") {
  const Scene scene = parse_scene(kCrossing);
  const Validity v(scene);
  Config to = scene.start;
  to.arms[0] = {-0.6, 0.4};
  to.arms[1] = {1.8, -0.5};
  const TransitResult r = transit(v, scene.start, to);
  require_path(scene, r, scene.start, to);
  CHECK(r.waypoints.size() == 2);
  CHECK(r.waypoints.back().arms == to.arms);
  CHECK(r.expanded == 0);
}

TEST_CASE("arms whose straight motions sweep through each other fold past one another",
          "[transit]") {
  const Scene scene = parse_scene(kCrossing);
  const Validity v(scene);
  REQUIRE_FALSE(v.is_motion_free(scene.start, scene.goal));
  const TransitResult r = transit(v, scene.start, scene.goal);
  require_path(scene, r, scene.start, scene.goal);
  CHECK(r.waypoints.size() > 2);
  CHECK(r.expanded > 0);
  // to get past, some elbow bends away from its straight start and goal value
  double bend = 0.0;
  for (const Config& c : r.waypoints) {
    bend = std::max({bend, std::abs(c.arms[0][1]), std::abs(c.arms[1][1])});
  }
  CHECK(bend > 0.5);
}

TEST_CASE("where the short straight motion is blocked, a shortcut passes without search",
          "[transit]") {
  // the other way round on some joint, or one arm after the other
  const Scene scene = parse_scene(kCrossing);
  const Validity v(scene);
  REQUIRE_FALSE(v.is_motion_free(scene.start, scene.goal));
  const TransitResult r = transit(v, scene.start, scene.goal, TransitSettings{});
  require_path(scene, r, scene.start, scene.goal);
  CHECK(r.expanded == 0);
  CHECK(r.waypoints.size() <= 3);
}

TEST_CASE("collinear grid steps are merged into one straight motion", "[transit]") {
  const Scene scene = parse_scene(kCrossing);
  const Validity v(scene);
  const TransitResult r = transit(v, scene.start, scene.goal);
  REQUIRE(r.found);
  const double step = TransitSettings{}.step_rad;
  // consecutive motions of one grid joint never keep going the same way
  for (std::size_t w = 0; w + 3 < r.waypoints.size(); ++w) {
    const Config& a = r.waypoints[w];
    const Config& b = r.waypoints[w + 1];
    const Config& c = r.waypoints[w + 2];
    int changed = 0;
    bool same_direction = true;
    for (std::size_t i = 0; i < 2; ++i) {
      for (std::size_t k = 0; k < 2; ++k) {
        const double d1 = b.arms[i][k] - a.arms[i][k];
        const double d2 = c.arms[i][k] - b.arms[i][k];
        if (d1 != 0.0 || d2 != 0.0) ++changed;
        if ((d1 > 0.0) != (d2 > 0.0) || d1 == 0.0 || d2 == 0.0) same_direction = false;
      }
    }
    INFO("waypoint " << w);
    CHECK_FALSE((changed == 1 && same_direction));
  }
  // and the waypoints between the ends lie on the grid
  for (std::size_t w = 1; w + 1 < r.waypoints.size(); ++w) {
    for (std::size_t i = 0; i < 2; ++i) {
      for (std::size_t k = 0; k < 2; ++k) {
        const double n = (r.waypoints[w].arms[i][k] - scene.start.arms[i][k]) / step;
        CHECK_THAT(n - std::round(n), WithinAbs(0.0, 1e-9));
      }
    }
  }
}

TEST_CASE("a joint without stop takes the short way round across +-pi", "[transit]") {
  const Scene scene = parse_scene(kWrap);
  const Validity v(scene);
  const double goal_q1 = -2.4 + kTwoPi;  // the short way from 2.4

  SECTION("in a straight motion when the way is free") {
    Config from = scene.start;
    Config to = scene.goal;
    from.arms[0][1] = 1.0;  // folded, the left arm passes the right one's base
    to.arms[0][1] = 1.0;
    const TransitResult r = transit(v, from, to);
    require_path(scene, r, from, to);
    REQUIRE(r.waypoints.size() == 2);
    CHECK_THAT(r.waypoints.back().arms[0][0], WithinAbs(goal_q1, 1e-12));
  }
  SECTION("by search, folding rather than going the long way round") {
    Config short_way = scene.goal;
    short_way.arms[0][0] = goal_q1;
    REQUIRE_FALSE(v.is_motion_free(scene.start, short_way));
    const TransitResult r = transit(v, scene.start, scene.goal);
    require_path(scene, r, scene.start, scene.goal);
    CHECK(r.waypoints.size() > 2);
    CHECK_THAT(r.waypoints.back().arms[0][0], WithinAbs(goal_q1, 1e-12));
    for (const Config& c : r.waypoints) {
      CHECK(c.arms[0][0] >= 2.4 - 0.2);
      CHECK(c.arms[0][0] <= goal_q1 + 0.2);
    }
  }
}

TEST_CASE("a limited joint goes the long way when the short way crosses its stop", "[transit]") {
  SECTION("with the stop, round through 0, the right arm making way") {
    const Scene scene = parse_scene(kLimited);
    const Validity v(scene);
    REQUIRE_FALSE(v.is_motion_free(scene.start, scene.goal));
    const TransitResult r = transit(v, scene.start, scene.goal);
    require_path(scene, r, scene.start, scene.goal);
    CHECK(r.waypoints.back().arms[0][0] == -2.8);
    bool through_zero = false;
    for (std::size_t w = 0; w < r.waypoints.size(); ++w) {
      const double q1 = r.waypoints[w].arms[0][0];
      CHECK(q1 >= -3.0);
      CHECK(q1 <= 3.0);
      if (w > 0 && (r.waypoints[w - 1].arms[0][0] >= 0.0) != (q1 >= 0.0)) through_zero = true;
    }
    CHECK(through_zero);
  }
  SECTION("without it, straight the short way across pi") {
    const Scene scene = parse_scene(replaced(kLimited, "[[-3, 3], null]", "[null, null]"));
    const Validity v(scene);
    const TransitResult r = transit(v, scene.start, scene.goal);
    require_path(scene, r, scene.start, scene.goal);
    CHECK(r.waypoints.size() == 2);
    CHECK_THAT(r.waypoints.back().arms[0][0], WithinAbs(-2.8 + kTwoPi, 1e-12));
  }
}

TEST_CASE("a one-arm transit keeps the other arm exactly where it is", "[transit]") {
  const Scene scene = parse_scene(kWrap);
  const Validity v(scene);
  TransitSettings settings = grid_only();
  settings.moving = {true, false};
  const TransitResult r = transit(v, scene.start, scene.goal, settings);
  require_path(scene, r, scene.start, scene.goal);
  CHECK(r.waypoints.size() > 2);
  for (const Config& c : r.waypoints) CHECK(c.arms[1] == scene.start.arms[1]);
}

TEST_CASE("a goal the moving arm cannot reach is not found once the grid is exhausted",
          "[transit]") {
  const Scene scene = parse_scene(kPocket);
  const Validity v(scene);
  TransitSettings one_arm = grid_only();
  one_arm.moving = {true, false};
  const TransitResult r = transit(v, scene.start, scene.goal, one_arm);
  CHECK_FALSE(r.found);
  CHECK(r.waypoints.empty());
  // the left arm's reachable grid: under 120 shoulder by 40 elbow nodes, far below the bound
  CHECK(r.expanded > 100);
  CHECK(r.expanded < 120 * 40);

  // when the right arm may make way, the same goal is reached
  const TransitResult both = transit(v, scene.start, scene.goal);
  require_path(scene, both, scene.start, scene.goal);
}

TEST_CASE("a goal in collision is refused without search", "[transit]") {
  const Scene scene = parse_scene(kCrossing);
  const Validity v(scene);
  Config to = scene.start;
  to.arms[0] = {0.0, 0.0};  // the left effector on the right arm's base
  REQUIRE_FALSE(v.is_free(to));
  const TransitResult r = transit(v, scene.start, to);
  CHECK_FALSE(r.found);
  CHECK(r.expanded == 0);
}

TEST_CASE("the search stops at its expansion bound", "[transit]") {
  const Scene scene = parse_scene(kCrossing);
  const Validity v(scene);
  TransitSettings settings = grid_only();
  settings.max_expansions = 5;
  const TransitResult r = transit(v, scene.start, scene.goal, settings);
  CHECK_FALSE(r.found);
  CHECK(r.expanded == 5);
}

TEST_CASE("a cancelled transit stops and the context reports it", "[transit]") {
  const Scene scene = parse_scene(kCrossing);
  const Validity v(scene);
  int calls = 0;
  PlanContext context(1, 60.0, [&calls](double fraction, std::string_view phase) {
    ++calls;
    CHECK(fraction >= 0.0);
    CHECK(fraction <= 1.0);
    CHECK(phase == "transit");
    return false;
  });
  context.report_interval_s = 0.0;
  const TransitResult r = plan_transit(v, scene.start, scene.goal, grid_only(), context);
  CHECK_FALSE(r.found);
  CHECK(r.expanded == 0);
  CHECK(calls == 1);
  CHECK(context.stop_status() == PlanStatus::Cancelled);
}

TEST_CASE("the same transit twice gives the same waypoints bit for bit", "[transit]") {
  const std::string text = GENERATE(std::string(kCrossing), std::string(kLimited));
  const Scene scene = parse_scene(text);
  const Validity v(scene);
  const TransitResult a = transit(v, scene.start, scene.goal);
  const TransitResult b = transit(v, scene.start, scene.goal);
  REQUIRE(a.found);
  CHECK(a.expanded == b.expanded);
  REQUIRE(a.waypoints.size() == b.waypoints.size());
  for (std::size_t w = 0; w < a.waypoints.size(); ++w) {
    CHECK(a.waypoints[w].arms == b.waypoints[w].arms);
  }
}

TEST_CASE("the grid strategy behind the door is the grid search plan_transit runs", "[transit]") {
  const std::string text = GENERATE(std::string(kCrossing), std::string(kLimited));
  const Scene scene = parse_scene(text);
  const Validity v(scene);
  const TransitResult paper = transit(v, scene.start, scene.goal);
  const std::array<TransitStrategy, 2> strategies{straight_transit, grid_transit};
  PlanContext context;
  const TransitResult r =
      plan_transit(v, scene.start, scene.goal, grid_only(), strategies, context);
  REQUIRE(paper.found);
  REQUIRE(r.found);
  CHECK(r.expanded == paper.expanded);
  REQUIRE(r.waypoints.size() == paper.waypoints.size());
  for (std::size_t w = 0; w < r.waypoints.size(); ++w) {
    CHECK(r.waypoints[w].arms == paper.waypoints[w].arms);
  }
}

TEST_CASE("a strategy of its own is asked after the ones before it fail, and only then",
          "[transit]") {
  const Scene scene = parse_scene(kCrossing);
  const Validity v(scene);
  int asked = 0;
  // a stand-in that knows the way: the left arm first, then the right
  const TransitStrategy in_turn = [&asked](const TransitProblem& p, PlanContext&,
                                           TransitResult& result) {
    ++asked;
    CHECK(p.joints.size() == 4);
    Config mid = p.from;
    mid.arms[0] = p.to.arms[0];
    result.waypoints = {p.from, mid, transit_goal_near(p, mid)};
    return true;
  };
  const std::array<TransitStrategy, 2> strategies{straight_transit, in_turn};
  PlanContext context;
  const TransitResult r =
      plan_transit(v, scene.start, scene.goal, TransitSettings{}, strategies, context);
  CHECK(asked == 1);
  CHECK(r.found);
  CHECK(r.waypoints.size() == 3);
  CHECK(r.expanded == 0);

  // a free straight motion needs no other strategy
  Config near = scene.start;
  near.arms[0] = {-0.6, 0.4};
  CHECK(plan_transit(v, scene.start, near, TransitSettings{}, strategies, context).found);
  CHECK(asked == 1);
  // and a blocked end none at all
  Config blocked = scene.start;
  blocked.arms[0] = {0.0, 0.0};  // the left arm through the right one's base
  REQUIRE_FALSE(v.is_free(blocked));
  CHECK_FALSE(plan_transit(v, scene.start, blocked, TransitSettings{}, strategies, context).found);
  CHECK(asked == 1);
}

TEST_CASE("transit_goal_near turns the joints without stop to the target nearest a configuration",
          "[transit]") {
  const Scene scene = parse_scene(kWrap);
  const Validity v(scene);
  const TransitSettings settings;
  const TransitProblem p = transit_problem(v, scene.start, scene.goal, settings);
  REQUIRE(p.joints.size() == 4);
  // the shoulder of the left arm from 2.4 rad: -2.4 is nearest as -2.4 + 2 pi
  const Config goal = transit_goal_near(p, scene.start);
  CHECK_THAT(goal.arms[0][0], WithinAbs(-2.4 + 2.0 * kPi, 1e-12));
  CHECK(goal.arms[1] == scene.goal.arms[1]);
}

}  // namespace dualarm
